/*---------------------------------------------------------------------------*\
  blockSettling project: src/blockCoupling
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Class
    Foam::blockMotion

Description
    The rigid motion of the DEM's blocks as the mesh sees it, for the parts
    of the coupling: a block's density, its inertia tensor in world axes, the
    rigid velocity at a point, and the solution of I w = L for an angular
    velocity or acceleration.

    On a 2D mesh (one cell thick, empty front and back) motion is in the
    mesh plane: vectors lose their empty component, torques and angular
    velocities keep only it, and I w = L is solved about the empty axis
    alone:
    \verbatim
        w_z = L_z/I_zz
    \endverbatim
    In 3D, w = I^-1 L (zero if I is singular).

SourceFiles
    blockMotion.C

\*---------------------------------------------------------------------------*/

#ifndef blockMotion_H
#define blockMotion_H

#include "fvMesh.H"
#include "tensor.H"
#include "world.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class blockMotion Declaration
\*---------------------------------------------------------------------------*/

class blockMotion
{
    // Private data

        const fvMesh& mesh_;

        const clumpDEM::world& world_;

        //- Mesh is 2D (one cell thick, empty front and back)
        const bool twoD_;


public:

    // Constructors

        //- Construct for the mesh and the DEM's world
        blockMotion(const fvMesh& mesh, const clumpDEM::world& world);


    // Member Functions

        //- True on a 2D mesh
        bool twoD() const
        {
            return twoD_;
        }

        //- Density of block b
        scalar density(const label b) const;

        //- Centre of mass of block b
        point centre(const label b) const;

        //- Inertia tensor of block b in world axes
        tensor inertia(const label b) const;

        //- From the centre of block b to p, in plane on 2D meshes; with
        //  periodic directions from the image of the centre nearest p
        vector arm(const label b, const point& p) const;

        //- Rigid velocity of block b at p (in plane on 2D meshes)
        vector velocityAt(const label b, const point& p) const;

        //- Solve I w = L; on 2D meshes about the empty axis only
        vector solveInertia(const tensor& I, const vector& L) const;

        //- v without its empty component (2D meshes)
        vector inPlane(const vector& v) const;

        //- Forces in the plane, torques about the empty axis (2D meshes)
        void planar(vector& F, vector& T) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
