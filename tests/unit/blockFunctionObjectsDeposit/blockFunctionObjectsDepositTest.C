/*---------------------------------------------------------------------------*\
  blockSettling project: unit tests of the plain parts of blockFunctionObjects
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE

  - depositGeometry (the core of depositProfile) on constructed piles of known
    shape: a single disc, a hexagonally packed triangle of discs (known
    height, footprint and 60 degree flanks), a smooth 30 degree heap, a pile
    with a stray block;
  - the 3D height map: one sphere on the bed (its cap, area pi r^2), a
    square of four touching spheres under a fifth (the pyramid's height,
    peak and covered area), bad input;
  - bandDistribution (the banding of PkSGS): edges, end bins, sums to 1.
\*---------------------------------------------------------------------------*/

#include "depositGeometry.H"
#include "bandDistribution.H"

#include <gtest/gtest.h>
#include <cmath>
#include <iostream>

using namespace Foam::depositGeometry;

namespace
{

// Hexagonally packed triangle of touching discs of radius r on the bed:
// nBase discs in the bottom row centred on s = 0, each row above one fewer.
// Height 2 r + (nBase - 1) sqrt(3) r, footprint [-nBase r, nBase r],
// the outer centres lie on lines at 60 degrees.
std::vector<circle> trianglePile(const int nBase, const double r)
{
    std::vector<circle> c;
    for (int row = 0; row < nBase; ++row)
    {
        const int n = nBase - row;
        const double h = r + row*std::sqrt(3.0)*r;
        for (int i = 0; i < n; ++i)
        {
            c.push_back({(2*i - (n - 1))*r, h, r});
        }
    }
    return c;
}

} // namespace


TEST(depositGeometry, singleDiscEnvelopeIsTheCircle)
{
    const circle c{0.3, 0.05, 0.05};
    const profile p = envelope({c}, 0.2, 0.4, 0.001);
    ASSERT_EQ(int(p.s.size()), 200);
    double maxErr = 0;
    for (size_t k = 0; k < p.s.size(); ++k)
    {
        const double d = p.s[k] - c.s;
        const double H = (std::abs(d) <= c.r) ? c.h + std::sqrt(c.r*c.r - d*d) : 0;
        maxErr = std::max(maxErr, std::abs(p.H[k] - H));
    }
    EXPECT_LT(maxErr, 1e-14);
}


TEST(depositGeometry, lineFitIsExactOnALine)
{
    std::vector<double> x, y;
    for (int i = 0; i < 10; ++i)
    {
        x.push_back(0.1*i);
        y.push_back(2.0 - 0.5*x.back());
    }
    const flankFit f = lineFit(x, y);
    EXPECT_EQ(f.nPoints, 10);
    EXPECT_NEAR(f.slope, -0.5, 1e-13);
    EXPECT_NEAR(f.intercept, 2.0, 1e-13);
    EXPECT_NEAR(f.angleDeg, std::atan(0.5)*180/M_PI, 1e-11);
    EXPECT_EQ(lineFit({1.0}, {2.0}).angleDeg, -1);
}


TEST(depositGeometry, trianglePileHeightFootprintSlopes)
{
    const double r = 0.01;
    const int nBase = 15;
    const auto pile = trianglePile(nBase, r);

    profile p;
    const double ds = r/50;
    const moundShape m = measure(pile, ds, 0.1*r, 0.2, 0.8, p);

    const double Hexact = 2*r + (nBase - 1)*std::sqrt(3.0)*r;
    std::cout << "triangle pile: height " << m.peakHeight << " (exact "
        << Hexact << "), width " << m.width << ", flanks "
        << m.left.angleDeg << " / " << m.right.angleDeg << " deg ("
        << m.left.nPoints << " samples each)" << std::endl;
    EXPECT_EQ(m.nCircles, nBase*(nBase + 1)/2);
    EXPECT_NEAR(m.footprintLeft, -nBase*r, 1e-12);
    EXPECT_NEAR(m.footprintRight, nBase*r, 1e-12);
    EXPECT_NEAR(m.width, 2*nBase*r, 1e-12);
    // Peak sampled within ds/2 of the top disc's centre
    EXPECT_NEAR(m.peakHeight, Hexact, r*(1 - std::cos(std::asin(0.5*ds/r))) + 1e-12);
    EXPECT_NEAR(m.peakPosition, 0, ds);

    // Flanks at 60 degrees (the envelope is scalloped: the fit is within half a
    // degree of the line of the outer centres)
    EXPECT_GT(m.left.slope, 0);
    EXPECT_LT(m.right.slope, 0);
    EXPECT_NEAR(m.left.angleDeg, 60, 0.5);
    EXPECT_NEAR(m.right.angleDeg, 60, 0.5);
    EXPECT_NEAR(m.left.angleDeg, m.right.angleDeg, 1e-6);   // symmetric pile
    EXPECT_NEAR(m.reposeAngleDeg, 60, 0.5);
    EXPECT_GT(m.left.nPoints, 100);
}


TEST(depositGeometry, smoothHeapGivesItsSlope)
{
    // A heap of fine discs whose tops follow a triangle of known slope:
    // H(s) = Hpeak - tan(30 deg) |s|, built from discs of radius rf on it
    const double rf = 1e-4;
    const double slope = std::tan(30*M_PI/180);
    const double Hpeak = 0.1;
    const double half = Hpeak/slope;
    std::vector<circle> c;
    for (double s = -half + rf; s <= half - rf; s += rf)
    {
        c.push_back({s, Hpeak - slope*std::abs(s) - rf, rf});
    }
    profile p;
    const moundShape m = measure(c, rf/2, rf, 0.2, 0.8, p);
    std::cout << "30 degree heap: flanks " << m.left.angleDeg << " / "
        << m.right.angleDeg << " deg, height " << m.peakHeight << std::endl;
    EXPECT_NEAR(m.left.angleDeg, 30, 0.05);
    EXPECT_NEAR(m.right.angleDeg, 30, 0.05);
    EXPECT_NEAR(m.peakHeight, Hpeak, 2*rf);
    EXPECT_NEAR(m.width, 2*half, 2*rf);
}


TEST(depositGeometry, strayBlockIsNotPartOfTheMound)
{
    const double r = 0.01;
    auto pile = trianglePile(5, r);
    const int nPile = int(pile.size());
    pile.push_back({1.0, r, r});     // far away on the bed
    profile p;
    const moundShape m = measure(pile, r/20, 0.1*r, 0.2, 0.8, p);
    EXPECT_EQ(m.nCircles, nPile);
    EXPECT_NEAR(m.width, 10*r, 1e-12);

    const auto pieces = footprints(pile, 0.1*r);
    ASSERT_EQ(pieces.size(), 2u);
    EXPECT_NEAR(pieces[1].first, 1.0 - r, 1e-12);
}


TEST(depositGeometry, emptyPileAndBadInput)
{
    profile p;
    const moundShape m = measure({}, 0.01, 0, 0.2, 0.8, p);
    EXPECT_EQ(m.nCircles, 0);
    EXPECT_EQ(m.reposeAngleDeg, -1);
    EXPECT_THROW(envelope({}, 0, 1, 0), std::invalid_argument);
    EXPECT_THROW(measure({{0, 1, 1}}, 0.1, 0, 0.8, 0.2, p), std::invalid_argument);
}


TEST(depositGeometry, heightMapOfOneSphereIsItsCap)
{
    const double r = 0.01, ds = r/50;
    const heightMap m = mapHeights({{0.2, -0.1, r, r}}, ds);
    EXPECT_NEAR(m.peakHeight, 2*r, 1e-3*r);
    EXPECT_NEAR(m.peakS, 0.2, ds);
    EXPECT_NEAR(m.peakT, -0.1, ds);
    // Covered cells: centres within r of the sphere's axis
    EXPECT_NEAR(m.area, M_PI*r*r, 0.02*M_PI*r*r);
    for (int k = 0; k < m.ns; ++k)
    {
        for (int l = 0; l < m.nt; ++l)
        {
            const double a = m.s(k) - 0.2, b = m.t(l) + 0.1;
            const double q = r*r - a*a - b*b;
            EXPECT_NEAR(m.at(k, l), q >= 0 ? r + std::sqrt(q) : 0.0, 1e-12);
        }
    }
}


TEST(depositGeometry, heightMapOfAPyramid)
{
    // Four touching spheres on the bed at (+-r, +-r), a fifth on top of
    // them at the centre: its centre at r + sqrt(2) r
    const double r = 0.005, ds = r/40;
    std::vector<sphere> p;
    for (const double a : {-r, r})
    {
        for (const double b : {-r, r})
        {
            p.push_back({a, b, r, r});
        }
    }
    p.push_back({0, 0, r + std::sqrt(2.0)*r, r});
    const heightMap m = mapHeights(p, ds);
    EXPECT_NEAR(m.peakHeight, 2*r + std::sqrt(2.0)*r, 1e-3*r);
    EXPECT_NEAR(m.peakS, 0, ds);
    EXPECT_NEAR(m.peakT, 0, ds);
    // The four base spheres' disks (4 pi r^2: they touch in points only)
    // and the hole between them, (4 - pi) r^2, under the top sphere's disk
    EXPECT_NEAR(m.area, (3*M_PI + 4)*r*r, 0.01*(3*M_PI + 4)*r*r);
    EXPECT_EQ(m.ns, 160);
    EXPECT_EQ(m.nt, 160);

    EXPECT_THROW(mapHeights(p, 0), std::invalid_argument);
    EXPECT_EQ(mapHeights({}, ds).area, 0);
}


TEST(bandDistribution, edgesBinsAndSums)
{
    const Foam::bandDistribution log(4, 1e-4, 1, true);
    ASSERT_EQ(log.edges().size(), 5);
    EXPECT_NEAR(log.edges()[1], 1e-3, 1e-15);
    EXPECT_NEAR(log.edges()[3], 1e-1, 1e-15);
    EXPECT_EQ(log.bin(0), 0);            // P = 0 goes below
    EXPECT_EQ(log.bin(5e-5), 0);
    EXPECT_EQ(log.bin(1e-4), 1);         // lower edge belongs to the band
    EXPECT_EQ(log.bin(5e-3), 2);
    EXPECT_EQ(log.bin(0.999), 4);
    EXPECT_EQ(log.bin(1), 5);            // max goes above
    EXPECT_EQ(log.bin(7), 5);

    Foam::scalarField values({0, 2e-4, 2e-4, 0.5, 3});
    Foam::scalarField weights({1, 2, 3, 4, 10});
    Foam::scalarField f(log.binWeights(values, weights));
    ASSERT_EQ(f.size(), 6);
    EXPECT_DOUBLE_EQ(f[0], 1);
    EXPECT_DOUBLE_EQ(f[1], 5);
    EXPECT_DOUBLE_EQ(f[4], 4);
    EXPECT_DOUBLE_EQ(f[5], 10);
    Foam::bandDistribution::normalise(f);
    EXPECT_NEAR(Foam::sum(f), 1, 1e-15);
    EXPECT_NEAR(f[5], 0.5, 1e-15);

    const Foam::bandDistribution lin(5, 0, 10, false);
    EXPECT_DOUBLE_EQ(lin.edges()[2], 4);
    EXPECT_EQ(lin.bin(-1), 0);
    EXPECT_EQ(lin.bin(0), 1);
    EXPECT_EQ(lin.bin(9.99), 5);
}
