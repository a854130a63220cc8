/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Description
    The table of named shape kinds: the one place where the named
    blockProperties shape types are defined, each with its description.  The builder
    (blockProperties shapes/<name>/type), its error messages and the
    documentation's list come from it (shape::kinds()).  All elements of a
    named shape have the same radius; the centres lie in the x-y plane of
    the block frame and are shifted to the union's centre of mass by the
    shape.  s: centre spacing (> 0), n: number of elements (counted kinds).

    A new named shape: one entry below.
\*---------------------------------------------------------------------------*/

#include "shape.H"
#include <cmath>

namespace
{

//- Centres given in units of the spacing s
std::vector<clumpDEM::vector> scaled
(
    std::vector<clumpDEM::vector> unitCentres,
    double s
)
{
    for (clumpDEM::vector& c : unitCentres) c *= s;
    return unitCentres;
}

} // End anonymous namespace


const std::vector<clumpDEM::shapeKind>& clumpDEM::shape::kinds()
{
    static const std::vector<shapeKind> table
    {
        {
            "plate", {}, true,
            "nElements in a row along x, centres spacing apart",
            [](double s, int n)
            {
                std::vector<vector> c;
                for (int i = 0; i < n; ++i) c.push_back(vector(i*s, 0, 0));
                return c;
            }
        },
        {
            "square", {"square2x2"}, false,
            "4 at the corners of a square of side spacing",
            [](double s, int)
            {
                std::vector<vector> c;
                for (int j = 0; j < 2; ++j)
                {
                    for (int i = 0; i < 2; ++i) c.push_back(vector(i*s, j*s, 0));
                }
                return c;
            }
        },
        {
            "triangle", {}, false,
            "3 at the corners of an equilateral triangle of side spacing",
            [](double s, int)
            {
                return scaled
                (
                    {
                        vector(0, 0, 0), vector(1, 0, 0),
                        vector(0.5, 0.5*std::sqrt(3.0), 0)
                    },
                    s
                );
            }
        },
        {
            "cross", {}, false,
            "5: one at the centre, 4 at distance spacing along +-x, +-y",
            [](double s, int)
            {
                return scaled
                (
                    {
                        vector(0, 0, 0), vector(1, 0, 0), vector(-1, 0, 0),
                        vector(0, 1, 0), vector(0, -1, 0)
                    },
                    s
                );
            }
        }
    };
    return table;
}
