// Copyright (C) 2026 the blockSettling authors. GPL-3.0-or-later: part of
// blockSettling, free software under the GNU GPL version 3 or later (LICENSE).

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

// Face-to-cell reconstruction (fvc::reconstruct) with its per-cell inverse
// tensor computed once: the mesh is fixed
const faceReconstruction faceReconstruct(mesh);

// The DEM and the coupling (solid fraction of the initial positions);
// muSolid's default is the liquid's dynamic viscosity
blockSystem blocks(mesh);
blockCoupling coupling
(
    mesh,
    blocks,
    rhoLiquid*dimensionedScalar
    (
        "nu",
        dimViscosity,
        gAverage(laminarTransport.nu()().primitiveField())
    ),
    faceReconstruct,
    p_rgh
);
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

#include "createFvOptions.H"
