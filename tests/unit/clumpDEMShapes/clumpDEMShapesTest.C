/*---------------------------------------------------------------------------*\
  blockSettling: unit tests of clumpDEM shapes: mass, centre of mass and
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
  inertia of the UNION of overlapping elements vs exact formulas.
\*---------------------------------------------------------------------------*/

#include "clumpDEMTestTools.H"
#include "unionIntegrator.H"
#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

using namespace clumpDEMTest;

namespace
{

//- Gauss-Legendre 5 points on [a, b]: exact for polynomials of degree <= 9
template<class F>
double gauss5(double a, double b, const F& f)
{
    const double x[5] = {0, -0.5384693101056831, 0.5384693101056831,
        -0.9061798459386640, 0.9061798459386640};
    const double w[5] = {0.5688888888888889, 0.4786286704993665,
        0.4786286704993665, 0.2369268850561891, 0.2369268850561891};
    double s = 0;
    for (int i = 0; i < 5; ++i) s += w[i]*f(0.5*(a + b) + 0.5*(b - a)*x[i]);
    return 0.5*(b - a)*s;
}

}


TEST(clumpDEMShapes, singleDiscAndSphere)
{
    const double r = 0.3, D = 0.7;
    shape d("d", {{vector(1, 2, 0), r}}, 2, D);
    EXPECT_NEAR(d.volume(), pi*r*r*D, 1e-14);
    EXPECT_NEAR(d.inertiaPerDensity()(2, 2), pi*r*r*r*r/2*D, 1e-15);
    EXPECT_NEAR((d.originalCentre() - vector(1, 2, 0)).norm(), 0, 1e-14);
    EXPECT_NEAR(d.elements()[0].offset.norm(), 0, 1e-14);

    shape s("s", {{vector(1, 2, 3), r}}, 3, 1);
    const double V = 4.0/3.0*pi*r*r*r;
    EXPECT_NEAR(s.volume(), V, 1e-12*V);
    for (int k = 0; k < 3; ++k)
    {
        EXPECT_NEAR(s.inertiaPerDensity()(k, k), 0.4*V*r*r, 1e-10*V*r*r);
    }
    EXPECT_NEAR(s.inertiaPerDensity()(0, 1), 0, 1e-12*V*r*r);
}


TEST(clumpDEMShapes, twoOverlappingDiscsLens)
{
    // Union = 2 discs - lens; lens area 2 r^2 acos(d/2r) - (d/2) sqrt(4r^2 - d^2).
    // Polar moment about the midpoint by slicing along the centre line x:
    // at x > 0 the union's chord is the right disc's: I = 2 int (x^2 2s + 2s^3/3)
    const double r = 1, D = 0.5;
    for (double d : {0.3, 1.0, 1.7})
    {
        shape s("two", {{vector(0, 0, 0), r}, {vector(d, 0, 0), r}}, 2, D);
        const double lens = 2*r*r*std::acos(d/(2*r)) - 0.5*d*std::sqrt(4*r*r - d*d);
        const double A = 2*pi*r*r - lens;
        EXPECT_NEAR(s.volume(), A*D, 1e-12*A) << "d = " << d;

        // Exact polar moment: Ix (about the centre line) + Iy, numerically
        // exact by substitution x = d/2 + r sin(t) (smooth integrand)
        double J = 0;
        const int n = 20000;
        for (int i = 0; i < n; ++i)
        {
            // midpoint rule in t over the right half: x from 0 to d/2 + r
            const double t0 = std::asin(-d/(2*r)), t1 = pi/2;
            const double t = t0 + (i + 0.5)*(t1 - t0)/n;
            const double x = d/2 + r*std::sin(t), dx = r*std::cos(t)*(t1 - t0)/n;
            const double h = r*std::cos(t);     // half chord
            J += (x*x*2*h + 2*h*h*h/3)*dx;
        }
        J *= 2;
        EXPECT_NEAR(s.inertiaPerDensity()(2, 2), J*D, 1e-7*J) << "d = " << d;
        // Centre of mass midway; offsets are relative to it
        EXPECT_NEAR(s.originalCentre().x(), d/2, 1e-13);
        EXPECT_NEAR(s.elements()[0].offset.x(), -d/2, 1e-13);
        // Not the sum of the discs (which double counts the overlap)
        EXPECT_LT(s.volume(), 2*pi*r*r*D*(1 - 1e-3));
    }
}


TEST(clumpDEMShapes, twoOverlappingSpheres)
{
    // Centres at +-d/2 on x: slices x = const are single discs of radius
    // rho(x) of the nearer sphere: V = int pi rho^2, Ixx = int pi rho^4/2,
    // Iyy = int (pi rho^4/4 + x^2 pi rho^2)  (polynomials: Gauss exact)
    const double r = 0.5;
    for (double d : {0.2, 0.6, 0.9})
    {
        shape s("two", {{vector(-d/2, 0, 0), r}, {vector(d/2, 0, 0), r}}, 3, 1);
        auto rho2 = [&](double x) { return r*r - (x - d/2)*(x - d/2); };
        const double b = d/2 + r;
        const double V = 2*gauss5(0, b, [&](double x) { return pi*rho2(x); });
        const double Ixx = 2*gauss5(0, b, [&](double x) { return pi*rho2(x)*rho2(x)/2; });
        const double Iyy = 2*gauss5(0, b, [&](double x) { return pi*rho2(x)*rho2(x)/4 + x*x*pi*rho2(x); });
        const double lens = pi*(4*r + d)*(2*r - d)*(2*r - d)/12;
        EXPECT_NEAR(V, 2*4.0/3.0*pi*r*r*r - lens, 1e-14);
        EXPECT_NEAR(s.volume(), V, 1e-9*V) << "d = " << d;
        EXPECT_NEAR(s.inertiaPerDensity()(0, 0), Ixx, 1e-8*Ixx) << "d = " << d;
        EXPECT_NEAR(s.inertiaPerDensity()(1, 1), Iyy, 1e-8*Iyy) << "d = " << d;
        EXPECT_NEAR(s.inertiaPerDensity()(2, 2), Iyy, 1e-8*Iyy) << "d = " << d;
        EXPECT_NEAR(s.inertiaPerDensity()(0, 1), 0, 1e-10*Iyy);
    }
}


TEST(clumpDEMShapes, namedShapes)
{
    const double r = 0.1, D = 0.2;
    // Touching square: no overlap, union = sum; centres at distance sqrt(2) r
    const shape sq = shape::named("square2x2", r, 0, 0, "sq", 2, D);
    ASSERT_EQ(sq.elements().size(), 4u);
    EXPECT_NEAR(sq.volume(), 4*pi*r*r*D, 1e-12*sq.volume());
    EXPECT_NEAR(sq.inertiaPerDensity()(2, 2), 4*(pi*r*r*r*r/2 + pi*r*r*2*r*r)*D, 1e-11*sq.volume()*r*r);
    EXPECT_NEAR(sq.boundingRadius(), std::sqrt(2.0)*r + r, 1e-14);

    // Overlapping plate of 4 (spacing 1.5 r): 4 discs - 3 lenses
    const double s = 1.5*r;
    const shape p = shape::named("plate", r, s, 4, "plate", 2, D);
    const double lens = 2*r*r*std::acos(s/(2*r)) - 0.5*s*std::sqrt(4*r*r - s*s);
    EXPECT_NEAR(p.volume(), (4*pi*r*r - 3*lens)*D, 1e-12*p.volume());
    double xs = 0;
    for (const element& e : p.elements()) xs += e.offset.x();
    EXPECT_NEAR(xs, 0, 1e-14);

    EXPECT_EQ(shape::named("triangle", r, 0, 0, "t", 2, D).elements().size(), 3u);
    const shape c = shape::named("cross", r, 0, 0, "c", 3, 1);
    ASSERT_EQ(c.elements().size(), 5u);
    EXPECT_NEAR(c.volume(), 5*4.0/3.0*pi*r*r*r, 1e-9*c.volume());
    // Cross of touching spheres: Izz = 5 (2/5) m r^2 + 4 m (2r)^2 per density
    const double m = 4.0/3.0*pi*r*r*r;
    EXPECT_NEAR(c.inertiaPerDensity()(2, 2), 5*0.4*m*r*r + 4*m*4*r*r, 1e-8*m*r*r);
}


TEST(clumpDEMShapes, badInputNamesTheShapeAndElement)
{
    auto message = [](auto f) -> std::string
    {
        try { f(); } catch (const inputError& e) { return e.what(); }
        return "no error";
    };
    EXPECT_NE(message([]{ shape("empty", {}, 2, 1); }).find("empty has no elements"), std::string::npos);
    const std::string m1 = message([]{ shape("neg", {{vector::Zero(), 1}, {vector(1, 0, 0), -1}}, 2, 1); });
    EXPECT_NE(m1.find("shape neg: element 1"), std::string::npos) << m1;
    EXPECT_NE(m1.find("radius"), std::string::npos) << m1;
    const std::string m2 = message([]{ shape("z", {{vector(0, 0, 0.1), 1}}, 2, 1); });
    EXPECT_NE(m2.find("element 0 has z offset"), std::string::npos) << m2;
    const std::string m3 = message([]{ shape::named("plate", 1, 0, 0, "p0", 2, 1); });
    EXPECT_NE(m3.find("p0"), std::string::npos) << m3;
    const std::string m4 = message([]{ shape::named("hexagon", 1, 0, 0, "hx", 2, 1); });
    EXPECT_NE(m4.find("unknown kind hexagon"), std::string::npos) << m4;
}


// The named shapes come from one table: every kind (and alias) builds its
// elements through shape::named, and an unknown kind lists the table
TEST(clumpDEMShapes, namedShapesComeFromTheTable)
{
    const std::string names = shape::kindNames();
    for (const char* kind : {"plate", "square", "triangle", "cross"})
    {
        EXPECT_NE(names.find(kind), std::string::npos) << names;
    }
    for (const shapeKind& k : shape::kinds())
    {
        const int n = k.counted ? 3 : 0;
        const shape s = shape::named(k.name, 0.01, 0.03, n, "s", k.nDim == 3 ? 3 : 2, 1);
        EXPECT_EQ(s.elements().size(), k.centres(0.03, n, 1).size()) << k.name;
        EXPECT_FALSE(k.description.empty()) << k.name;
        EXPECT_EQ(shape::findKind(k.name), &k);
        for (const std::string& alias : k.aliases)
        {
            EXPECT_EQ(shape::findKind(alias), &k) << alias;
        }
    }
    EXPECT_EQ(shape::findKind("square2x2"), shape::findKind("square"));
    EXPECT_EQ(shape::findKind("hexagon"), nullptr);
    try
    {
        shape::named("hexagon", 1, 0, 0, "hx", 2, 1);
        ADD_FAILURE() << "no error for an unknown kind";
    }
    catch (const inputError& e)
    {
        EXPECT_NE(std::string(e.what()).find(names), std::string::npos) << e.what();
    }
}


// ---------------------------------------------------------------------------
// 3D named shapes (issue 20): armour units as clumps of spheres

namespace
{

double sqr(const double x) { return x*x; }

//- Volume of the lens of two spheres of radius r whose centres are d apart
double sphereLens(double r, double d)
{
    return d < 2*r ? pi*(4*r + d)*sqr(2*r - d)/12 : 0;
}

//- Volume, centre and inertia per density of a union of spheres by the
//  midpoint rule on an n^3 grid over its box: a method independent of
//  unionIntegrator, accurate to about the surface's share of one voxel
struct voxelMoments
{
    double V = 0;
    vector c = vector::Zero();
    tensor I = tensor::Zero();

    voxelMoments(const std::vector<element>& els, int n)
    {
        vector lo = els[0].offset, hi = els[0].offset;
        for (const element& e : els)
        {
            lo = lo.cwiseMin(e.offset - vector::Constant(e.radius));
            hi = hi.cwiseMax(e.offset + vector::Constant(e.radius));
        }
        const vector h = (hi - lo)/n;
        const double dV = h.prod();
        double S[10] = {0};
        for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
        {
            const vector p = lo + vector((i + 0.5)*h.x(), (j + 0.5)*h.y(), (k + 0.5)*h.z());
            bool in = false;
            for (const element& e : els)
            {
                if ((p - e.offset).squaredNorm() < sqr(e.radius)) { in = true; break; }
            }
            if (!in) continue;
            S[0] += 1;
            for (int a = 0; a < 3; ++a) S[1 + a] += p[a];
            S[4] += p.x()*p.x(); S[5] += p.y()*p.y(); S[6] += p.z()*p.z();
            S[7] += p.x()*p.y(); S[8] += p.x()*p.z(); S[9] += p.y()*p.z();
        }
        V = S[0]*dV;
        c = vector(S[1], S[2], S[3])*dV/V;
        const double xx = S[4]*dV - V*c.x()*c.x(), yy = S[5]*dV - V*c.y()*c.y();
        const double zz = S[6]*dV - V*c.z()*c.z(), xy = S[7]*dV - V*c.x()*c.y();
        const double xz = S[8]*dV - V*c.x()*c.z(), yz = S[9]*dV - V*c.y()*c.z();
        I << yy + zz, -xy, -xz, -xy, xx + zz, -yz, -xz, -yz, xx + yy;
    }
};

//- Inertia per density about the origin of touching (disjoint) spheres
tensor disjointInertia(const std::vector<element>& els)
{
    tensor I = tensor::Zero();
    for (const element& e : els)
    {
        const double m = 4.0/3.0*pi*std::pow(e.radius, 3);
        const vector& r = e.offset;
        I += m*(0.4*sqr(e.radius)*tensor::Identity()
          + r.squaredNorm()*tensor::Identity() - r*r.transpose());
    }
    return I;
}

//- |A - B| (max entry) relative to the largest diagonal entry of B
double relDiff(const tensor& A, const tensor& B)
{
    return (A - B).cwiseAbs().maxCoeff()/B.diagonal().maxCoeff();
}

}


// Touching spheres (spacing 2 r): the union is the sum of the spheres, whose
// volume and inertia are exact; the element counts follow the definitions
TEST(clumpDEMShapes, armourUnitsOfTouchingSpheres)
{
    const double r = 0.05;
    const double Vs = 4.0/3.0*pi*r*r*r;
    struct unit { const char* kind; int n; size_t elements; };
    for (const unit& u : {unit{"cube", 3, 27}, unit{"tetrapod", 2, 9}, unit{"xUnit", 2, 13}})
    {
        const shape s = shape::named(u.kind, r, 0, u.n, u.kind, 3, 1);
        ASSERT_EQ(s.elements().size(), u.elements) << u.kind;
        EXPECT_NEAR(s.volume(), u.elements*Vs, 1e-8*s.volume()) << u.kind;
        // The elements are shifted to the centre of mass: the mean offset is 0
        vector mean = vector::Zero();
        for (const element& e : s.elements()) mean += e.offset/double(u.elements);
        EXPECT_LT(mean.norm(), 1e-12) << u.kind;
        EXPECT_LT(relDiff(s.inertiaPerDensity(), disjointInertia(s.elements())), 1e-8) << u.kind;
    }

    // Cube: the lattice's corners are spacing (n - 1) apart along each axis
    const shape c = shape::named("cube", r, 0, 3, "c", 3, 1);
    EXPECT_NEAR(c.boundingRadius(), std::sqrt(3.0)*2*r + r, 1e-12);
    // Tetrapod: the legs are 109.47 deg apart
    const shape t = shape::named("tetrapod", r, 0, 1, "t", 3, 1);
    const vector a = t.elements()[1].offset - t.elements()[0].offset;
    const vector b = t.elements()[2].offset - t.elements()[0].offset;
    EXPECT_NEAR(std::acos(a.dot(b)/(a.norm()*b.norm()))*180/pi, 109.4712206, 1e-6);
}


// Overlapping spheres (spacing 1.5 r): neighbours overlap in lenses, no
// three spheres share a point, so the union volume is n V_s - pairs V_lens;
// centre and inertia against an independent voxel integration (0.5 %)
TEST(clumpDEMShapes, armourUnitsOfOverlappingSpheres)
{
    const double r = 0.05, s = 1.5*r;
    const double Vs = 4.0/3.0*pi*r*r*r, lens = sphereLens(r, s);
    struct unit { const char* kind; int n; int spheres; int pairs; };
    for (const unit& u : {unit{"cube", 2, 8, 12}, unit{"tetrapod", 2, 9, 8}, unit{"xUnit", 1, 7, 6}})
    {
        const shape sh = shape::named(u.kind, r, s, u.n, u.kind, 3, 1);
        ASSERT_EQ(int(sh.elements().size()), u.spheres) << u.kind;
        EXPECT_NEAR(sh.volume(), u.spheres*Vs - u.pairs*lens, 1e-8*sh.volume()) << u.kind;
        const voxelMoments vox(sh.elements(), 160);
        EXPECT_NEAR(vox.V, sh.volume(), 5e-3*sh.volume()) << u.kind;
        EXPECT_LT(vox.c.norm(), 5e-3*r) << u.kind;
        EXPECT_LT(relDiff(sh.inertiaPerDensity(), vox.I), 5e-3) << u.kind;
    }
}


// The rock: drawn from its seed (the same seed, the same rock; another seed,
// another rock), its centres at least spacing apart, its mass properties
// those of the union (voxel check at 0.5 %)
TEST(clumpDEMShapes, rockFromItsSeed)
{
    const double r = 0.05, s = 1.2*r;
    const shape a = shape::named("rock", r, s, 20, "rockA", 3, 1, 7);
    const shape b = shape::named("rock", r, s, 20, "rockB", 3, 1, 7);
    const shape c = shape::named("rock", r, s, 20, "rockC", 3, 1, 8);
    ASSERT_EQ(a.elements().size(), 20u);
    ASSERT_EQ(c.elements().size(), 20u);
    double maxDiffSame = 0, maxDiffOther = 0;
    for (size_t i = 0; i < 20; ++i)
    {
        maxDiffSame = std::max(maxDiffSame, (a.elements()[i].offset - b.elements()[i].offset).norm());
        maxDiffOther = std::max(maxDiffOther, (a.elements()[i].offset - c.elements()[i].offset).norm());
        for (size_t j = 0; j < i; ++j)
        {
            EXPECT_GE((a.elements()[i].offset - a.elements()[j].offset).norm(), s*(1 - 1e-12));
        }
    }
    EXPECT_EQ(maxDiffSame, 0);
    EXPECT_GT(maxDiffOther, r);
    EXPECT_GT(a.volume(), 0);
    EXPECT_LT(a.volume(), 20*4.0/3.0*pi*r*r*r);
    const voxelMoments vox(a.elements(), 160);
    EXPECT_NEAR(vox.V, a.volume(), 5e-3*a.volume());
    EXPECT_LT(vox.c.norm(), 5e-3*a.boundingRadius());
    EXPECT_LT(relDiff(a.inertiaPerDensity(), vox.I), 5e-3);
    // Irregular: the principal moments differ
    Eigen::SelfAdjointEigenSolver<tensor> eig(a.inertiaPerDensity());
    EXPECT_GT(eig.eigenvalues()(2)/eig.eigenvalues()(0), 1.05);
}


// A 3D kind in a 2D case is refused, naming the shape and the planar kinds
TEST(clumpDEMShapes, armourUnitsAreThreeDimensional)
{
    for (const char* kind : {"cube", "tetrapod", "xUnit", "rock"})
    {
        try
        {
            shape::named(kind, 0.01, 0, 2, "unit2D", 2, 1);
            ADD_FAILURE() << kind << " built in 2D";
        }
        catch (const inputError& e)
        {
            const std::string m = e.what();
            EXPECT_NE(m.find("unit2D"), std::string::npos) << m;
            EXPECT_NE(m.find("is a 3D shape"), std::string::npos) << m;
            EXPECT_NE(m.find("plate"), std::string::npos) << m;
        }
    }
}


// The line integrator (many spheres) against the exact one on a cube of 64
// overlapping spheres and a rock: volume, centre and inertia within 1e-4
TEST(clumpDEMShapes, lineIntegratorAgainstTheExactOne)
{
    const double r = 0.05;
    for (const shape& s :
        {
            shape::named("cube", r, 1.2*r, 4, "c", 3, 1),
            shape::named("rock", r, 1.2*r, 40, "k", 3, 1, 2)
        })
    {
        const unionIntegrator::moments e = unionIntegrator::spheres(s.elements());
        const unionIntegrator::moments l = unionIntegrator::spheresOnLines(s.elements());
        EXPECT_NEAR(l[0], e[0], 1e-4*e[0]) << s.name();
        const double R = s.boundingRadius();
        for (int k = 1; k < 4; ++k) EXPECT_NEAR(l[k], e[k], 1e-4*e[0]*R) << s.name() << k;
        for (int k = 4; k < 10; ++k) EXPECT_NEAR(l[k], e[k], 1e-4*e[0]*R*R) << s.name() << k;
    }
    // Above exactSpheres the shape uses it: a cube of 5^3 spheres
    const shape big = shape::named("cube", r, 1.2*r, 5, "big", 3, 1);
    ASSERT_GT(big.elements().size(), shape::exactSpheres);
    const voxelMoments vox(big.elements(), 160);
    EXPECT_NEAR(vox.V, big.volume(), 5e-3*big.volume());
    EXPECT_LT(relDiff(big.inertiaPerDensity(), vox.I), 5e-3);
}
