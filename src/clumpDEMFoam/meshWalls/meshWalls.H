/*---------------------------------------------------------------------------*\
  blockSettling: OpenFOAM layer of the clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE

Class
    Foam::meshWalls

Description
    The DEM walls taken from a mesh: the planar pieces of its wall-type
    patches as infinite planes with the unit normal pointing INTO the
    domain, and the faces of its curved and non-convex wall patches as wall
    faces (clumpDEM::wallFace).

    Every face f of a wall patch has the inward unit normal n_f = -S_f/|S_f|
    and the plane offset d_f = n_f . C_f.  Faces whose normals agree within
    the angle tolerance (1 - n_a . n_b < normalTol) and whose offsets agree
    within offsetTol times the mesh size are one plane; the plane's point is
    the area-weighted centre of its faces and its normal their area-weighted
    mean normal.  A plane becomes a DEM wall only if the whole mesh lies on
    its inner side (every mesh point has n . (p - p0) >= -offsetTol*L): an
    infinite plane is a valid contact surface only where the domain is convex
    there.  The faces of pieces that fail this test (a ridge, an inner
    corner), and of patches that break into more than maxPlanes pieces
    (curved: an arc, a snapped bed), become wall faces: each face a planar
    polygon (its points, centre and inward normal), named
    <patch>_face<i>, its surface the patch; the log says how many of each
    patch.

    Parallel: the planes of every processor are gathered and merged, then
    sorted by (patch, normal, offset), and the faces gathered and sorted by
    (patch, centre), so that all processors get the same list in the same
    order as a serial run (the restart state refers to walls by index).

Usage
    \verbatim
    std::vector<clumpDEM::wall> walls = meshWalls::planes(mesh);
    \endverbatim

    Optional entries of the blockProperties sub-dictionary meshWalls:
    \table
        Property     | Description                           | Default
        use          | take walls from the mesh               | true
        normalTol    | 1 - cos(angle) for faces of one plane  | 1e-6
        offsetTol    | offset tolerance / mesh size           | 1e-6
        maxPlanes    | more pieces in a patch: curved, its faces | 20
        patches      | only these wall patches (wordRes)      | all
    \endtable

SourceFiles
    meshWalls.C

\*---------------------------------------------------------------------------*/

#ifndef meshWalls_H
#define meshWalls_H

#include "world.H"

#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

// Forward Declarations
class polyMesh;
class dictionary;

/*---------------------------------------------------------------------------*\
                         Class meshWalls Declaration
\*---------------------------------------------------------------------------*/

class meshWalls
{
public:

    //- The planes and wall faces of the mesh's wall patches (see above);
    //  controls from the optional dictionary (may be empty)
    static std::vector<clumpDEM::wall> planes
    (
        const polyMesh& mesh,
        const dictionary& controls
    );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
