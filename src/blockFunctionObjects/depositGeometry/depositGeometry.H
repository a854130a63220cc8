/*---------------------------------------------------------------------------*\
  blockSettling project: library blockFunctionObjects
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Namespace
    Foam::depositGeometry

Description
    Geometric core of the depositProfile function object: the shape of a
    mound of circular elements (discs in 2D; spheres in 3D seen from the side,
    i.e. projected on the vertical plane through the profile direction, where
    a sphere is a circle of its own radius).  Plain functions of plain data
    (no mesh, no OpenFOAM types) so that a unit test can call them on a
    constructed pile of known shape.

    Input: circles (s, h, r): position along the bed s, height of the centre
    above the bed h, radius r.

    Envelope (deposit height) sampled at s_k = sMin + (k + 1/2) ds, k = 0..n-1:
    \f[
        H(s) = \max\Big(0,\ \max_{i:\,|s - s_i| \le r_i}
               h_i + \sqrt{r_i^2 - (s - s_i)^2}\Big)
    \f]

    Footprint: the union of the intervals [s_i - r_i, s_i + r_i] is merged
    into connected pieces (gaps narrower than \c gap are bridged); the
    footprint is the piece that holds the highest point; width = right - left.
    Elements outside it (stray blocks) do not count in the peak and slopes.

    Peak: the largest H of the envelope samples in the footprint, and its s.

    Side slopes: least-squares line H = a + b s through the envelope samples
    of each flank (left: footprint left .. peak; right: peak .. footprint
    right) whose heights lie in [fitLow, fitHigh] x peak height (default
    0.2 .. 0.8: above the toe, below the rounded top); slope angle
    atan(|b|) in degrees.  The angle of repose estimate is the mean of the
    two flanks (of the one that could be fitted when only one had >= 2
    samples).  A flank without 2 samples gives angle -1 (not available).

    Height map (3D): spheres (s, t, h, r), t across the bed (direction x up),
    sampled on the grid s_k, t_l of spacing ds over their footprint's
    bounding box:
    \f[
        H(s, t) = \max\Big(0,\ \max_{i} h_i
               + \sqrt{r_i^2 - (s - s_i)^2 - (t - t_i)^2}\Big)
    \f]
    with the covered area (the cells with H > 0, times ds^2), the highest
    point and the section through it along t.

Usage
    \verbatim
    std::vector<depositGeometry::circle> c{{0, 0.005, 0.005}, {0.01, 0.005, 0.005}};
    depositGeometry::profile prof;
    const depositGeometry::moundShape m =
        depositGeometry::measure(c, 0.001, 0.001, 0.2, 0.8, prof);
    // m.peakHeight, m.width, m.left.angleDeg, m.reposeAngleDeg, prof.H
    \endverbatim

    Arguments of measure:
    \table
        Argument | Description                                   | depositProfile entry
        circles  | (s, h, r) of every element of the blocks at rest | -
        ds       | envelope sample spacing [m]                   | resolution
        gap      | footprint gaps narrower than this are bridged [m] | gap
        fitLow   | lowest height of the flank fit / peak height  | fitRange (first)
        fitHigh  | highest height of the flank fit / peak height | fitRange (second)
        prof     | returned: the envelope sampled over the footprint | -
    \endtable

SourceFiles
    depositGeometry.C

\*---------------------------------------------------------------------------*/

#ifndef depositGeometry_H
#define depositGeometry_H

#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace depositGeometry
{

//- A circle in the bed frame: along-bed position, height of the centre
//  above the bed, radius
struct circle
{
    double s;
    double h;
    double r;
};


//- Sampled envelope
struct profile
{
    double sMin = 0;            //!< start of the sampled range
    double ds = 0;              //!< sample spacing
    std::vector<double> s;      //!< sample positions (bin centres)
    std::vector<double> H;      //!< deposit height at s (0: bare bed)
};


//- Result of a line fit of one flank
struct flankFit
{
    int nPoints = 0;            //!< samples used
    double slope = 0;           //!< dH/ds
    double intercept = 0;       //!< H at s = 0
    double angleDeg = -1;       //!< atan(|slope|) in degrees, -1 if n < 2
};


//- The measures of a mound
struct moundShape
{
    int nCircles = 0;           //!< circles in the footprint
    double footprintLeft = 0;
    double footprintRight = 0;
    double width = 0;
    double peakHeight = 0;
    double peakPosition = 0;
    flankFit left;
    flankFit right;
    double reposeAngleDeg = -1; //!< mean of the flank angles (-1: none)
};


//- A sphere in the bed frame (3D): along-bed and across-bed position,
//  height of the centre above the bed, radius
struct sphere
{
    double s;
    double t;
    double h;
    double r;
};


//- Height map of spheres sampled on a grid (3D)
struct heightMap
{
    double sMin = 0, tMin = 0;  //!< corner of the sampled range
    double ds = 0;              //!< grid spacing
    int ns = 0, nt = 0;         //!< grid size
    std::vector<double> H;      //!< height at (s_k, t_l): H[k*nt + l]
    double area = 0;            //!< covered bed area (cells with H > 0)
    double peakHeight = 0;
    double peakS = 0, peakT = 0;

    double s(int k) const { return sMin + (k + 0.5)*ds; }
    double t(int l) const { return tMin + (l + 0.5)*ds; }
    double at(int k, int l) const { return H[k*nt + l]; }
};


//- Height map of the spheres, spacing ds, over their bounding box
heightMap mapHeights(const std::vector<sphere>& spheres, double ds);


//- Envelope of the circles, sampled with spacing ds over [sMin, sMax]
profile envelope
(
    const std::vector<circle>& circles,
    double sMin,
    double sMax,
    double ds
);

//- Least-squares line through (x, y); angle -1 when fewer than 2 points
flankFit lineFit(const std::vector<double>& x, const std::vector<double>& y);

//- Connected pieces of the union of [s_i - r_i, s_i + r_i] (gaps < gap
//  bridged), as (left, right) pairs in increasing order
std::vector<std::pair<double, double>> footprints
(
    const std::vector<circle>& circles,
    double gap
);

//- Footprint, peak and slopes of the mound (see the namespace description).
//  ds: envelope resolution; gap: footprint bridging distance;
//  fitLow, fitHigh: height range of the slope fit as fractions of the peak.
//  Also returns the sampled envelope over the footprint in prof.
moundShape measure
(
    const std::vector<circle>& circles,
    double ds,
    double gap,
    double fitLow,
    double fitHigh,
    profile& prof
);

} // End namespace depositGeometry
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
