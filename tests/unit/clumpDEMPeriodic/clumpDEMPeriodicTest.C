/*---------------------------------------------------------------------------*\
  blockSettling: unit tests of periodic directions in the clumpDEM world:
  blocks leave through one periodic plane and come back through the other,
  and collide across it exactly as they do away from it.
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "clumpDEMTestTools.H"
#include <gtest/gtest.h>
#include <iostream>

using namespace clumpDEMTest;

namespace
{

const double L = 0.3;       // the period along x (and z in 3D)

//- Two crosses of 5 elements flying at each other, spinning, in a box
//  [0, L] along x (periodic if asked) with a floor; the pair meets at
//  x = xm (0 or L: on the periodic plane; L/2: inside)
std::unique_ptr<world> collide(int nDim, bool periodic, double xm, int steps)
{
    settings s;
    s.nDim = nDim;
    s.depth = 0.02;
    s.gravity = vector(0, -9.81, 0);
    s.contactModel = "linearSpringDashpot";
    auto pw = std::make_unique<world>(s);
    world& w = *pw;
    w.addMaterial(makeMaterial(2400, 1e7, 0.25, 0.4, 0.6));
    w.addShape(shape::named("cross", 0.01, 0.016, 0, "cr", nDim, s.depth));
    w.addWall({"floor", vector::Zero(), vector(0, 1, 0)});
    if (periodic)
    {
        w.addPeriodic({vector::Zero(), vector(L, 0, 0)});
        if (nDim == 3) w.addPeriodic({vector::Zero(), vector(0, 0, L)});
    }
    const double zm = nDim == 3 ? 0.15 : 0;
    auto wrap = [&](double x) { return x - L*std::floor(x/L); };
    const double xa = periodic ? wrap(xm - 0.05) : xm - 0.05;
    const double xb = periodic ? wrap(xm + 0.05) : xm + 0.05;
    const vector spinA = nDim == 3 ? vector(1, 2, 4) : vector(0, 0, 4);
    const vector spinB = nDim == 3 ? vector(-2, 0, -3) : vector(0, 0, -3);
    w.addBlock(0, 0, vector(xa, 0.05, zm), identity(), vector(1.0, 0, nDim == 3 ? 0.2 : 0), spinA);
    w.addBlock(0, 0, vector(xb, 0.055, zm), identity(), vector(-1.2, 0.1, 0), spinB);
    w.check();
    for (int i = 0; i < steps; ++i) w.advance(5e-4);
    return pw;
}

} // End anonymous namespace


TEST(clumpDEMPeriodic, collisionAcrossThePlaneIsTheCollisionInside)
{
    for (const int nDim : {2, 3})
    {
        const int steps = 200;      // 0.1 s: they meet, rebound, fall
        const std::unique_ptr<world> pi = collide(nDim, false, L/2, steps);
        const std::unique_ptr<world> pa = collide(nDim, true, 0, steps);
        const world& inside = *pi;
        const world& across = *pa;
        double worst = 0, worstV = 0;
        for (int b = 0; b < 2; ++b)
        {
            const world::block& a = inside.blockAt(b);
            const world::block& c = across.blockAt(b);
            // positions modulo the period (inside: shifted by L/2)
            const vector d = across.minimumImage(c.x - (a.x - vector(L/2, 0, 0)));
            worst = std::max(worst, d.norm());
            worstV = std::max(worstV, (a.v - c.v).norm() + (a.omega - c.omega).norm());
            // in the box
            EXPECT_GE(c.x.x(), 0) << nDim << "D block " << b;
            EXPECT_LT(c.x.x(), L) << nDim << "D block " << b;
        }
        std::cout << nDim << "D: position difference " << worst << " m, velocity " << worstV << ", v_x of block 0 " << across.blockAt(0).v.x() << std::endl;
        EXPECT_LT(worst, 1e-9) << nDim << "D";
        EXPECT_LT(worstV, 1e-6) << nDim << "D";
        // They did collide: the velocities changed beyond gravity's share
        EXPECT_LT(across.blockAt(0).v.x(), 0.9) << nDim << "D";
    }
}


TEST(clumpDEMPeriodic, blocksLeaveAndComeBack)
{
    settings s;
    s.nDim = 2;
    s.depth = 0.02;
    s.gravity = vector::Zero();
    world w(s);
    w.addMaterial(makeMaterial(2400, 1e7, 0.25, 0.4, 0.6));
    w.addShape(shape::named("square2x2", 0.01, 0, 0, "sq", 2, s.depth));
    w.addPeriodic({vector(-0.1, 0, 0), vector(0.5, 0, 0)});
    w.addBlock(0, 0, vector(0.3, 0.1, 0), identity(), vector(2, 0, 0), vector::Zero());
    w.addBlock(0, 0, vector(0.0, 0.1, 0), identity(), vector(-3, 0, 0), vector::Zero());
    w.check();
    double x0 = w.blockAt(0).x.x(), x1 = w.blockAt(1).x.x();
    for (int i = 0; i < 100; ++i)
    {
        w.advance(1e-3);
        for (int b = 0; b < 2; ++b)
        {
            EXPECT_GE(w.blockAt(b).x.x(), -0.1);
            EXPECT_LT(w.blockAt(b).x.x(), 0.4);
        }
    }
    // Unwrapped travel: 0.2 and -0.3 m (no contact: they pass at the same
    // height? no: they meet, so only check they stay in the box and move)
    EXPECT_NE(w.blockAt(0).x.x(), x0);
    EXPECT_NE(w.blockAt(1).x.x(), x1);
    EXPECT_NEAR(w.minimumImage(vector(0.45, 0, 0)).x(), -0.05, 1e-15);
}


TEST(clumpDEMPeriodic, badPeriodsAreInputErrors)
{
    settings s;
    s.nDim = 2;
    s.depth = 0.02;
    world w(s);
    w.addMaterial(makeMaterial(2400, 1e7, 0.25, 0.4, 0.6));
    w.addShape(shape::named("square2x2", 0.01, 0, 0, "sq", 2, s.depth));
    EXPECT_THROW(w.addPeriodic({vector::Zero(), vector::Zero()}), inputError);
    EXPECT_THROW(w.addPeriodic({vector::Zero(), vector(0, 0, 1)}), inputError);
    w.addPeriodic({vector::Zero(), vector(0.07, 0, 0)});
    EXPECT_THROW(w.addPeriodic({vector::Zero(), vector(1, 1, 0)}), inputError);
    // a block of reach 0.024 in a period of 0.07: too large
    w.addBlock(0, 0, vector(0.03, 0.1, 0), identity(), vector::Zero(), vector::Zero());
    try
    {
        w.check();
        FAIL() << "a block larger than a quarter of the period was accepted";
    }
    catch (const inputError& e)
    {
        EXPECT_NE(std::string(e.what()).find("block 0"), std::string::npos) << e.what();
    }
}
