/*---------------------------------------------------------------------------*\
  blockSettling project: src/blockCoupling
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "hydrodynamicForce.H"
#include "clumpDEMFoamTools.H"
#include "rigidMoments.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::hydrodynamicForce::hydrodynamicForce
(
    const fvMesh& mesh,
    blockSystem& blocks,
    const blockCoverage& coverage,
    const blockMotion& motion,
    const bool contactsInFlow
)
:
    mesh_(mesh),
    blocks_(blocks),
    coverage_(coverage),
    motion_(motion),
    contactsInFlow_(contactsInFlow)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::hydrodynamicForce::meanIncrement
(
    const volVectorField& U,
    vectorField& dv,
    vectorField& dw
) const
{
    const label nB = blocks_.nBlocks();
    const scalarField& V = mesh_.V();

    // Per block over its cells (mass rho_b phi V): the moments of U - u_b
    rigidMoments m(nB);

    for (label b = 0; b < nB; ++b)
    {
        const scalar rhob = motion_.density(b);
        coverage_.forEachCell
        (
            b,
            [&](const label c, const scalar phi, const point& xc)
            {
                m.add
                (
                    b,
                    rhob*phi*V[c],
                    motion_.arm(b, xc),
                    U[c] - motion_.velocityAt(b, xc)
                );
            }
        );
    }
    m.reduce();

    dv.setSize(nB);
    dw.setSize(nB);

    for (label b = 0; b < nB; ++b)
    {
        dv[b] = Zero;
        dw[b] = Zero;

        const scalar M = m.mass[b];
        if (M > VSMALL)
        {
            // About the discrete centre of mass
            const vector s = m.first[b]/M;
            const vector Ld = m.angular[b] - (s ^ m.momentum[b]);
            const tensor Id = m.inertia[b] - M*(magSqr(s)*tensor::I - sqr(s));

            dv[b] = m.momentum[b]/M;
            dw[b] = motion_.solveInertia(Id, Ld);
            motion_.planar(dv[b], dw[b]);
        }
    }
}


void Foam::hydrodynamicForce::apply
(
    const volVectorField& U,
    const uniformDimensionedVectorField& g
)
{
    clumpDEM::world& w = blocks_.world();
    const label nB = w.nBlocks();
    const scalar dt = mesh_.time().deltaTValue();
    const vector gv = g.value();

    // <Du/Dt> dt and the discrete angular-velocity change; gravity's part
    // of the angular change about the discrete centre of mass is zero
    vectorField dv;
    vectorField dw;
    meanIncrement(U, dv, dw);

    for (label b = 0; b < nB; ++b)
    {
        const clumpDEM::world::block& B = w.blockAt(b);

        vector F(Zero);
        vector T(Zero);

        // (a held block waits for its release at rest: it gets no force,
        // which would act at its release; a fixed block's force is
        // reported, the DEM does not move it)
        if (coverage_.discreteMass(b) > VSMALL && !B.held())
        {
            F = B.mass*(dv[b]/dt - gv);
            T = motion_.inertia(b) & (dw[b]/dt);
            motion_.planar(F, T);

            if (contactsInFlow_)
            {
                vector Fc = toFoam(B.fContact);
                vector Tc = toFoam(B.tContact);
                motion_.planar(Fc, Tc);
                F -= Fc;
                T -= Tc;
            }
        }

        w.setExternal(b, toDEM(F), toDEM(T));
    }
}


void Foam::hydrodynamicForce::absorb(const volVectorField& U)
{
    clumpDEM::world& w = blocks_.world();

    vectorField dv;
    vectorField dw;
    meanIncrement(U, dv, dw);

    for (label b = 0; b < w.nBlocks(); ++b)
    {
        if (coverage_.discreteMass(b) > VSMALL)
        {
            w.addVelocity(b, toDEM(dv[b]), toDEM(dw[b]));
        }
    }
}


// ************************************************************************* //
