/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Description
    The table of named shape kinds: the one place where the named
    blockProperties shape types are defined, each with its description.  The builder
    (blockProperties shapes/<name>/type), its error messages and the
    documentation's list come from it (shape::kinds()).  All elements of a
    named shape have the same radius; the centres of the planar kinds lie in
    the x-y plane of the block frame, those of the 3D kinds (cube, tetrapod,
    xUnit, rock: armour units as clumps of spheres) in space; the shape
    shifts them to the union's centre of mass.  s: centre spacing (> 0),
    n: the count (counted kinds), seed: the random draw (rock).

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

//- The 4 unit vectors from the centre of a regular tetrahedron to its
//  corners
const clumpDEM::vector tetrahedral[4] =
{
    clumpDEM::vector(1, 1, 1)/std::sqrt(3.0),
    clumpDEM::vector(1, -1, -1)/std::sqrt(3.0),
    clumpDEM::vector(-1, 1, -1)/std::sqrt(3.0),
    clumpDEM::vector(-1, -1, 1)/std::sqrt(3.0)
};


//- SplitMix64 (Steele, Lea & Flood 2014): the same numbers from a seed on
//  every platform and compiler (the std distributions are not specified)
class splitMix
{
    unsigned long long state_;

public:

    explicit splitMix(unsigned long seed)
    :
        state_(0x9E3779B97F4A7C15ULL*(seed + 1))
    {}

    //- Uniform in [0, 1)
    double uniform()
    {
        unsigned long long z = (state_ += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30))*0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27))*0x94D049BB133111EBULL;
        z ^= z >> 31;
        return (z >> 11)*(1.0/9007199254740992.0);
    }

    //- A unit vector, uniform on the sphere
    clumpDEM::vector direction()
    {
        const double z = 2*uniform() - 1;
        const double t = 2*M_PI*uniform();
        const double r = std::sqrt(std::max(0.0, 1 - z*z));
        return clumpDEM::vector(r*std::cos(t), r*std::sin(t), z);
    }
};


//- The rock: n centres at least s apart inside a convex body, an ellipsoid
//  of semi-axes (1, b, c) L cut by 6 planes, all drawn from the seed.  L is
//  set so that the body holds the n centres: the draw is repeated with a
//  5 % larger body until n fit (dart throwing, 400 n tries each).
std::vector<clumpDEM::vector> rockCentres(double s, int n, unsigned long seed)
{
    typedef clumpDEM::vector vector;
    splitMix rng(seed);
    // (each draw its own statement: the order of a call's arguments is
    // unspecified in C++, and the rock must be the same everywhere)
    const double c2 = 0.45 + 0.3*rng.uniform();
    const double b2 = 0.65 + 0.3*rng.uniform();
    const vector axes(1, b2, c2);

    struct cut { vector normal; double offset; };
    std::vector<cut> cuts;
    for (int i = 0; i < 6; ++i)
    {
        const vector m = rng.direction();
        // The ellipsoid's support in direction m, cut at 55-90 % of it
        const double h = axes.cwiseProduct(m).norm();
        cuts.push_back({m, (0.55 + 0.35*rng.uniform())*h});
    }
    auto inside = [&](const vector& p)
    {
        if (p.cwiseQuotient(axes).squaredNorm() > 1) return false;
        for (const cut& k : cuts)
        {
            if (p.dot(k.normal) > k.offset) return false;
        }
        return true;
    };

    // A point uniform in the unit body's box
    auto inBox = [&]()
    {
        const double z = (2*rng.uniform() - 1)*axes.z();
        const double y = (2*rng.uniform() - 1)*axes.y();
        const double x = (2*rng.uniform() - 1)*axes.x();
        return vector(x, y, z);
    };

    // The unit body's volume (Monte Carlo in its box) and the first scale:
    // room for n points s apart at a loose packing (about 0.3 of the
    // densest, by the volume of spheres of diameter s)
    int hits = 0;
    const int nMC = 20000;
    for (int i = 0; i < nMC; ++i)
    {
        hits += inside(inBox());
    }
    const double unitVolume = 8*axes.prod()*hits/nMC;
    double L = std::cbrt(n*(M_PI/6)*s*s*s/0.3/unitVolume);

    for (int attempt = 0; attempt < 200; ++attempt, L *= 1.05)
    {
        std::vector<vector> c;
        for (int t = 0; t < 400*n && int(c.size()) < n; ++t)
        {
            const vector u = inBox();
            if (!inside(u)) continue;
            const vector p = L*u;
            bool free = true;
            for (const vector& q : c)
            {
                if ((p - q).squaredNorm() < s*s) { free = false; break; }
            }
            if (free) c.push_back(p);
        }
        if (int(c.size()) == n) return c;
    }
    throw clumpDEM::inputError
    (
        "no draw of " + std::to_string(n) + " centres " + std::to_string(s)
      + " apart"
    );
}

} // End anonymous namespace


const std::vector<clumpDEM::shapeKind>& clumpDEM::shape::kinds()
{
    static const std::vector<shapeKind> table
    {
        {
            "plate", {}, true,
            "nElements in a row along x, centres spacing apart",
            [](double s, int n, unsigned long)
            {
                std::vector<vector> c;
                for (int i = 0; i < n; ++i) c.push_back(vector(i*s, 0, 0));
                return c;
            }
        },
        {
            "square", {"square2x2"}, false,
            "4 at the corners of a square of side spacing",
            [](double s, int, unsigned long)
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
            [](double s, int, unsigned long)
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
            [](double s, int, unsigned long)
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
        },
        {
            "cube", {}, true,
            "3D: nElements^3 spheres on a cubic lattice, nElements per edge,"
            " centres spacing apart",
            [](double s, int n, unsigned long)
            {
                std::vector<vector> c;
                for (int k = 0; k < n; ++k)
                {
                    for (int j = 0; j < n; ++j)
                    {
                        for (int i = 0; i < n; ++i)
                        {
                            c.push_back(vector(i*s, j*s, k*s));
                        }
                    }
                }
                return c;
            },
            3
        },
        {
            "tetrapod", {}, true,
            "3D: one sphere at the centre and four legs of nElements spheres"
            " each, spacing apart, along the directions from the centre of a"
            " regular tetrahedron to its corners (109.5 deg apart)",
            [](double s, int n, unsigned long)
            {
                std::vector<vector> c{vector::Zero()};
                for (const vector& leg : tetrahedral)
                {
                    for (int k = 1; k <= n; ++k) c.push_back(k*s*leg);
                }
                return c;
            },
            3
        },
        {
            "xUnit", {}, true,
            "3D interlocking unit (accropode- or X-block-like): a spine of"
            " 2 nElements + 1 spheres along z, crossed at its top end by an arm"
            " of 2 nElements + 1 along x and at its bottom end by one along y,"
            " centres spacing apart",
            [](double s, int n, unsigned long)
            {
                std::vector<vector> c;
                for (int k = -n; k <= n; ++k) c.push_back(vector(0, 0, k*s));
                for (int k = -n; k <= n; ++k)
                {
                    if (k == 0) continue;
                    c.push_back(vector(k*s, 0, n*s));
                    c.push_back(vector(0, k*s, -n*s));
                }
                return c;
            },
            3
        },
        {
            "rock", {}, true,
            "3D: nElements spheres at least spacing apart, drawn from the seed"
            " inside an irregular convex body (an ellipsoid of random axes cut"
            " by 6 random planes); spacing below 2 radius makes the spheres"
            " overlap into one solid",
            rockCentres,
            3, true
        }
    };
    return table;
}
