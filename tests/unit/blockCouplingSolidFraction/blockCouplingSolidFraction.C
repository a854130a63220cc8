/*---------------------------------------------------------------------------*\
  blockSettling project: tests/unit/blockCouplingSolidFraction
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE

Description
    Unit tests of Foam::solidFraction (src/blockCoupling): the covered
    fraction of the cells by a union of discs (2D mesh) or spheres (3D mesh)
    against exact areas/volumes, first moments (centroid), bounds, the union
    (overlaps counted once), graded (non-uniform) meshes, and that only
    cells near the elements are returned; the cached-box octree gives the
    same cover as polyMesh::cellTree() and findCell the same cell as
    polyMesh::findCell.

    Each test meshes a small case with blockMesh in a temporary folder.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "fvCFD.H"
#include "solidFraction.H"
#include "Random.H"
#include "meshCase.H"

namespace
{

using namespace Foam;
using blockCouplingTest::meshCase;

struct coverage
{
    DynamicList<label> cells;
    DynamicList<scalar> frac;
    DynamicList<point> cents;

    scalar measure(const fvMesh& mesh, scalar depth) const
    {
        scalar s = 0;
        forAll(cells, i)
        {
            s += frac[i]*mesh.V()[cells[i]]/depth;
        }
        return s;
    }

    vector moment(const fvMesh& mesh, scalar depth) const
    {
        vector s(Zero);
        forAll(cells, i)
        {
            s += frac[i]*mesh.V()[cells[i]]/depth*cents[i];
        }
        return s;
    }
};

} // namespace


TEST(solidFraction, discAreaAndCentroidOnUniformMesh)
{
    const double L = 1, dz = 0.05;
    meshCase mc("uniform", 40, 40, 1, L, dz);
    solidFraction sf(*mc.mesh, 8);
    ASSERT_TRUE(sf.twoD());

    // Radius 0.1 = 4 cells; centre off the grid lines
    const pointField c(1, point(0.4137, 0.5291, 0.5*dz));
    const scalarField r(1, 0.1);
    coverage cv;
    sf.cover(c, r, cv.cells, cv.frac, cv.cents);

    const scalar A = cv.measure(*mc.mesh, dz);
    const scalar Aexact = constant::mathematical::pi*sqr(r[0]);
    EXPECT_NEAR(A/Aexact, 1, 2e-3);

    const vector xc = cv.moment(*mc.mesh, dz)/A;
    EXPECT_NEAR(xc.x(), c[0].x(), 1e-4);
    EXPECT_NEAR(xc.y(), c[0].y(), 1e-4);
    EXPECT_NEAR(xc.z(), 0.5*dz, 1e-12);

    for (const scalar f : cv.frac)
    {
        EXPECT_GT(f, 0);
        EXPECT_LE(f, 1);
    }

    // Only cells near the disc: at most the cells of its bounding square
    // (plus one ring), not the mesh
    EXPECT_LE(cv.cells.size(), 10*10);
    EXPECT_GE(cv.cells.size(), label(Aexact/sqr(L/40)));
}


TEST(solidFraction, errorDecreasesWithSubSampling)
{
    const double dz = 0.05;
    meshCase mc("subSample", 20, 20, 1, 1, dz);
    const pointField c(1, point(0.5031, 0.4877, 0.5*dz));
    const scalarField r(1, 0.2);
    const scalar Aexact = constant::mathematical::pi*sqr(r[0]);

    scalar err1 = 0, err8 = 0;
    for (const label n : {1, 8})
    {
        solidFraction sf(*mc.mesh, n);
        coverage cv;
        sf.cover(c, r, cv.cells, cv.frac, cv.cents);
        const scalar e = mag(cv.measure(*mc.mesh, dz)/Aexact - 1);
        (n == 1 ? err1 : err8) = e;
    }
    EXPECT_LT(err8, 2e-3);
    EXPECT_LT(err8, err1 + 1e-12);
}


TEST(solidFraction, unionOfOverlappingDiscsCountedOnce)
{
    const double dz = 0.02;
    meshCase mc("union", 50, 50, 1, 1, dz);
    solidFraction sf(*mc.mesh, 8);

    // Two discs of radius R at distance s: union = 2 pi R^2 - lens
    const scalar R = 0.1, s = 0.1;
    const pointField c({point(0.43, 0.51, 0.01), point(0.43 + s, 0.51, 0.01)});
    const scalarField r(2, R);
    coverage cv;
    sf.cover(c, r, cv.cells, cv.frac, cv.cents);

    const scalar lens =
        2*sqr(R)*Foam::acos(s/(2*R)) - 0.5*s*Foam::sqrt(4*sqr(R) - sqr(s));
    const scalar Aexact = 2*constant::mathematical::pi*sqr(R) - lens;
    EXPECT_NEAR(cv.measure(*mc.mesh, dz)/Aexact, 1, 2e-3);

    for (const scalar f : cv.frac)
    {
        EXPECT_LE(f, 1);
    }
}


TEST(solidFraction, gradedMesh)
{
    const double dz = 0.03;
    meshCase mc("graded", 30, 25, 1, 1, dz, "(4 0.3 1)");
    solidFraction sf(*mc.mesh, 8);

    const pointField c(1, point(0.6, 0.35, 0.5*dz));
    const scalarField r(1, 0.15);
    coverage cv;
    sf.cover(c, r, cv.cells, cv.frac, cv.cents);

    const scalar A = cv.measure(*mc.mesh, dz);
    EXPECT_NEAR(A/(constant::mathematical::pi*sqr(r[0])), 1, 2e-3);
    const vector xc = cv.moment(*mc.mesh, dz)/A;
    EXPECT_NEAR(xc.x(), 0.6, 2e-4);
    EXPECT_NEAR(xc.y(), 0.35, 2e-4);
}


TEST(solidFraction, sphereVolume3D)
{
    meshCase mc("sphere", 16, 16, 16, 1, 1, "(1 1 1)", true);
    solidFraction sf(*mc.mesh, 4);
    ASSERT_FALSE(sf.twoD());

    const pointField c(1, point(0.48, 0.52, 0.505));
    const scalarField r(1, 0.25);
    coverage cv;
    sf.cover(c, r, cv.cells, cv.frac, cv.cents);

    const scalar V = cv.measure(*mc.mesh, 1);
    const scalar Vexact = 4.0/3.0*constant::mathematical::pi*pow3(r[0]);
    EXPECT_NEAR(V/Vexact, 1, 5e-3);
    const vector xc = cv.moment(*mc.mesh, 1)/V;
    EXPECT_NEAR(mag(xc - c[0]), 0, 1e-3);
}


TEST(solidFraction, elementOutsideMeshGivesNothing)
{
    const double dz = 0.05;
    meshCase mc("outside", 10, 10, 1, 1, dz);
    solidFraction sf(*mc.mesh, 4);
    const pointField c(1, point(3, 3, 0.5*dz));
    const scalarField r(1, 0.2);
    coverage cv;
    sf.cover(c, r, cv.cells, cv.frac, cv.cents);
    EXPECT_EQ(cv.cells.size(), 0);
}


namespace
{

// Cover with the cached boxes (own octree) and without (polyMesh::cellTree
// and boxes recomputed from the points): same cells in the same order,
// same fractions and centroids to the bit
void expectSameCover
(
    const solidFraction& sf,
    const pointField& c,
    const scalarField& r
)
{
    coverage cached, uncached;
    sf.cover(c, r, cached.cells, cached.frac, cached.cents, true);
    sf.cover(c, r, uncached.cells, uncached.frac, uncached.cents, false);

    ASSERT_GT(cached.cells.size(), 0);
    ASSERT_EQ(cached.cells.size(), uncached.cells.size());
    forAll(cached.cells, i)
    {
        EXPECT_EQ(cached.cells[i], uncached.cells[i]);
        EXPECT_EQ(cached.frac[i], uncached.frac[i]);
        for (direction k = 0; k < 3; ++k)
        {
            EXPECT_EQ(cached.cents[i][k], uncached.cents[i][k]);
        }
    }
}

} // namespace


TEST(solidFraction, cachedBoxesGiveTheSameCover2D)
{
    const double dz = 0.03;
    meshCase mc("cached2D", 30, 25, 1, 1, dz, "(4 0.3 1)");
    solidFraction sf(*mc.mesh, 6);

    // A clump of overlapping discs, one of them across the wall x = 1
    const pointField c
    ({
        point(0.6, 0.35, 0.5*dz),
        point(0.7, 0.4, 0.5*dz),
        point(0.97, 0.3, 0.5*dz),
        point(0.2, 0.8, 0.5*dz)
    });
    const scalarField r({0.12, 0.08, 0.06, 0.03});
    expectSameCover(sf, c, r);
}


TEST(solidFraction, cachedBoxesGiveTheSameCover3D)
{
    meshCase mc("cached3D", 12, 10, 9, 1, 1, "(3 0.5 2)", true);
    solidFraction sf(*mc.mesh, 3);

    const pointField c
    ({
        point(0.45, 0.5, 0.55),
        point(0.6, 0.45, 0.5),
        point(0.1, 0.9, 0.95)
    });
    const scalarField r({0.2, 0.15, 0.12});
    expectSameCover(sf, c, r);
}


TEST(solidFraction, findCellAsPolyMesh)
{
    const double dz = 0.03;
    meshCase mc("findCell", 30, 25, 1, 1, dz, "(4 0.3 1)");
    const fvMesh& mesh = *mc.mesh;
    solidFraction sf(mesh, 2);

    // Points inside (random, cell centres, cell points) and outside
    Random rnd(1234);
    label nFound = 0;
    for (label i = 0; i < 500; ++i)
    {
        const point p
        (
            rnd.sample01<scalar>(),
            rnd.sample01<scalar>(),
            dz*rnd.sample01<scalar>()
        );
        const label celli = sf.findCell(p);
        EXPECT_EQ(celli, mesh.findCell(p))
            << "at (" << p.x() << " " << p.y() << " " << p.z() << ")";
        if (celli >= 0)
        {
            ++nFound;
            EXPECT_TRUE(mesh.pointInCell(p, celli));
        }
    }
    EXPECT_EQ(nFound, 500);

    forAll(mesh.C(), celli)
    {
        EXPECT_EQ(sf.findCell(mesh.C()[celli]), celli);
    }
    EXPECT_EQ(sf.findCell(point(1.5, 0.5, 0.5*dz)), -1);
    EXPECT_EQ(sf.findCell(point(0.5, -0.01, 0.5*dz)), -1);
}
