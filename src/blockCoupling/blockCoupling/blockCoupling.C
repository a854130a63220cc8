/*---------------------------------------------------------------------------*\
  blockSettling project: src/blockCoupling
\*---------------------------------------------------------------------------*/

#include "blockCoupling.H"
#include "fvc.H"
#include "zeroGradientFvPatchFields.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(blockCoupling, 0);
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    inline Foam::vector foamVector(const clumpDEM::vector& v)
    {
        return Foam::vector(v.x(), v.y(), v.z());
    }

    inline clumpDEM::vector demVector(const Foam::vector& v)
    {
        return clumpDEM::vector(v.x(), v.y(), v.z());
    }

    //- A two-way word entry of dict (default: first): true for first,
    //  false for second, a FatalIOError naming the entry for anything else
    bool readChoice
    (
        const Foam::IOdictionary& dict,
        const Foam::word& key,
        const Foam::word& first,
        const Foam::word& second
    )
    {
        const Foam::word v(dict.getOrDefault<Foam::word>(key, first));
        if (v != first && v != second)
        {
            FatalIOErrorInFunction(dict)
                << "Entry " << key << " = " << v << " in "
                << dict.objectPath() << " must be " << first << " or "
                << second << Foam::exit(Foam::FatalIOError);
        }
        return v == first;
    }
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::scalar Foam::blockCoupling::density(const label b) const
{
    return blocks_.world().materialOf(b).density;
}


Foam::tensor Foam::blockCoupling::inertiaWorld(const label b) const
{
    const clumpDEM::world::block& B = blocks_.world().blockAt(b);
    const clumpDEM::tensor R = B.q.toRotationMatrix();
    const clumpDEM::tensor I = R*B.inertiaBody*R.transpose();

    tensor T;
    for (direction i = 0; i < 3; ++i)
    {
        for (direction j = 0; j < 3; ++j)
        {
            T(i, j) = I(i, j);
        }
    }
    return T;
}


Foam::vector Foam::blockCoupling::solveInertia
(
    const tensor& I,
    const vector& y
) const
{
    if (fraction_.twoD())
    {
        // Rotation about the empty axis only
        const Vector<label>& gD = mesh_.geometricD();
        vector x(Zero);
        for (direction d = 0; d < 3; ++d)
        {
            if (gD[d] < 0 && mag(I(d, d)) > VSMALL)
            {
                x[d] = y[d]/I(d, d);
            }
        }
        return x;
    }

    if (mag(det(I)) < VSMALL)
    {
        return Zero;
    }
    return inv(I) & y;
}


Foam::vector Foam::blockCoupling::inPlane(const vector& v) const
{
    vector w(v);
    if (fraction_.twoD())
    {
        const Vector<label>& gD = mesh_.geometricD();
        for (direction d = 0; d < 3; ++d)
        {
            if (gD[d] < 0)
            {
                w[d] = 0;
            }
        }
    }
    return w;
}


void Foam::blockCoupling::planar(vector& F, vector& T) const
{
    if (fraction_.twoD())
    {
        const Vector<label>& gD = mesh_.geometricD();
        for (direction d = 0; d < 3; ++d)
        {
            if (gD[d] < 0)
            {
                F[d] = 0;
            }
            else
            {
                T[d] = 0;
            }
        }
    }
}


void Foam::blockCoupling::checkResolution() const
{
    const clumpDEM::world& w = blocks_.world();
    const boundBox& bb = mesh_.bounds();

    for (label b = 0; b < w.nBlocks(); ++b)
    {
        const std::vector<clumpDEM::element>& els = w.shapeOf(b).elements();

        for (label e = 0; e < label(els.size()); ++e)
        {
            point x = foamVector(w.elementCentre(b, e));
            if (fraction_.twoD())
            {
                // The mesh's mid-plane
                const Vector<label>& gD = mesh_.geometricD();
                for (direction d = 0; d < 3; ++d)
                {
                    if (gD[d] < 0)
                    {
                        x[d] = 0.5*(bb.min()[d] + bb.max()[d]);
                    }
                }
            }

            // solidFraction's octree (cached cell boxes; same cell as
            // mesh_.findCell(x), whose tree recomputes every box it visits)
            const label celli = fraction_.findCell(x);
            scalar h = (celli >= 0 ? fraction_.cellSize(celli) : -1);
            reduce(h, maxOp<scalar>());

            if (h <= 0)
            {
                continue;   // outside the mesh: blockSystem's check
            }

            const scalar d = 2*els[e].radius;
            if (d < h)
            {
                FatalIOErrorInFunction(blocks_.dict())
                    << "constant/blockProperties: block " << b
                    << " (" << blocks_.blockNames()[b] << ", shape " << w.shapeOf(b).name() << "), element "
                    << e << ": diameter " << d << " is smaller than one cell"
                    << " (cell size " << h << " at " << x << ", "
                    << d/h << " cells per diameter). Refine the mesh or"
                    << " enlarge the element." << exit(FatalIOError);
            }
            else if (d < 2*h)
            {
                WarningInFunction
                    << "constant/blockProperties: block " << b
                    << " (" << blocks_.blockNames()[b] << ", shape " << w.shapeOf(b).name() << "), element "
                    << e << ": diameter " << d << " is resolved by only "
                    << d/h << " cells (cell size " << h << "); at least 2"
                    << " and preferably 16 cells per diameter are needed"
                    << " for the forces." << endl;
            }
        }
    }
}


void Foam::blockCoupling::openOutput()
{
    if (!Pstream::master())
    {
        return;
    }

    const fileName dir
    (
        mesh_.time().globalPath()/"postProcessing"/"blockCoupling"
       /mesh_.time().timeName()
    );
    mkDir(dir);
    outPtr_.reset(new OFstream(dir/"blocks.dat"));
    outPtr_().precision(10);
    outPtr_()
        << "# time block x y z vx vy vz omegax omegay omegaz"
        << " Fflowx Fflowy Fflowz Tflowx Tflowy Tflowz massDisc/mass" << nl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::blockCoupling::blockCoupling(const fvMesh& mesh, blockSystem& blocks)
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
    fraction_
    (
        mesh,
        dict_.getOrDefault<label>
        (
            "nSubSample",
            mesh.nGeometricD() == 2 ? 8 : 4
        )
    ),
    maxBlockCourant_(dict_.getOrDefault<scalar>("maxBlockCourant", 0.1)),
    maxVelocity_(dict_.get<scalar>("maxVelocity")),
    muSolid_
    (
        "muSolid",
        dimDynamicViscosity,
        dict_.getOrDefault<scalar>("muSolid", 0)
    ),
    contactBodyForce_(dict_.getOrDefault<bool>("contactBodyForce", true)),
    nRigidCorrectors_(dict_.getOrDefault<label>("nRigidCorrectors", 1)),
    blockReference_
    (
        readChoice(dict_, "velocityReference", "block", "mixture")
    ),
    fluxIncrement_(readChoice(dict_, "rigidFlux", "increment", "interpolate")),
    rigidCells_(readChoice(dict_, "partialCells", "rigid", "solidPart")),
    nReport_(dict_.getOrDefault<label>("nReport", 5)),
    alpha_
    (
        IOobject
        (
            "alpha.solid",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    rhoSolid_
    (
        IOobject
        (
            "rhoSolid",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedScalar(dimDensity, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    rhoSolidA_
    (
        IOobject
        (
            "rhoSolidA",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedVector(dimForce/dimVolume, Zero),
        zeroGradientFvPatchVectorField::typeName
    ),
    rhoSolidAx_
    (
        IOobject
        (
            "rhoSolidAx",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedScalar(dimForce/dimArea, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    fRot_
    (
        IOobject
        (
            "fContactRotation",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedVector(dimForce/dimVolume, Zero),
        zeroGradientFvPatchVectorField::typeName
    ),
    fContactf_
    (
        IOobject
        (
            "fContactf",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedScalar(dimForce/dimVolume, Zero)
    ),
    contactActive_(true),
    Urigid_
    (
        IOobject
        (
            "Urigid",
            mesh.time().timeName(),
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedVector(dimVelocity, Zero)
    ),
    restarted_(Urigid_.headerOk())
{
    const label nB = blocks_.world().nBlocks();

    if (dict_.getOrDefault<label>("nSubSample", 1) < 1)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry nSubSample in " << dict_.objectPath()
            << " must be >= 1" << exit(FatalIOError);
    }
    if (maxBlockCourant_ <= 0)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry maxBlockCourant = " << maxBlockCourant_ << " in "
            << dict_.objectPath() << " must be positive"
            << exit(FatalIOError);
    }
    if (maxVelocity_ <= 0)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry maxVelocity = " << maxVelocity_ << " in "
            << dict_.objectPath() << " must be positive"
            << exit(FatalIOError);
    }
    if (rigidCells_ && !blockReference_)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry partialCells rigid in " << dict_.objectPath()
            << " needs velocityReference block" << exit(FatalIOError);
    }
    if (nRigidCorrectors_ < 1)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry nRigidCorrectors = " << nRigidCorrectors_ << " in "
            << dict_.objectPath() << " must be >= 1" << exit(FatalIOError);
    }
    if (muSolid_.value() < 0)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry muSolid = " << muSolid_.value() << " in "
            << dict_.objectPath() << " must not be negative"
            << exit(FatalIOError);
    }

    cells_.setSize(nB);
    phi_.setSize(nB);
    centroids_.setSize(nB);
    coverX_.setSize(nB, Zero);
    coverQ_.setSize(nB, FixedList<scalar, 4>(Zero));
    coverValid_.setSize(nB, false);
    massDisc_.setSize(nB, 0);
    hMin_.setSize(nB, GREAT);
    Fflow_.setSize(nB, Zero);
    Tflow_.setSize(nB, Zero);

    Info<< "blockCoupling: " << nB << " blocks, "
        << (fraction_.twoD() ? "2D (discs)" : "3D (spheres)")
        << ", solid fraction by sub-sampling with nSubSample = "
        << fraction_.nSubSample()
        << ", contact body force " << (contactBodyForce_ ? "on" : "off")
        << nl << endl;

    checkResolution();

    update();

    openOutput();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::blockCoupling::update()
{
    const clumpDEM::world& w = blocks_.world();
    const label nB = w.nBlocks();
    const scalarField& V = mesh_.V();

    scalarField& alpha = alpha_.primitiveFieldRef();
    scalarField& rhoS = rhoSolid_.primitiveFieldRef();
    alpha = 0;
    rhoS = 0;

    DynamicList<label> cells;
    DynamicList<scalar> frac;
    DynamicList<point> cents;

    for (label b = 0; b < nB; ++b)
    {
        const clumpDEM::world::block& B = w.blockAt(b);
        const vector xb(foamVector(B.x));
        const FixedList<scalar, 4> qb
        ({B.q.w(), B.q.x(), B.q.y(), B.q.z()});

        if (!coverValid_[b] || xb != coverX_[b] || qb != coverQ_[b])
        {
            const std::vector<clumpDEM::element>& els =
                w.shapeOf(b).elements();
            pointField centres(els.size());
            scalarField radii(els.size());
            forAll(centres, e)
            {
                centres[e] = foamVector(w.elementCentre(b, e));
                radii[e] = els[e].radius;
            }

            fraction_.cover(centres, radii, cells, frac, cents);

            cells_[b] = cells;
            phi_[b] = frac;
            centroids_[b] = cents;
            coverX_[b] = xb;
            coverQ_[b] = qb;
            coverValid_[b] = true;
        }

        const labelList& bCells = cells_[b];
        const scalarField& bFrac = phi_[b];
        const scalar rhob = density(b);
        scalar M = 0;
        scalar h = GREAT;
        forAll(bCells, i)
        {
            const label c = bCells[i];
            alpha[c] += bFrac[i];
            rhoS[c] += rhob*bFrac[i];
            M += rhob*bFrac[i]*V[c];
            h = min(h, fraction_.cellSize(c));
        }
        massDisc_[b] = M;
        hMin_[b] = h;
    }

    reduce(massDisc_, sumOp<scalarField>());
    Pstream::listCombineGather(hMin_, minEqOp<scalar>());
    Pstream::listCombineScatter(hMin_);

    alpha = min(alpha, scalar(1));
    alpha_.correctBoundaryConditions();
    rhoSolid_.correctBoundaryConditions();
}


void Foam::blockCoupling::updateContactForce()
{
    const clumpDEM::world& w = blocks_.world();
    const label nB = w.nBlocks();

    // No contact force on any block (nothing touches, or the option is
    // off): the body force is zero, skip the face-field work
    bool anyContact = false;
    if (contactBodyForce_)
    {
        for (label b = 0; b < nB && !anyContact; ++b)
        {
            const clumpDEM::world::block& B = w.blockAt(b);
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
        if (contactActive_)
        {
            fContactf_ = dimensionedScalar(fContactf_.dimensions(), Zero);
            contactActive_ = false;
        }
        return;
    }
    contactActive_ = true;

    vectorField& rA = rhoSolidA_.primitiveFieldRef();
    scalarField& rAx = rhoSolidAx_.primitiveFieldRef();
    vectorField& fR = fRot_.primitiveFieldRef();
    rA = Zero;
    rAx = Zero;
    fR = Zero;

    if (contactBodyForce_)
    {
        for (label b = 0; b < nB; ++b)
        {
            const clumpDEM::world::block& B = w.blockAt(b);
            if (B.mass <= 0)
            {
                continue;
            }
            vector Fc = foamVector(B.fContact);
            vector Tc = foamVector(B.tContact);
            planar(Fc, Tc);

            const vector a = Fc/B.mass;
            const vector dw = solveInertia(inertiaWorld(b), Tc);
            const point xb = foamVector(B.x);
            const scalar ax = a & xb;
            const scalar rhob = density(b);

            const labelList& cells = cells_[b];
            forAll(cells, i)
            {
                const label c = cells[i];
                const scalar wc = rhob*phi_[b][i];
                rA[c] += wc*a;
                rAx[c] += wc*ax;
                fR[c] += wc*(dw ^ (centroids_[b][i] - xb));
            }
        }
    }

    rhoSolidA_.correctBoundaryConditions();
    rhoSolidAx_.correctBoundaryConditions();
    fRot_.correctBoundaryConditions();

    // Each block's potential form about its own centre (see the header)
    fContactf_ =
        -(fvc::snGrad(rhoSolidA_) & mesh_.Cf())
      + fvc::snGrad(rhoSolidAx_)
      + (fvc::interpolate(fRot_) & mesh_.Sf())/mesh_.magSf();
}


void Foam::blockCoupling::meanIncrement
(
    const volVectorField& U,
    vectorField& dv,
    vectorField& dw
) const
{
    const volVectorField& U0 = Urigid_;
    const clumpDEM::world& w = blocks_.world();
    const label nB = w.nBlocks();
    const scalarField& V = mesh_.V();

    // Per block: [mass, first moment, momentum change, angular, inertia]
    scalarField M(nB, 0);
    vectorField S(nB, Zero);
    vectorField P(nB, Zero);
    vectorField L(nB, Zero);
    tensorField I(nB, Zero);

    for (label b = 0; b < nB; ++b)
    {
        const point xb = foamVector(w.blockAt(b).x);
        const scalar rhob = density(b);
        const labelList& cells = cells_[b];

        forAll(cells, i)
        {
            const label c = cells[i];
            const scalar wc = rhob*phi_[b][i]*V[c];
            const vector r = inPlane(centroids_[b][i] - xb);
            const vector ub =
                inPlane(foamVector(w.velocityAt(b, demVector(centroids_[b][i]))));
            const vector du = U[c] - (blockReference_ ? ub : U0[c]);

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
            dw[b] = solveInertia(Id, Ld);
            planar(dv[b], dw[b]);
        }
    }
}


void Foam::blockCoupling::setFlowForces
(
    const volVectorField& U,
    const uniformDimensionedVectorField& g
)
{
    clumpDEM::world& w = blocks_.world();
    const clumpDEM::world& cw = w;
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
        const clumpDEM::world::block& B = cw.blockAt(b);

        vector F(Zero);
        vector T(Zero);

        if (massDisc_[b] > VSMALL && !B.fixed)
        {
            F = B.mass*(dv[b]/dt - gv);
            T = inertiaWorld(b) & (dw[b]/dt);
            planar(F, T);

            if (contactBodyForce_)
            {
                // Already applied in the flow step
                vector Fc = foamVector(B.fContact);
                vector Tc = foamVector(B.tContact);
                planar(Fc, Tc);
                F -= Fc;
                T -= Tc;
            }

            // Hydrodynamic force and torque (pressure and viscous, without
            // gravity and the contacts), reported
            Fflow_[b] = F;
            Tflow_[b] = T;
        }
        else
        {
            Fflow_[b] = Zero;
            Tflow_[b] = Zero;
        }

        w.setExternal(b, demVector(F), demVector(T));
    }
}


void Foam::blockCoupling::absorbCorrection(const volVectorField& U)
{
    clumpDEM::world& w = blocks_.world();

    vectorField dv;
    vectorField dw;
    meanIncrement(U, dv, dw);

    for (label b = 0; b < w.nBlocks(); ++b)
    {
        clumpDEM::world::block& B = w.blockAt(b);
        if (massDisc_[b] > VSMALL && !B.fixed && !B.asleep)
        {
            B.v += demVector(dv[b]);
            B.omega += demVector(dw[b]);
        }
    }
}


bool Foam::blockCoupling::covered() const
{
    bool any = false;
    forAll(cells_, b)
    {
        if (cells_[b].size())
        {
            any = true;
            break;
        }
    }
    return returnReduce(any, orOp<bool>());
}


void Foam::blockCoupling::carryLiquid
(
    const volVectorField& U,
    const volScalarField& rho,
    const scalarField& phiSum,
    const vectorField& xLiquid
)
{
    clumpDEM::world& w = blocks_.world();
    const label nB = w.nBlocks();
    const scalarField& V = mesh_.V();
    const scalarField& rhoc = rho.primitiveField();
    const scalarField& rhoS = rhoSolid_.primitiveField();

    // Per block, over the liquid of its cells (mass E_c, the block's share
    // phi_b/phiSum of the cell's liquid (rho_c - rhoSolid_c) V_c):
    // [mass, first moment, inertia, momentum deficit Q, angular deficit K]
    scalarField Me(nB, 0);
    vectorField S(nB, Zero);
    tensorField J(nB, Zero);
    vectorField Q(nB, Zero);
    vectorField K(nB, Zero);

    for (label b = 0; b < nB; ++b)
    {
        const point xb = foamVector(w.blockAt(b).x);
        const labelList& cells = cells_[b];
        forAll(cells, i)
        {
            const label c = cells[i];
            const scalar E =
                max(rhoc[c] - rhoS[c], scalar(0))*V[c]
               *phi_[b][i]/max(phiSum[c], VSMALL);
            const vector r = inPlane(xLiquid[c] - xb);
            const vector ub =
                inPlane(foamVector(w.velocityAt(b, demVector(xLiquid[c]))));
            const vector du = U[c] - ub;

            Me[b] += E;
            S[b] += E*r;
            J[b] += E*(magSqr(r)*tensor::I - sqr(r));
            Q[b] += E*du;
            K[b] += E*(r ^ du);
        }
    }

    reduce(Me, sumOp<scalarField>());
    reduce(S, sumOp<vectorField>());
    reduce(J, sumOp<tensorField>());
    reduce(Q, sumOp<vectorField>());
    reduce(K, sumOp<vectorField>());

    for (label b = 0; b < nB; ++b)
    {
        clumpDEM::world::block& B = w.blockAt(b);
        if (B.fixed || B.asleep || B.mass <= 0 || Me[b] <= VSMALL)
        {
            continue;
        }

        // (m + Me) dv + dw ^ S = Q,  S ^ dv + (I + J) dw = K
        const scalar mt = B.mass + Me[b];
        const tensor A =
            inertiaWorld(b) + J[b]
          - (magSqr(S[b])*tensor::I - sqr(S[b]))/mt;
        vector dw = solveInertia(A, K[b] - (S[b] ^ Q[b])/mt);
        vector dv = (Q[b] - (dw ^ S[b]))/mt;
        planar(dv, dw);

        B.v += demVector(dv);
        B.omega += demVector(dw);
    }
}


void Foam::blockCoupling::correctVelocity
(
    volVectorField& U,
    const volScalarField& rho
)
{
    const clumpDEM::world& w = blocks_.world();
    const label nB = w.nBlocks();

    vectorField& Ui = U.primitiveFieldRef();

    // Sums of phi_b and phi_b x_c per cell (blocks may share cells)
    scalarField phiSum(mesh_.nCells(), Zero);
    vectorField xLiquid(rigidCells_ ? mesh_.nCells() : 0, Zero);
    DynamicList<label> touched;
    for (label b = 0; b < nB; ++b)
    {
        const labelList& cells = cells_[b];
        forAll(cells, i)
        {
            const label c = cells[i];
            if (phiSum[c] == 0)
            {
                touched.append(c);
            }
            phiSum[c] += phi_[b][i];
            if (rigidCells_)
            {
                xLiquid[c] += phi_[b][i]*centroids_[b][i];
            }
        }
    }

    if (rigidCells_)
    {
        // Centroid of the liquid part: C = alpha x_solid + (1 - alpha) x_l
        const vectorField& C = mesh_.C();
        for (const label c : touched)
        {
            const scalar l = 1 - phiSum[c];
            xLiquid[c] = l > SMALL ? (C[c] - xLiquid[c])/l : C[c];
        }

        // (not at the start of a run: the blocks keep the velocities given
        // in blockProperties, the liquid of their cells takes them)
        if (mesh_.time().timeIndex() > mesh_.time().startTimeIndex())
        {
            carryLiquid(U, rho, phiSum, xLiquid);
        }
    }

    // Sums of phi_b u_b, weighted by rho_b for the mass-weighted blend
    // (rigid: uSum of the liquid, u_b at the liquid's centroid)
    vectorField uSum(mesh_.nCells(), Zero);
    scalarField phiSumRho(mesh_.nCells(), Zero);
    vectorField uSumRho(mesh_.nCells(), Zero);

    for (label b = 0; b < nB; ++b)
    {
        const labelList& cells = cells_[b];
        forAll(cells, i)
        {
            const label c = cells[i];
            const vector ub =
                inPlane(foamVector(w.velocityAt(b, demVector(centroids_[b][i]))));
            uSum[c] += phi_[b][i]*
            (
                rigidCells_
              ? inPlane(foamVector(w.velocityAt(b, demVector(xLiquid[c]))))
              : ub
            );
            phiSumRho[c] += density(b)*phi_[b][i];
            uSumRho[c] += density(b)*phi_[b][i]*ub;
        }
    }

    const scalarField& rhoc = rho.primitiveField();

    for (const label c : touched)
    {
        const scalar s = phiSum[c];
        const scalar a = min(s, scalar(1));
        if (rigidCells_)
        {
            // The whole cell moves with its blocks: the solid parts at their
            // centroids, each block's share phi_b/phiSum of the liquid at the
            // liquid's centroid (mass-weighted where blocks share the cell)
            const scalar rhoL =
                max(rhoc[c] - rhoSolid_.primitiveField()[c], scalar(0));
            Ui[c] = (uSumRho[c] + rhoL*uSum[c]/s)/(phiSumRho[c] + rhoL);
        }
        else if (blockReference_)
        {
            // Mass-weighted: the solid part of the cell takes the rigid
            // velocity, the liquid part keeps U (momentum of the cell
            // rho U = sum rho_b phi_b u_b + rho_l (1 - alpha) U)
            const scalar m = min((a/s)*phiSumRho[c]/rhoc[c], scalar(1));
            Ui[c] = (a/s)*uSumRho[c]/rhoc[c] + (1 - m)*Ui[c];
        }
        else
        {
            Ui[c] = (a/s)*uSum[c] + (1 - a)*Ui[c];
        }
    }

    U.correctBoundaryConditions();

    Urigid_ = U;
}


Foam::scalar Foam::blockCoupling::maxDeltaT() const
{
    const clumpDEM::world& w = blocks_.world();
    scalar dt = GREAT;

    for (label b = 0; b < w.nBlocks(); ++b)
    {
        const clumpDEM::world::block& B = w.blockAt(b);
        const scalar speed =
            mag(foamVector(B.v))
          + mag(foamVector(B.omega))*w.shapeOf(b).boundingRadius();

        if (speed > VSMALL && hMin_[b] < GREAT)
        {
            dt = min(dt, maxBlockCourant_*hMin_[b]/speed);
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
               (mag(U.primitiveField())*pos0(-alpha_.primitiveField()))()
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

        if (!ok || mag(foamVector(B.v)) > maxVelocity_)
        {
            FatalErrorInFunction
                << "Block " << b << " diverged at time "
                << mesh_.time().timeName() << ": x = " << foamVector(B.x)
                << ", v = " << foamVector(B.v) << ", omega = "
                << foamVector(B.omega) << " (maxVelocity = " << maxVelocity_
                << " of " << dict_.objectPath() << ")" << exit(FatalError);
        }
    }
}


void Foam::blockCoupling::report()
{
    const clumpDEM::world& w = blocks_.world();
    const label nB = w.nBlocks();

    for (label b = 0; b < min(nB, nReport_); ++b)
    {
        const clumpDEM::world::block& B = w.blockAt(b);
        Info<< "Block " << b << ": x = " << foamVector(B.x)
            << " v = " << foamVector(B.v)
            << " omega = " << foamVector(B.omega)
            << " Fflow = " << Fflow_[b]
            << " Fcontact = " << foamVector(B.fContact)
            << " cells = " << returnReduce(cells_[b].size(), sumOp<label>())
            << " mDisc/m = " << (B.mass > 0 ? massDisc_[b]/B.mass : 0)
            << endl;
    }

    if (outPtr_.valid())
    {
        OFstream& os = outPtr_();
        for (label b = 0; b < nB; ++b)
        {
            const clumpDEM::world::block& B = w.blockAt(b);
            const vector x(foamVector(B.x));
            const vector v(foamVector(B.v));
            const vector om(foamVector(B.omega));
            os  << mesh_.time().value() << ' ' << b << ' '
                << x.x() << ' ' << x.y() << ' ' << x.z() << ' '
                << v.x() << ' ' << v.y() << ' ' << v.z() << ' '
                << om.x() << ' ' << om.y() << ' ' << om.z() << ' '
                << Fflow_[b].x() << ' ' << Fflow_[b].y() << ' '
                << Fflow_[b].z() << ' '
                << Tflow_[b].x() << ' ' << Tflow_[b].y() << ' '
                << Tflow_[b].z() << ' '
                << (B.mass > 0 ? massDisc_[b]/B.mass : 0) << nl;
        }
        os.flush();
    }
}


// ************************************************************************* //
