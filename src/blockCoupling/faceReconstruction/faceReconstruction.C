/*---------------------------------------------------------------------------*\
  blockSettling project: src/blockCoupling
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "faceReconstruction.H"
#include "fvcSurfaceIntegrate.H"
#include "extrapolatedCalculatedFvPatchFields.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::faceReconstruction::faceReconstruction(const fvMesh& mesh)
:
    mesh_(mesh),
    SfHat_("faceReconstruction::SfHat", mesh.Sf()/mesh.magSf()),
    invT_
    (
        "faceReconstruction::invT",
        inv(fvc::surfaceSum(SfHat_*mesh.Sf()))
    )
{}


// * * * * * * * * * * * * * * * Member Operators  * * * * * * * * * * * * * //

Foam::tmp<Foam::volVectorField> Foam::faceReconstruction::operator()
(
    const surfaceScalarField& ssf
) const
{
    // The face sum is a named field, not a tmp: with a tmp right operand
    // OpenFOAM computes the product in place, and its field loops declare
    // the result and the operands __restrict__, so that an optimising
    // compiler (gcc 12) may write a component of the result before it has
    // read the operand's others. The result's y then takes the new x: wrong
    // wherever invT has off-diagonal terms (any face not normal to the
    // axes). A liquid at rest on a gmsh mesh diverged from it
    // (docs/validation.md, "Meshes other than uniform hexahedra").
    const volVectorField faceSum(fvc::surfaceSum(SfHat_*ssf));
    return tmp<volVectorField>
    (
        new volVectorField
        (
            IOobject
            (
                "volIntegrate(" + ssf.name() + ')',
                ssf.instance(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            invT_ & faceSum,
            extrapolatedCalculatedFvPatchVectorField::typeName
        )
    );
}


Foam::tmp<Foam::volVectorField> Foam::faceReconstruction::operator()
(
    const tmp<surfaceScalarField>& tssf
) const
{
    tmp<volVectorField> tU(operator()(tssf()));
    tssf.clear();
    return tU;
}


// ************************************************************************* //
