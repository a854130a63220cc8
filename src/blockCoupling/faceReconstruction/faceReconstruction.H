/*---------------------------------------------------------------------------*\
  blockSettling project: src/blockCoupling
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Class
    Foam::faceReconstruction

Description
    Cell vectors from face-normal components on a fixed mesh: the same
    operator as fvc::reconstruct,

    \verbatim
        u_c = [ sum_f (n_f S_f) ]^-1 & sum_f n_f s_f,     n_f = S_f/|S_f|
    \endverbatim

    with the inverse tensor of each cell computed once instead of on every
    call (on a fixed mesh it never changes). fvc::reconstruct rebuilds and
    inverts that tensor field each time; in blockSettlingFoam, which
    reconstructs the face-based pressure, gravity and contact forces in the
    momentum predictor and in every PISO corrector, that was about 14 % of
    the CPU time of a step without blocks (perf, 102,400-cell box). The
    2D treatment of the singular direction is that of OpenFOAM's inv of a
    tensor field.

Usage
    \verbatim
    const faceReconstruction faceReconstruct(mesh);  // once (createFields)
    U = HbyA + rAU*faceReconstruct((phig - p_rghEqn.flux())/rAUf);
    \endverbatim

SourceFiles
    faceReconstruction.C

\*---------------------------------------------------------------------------*/

#ifndef faceReconstruction_H
#define faceReconstruction_H

#include "volFields.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class faceReconstruction Declaration
\*---------------------------------------------------------------------------*/

class faceReconstruction
{
    // Private Data

        const fvMesh& mesh_;

        //- Unit face normals S_f/|S_f|
        const surfaceVectorField SfHat_;

        //- [sum_f n_f S_f]^-1 per cell
        const volTensorField invT_;


public:

    // Constructors

        //- Construct for a fixed mesh
        explicit faceReconstruction(const fvMesh& mesh);

        //- No copy construct
        faceReconstruction(const faceReconstruction&) = delete;

        //- No copy assignment
        void operator=(const faceReconstruction&) = delete;


    // Member Operators

        //- The cell vector field of the face-normal components ssf (what
        //  fvc::reconstruct(ssf) gives)
        tmp<volVectorField> operator()(const surfaceScalarField& ssf) const;

        //- The same of a tmp
        tmp<volVectorField> operator()
        (
            const tmp<surfaceScalarField>& tssf
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
