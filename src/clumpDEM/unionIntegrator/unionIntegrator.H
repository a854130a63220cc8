/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Description
    Volume, first and second moments of the UNION of discs (2D) or spheres
    (3D), overlaps counted once.

    2D: at each height y the union of the discs' chords is a set of disjoint
    x intervals, merged exactly; its length and x, x^2 moments are exact.
    The y integral is split at every disc top/bottom and every height where
    two circles cross, and on each piece y = (a+b)/2 - (b-a)/2 cos t turns the
    square-root ends into smooth integrands; Gauss-Legendre in t with the
    order doubled until the result changes by less than the tolerance.
    3D: the same in z over the 2D union of the slices' discs, split at
    sphere poles and at the z-extent of every pairwise intersection circle.
    Many overlapping spheres (STL fills): spheresOnLines, exact along x on
    a grid of lines.

    moments: [0] = V, [1..3] = int x, y, z, [4..9] = int xx, yy, zz, xy, xz, yz
    (2D: per unit depth, z terms zero).

Usage
    const unionIntegrator::moments m = unionIntegrator::discs(elements);
    // m[0] volume (area), m[1..3] first moments, m[4..9] second moments
\*---------------------------------------------------------------------------*/

#ifndef clumpDEMUnionIntegrator_H
#define clumpDEMUnionIntegrator_H

#include "clumpDEMTypes.H"
#include <array>
#include <vector>

namespace clumpDEM
{

class unionIntegrator
{
public:

    typedef std::array<double, 10> moments;

    //- Moments of the union of discs (centres' z ignored)
    static moments discs
    (
        const std::vector<element>& els, double relTol = 1e-13
    );

    //- Moments of the union of spheres
    static moments spheres
    (
        const std::vector<element>& els, double relTol = 1e-10
    );

    //- Moments of the union of spheres on n x n lines along x: on each
    //  line (midpoints of a uniform grid in y, z over the union's box) the
    //  union of the chords is merged exactly; the y-z integral is the
    //  midpoint rule.  Cost ~ n^2 times the spheres a line meets, instead
    //  of the O(N^3) breakpoints of spheres(); relative accuracy about
    //  (R/(n h))^1.5 for spheres of radius R on grid spacing h (about 1e-5
    //  at n = 512 for a few dozen spheres across, tests/unit/clumpDEMShapes)
    static moments spheresOnLines
    (
        const std::vector<element>& els, int n = 512
    );
};

} // End namespace clumpDEM

#endif
