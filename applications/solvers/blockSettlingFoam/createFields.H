Info<< "Reading field p_rgh\n" << endl;
volScalarField p_rgh
(
    IOobject
    (
        "p_rgh",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject
    (
        "U",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

#include "createPhi.H"

// Liquid: transportModel and nu (kinematic) from constant/transportProperties,
// plus the liquid density rho
Info<< "Reading transportProperties\n" << endl;
singlePhaseTransportModel laminarTransport(U, phi);

const dimensionedScalar rhoLiquid("rho", dimDensity, laminarTransport);
if (rhoLiquid.value() <= 0)
{
    FatalIOErrorInFunction(laminarTransport)
        << "Entry rho = " << rhoLiquid.value() << " (liquid density) in "
        << laminarTransport.objectPath() << " must be positive"
        << exit(FatalIOError);
}

autoPtr<incompressible::turbulenceModel> turbulence
(
    incompressible::turbulenceModel::New(U, phi, laminarTransport)
);

#include "readGravitationalAcceleration.H"
#include "readhRef.H"
#include "gh.H"

// The DEM and the coupling (solid fraction of the initial positions)
blockSystem blocks(mesh);
blockCoupling coupling(mesh, blocks);
const volScalarField& alphaSolid = coupling.alpha();

// Mixture density and viscosity, eq. (5)
volScalarField rho
(
    IOobject
    (
        "rho",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    (1 - alphaSolid)*rhoLiquid + coupling.rhoSolid()
);
rho.oldTime();

// Effective viscosity: (1 - phi)(mu_l + rho_l nu_t) + phi mu_p
volScalarField muEff
(
    IOobject
    (
        "muEff",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    (1 - alphaSolid)*rhoLiquid*(laminarTransport.nu() + turbulence->nut())
  + alphaSolid*coupling.muSolid()
);

surfaceScalarField rhoPhi
(
    IOobject
    (
        "rhoPhi",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    fvc::interpolate(rho)*phi
);

volScalarField p
(
    IOobject
    (
        "p",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    p_rgh + rho*gh
);

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, p_rgh, piso.dict(), pRefCell, pRefValue);

if (p_rgh.needReference())
{
    p += dimensionedScalar
    (
        "p",
        p.dimensions(),
        pRefValue - getRefCellValue(p, pRefCell)
    );
    p_rgh = p - rho*gh;
}

mesh.setFluxRequired(p_rgh.name());
mesh.setFluxRequired("pcorr");

// Boundary types of the flux-correction potential of the rigid correction
wordList pcorrTypes
(
    p_rgh.boundaryField().size(),
    zeroGradientFvPatchScalarField::typeName
);
forAll(p_rgh.boundaryField(), patchi)
{
    if (p_rgh.boundaryField()[patchi].fixesValue())
    {
        pcorrTypes[patchi] = fixedValueFvPatchScalarField::typeName;
    }
}

// The flux-correction potential itself, kept from step to step as the
// initial guess of the next re-projection (the blocks move by a fraction of
// a cell per step, so it changes little) and written with the fields, so
// that a restart starts its first re-projection from the same guess
volScalarField pcorr
(
    IOobject
    (
        "pcorr",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    ),
    mesh,
    dimensionedScalar(p_rgh.dimensions(), Zero),
    pcorrTypes
);


// Face-to-cell reconstruction (fvc::reconstruct) with its per-cell inverse
// tensor computed once: the mesh is fixed
const faceReconstruction faceReconstruct(mesh);

#include "createFvOptions.H"
