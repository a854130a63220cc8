/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Description
    The geometry of a block: elements (discs in 2D, spheres in 3D) with
    offsets and radii in the block frame.  Elements may overlap.

    Volume, centre of mass and inertia are those of the UNION of the elements
    (overlaps counted once), integrated numerically by unionIntegrator to a
    relative accuracy of ~1e-12 (2D) / ~1e-9 (3D, up to exactSpheres = 64
    spheres; above, on 512 x 512 lines: ~1e-5).  On construction the
    offsets are shifted so that they are relative to the union's centre of
    mass (the block's reference point).

    Per unit density:
        3D: volume() = V,  inertiaPerDensity() = int (r.r I - r r) dV
        2D: volume() = A depth, inertiaPerDensity() of the slab of thickness
            depth (zz = depth int (x^2 + y^2) dA, the only one used in 2D)

Usage
    clumpDEM::shape s("myBlock", {{vector(0,0,0), 0.1}, {vector(0.1,0,0), 0.1}}, 2, 1.0);
    clumpDEM::shape p = clumpDEM::shape::named("plate", 0.05, 0.07, 4, "plate4", 2, 1.0);

    Named kinds (the blockProperties shape types other than elements): the
    table shape::kinds(), defined in shapeKinds.C only; each entry gives
    the element centres of its kind from the centre spacing (spacing <= 0
    means 2 radius, i.e. touching elements), for a counted kind the number
    of elements (or of elements per edge or leg), and for a seeded kind the
    seed of its random draw.  Planar kinds (nDim 0) serve 2D and 3D cases;
    the 3D kinds (cube, tetrapod, xUnit, rock) are refused in a 2D case.
    A new named shape is one entry in that table.
\*---------------------------------------------------------------------------*/

#ifndef clumpDEMShape_H
#define clumpDEMShape_H

#include "clumpDEMTypes.H"
#include <vector>

namespace clumpDEM
{

//- A named kind of shape: elements of one radius at centres given by the
//  centre spacing s (> 0), if counted the count n, if seeded the seed
struct shapeKind
{
    //- Name (the blockProperties entry type)
    std::string name;

    //- Other names accepted for it
    std::vector<std::string> aliases;

    //- Needs a count (blockProperties entry nElements)
    bool counted;

    //- What it is, for messages and documentation
    std::string description;

    //- Element centres in the block frame (in the x-y plane if nDim is 0);
    //  throws inputError where the parameters give no shape
    std::vector<vector> (*centres)(double s, int n, unsigned long seed);

    //- 0: planar, for 2D and 3D cases; 3: 3D cases only
    int nDim = 0;

    //- Drawn at random from a seed (blockProperties entry seed)
    bool seeded = false;
};


class shape
{
    std::string name_;
    std::vector<element> elements_;
    int nDim_;
    double depth_;
    double volume_;
    tensor inertia_;
    vector originalCentre_;
    double boundingRadius_;
    double minRadius_;

public:

    //- 3D: the most spheres integrated exactly (unionIntegrator::spheres);
    //  more are integrated on lines (unionIntegrator::spheresOnLines)
    static constexpr size_t exactSpheres = 64;

    //- Construct; throws inputError (no elements, radius <= 0, 2D z offset)
    shape
    (
        const std::string& name,
        std::vector<element> elements,
        int nDim = 3,
        double depth = 1
    );

    //- The table of named kinds (shapeKinds.C)
    static const std::vector<shapeKind>& kinds();

    //- The kind of that name or alias; nullptr if there is none
    static const shapeKind* findKind(const std::string& kind);

    //- The kinds' names, space separated, for messages; nDim >= 0: only
    //  the kinds of that nDim (0: the planar ones)
    static std::string kindNames(int nDim = -1);

    //- A shape of a named kind (see kinds()); throws inputError for an
    //  unknown kind, radius <= 0, (counted kinds) n < 1 or a 3D kind in a
    //  2D case
    static shape named
    (
        const std::string& kind,
        double radius,
        double spacing,
        int n,
        const std::string& name,
        int nDim = 3,
        double depth = 1,
        unsigned long seed = 1
    );

    const std::string& name() const { return name_; }
    const std::vector<element>& elements() const { return elements_; }
    int nDim() const { return nDim_; }
    double depth() const { return depth_; }

    //- Union volume (2D: area x depth)
    double volume() const { return volume_; }

    //- Union inertia about the centre of mass per unit density
    const tensor& inertiaPerDensity() const { return inertia_; }

    //- Centre of mass of the given offsets (before they were shifted)
    const vector& originalCentre() const { return originalCentre_; }

    //- max |offset| + radius
    double boundingRadius() const { return boundingRadius_; }
    double minRadius() const { return minRadius_; }
};

} // End namespace clumpDEM

#endif
