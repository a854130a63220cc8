/*---------------------------------------------------------------------------*\
  blockSettling project: src/blockCoupling
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "blockCoupling.H"
#include "clumpDEMFoamTools.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(blockCoupling, 0);
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::label Foam::blockCoupling::readLabel
(
    const word& key,
    const label deflt,
    const label minValue
) const
{
    const label n = dict_.getOrDefault<label>(key, deflt);
    if (n < minValue)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry " << key << " = " << n << " in " << dict_.objectPath()
            << " must be >= " << minValue << exit(FatalIOError);
    }
    return n;
}


Foam::scalar Foam::blockCoupling::positive
(
    const word& key,
    const scalar x
) const
{
    if (!(x > 0))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry " << key << " = " << x << " in " << dict_.objectPath()
            << " must be positive" << exit(FatalIOError);
    }
    return x;
}


void Foam::blockCoupling::checkRemovedEntries() const
{
    // Variants of earlier versions, and what the coupling always does now
    static const char* removed[][2] =
    {
        {"velocityReference", "the force is relative to the blocks' rigid"
            " velocity"},
        {"partialCells", "partly covered cells move rigidly with their"
            " blocks"},
        {"rigidFlux", "the flux after the rigid overwrite is the flow step's"
            " plus the flux of the change"}
    };

    for (const auto& entry : removed)
    {
        if (dict_.found(entry[0]))
        {
            FatalIOErrorInFunction(dict_)
                << "Entry " << entry[0] << " in " << dict_.objectPath()
                << " has been removed (" << entry[1] << "): delete it"
                << exit(FatalIOError);
        }
    }
}


void Foam::blockCoupling::setLubrication(const scalar muLiquid)
{
    if (!dict_.getOrDefault<bool>("lubrication", false))
    {
        for (const word key : {"lubricationCells", "roughness"})
        {
            if (dict_.found(key))
            {
                FatalIOErrorInFunction(dict_)
                    << "Entry " << key << " in " << dict_.objectPath()
                    << " has no effect without lubrication true"
                    << exit(FatalIOError);
            }
        }
        return;
    }

    clumpDEM::world& w = blocks_.world();
    const bool twoD = w.config().nDim == 2;

    // The largest cell's length: the gap below which no cell of the mesh
    // resolves the film (2D: the cell's side in the plane of one depth)
    scalar cellLength = 0;
    forAll(mesh_.V(), celli)
    {
        const scalar V = mesh_.V()[celli];
        cellLength = max
        (
            cellLength,
            twoD ? Foam::sqrt(V/w.config().depth) : Foam::cbrt(V)
        );
    }
    reduce(cellLength, maxOp<scalar>());

    double smallest = GREAT;
    for (label b = 0; b < w.nBlocks(); ++b)
    {
        for (const clumpDEM::element& e : w.shapeOf(b).elements())
        {
            smallest = std::min(smallest, e.radius);
        }
    }
    const scalar range =
        positive
        (
            "lubricationCells",
            dict_.getOrDefault<scalar>("lubricationCells", 1)
        )*cellLength;
    const scalar roughness =
        positive
        (
            "roughness",
            dict_.getOrDefault<scalar>("roughness", 1e-3*smallest)
        );
    if (!(roughness < range))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry roughness = " << roughness << " in "
            << dict_.objectPath() << " must be below the lubrication range "
            << range << " (lubricationCells x the largest cell length "
            << cellLength << ")" << exit(FatalIOError);
    }
    w.setLubrication(muLiquid, range, roughness);
    Info<< "blockCoupling: lubrication below gaps of " << range
        << " m (largest cell " << cellLength << " m), roughness "
        << roughness << " m, liquid viscosity " << muLiquid << " Pa s"
        << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::blockCoupling::blockCoupling
(
    const fvMesh& mesh,
    blockSystem& blocks,
    const dimensionedScalar& muLiquid,
    const faceReconstruction& reconstruct,
    const volScalarField& p
)
:
    mesh_(mesh),
    blocks_(blocks),
    dict_
    (
        IOobject
        (
            "couplingProperties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    maxBlockCourant_
    (
        positive
        (
            "maxBlockCourant",
            dict_.getOrDefault<scalar>("maxBlockCourant", 0.1)
        )
    ),
    maxVelocity_(positive("maxVelocity", dict_.get<scalar>("maxVelocity"))),
    muSolid_
    (
        "muSolid",
        dimDynamicViscosity,
        dict_.getOrDefault<scalar>("muSolid", muLiquid.value())
    ),
    nRigidCorrectors_(readLabel("nRigidCorrectors", 1, 1)),
    nReport_(readLabel("nReport", 5, 0)),
    motion_(mesh, blocks.world()),
    coverage_
    (
        mesh,
        blocks,
        readLabel("nSubSample", mesh.nGeometricD() == 2 ? 8 : 4, 1)
    ),
    contactBodyForce_
    (
        mesh,
        blocks.world(),
        coverage_,
        motion_,
        dict_.getOrDefault<bool>("contactBodyForce", true)
    ),
    hydrodynamicForce_
    (
        mesh,
        blocks,
        coverage_,
        motion_,
        contactBodyForce_.enabled()
    ),
    rigidBodyProjection_(mesh, blocks, coverage_, motion_, reconstruct, p),
    rigidityForce_
    (
        mesh,
        blocks,
        coverage_,
        motion_,
        positive
        (
            "rigidityRelaxation",
            dict_.getOrDefault<scalar>("rigidityRelaxation", 1.5)
        ),
        readLabel("nFlowPasses", 1, 1)
    )
{
    checkRemovedEntries();
    if (rigidityForce_.relaxation() > 2)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry rigidityRelaxation = " << rigidityForce_.relaxation()
            << " in " << dict_.objectPath() << " must be in (0, 2]"
            << exit(FatalIOError);
    }

    if (muSolid_.value() < 0)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry muSolid = " << muSolid_.value() << " in "
            << dict_.objectPath() << " must not be negative"
            << exit(FatalIOError);
    }

    setLubrication(muLiquid.value());

    Info<< "blockCoupling: " << blocks_.nBlocks() << " blocks, "
        << (motion_.twoD() ? "2D (discs)" : "3D (spheres)")
        << ", solid fraction by sub-sampling with nSubSample = "
        << coverage_.sampler().nSubSample()
        << ", contact body force "
        << (contactBodyForce_.enabled() ? "on" : "off")
        << ", muSolid " << muSolid_.value() << " Pa s, "
        << rigidityForce_.nPasses() << " flow passes per step"
        << " (rigidityRelaxation " << rigidityForce_.relaxation() << ")"
        << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::blockCoupling::updateContactForce()
{
    contactBodyForce_.update();
}


void Foam::blockCoupling::setFlowForces
(
    const volVectorField& U,
    const uniformDimensionedVectorField& g
)
{
    hydrodynamicForce_.apply(U, g);
}


void Foam::blockCoupling::updateCoverage()
{
    coverage_.update();
}


void Foam::blockCoupling::correctRigid
(
    volVectorField& U,
    surfaceScalarField& phi,
    const volScalarField& rho,
    pisoControl& piso,
    const label pRefCell
)
{
    if (!coverage_.covered())
    {
        return;
    }

    for (label corr = 0; corr < nRigidCorrectors_; ++corr)
    {
        if (corr > 0)
        {
            hydrodynamicForce_.absorb(U);
        }
        rigidBodyProjection_.correct(U, phi, rho, piso, pRefCell);
    }
}


Foam::scalar Foam::blockCoupling::maxDeltaT() const
{
    const clumpDEM::world& w = blocks_.world();
    scalar dt = GREAT;

    for (label b = 0; b < w.nBlocks(); ++b)
    {
        const clumpDEM::world::block& B = w.blockAt(b);
        const scalar speed =
            mag(toFoam(B.v))
          + mag(toFoam(B.omega))*w.shapeOf(b).boundingRadius();
        const scalar h = coverage_.minCellSize(b);

        if (speed > VSMALL && h < GREAT)
        {
            dt = min(dt, maxBlockCourant_*h/speed);
        }
    }
    return dt;
}


void Foam::blockCoupling::checkDivergence(const volVectorField& U) const
{
    const scalar Umax = gMax(mag(U.primitiveField())());

    Info<< "Mixture: max |U| = " << Umax << ", max |U| in the liquid = "
        << gMax
           (
               (mag(U.primitiveField())*pos0(-alpha().primitiveField()))()
           )
        << endl;

    if (!std::isfinite(Umax) || Umax > maxVelocity_)
    {
        FatalErrorInFunction
            << "The mixture velocity diverged at time "
            << mesh_.time().timeName() << ": max |U| = " << Umax
            << " exceeds maxVelocity = " << maxVelocity_ << " of "
            << dict_.objectPath() << ". Reduce the time step (maxCo,"
            << " maxBlockCourant) or check the case." << exit(FatalError);
    }

    const clumpDEM::world& w = blocks_.world();
    for (label b = 0; b < w.nBlocks(); ++b)
    {
        const clumpDEM::world::block& B = w.blockAt(b);
        const bool ok =
            B.x.allFinite() && B.v.allFinite() && B.omega.allFinite()
         && B.q.coeffs().allFinite();

        if (!ok || mag(toFoam(B.v)) > maxVelocity_)
        {
            FatalErrorInFunction
                << "Block " << b << " diverged at time "
                << mesh_.time().timeName() << ": x = " << toFoam(B.x)
                << ", v = " << toFoam(B.v) << ", omega = "
                << toFoam(B.omega) << " (maxVelocity = " << maxVelocity_
                << " of " << dict_.objectPath() << ")" << exit(FatalError);
        }
    }
}


void Foam::blockCoupling::report() const
{
    const clumpDEM::world& w = blocks_.world();

    for (label b = 0; b < min(w.nBlocks(), nReport_); ++b)
    {
        const clumpDEM::world::block& B = w.blockAt(b);
        Info<< "Block " << b << ": x = " << toFoam(B.x)
            << " v = " << toFoam(B.v)
            << " omega = " << toFoam(B.omega)
            << " Fhydro = " << toFoam(B.fExt)
            << " Fcontact = " << toFoam(B.fContact)
            << " cells = "
            << returnReduce(coverage_.cells(b).size(), sumOp<label>())
            << " mDisc/m = "
            << (B.mass > 0 ? coverage_.discreteMass(b)/B.mass : 0)
            << endl;
    }
}


// ************************************************************************* //
