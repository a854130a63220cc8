/*---------------------------------------------------------------------------*\
  blockSettling project: src/clumpDEMFoam
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Class
    Foam::surfaceFill

Description
    Fills a closed triangulated surface (an armour unit's STL from CAD) with
    overlapping spheres: the elements of a 3D block shape.

    The sphere centres are the points of a cubic lattice of the given
    spacing s, centred on the surface's bounding box, that lie inside the
    surface.  Each sphere is the largest one about its centre that stays
    inside, radius = min(d, maxRadius), with d the distance from the centre
    to the surface; centres closer to the surface than s/4 are left out.
    Taken largest first, a sphere that lies inside one already kept adds
    nothing to the union and is left out: where a large sphere touches the
    surface, the smaller ones nearer the surface on the same normal are
    nested in it, so that the element count grows more like the surface's
    area over s^2 than like its volume over s^3.
    The union of the spheres therefore lies inside the surface and tends to
    it as s is refined; its volume is below the surface's by about the
    scallops between the outer spheres (a few per cent at 10 spheres across,
    tests/unit/clumpDEMFoamBuilder).  The block's mass, centre and inertia
    are those of the union (clumpDEM::shape), i.e. of what the flow sees; the
    surface's own volume is kept to report the difference.

    The surface must be closed (every edge shared by two triangles) with
    consistently outward normals (positive enclosed volume): otherwise a
    FatalIOError names the file.

Usage
    In constant/blockProperties (3D cases):
    \verbatim
    shapes
    {
        unit
        {
            type        stl;
            file        "constant/triSurface/unit.stl"; // relative: the case
            spacing     0.01;   // [m] lattice spacing of the sphere centres
            maxRadius   0.02;   // optional [m], default no limit
            scale       1;      // optional: the surface's points times this
        }
    }
    \endverbatim

SourceFiles
    surfaceFill.C

\*---------------------------------------------------------------------------*/

#ifndef surfaceFill_H
#define surfaceFill_H

#include "triSurface.H"
#include "clumpDEMTypes.H"

#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class surfaceFill Declaration
\*---------------------------------------------------------------------------*/

class surfaceFill
{
    // Private Data

        //- The spheres, in the surface's coordinates
        std::vector<clumpDEM::element> elements_;

        //- Volume enclosed by the surface
        scalar surfaceVolume_;

        //- Lattice points tried
        label nLattice_;


public:

    // Constructors

        //- Fill the surface; what: the file and entry, for messages
        //- (FatalError for an open or inside-out surface, or one that no
        //- lattice point lies inside of by s/4)
        surfaceFill
        (
            const triSurface& surf,
            const scalar spacing,
            const scalar maxRadius,
            const string& what
        );


    // Member Functions

        //- The spheres (centre, radius)
        const std::vector<clumpDEM::element>& elements() const
        {
            return elements_;
        }

        //- Volume enclosed by the surface (divergence theorem)
        scalar surfaceVolume() const
        {
            return surfaceVolume_;
        }

        //- Number of lattice points in the bounding box
        label nLattice() const
        {
            return nLattice_;
        }

        //- Volume enclosed by a closed, outward-oriented surface
        static scalar enclosedVolume(const triSurface& surf);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
