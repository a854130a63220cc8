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
        const bool periodic = !world_.periodic().empty();
        const scalar rhob = motion_.density(b);

        coverage_.forEachCell
        (
            b,
            [&](const label c, const scalar phi, const point& xc)
            {
                // periodic: the block's centre as this cell sees it (its
                // nearest image)
                const scalar wc = rhob*phi;
                rA[c] += wc*a;
                if (periodic)
                {
                    const vector r = motion_.arm(b, xc);
                    rAx[c] += wc*(a & (xc - r));
                    fR[c] += wc*(dw ^ r);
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
    force_ =
        -(fvc::snGrad(rhoSolidA_) & mesh_.Cf())
      + fvc::snGrad(rhoSolidAx_)
      + (fvc::interpolate(fRotation_) & mesh_.Sf())/mesh_.magSf();

    // Periodic: rhoSolidAx holds each cell's nearest image of the block's
    // centre; across a cyclic face the neighbour's image is that of the
    // neighbour's side, which lies a translation s away (s: the matching
    // face of the other patch less this face). Its share, the gradient of
    // rhoSolidA & s, is taken out again
    if (!world_.periodic().empty())
    {
        const polyBoundaryMesh& patches = mesh_.boundaryMesh();
        forAll(patches, patchi)
        {
            if (!isA<cyclicPolyPatch>(patches[patchi]))
            {
                continue;
            }
            const cyclicPolyPatch& cp =
                refCast<const cyclicPolyPatch>(patches[patchi]);
            const vectorField s
            (
                cp.neighbPatch().faceCentres() - cp.faceCentres()
            );
            const vectorField aN
            (
                rhoSolidA_.boundaryField()[patchi].patchNeighbourField()
            );
            const scalarField& delta =
                mesh_.nonOrthDeltaCoeffs().boundaryField()[patchi];
            scalarField& f = force_.boundaryFieldRef()[patchi];
            f -= delta*(aN & s);
        }
    }
}


// ************************************************************************* //
