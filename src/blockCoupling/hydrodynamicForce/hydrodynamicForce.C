/*---------------------------------------------------------------------------*\
  blockSettling project: src/blockCoupling
\*---------------------------------------------------------------------------*/

#include "hydrodynamicForce.H"
#include "clumpDEMFoamTools.H"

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

    // Per block: mass, first moment, momentum change, angular, inertia
    scalarField M(nB, 0);
    vectorField S(nB, Zero);
    vectorField P(nB, Zero);
    vectorField L(nB, Zero);
    tensorField I(nB, Zero);

    for (label b = 0; b < nB; ++b)
    {
        const point xb = motion_.centre(b);
        const scalar rhob = motion_.density(b);
        const labelList& cells = coverage_.cells(b);
        const scalarField& frac = coverage_.fractions(b);
        const pointField& cents = coverage_.centroids(b);

        forAll(cells, i)
        {
            const label c = cells[i];
            const scalar wc = rhob*frac[i]*V[c];
            const vector r = motion_.inPlane(cents[i] - xb);
            const vector du = U[c] - motion_.velocityAt(b, cents[i]);

            M[b] += wc;
            S[b] += wc*r;
            P[b] += wc*du;
            L[b] += wc*(r ^ du);
            I[b] += wc*(magSqr(r)*tensor::I - sqr(r));
        }
    }

    reduce(M, sumOp<scalarField>());
    reduce(S, sumOp<vectorField>());
    reduce(P, sumOp<vectorField>());
    reduce(L, sumOp<vectorField>());
    reduce(I, sumOp<tensorField>());

    dv.setSize(nB);
    dw.setSize(nB);

    for (label b = 0; b < nB; ++b)
    {
        dv[b] = Zero;
        dw[b] = Zero;

        if (M[b] > VSMALL)
        {
            // About the discrete centre of mass
            const vector s = S[b]/M[b];
            const vector Ld = L[b] - (s ^ P[b]);
            const tensor Id = I[b] - M[b]*(magSqr(s)*tensor::I - sqr(s));

            dv[b] = P[b]/M[b];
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

        if (coverage_.discreteMass(b) > VSMALL && !B.fixed)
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
