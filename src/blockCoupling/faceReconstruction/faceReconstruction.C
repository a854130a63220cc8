/*---------------------------------------------------------------------------*\
  blockSettling project: src/blockCoupling
-------------------------------------------------------------------------------
License
    Copyright (C) 2026 the blockSettling authors. This file is part of
    blockSettling, free software under the GNU General Public License,
    version 3 or (at your option) any later version; see LICENSE.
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
