/*---------------------------------------------------------------------------*\
  blockSettling project: src/blockCoupling
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "rigidBodyProjection.H"
#include "clumpDEMFoamTools.H"
#include "rigidMoments.H"
#include "fvCFD.H"
#include "fixedValueFvPatchFields.H"
#include "zeroGradientFvPatchFields.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::wordList Foam::rigidBodyProjection::pcorrTypes(const volScalarField& p)
{
    wordList types
    (
        p.boundaryField().size(),
        zeroGradientFvPatchScalarField::typeName
    );
    forAll(p.boundaryField(), patchi)
    {
        if (p.boundaryField()[patchi].fixesValue())
        {
            types[patchi] = fixedValueFvPatchScalarField::typeName;
        }
    }
    return types;
}


void Foam::rigidBodyProjection::carryLiquid
(
    const volVectorField& U,
    const volScalarField& rho,
    const scalarField& coveredSum,
    const vectorField& liquidCentroid
)
{
    clumpDEM::world& w = blocks_.world();
    const label nB = w.nBlocks();
    const scalarField& V = mesh_.V();
    const scalarField& rhoc = rho.primitiveField();
    const scalarField& rhoS = coverage_.rhoSolid().primitiveField();

    // Per block, over the liquid of its cells (mass E_c): Me, S, J and the
    // momentum and angular-momentum deficits Q, K
    rigidMoments m(nB);

    for (label b = 0; b < nB; ++b)
    {
        coverage_.forEachCell
        (
            b,
            [&](const label c, const scalar phi, const point&)
            {
                const scalar E =
                    max(rhoc[c] - rhoS[c], scalar(0))*V[c]
                   *phi/max(coveredSum[c], VSMALL);
                const point& xl = liquidCentroid[c];
                m.add
                (
                    b, E, motion_.arm(b, xl),
                    U[c] - motion_.velocityAt(b, xl)
                );
            }
        );
    }
    m.reduce();

    for (label b = 0; b < nB; ++b)
    {
        const clumpDEM::world::block& B = w.blockAt(b);
        if (B.mass <= 0 || m.mass[b] <= VSMALL)
        {
            continue;
        }

        if (B.fixed && !B.held())
        {
            // A fixed block does not move: the momentum its cells' liquid
            // gives up to come to rest is part of the force the body
            // takes, added to the reported hydrodynamic force and torque
            vector F = m.momentum[b]/mesh_.time().deltaTValue();
            vector T = m.angular[b]/mesh_.time().deltaTValue();
            motion_.planar(F, T);
            w.setExternal(b, B.fExt + toDEM(F), B.tExt + toDEM(T));
            continue;
        }

        if (B.fixed || B.asleep)
        {
            continue;
        }

        // (m + Me) dv + dw ^ S = Q,  S ^ dv + (I + J) dw = K
        const vector& S = m.first[b];
        const vector& Q = m.momentum[b];
        const scalar mt = B.mass + m.mass[b];
        const tensor A =
            motion_.inertia(b) + m.inertia[b]
          - (magSqr(S)*tensor::I - sqr(S))/mt;
        vector dw = motion_.solveInertia(A, m.angular[b] - (S ^ Q)/mt);
        vector dv = (Q - (dw ^ S))/mt;
        motion_.planar(dv, dw);

        w.addVelocity(b, toDEM(dv), toDEM(dw));
    }
}


void Foam::rigidBodyProjection::overwrite
(
    volVectorField& U,
    const volScalarField& rho
)
{
    const label nB = blocks_.nBlocks();

    vectorField& Ui = U.primitiveFieldRef();

    // Sums of phi_b and phi_b x_c per cell (blocks may share cells)
    scalarField coveredSum(mesh_.nCells(), Zero);
    vectorField liquidCentroid(mesh_.nCells(), Zero);
    DynamicList<label> touched;
    for (label b = 0; b < nB; ++b)
    {
        coverage_.forEachCell
        (
            b,
            [&](const label c, const scalar phi, const point& xc)
            {
                if (coveredSum[c] == 0)
                {
                    touched.append(c);
                }
                coveredSum[c] += phi;
                liquidCentroid[c] += phi*xc;
            }
        );
    }

    // Centroid of the liquid part: C = alpha x_solid + (1 - alpha) x_l
    const vectorField& C = mesh_.C();
    for (const label c : touched)
    {
        const scalar l = 1 - coveredSum[c];
        liquidCentroid[c] =
            l > SMALL ? (C[c] - liquidCentroid[c])/l : C[c];
    }

    if (mesh_.time().timeIndex() > mesh_.time().startTimeIndex())
    {
        carryLiquid(U, rho, coveredSum, liquidCentroid);
    }

    // Per cell: sum_b phi_b u_b(x_l) (the liquid), sum_b rho_b phi_b and
    // sum_b rho_b phi_b u_b(x_c) (the solid parts)
    vectorField uLiquid(mesh_.nCells(), Zero);
    scalarField rhoSum(mesh_.nCells(), Zero);
    vectorField rhoUSum(mesh_.nCells(), Zero);

    for (label b = 0; b < nB; ++b)
    {
        const scalar rhob = motion_.density(b);
        coverage_.forEachCell
        (
            b,
            [&](const label c, const scalar phi, const point& xc)
            {
                uLiquid[c] += phi*motion_.velocityAt(b, liquidCentroid[c]);
                rhoSum[c] += rhob*phi;
                rhoUSum[c] += rhob*phi*motion_.velocityAt(b, xc);
            }
        );
    }

    const scalarField& rhoc = rho.primitiveField();
    const scalarField& rhoS = coverage_.rhoSolid().primitiveField();

    // The whole cell moves with its blocks: the solid parts at their
    // centroids, each block's share phi_b/sum_b phi_b of the liquid at the
    // liquid's centroid (mass-weighted where blocks share the cell)
    for (const label c : touched)
    {
        const scalar rhoL = max(rhoc[c] - rhoS[c], scalar(0));
        Ui[c] =
            (rhoUSum[c] + rhoL*uLiquid[c]/coveredSum[c])/(rhoSum[c] + rhoL);
    }

    U.correctBoundaryConditions();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rigidBodyProjection::rigidBodyProjection
(
    const fvMesh& mesh,
    blockSystem& blocks,
    const blockCoverage& coverage,
    const blockMotion& motion,
    const faceReconstruction& reconstruct,
    const volScalarField& p
)
:
    mesh_(mesh),
    blocks_(blocks),
    coverage_(coverage),
    motion_(motion),
    reconstruct_(reconstruct),
    pcorr_
    (
        IOobject
        (
            "pcorr",
            mesh.time().timeName(),
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar(p.dimensions(), Zero),
        pcorrTypes(p)
    ),
    cumulativeContErr_(0)
{
    mesh.setFluxRequired(pcorr_.name());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::rigidBodyProjection::correct
(
    volVectorField& U,
    surfaceScalarField& phi,
    const volScalarField& rho,
    pisoControl& piso,
    const label pRefCell
)
{
    // The flow step's flux, changed by the flux of the overwrite's change
    // (zero away from the blocks)
    {
        const volVectorField Uflow("Uflow", U);
        overwrite(U, rho);
        phi += fvc::flux(U - Uflow);
    }

    // Re-projection
    const surfaceScalarField rAUc
    (
        "rAUc",
        mesh_.time().deltaT()/fvc::interpolate(rho)
    );

    if (pcorr_.needReference())
    {
        adjustPhi(phi, U, pcorr_);
    }

    while (piso.correctNonOrthogonal())
    {
        fvScalarMatrix pcorrEqn
        (
            fvm::laplacian(rAUc, pcorr_) == fvc::div(phi)
        );

        pcorrEqn.setReference(pRefCell, 0);
        pcorrEqn.solve(mesh_.solver("pcorr"));

        if (piso.finalNonOrthogonalIter())
        {
            const surfaceScalarField dPhi(pcorrEqn.flux());
            phi -= dPhi;
            U -= reconstruct_(dPhi);
            U.correctBoundaryConditions();
        }
    }

    // Continuity error after the re-projection
    const volScalarField contErr(fvc::div(phi));
    const scalar dt = mesh_.time().deltaTValue();
    const scalar sumLocalContErr =
        dt*mag(contErr)().weightedAverage(mesh_.V()).value();
    const scalar globalContErr =
        dt*contErr.weightedAverage(mesh_.V()).value();
    cumulativeContErr_ += globalContErr;

    Info<< "Rigid correction: time step continuity errors : sum local = "
        << sumLocalContErr << ", global = " << globalContErr
        << ", cumulative = " << cumulativeContErr_ << endl;
}


// ************************************************************************* //
