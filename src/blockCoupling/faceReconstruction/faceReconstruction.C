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
            invT_ & fvc::surfaceSum(SfHat_*ssf),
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
