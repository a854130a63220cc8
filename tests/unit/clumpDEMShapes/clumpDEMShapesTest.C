/*---------------------------------------------------------------------------*\
  blockSettling: unit tests of clumpDEM shapes: mass, centre of mass and
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
  inertia of the UNION of overlapping elements vs exact formulas.
\*---------------------------------------------------------------------------*/

#include "clumpDEMTestTools.H"
#include "unionIntegrator.H"
#include <gtest/gtest.h>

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
        const shape s = shape::named(k.name, 0.01, 0.03, n, "s", 2, 1);
        EXPECT_EQ(s.elements().size(), k.centres(0.03, n).size()) << k.name;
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
