/*---------------------------------------------------------------------------*\
  blockSettling project: src/blockCoupling
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "rigidityForce.H"
#include "Map.H"
#include <Eigen/Dense>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rigidityForce::rigidityForce
(
    const fvMesh& mesh,
    const blockSystem& blocks,
    const blockCoverage& coverage,
    const blockMotion& motion,
    const scalar relaxation,
    const label nPasses
)
:
    mesh_(mesh),
    blocks_(blocks),
    coverage_(coverage),
    motion_(motion),
    relaxation_(relaxation),
    nPasses_(nPasses),
    applied_(false),
    force_
    (
        IOobject
        (
            "fRigid",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedVector(dimForce/dimVolume, Zero)
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::rigidityForce::start()
{
    if (applied_)
    {
        force_.primitiveFieldRef() = Zero;
        applied_ = false;
    }
}


void Foam::rigidityForce::iterate
(
    const volVectorField& U,
    const volScalarField& rho
)
{
    const label nB = blocks_.nBlocks();
    const scalar dt = mesh_.time().deltaTValue();
    const scalarField& V = mesh_.V();
    const vectorField& C = mesh_.C();
    const scalarField& rhoc = rho.primitiveField();
    const scalarField& rhoS = coverage_.rhoSolid().primitiveField();
    vectorField& f = force_.primitiveFieldRef();

    // Per covered cell: sum of the blocks' fractions and of phi x_c
    Map<scalar> coveredSum;
    Map<vector> solidMoment;
    for (label b = 0; b < nB; ++b)
    {
        coverage_.forEachCell
        (
            b,
            [&](const label c, const scalar phi, const point& xc)
            {
                coveredSum(c) += phi;
                // (Map's operator() would start from an uninitialised vector)
                auto iter = solidMoment.find(c);
                if (iter.found())
                {
                    *iter += phi*xc;
                }
                else
                {
                    solidMoment.insert(c, phi*xc);
                }
            }
        );
    }

    // Centroid of a cell's liquid part (as rigidBodyProjection's)
    auto liquidCentroid = [&](const label c)
    {
        const scalar l = 1 - coveredSum[c];
        return l > SMALL ? point((C[c] - solidMoment[c])/l) : C[c];
    };

    // The rigid modes at r: e_k (k < 3), e_(k-3) ^ r (k >= 3)
    auto mode = [](const label k, const vector& r)
    {
        vector e(Zero);
        e[k % 3] = 1;
        return k < 3 ? e : vector(e ^ r);
    };

    // Per block, the two channels that move it: the solid parts (mass w,
    // at their centroids; hydrodynamicForce) and the liquid it carries
    // (mass E, at the liquid centroids; rigidBodyProjection). The force's
    // nominal impulse is made free of rigid motion in each channel:
    //     g' = g - theta (a_s + alpha_s ^ r_s) - (1 - theta)(a_l + alpha_l ^ r_l)
    // with g = -relaxation U/dt and theta = w/(w + E), so that neither the
    // force on the block nor the momentum of its liquid sees it.
    const label nU = 12;
    List<scalarField> sums(nB, scalarField(nU*nU + nU, Zero));

    auto visit = [&](const label b, auto&& cellOp)
    {
        const scalar rhob = motion_.density(b);
        coverage_.forEachCell
        (
            b,
            [&](const label c, const scalar phi, const point& xc)
            {
                const scalar w = rhob*phi*V[c];
                const scalar E =
                    max(rhoc[c] - rhoS[c], scalar(0))*V[c]*phi/coveredSum[c];
                const vector rs = motion_.arm(b, xc);
                const vector rl = motion_.arm(b, liquidCentroid(c));
                cellOp(c, w, E, rs, rl);
            }
        );
    };

    for (label b = 0; b < nB; ++b)
    {
        scalarField& S = sums[b];
        visit
        (
            b,
            [&](const label c, const scalar w, const scalar E,
                const vector& rs, const vector& rl)
            {
                const scalar theta = w/max(w + E, VSMALL);
                const vector g = -relaxation_*U[c]/dt;
                for (label i = 0; i < nU; ++i)
                {
                    const scalar Wi = i < 6 ? w : E;
                    const vector ti = mode(i % 6, i < 6 ? rs : rl);
                    for (label j = 0; j < nU; ++j)
                    {
                        const vector psi =
                            j < 6
                          ? theta*mode(j, rs)
                          : (1 - theta)*mode(j - 6, rl);
                        S[i*nU + j] += Wi*(ti & psi);
                    }
                    S[nU*nU + i] += Wi*(ti & g);
                }
            }
        );
    }
    forAll(sums, b)
    {
        reduce(sums[b], sumOp<scalarField>());
    }

    // Modes a 2D mesh does not have: z translation, x and y rotation
    // (the mesh's empty direction)
    boolList active(nU, true);
    if (motion_.twoD())
    {
        const Vector<label>& gD = mesh_.geometricD();
        for (direction d = 0; d < 3; ++d)
        {
            const bool empty = gD[d] < 0;
            for (label ch = 0; ch < 2; ++ch)
            {
                active[6*ch + d] = !empty;        // translation in the plane
                active[6*ch + 3 + d] = empty;     // rotation about the normal
            }
        }
    }

    for (label b = 0; b < nB; ++b)
    {
        const scalarField& S = sums[b];
        Eigen::Matrix<scalar, 12, 12> A;
        Eigen::Matrix<scalar, 12, 1> rhs;
        scalar scale = 0;
        for (label i = 0; i < nU; ++i)
        {
            scale = max(scale, mag(S[i*nU + i]));
        }
        if (scale <= VSMALL)
        {
            continue;
        }
        for (label i = 0; i < nU; ++i)
        {
            const bool rowOk = active[i] && mag(S[i*nU + i]) > 1e-12*scale;
            for (label j = 0; j < nU; ++j)
            {
                A(i, j) = rowOk ? S[i*nU + j] : (i == j ? scale : 0);
            }
            rhs(i) = rowOk ? S[nU*nU + i] : 0;
        }
        for (label j = 0; j < nU; ++j)
        {
            if (!active[j] || mag(S[j*nU + j]) <= 1e-12*scale)
            {
                for (label i = 0; i < nU; ++i)
                {
                    if (i != j) A(i, j) = 0;
                }
            }
        }
        const Eigen::Matrix<scalar, 12, 1> x = A.fullPivLu().solve(rhs);

        visit
        (
            b,
            [&](const label c, const scalar w, const scalar E,
                const vector& rs, const vector& rl)
            {
                const scalar theta = w/max(w + E, VSMALL);
                vector g = -relaxation_*U[c]/dt;
                for (label j = 0; j < nU; ++j)
                {
                    g -=
                        x(j)
                       *(
                           j < 6
                         ? theta*mode(j, rs)
                         : (1 - theta)*mode(j - 6, rl)
                        );
                }
                vector noTorque(Zero);
                motion_.planar(g, noTorque);
                f[c] += (w + E)/V[c]*g;
            }
        );
    }

    force_.correctBoundaryConditions();
    applied_ = true;
}


// ************************************************************************* //
