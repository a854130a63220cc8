/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
-------------------------------------------------------------------------------
Description
    The geometry of a block: elements (discs in 2D, spheres in 3D) with
    offsets and radii in the block frame.  Elements may overlap.

    Volume, centre of mass and inertia are those of the UNION of the elements
    (overlaps counted once), integrated numerically by unionIntegrator to a
    relative accuracy of ~1e-12 (2D) / ~1e-9 (3D).  On construction the
    offsets are shifted so that they are relative to the union's centre of
    mass (the block's reference point).

    Per unit density:
        3D: volume() = V,  inertiaPerDensity() = int (r.r I - r r) dV
        2D: volume() = A depth, inertiaPerDensity() of the slab of thickness
            depth (zz = depth int (x^2 + y^2) dA, the only one used in 2D)

Usage
    clumpDEM::shape s("myBlock", {{vector(0,0,0), 0.1}, {vector(0.1,0,0), 0.1}}, 2, 1.0);
    clumpDEM::shape p = clumpDEM::shape::named("plate", 0.05, 0.07, 4, "plate4", 2, 1.0);

    Named kinds (spacing <= 0 means 2 radius, i.e. touching elements), all in
    the x-y plane of the block frame:
    | kind      | elements                                          |
    |-----------|---------------------------------------------------|
    | plate     | n in a row along x, centres spacing apart         |
    | square2x2 | 4 at the corners of a square of side spacing      |
    | triangle  | 3 at the corners of an equilateral triangle of side spacing |
    | cross     | 5: one at the centre, 4 at distance spacing along +-x, +-y |
\*---------------------------------------------------------------------------*/

#ifndef clumpDEMShape_H
#define clumpDEMShape_H

#include "clumpDEMTypes.H"
#include <vector>

namespace clumpDEM
{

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

    //- Construct; throws inputError (no elements, radius <= 0, 2D z offset)
    shape
    (
        const std::string& name,
        std::vector<element> elements,
        int nDim = 3,
        double depth = 1
    );

    //- Named shapes (see the table above)
    static shape named
    (
        const std::string& kind,
        double radius,
        double spacing,
        int n,
        const std::string& name,
        int nDim = 3,
        double depth = 1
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
