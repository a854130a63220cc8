/*---------------------------------------------------------------------------*\
  blockSettling: unit tests of the wall faces (clumpDEM::wallFace and the
  world's contacts with surfaces of faces): the closest point, a block on a
  surface of many faces against the plane they form, one contact on a
  ridge's edge and on a vertex, two in a concave fold.
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "clumpDEMTestTools.H"
#include <gtest/gtest.h>
#include <iostream>

using namespace clumpDEMTest;

namespace
{

//- A face wall: polygon, inward normal (normalised here), surface name
wall face
(
    const std::string& name, const std::vector<vector>& poly,
    const vector& normal, const std::string& surface = "bed"
)
{
    vector c = vector::Zero();
    for (const vector& p : poly) c += p;
    c /= double(poly.size());
    return wall{name, c, normal.normalized(), -1, poly, surface};
}


//- Settings with gravity -y
settings withGravity(int nDim, double depth)
{
    settings s;
    s.nDim = nDim;
    s.depth = depth;
    s.gravity = vector(0, -9.81, 0);
    s.contactModel = "linearSpringDashpot";
    return s;
}


//- The plane through the origin with normal (-sin a, cos a, 0) as an
//  infinite wall (faces false) or as a surface of faces over x in [-L, L]
//  (2D: n segments; 3D: n x n squares in x and z, each as two triangles)
void addIncline(world& w, double a, double L, int n, int faces)
{
    const vector N(-std::sin(a), std::cos(a), 0);
    if (faces <= 0)
    {
        // faces -1: the same plane through another of its points
        const vector p = faces < 0
          ? vector(0.3*vector(std::cos(a), std::sin(a), 0) + vector(0, 0, 0.1))
          : vector(vector::Zero());
        w.addWall({"incline", p, N});
        return;
    }
    const vector t(std::cos(a), std::sin(a), 0);    // down-slope is -t
    const double h = 2*L/n;
    if (w.config().nDim == 2)
    {
        for (int i = 0; i < n; ++i)
        {
            const vector p0 = (-L + i*h)*t, p1 = (-L + (i + 1)*h)*t;
            w.addWall(face("s" + std::to_string(i), {p0, p1}, N));
        }
        return;
    }
    const vector z = vector::UnitZ();
    for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k)
    {
        const vector o = (-L + i*h)*t + (-L + k*h)*z;
        const vector a0 = o, a1 = o + h*t, a2 = o + h*t + h*z, a3 = o + h*z;
        const std::string id = std::to_string(i) + "_" + std::to_string(k);
        w.addWall(face("t" + id + "a", {a0, a1, a2}, N));
        w.addWall(face("t" + id + "b", {a0, a2, a3}, N));
    }
}


//- A clump sliding and rolling down an incline: its path on the infinite
//  plane and on the faces
std::vector<vector> slide(int nDim, int faces, double& maxContacts)
{
    const double depth = 0.02, r = 0.01, a = 0.35;
    world w(withGravity(nDim, depth));
    w.addMaterial(makeMaterial(2400, 1e7, 0.25, 0.3, 0.5));
    w.addShape(shape::named("cross", r, 1.6*r, 0, "cr", nDim, depth));
    addIncline(w, a, 0.5, 23, faces);
    const vector N(-std::sin(a), std::cos(a), 0);
    // Released just above the plane, spinning, moving across the slope in 3D
    const vector x0 = 0.3*vector(std::cos(a), std::sin(a), 0) + 0.0345*N
      + (nDim == 3 ? vector(0, 0, -0.2) : vector::Zero());
    const vector v0(0, 0, nDim == 3 ? 0.4 : 0);
    const vector w0 = nDim == 3 ? vector(3, 1, 5) : vector(0, 0, 5);
    w.addBlock(0, 0, x0, identity(), v0, w0);
    w.check();
    std::vector<vector> path;
    maxContacts = 0;
    for (int i = 0; i < 600; ++i)
    {
        w.advance(1e-3);
        path.push_back(w.blockAt(0).x);
        path.push_back(w.blockAt(0).omega);
        maxContacts = std::max(maxContacts, double(w.nContacts()));
    }
    return path;
}


//- The settled overlap of a disc (2D) or sphere (3D) of radius r resting
//  on the given walls at x0 (the largest over its contacts), and the
//  number of contacts
double restingOverlap
(
    int nDim, const std::vector<wall>& walls, const vector& x0, int& nContacts,
    double mu = 0.3
)
{
    const double depth = 0.02, r = 0.01;
    world w(withGravity(nDim, depth));
    w.addMaterial(makeMaterial(2400, 1e7, 0.25, mu, 0.3));
    w.addShape(shape("ball", {{vector::Zero(), r}}, nDim, depth));
    for (const wall& wl : walls) w.addWall(wl);
    w.addBlock(0, 0, x0, identity(), vector::Zero(), vector::Zero());
    for (int i = 0; i < 3000; ++i) w.advance(1e-4);
    double delta = 0;
    for (const world::contact& c : w.contacts()) delta = std::max(delta, c.delta);
    nContacts = w.nContacts();
    return delta;
}

} // End anonymous namespace


TEST(clumpDEMWallFaces, closestPointInsideOnAnEdgeAndAtAVertex)
{
    // The unit square in the plane y = 0, normal +y
    const wall sq = face
    (
        "sq", {vector(0, 0, 0), vector(1, 0, 0), vector(1, 0, 1), vector(0, 0, 1)},
        vector(0, 1, 0)
    );
    const wallFace f(sq, 3);
    wallFace::point c = f.closest(vector(0.3, 2, 0.6));
    EXPECT_TRUE(c.inside);
    EXPECT_NEAR((c.x - vector(0.3, 0, 0.6)).norm(), 0, 1e-15);
    EXPECT_NEAR(f.height(vector(0.3, 2, 0.6)), 2, 1e-15);
    c = f.closest(vector(1.5, 1, 0.5));
    EXPECT_FALSE(c.inside);
    EXPECT_NEAR((c.x - vector(1, 0, 0.5)).norm(), 0, 1e-15);
    c = f.closest(vector(-1, -1, 2));
    EXPECT_FALSE(c.inside);
    EXPECT_NEAR((c.x - vector(0, 0, 1)).norm(), 0, 1e-15);
    EXPECT_TRUE(f.contains(vector(1, 0, 0.5), 1e-12));
    EXPECT_FALSE(f.contains(vector(1.1, 0, 0.5), 1e-12));
    EXPECT_FALSE(f.contains(vector(0.5, 0.1, 0.5), 1e-12));
    // Either winding
    const wall sq2 = face
    (
        "sq2", {vector(0, 0, 0), vector(0, 0, 1), vector(1, 0, 1), vector(1, 0, 0)},
        vector(0, 1, 0)
    );
    EXPECT_TRUE(wallFace(sq2, 3).closest(vector(0.9, 1, 0.1)).inside);

    // 2D: the extruded face of a mesh is the segment of its extreme points
    const wall seg = face
    (
        "seg", {vector(0, 0, 0), vector(1, 1, 0), vector(1, 1, 0.1), vector(0, 0, 0.1)},
        vector(-1, 1, 0)
    );
    const wallFace s(seg, 2);
    c = s.closest(vector(0, 1, 0.05));
    EXPECT_TRUE(c.inside);
    EXPECT_NEAR((c.x - vector(0.5, 0.5, 0.05)).norm(), 0, 1e-15);
    c = s.closest(vector(2, 1.5, 0.05));
    EXPECT_FALSE(c.inside);
    EXPECT_NEAR((c.x - vector(1, 1, 0.05)).norm(), 0, 1e-15);
    // Bad faces are input errors naming the wall
    try
    {
        wallFace(face("bad", {vector(0, 0, 0), vector(1, 0, 0)}, vector(0, 1, 0)), 3);
        FAIL() << "a face of 2 vertices was accepted in 3D";
    }
    catch (const inputError& e)
    {
        EXPECT_NE(std::string(e.what()).find("bad"), std::string::npos);
    }
}


TEST(clumpDEMWallFaces, blockOnManyFacesMovesAsOnTheirPlane)
{
    // A cross of 5 elements released spinning onto an incline of 23 (2D)
    // or 23 x 23 x 2 (3D) faces slides and rolls over many of them: its path
    // is that on the infinite plane (the contact moves from face to face
    // with its tangential spring)
    for (const int nDim : {2, 3})
    {
        double nPlane, nFaces, nOther;
        const std::vector<vector> a = slide(nDim, 0, nPlane);
        const std::vector<vector> b = slide(nDim, 1, nFaces);
        const std::vector<vector> c = slide(nDim, -1, nOther);
        double base = 0, baseW = 0;
        for (size_t i = 0; i < a.size(); i += 2)
        {
            base = std::max(base, (a[i] - c[i]).norm());
            baseW = std::max(baseW, (a[i + 1] - c[i + 1]).norm());
        }
        std::cout << nDim << "D: the plane through another point: " << base << " m, " << baseW << " 1/s" << std::endl;
        ASSERT_EQ(a.size(), b.size());
        double worst = 0, scale = 0;
        for (size_t i = 0; i < a.size(); i += 2)
        {
            worst = std::max(worst, (a[i] - b[i]).norm());
            scale = std::max(scale, (a[i] - a[0]).norm());
        }
        EXPECT_GT(scale, 0.1) << nDim << "D: the block did not travel";
        // As close as round-off allows: the plane through another of its
        // points moves the path by base (its round-off, grown over the
        // bounces)
        std::cout << nDim << "D: faces: " << worst << " m" << std::endl;
        EXPECT_LE(worst, std::max(2*base, 1e-12*scale)) << nDim << "D";
        EXPECT_EQ(nPlane, nFaces) << nDim << "D";
        double worstW = 0;
        for (size_t i = 1; i < a.size(); i += 2)
        {
            worstW = std::max(worstW, (a[i] - b[i]).norm());
        }
        std::cout << nDim << "D: faces: " << worstW << " 1/s" << std::endl;
        EXPECT_LE(worstW, std::max(2*baseW, 1e-9)) << nDim << "D: angular velocity";
    }
}


TEST(clumpDEMWallFaces, ridgeAndVertexAreOneContact)
{
    int n;
    const vector up(0, 1, 0);
    // On a flat wall
    const double flat2 = restingOverlap
    (
        2, {wall{"floor", vector::Zero(), up}}, vector(0, 0.0099, 0), n
    );
    EXPECT_EQ(n, 1);
    EXPECT_GT(flat2, 0);
    // On the edge of a ridge of two slopes (2D): the same overlap
    const double s = 0.3;
    const double ridge2 = restingOverlap
    (
        2,
        {
            face("left", {vector(-1, -s, 0), vector(0, 0, 0)}, vector(-s, 1, 0)),
            face("right", {vector(0, 0, 0), vector(1, -s, 0)}, vector(s, 1, 0))
        },
        vector(0, 0.0099, 0), n
    );
    EXPECT_EQ(n, 1);
    EXPECT_NEAR(ridge2, flat2, 1e-6*flat2);

    // 3D: a sphere on the apex of a pyramid of four triangles, and on the
    // ridge of two rectangles
    const double flat3 = restingOverlap
    (
        3, {wall{"floor", vector::Zero(), up}}, vector(0, 0.0099, 0), n
    );
    EXPECT_EQ(n, 1);
    std::vector<wall> pyramid;
    const vector corners[4] =
        {vector(1, -s, 1), vector(1, -s, -1), vector(-1, -s, -1), vector(-1, -s, 1)};
    for (int k = 0; k < 4; ++k)
    {
        const vector& a = corners[k];
        const vector& b = corners[(k + 1) % 4];
        vector nrm = (b - a).cross(vector::Zero() - a).normalized();
        if (nrm.y() < 0) nrm = -nrm;
        pyramid.push_back(face("p" + std::to_string(k), {vector::Zero(), a, b}, nrm));
    }
    const double apex = restingOverlap(3, pyramid, vector(0, 0.0099, 0), n);
    EXPECT_EQ(n, 1);
    EXPECT_NEAR(apex, flat3, 1e-6*flat3);
    const double ridge3 = restingOverlap
    (
        3,
        {
            face("l", {vector(-1, -s, -1), vector(0, 0, -1), vector(0, 0, 1), vector(-1, -s, 1)}, vector(-s, 1, 0)),
            face("r", {vector(0, 0, -1), vector(1, -s, -1), vector(1, -s, 1), vector(0, 0, 1)}, vector(s, 1, 0))
        },
        vector(0, 0.0099, 0), n
    );
    EXPECT_EQ(n, 1);
    EXPECT_NEAR(ridge3, flat3, 1e-6*flat3);
}


TEST(clumpDEMWallFaces, concaveFoldTouchesBothFaces)
{
    // A disc in a V of two 45 degree faces rests on both: two contacts,
    // each carrying m g / (2 cos 45), so each overlap is the flat one /
    // sqrt 2 (frictionless: a tangential spring would carry some weight)
    int n;
    const double flat = restingOverlap
    (
        2, {wall{"floor", vector::Zero(), vector(0, 1, 0)}}, vector(0, 0.0099, 0), n, 0
    );
    const double r = 0.01;
    const double fold = restingOverlap
    (
        2,
        {
            face("l", {vector(-1, 1, 0), vector(0, 0, 0)}, vector(1, 1, 0)),
            face("r", {vector(0, 0, 0), vector(1, 1, 0)}, vector(-1, 1, 0))
        },
        vector(0, 0.99*r*std::sqrt(2.0), 0), n, 0
    );
    EXPECT_EQ(n, 2);
    EXPECT_NEAR(fold, flat/std::sqrt(2.0), 1e-4*flat);
}


TEST(clumpDEMWallFaces, elementOverlappingAFaceIsAnInputError)
{
    world w(withGravity(2, 0.02));
    w.addMaterial(makeMaterial(2400, 1e7, 0.25, 0.3, 0.3));
    w.addShape(shape("ball", {{vector::Zero(), 0.01}}, 2, 0.02));
    w.addWall(face("slopeFace", {vector(-1, -1, 0), vector(1, 1, 0)}, vector(-1, 1, 0)));
    w.addBlock(0, 0, vector(0, 0.005, 0), identity(), vector::Zero(), vector::Zero());
    try
    {
        w.check();
        FAIL() << "an element overlapping a face was accepted";
    }
    catch (const inputError& e)
    {
        const std::string m(e.what());
        EXPECT_NE(m.find("slopeFace"), std::string::npos) << m;
        EXPECT_NE(m.find("block 0 element 0"), std::string::npos) << m;
    }
}


TEST(clumpDEMWallFaces, facesMeetElementsAcrossAPeriodicPlane)
{
    // A plate of 5 elements lying on a floor slides along it through the
    // periodic plane of a box periodic along x (L = 0.3) twice, its
    // elements on both sides of the plane on the way: the floor as 10
    // faces (their images meet the elements across the plane) against the
    // floor as a plane; the same periodic box through another origin
    // measures the round-off
    auto run = [](bool faces, double origin)
    {
        const double L = 0.3, depth = 0.02, r = 0.01;
        world w(withGravity(2, depth));
        w.addMaterial(makeMaterial(2400, 1e7, 0.25, 0.3, 0.5));
        w.addShape(shape::named("plate", r, 1.6*r, 5, "pl", 2, depth));
        w.addPeriodic({vector(origin, 0, 0), vector(L, 0, 0)});
        if (faces)
        {
            for (int i = 0; i < 10; ++i)
            {
                w.addWall
                (
                    face
                    (
                        "f" + std::to_string(i),
                        {vector(i*L/10, 0, 0), vector((i + 1)*L/10, 0, 0)},
                        vector(0, 1, 0)
                    )
                );
            }
        }
        else
        {
            w.addWall({"floor", vector::Zero(), vector(0, 1, 0)});
        }
        w.addBlock(0, 0, vector(0.25, 0.0101, 0), identity(), vector(2.0, 0, 0), vector::Zero());
        w.check();
        std::vector<vector> path;
        for (int i = 0; i < 600; ++i)
        {
            w.advance(1e-3);
            path.push_back(w.blockAt(0).x);
            EXPECT_GE(w.blockAt(0).x.x(), origin);
            EXPECT_LT(w.blockAt(0).x.x(), origin + L);
        }
        return path;
    };
    const std::vector<vector> plane = run(false, 0);
    const std::vector<vector> other = run(false, -0.1);
    const std::vector<vector> faces = run(true, 0);
    const double L = 0.3;
    auto dist = [L](const vector& a, const vector& b)
    {
        vector d = a - b;
        d.x() -= L*std::round(d.x()/L);
        return d.norm();
    };
    double base = 0, worst = 0, lowest = 1;
    for (size_t i = 0; i < plane.size(); ++i)
    {
        base = std::max(base, dist(plane[i], other[i]));
        worst = std::max(worst, dist(plane[i], faces[i]));
        lowest = std::min(lowest, faces[i].y());
    }
    std::cout << "periodic floor: faces against the plane " << worst
        << " m, the plane through another origin " << base << " m" << std::endl;
    EXPECT_LE(worst, std::max(2*base, 1e-12));
    EXPECT_GT(lowest, 0.0099);  // never sank into the floor
}
