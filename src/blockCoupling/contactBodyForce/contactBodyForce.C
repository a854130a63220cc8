/*---------------------------------------------------------------------------*\
  blockSettling project: src/blockCoupling
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "contactBodyForce.H"
#include "clumpDEMFoamTools.H"
#include "fvc.H"
#include "couplingFieldIO.H"
#include "zeroGradientFvPatchFields.H"
#include "cyclicPolyPatch.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::contactBodyForce::contactBodyForce
(
    const fvMesh& mesh,
    const clumpDEM::world& world,
    const blockCoverage& coverage,
    const blockMotion& motion,
    const bool enabled
)
:
    mesh_(mesh),
    world_(world),
    coverage_(coverage),
    motion_(motion),
    enabled_(enabled),
    rhoSolidA_
    (
        couplingFieldIO(mesh, "rhoSolidA"),
        mesh,
        dimensionedVector(dimForce/dimVolume, Zero),
        zeroGradientFvPatchVectorField::typeName
    ),
    rhoSolidAx_
    (
        couplingFieldIO(mesh, "rhoSolidAx"),
        mesh,
        dimensionedScalar(dimForce/dimArea, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    fRotation_
    (
        couplingFieldIO(mesh, "fContactRotation"),
        mesh,
        dimensionedVector(dimForce/dimVolume, Zero),
        zeroGradientFvPatchVectorField::typeName
    ),
    force_
    (
        couplingFieldIO(mesh, "fContactf"),
        mesh,
        dimensionedScalar(dimForce/dimVolume, Zero)
    ),
    active_(true)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::contactBodyForce::update()
{
    const label nB = world_.nBlocks();

    // No contact force on any block (nothing touches, or the option is
    // off): the body force is zero, skip the face-field work
    bool anyContact = false;
    if (enabled_)
    {
        for (label b = 0; b < nB && !anyContact; ++b)
        {
            const clumpDEM::world::block& B = world_.blockAt(b);
            anyContact =
                B.mass > 0
             && (B.fContact.squaredNorm() > 0 || B.tContact.squaredNorm() > 0);
        }
    }
    // (the DEM state is the same on every processor; reduced to be sure,
    // the face-field work below communicates)
    reduce(anyContact, orOp<bool>());
    if (!anyContact)
    {
        if (active_)
        {
            force_ = dimensionedScalar(force_.dimensions(), Zero);
            active_ = false;
        }
        return;
    }
    active_ = true;

    vectorField& rA = rhoSolidA_.primitiveFieldRef();
    scalarField& rAx = rhoSolidAx_.primitiveFieldRef();
    vectorField& fR = fRotation_.primitiveFieldRef();
    rA = Zero;
    rAx = Zero;
    fR = Zero;

    const bool periodic = !world_.periodic().empty();
    const volVectorField& C = mesh_.C();
    for (label b = 0; b < nB; ++b)
    {
        const clumpDEM::world::block& B = world_.blockAt(b);
        if (B.mass <= 0)
        {
            continue;
        }
        vector Fc = toFoam(B.fContact);
        vector Tc = toFoam(B.tContact);
        motion_.planar(Fc, Tc);

        const vector a = Fc/B.mass;
        const vector dw = motion_.solveInertia(motion_.inertia(b), Tc);
        const point xb = toFoam(B.x);
        const scalar ax = a & xb;
        const scalar rhob = motion_.density(b);

        coverage_.forEachCell
        (
            b,
            [&](const label c, const scalar phi, const point& xc)
            {
                // periodic: rhoSolidAx holds rho_b phi_b a_b & r, r from
                // the block's nearest image to the cell centre (see below)
                const scalar wc = rhob*phi;
                rA[c] += wc*a;
                if (periodic)
                {
                    rAx[c] += wc*(a & motion_.arm(b, C[c]));
                    fR[c] += wc*(dw ^ motion_.arm(b, xc));
                }
                else
                {
                    rAx[c] += wc*ax;
                    fR[c] += wc*(dw ^ (xc - xb));
                }
            }
        );
    }

    rhoSolidA_.correctBoundaryConditions();
    rhoSolidAx_.correctBoundaryConditions();
    fRotation_.correctBoundaryConditions();

    // Each block's potential form about its own centre (see the header)
    if (world_.periodic().empty())
    {
        force_ =
            -(fvc::snGrad(rhoSolidA_) & mesh_.Cf())
          + fvc::snGrad(rhoSolidAx_)
          + (fvc::interpolate(fRotation_) & mesh_.Sf())/mesh_.magSf();
        return;
    }

    // Periodic: the same about each cell's nearest image of the block's
    // centre, x_b = C - r (rhoSolidAx = sum rho_b phi_b a_b & r, which is
    // continuous across a cyclic face where a_b & x_b is not):
    //     f_f = -snGrad(rhoSolidAx)
    //         + delta_f (rhoSolidA_N & (C_N - C_f) - rhoSolidA_P & (C_P - C_f))
    // with each cell's offset to the face in its own frame (on a cyclic
    // face the neighbour's from the matching face of the other patch)
    const surfaceScalarField& delta = mesh_.nonOrthDeltaCoeffs();
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    const surfaceVectorField& Cf = mesh_.Cf();
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    surfaceScalarField geometric
    (
        IOobject("contactBodyForceGeometric", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedScalar(force_.dimensions(), Zero)
    );
    scalarField& gi = geometric.primitiveFieldRef();
    forAll(own, f)
    {
        gi[f] = delta[f]*
        (
            (rA[nei[f]] & (C[nei[f]] - Cf[f]))
          - (rA[own[f]] & (C[own[f]] - Cf[f]))
        );
    }
    forAll(patches, patchi)
    {
        const fvPatchVectorField& pA = rhoSolidA_.boundaryField()[patchi];
        if (!pA.coupled())
        {
            continue;
        }
        // dP = C_P - C_f; the patch's delta (C_P to C_N, the neighbour
        // seen across the coupling) gives dN = C_N - C_f = delta + dP
        const fvPatch& fp = mesh_.boundary()[patchi];
        const vectorField aN(pA.patchNeighbourField());
        const vectorField aP(pA.patchInternalField());
        const vectorField dP(fp.Cn() - Cf.boundaryField()[patchi]);
        const vectorField dN(fp.delta() + dP);
        geometric.boundaryFieldRef()[patchi] =
            delta.boundaryField()[patchi]*((aN & dN) - (aP & dP));
    }

    force_ =
        -fvc::snGrad(rhoSolidAx_)
      + geometric
      + (fvc::interpolate(fRotation_) & mesh_.Sf())/mesh_.magSf();
}


// ************************************************************************* //
