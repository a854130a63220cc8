/*---------------------------------------------------------------------------*\
  blockSettling project: src/blockCoupling
-------------------------------------------------------------------------------
Class
    Foam::blockCoupling

Description
    OpenFOAM side of the mixture-DEM coupling of blockSettlingFoam
    (method.md sections 2-4; paper eq. 5, 6, 9-11, 16).

    Per block b (a rigid clump of elements, density rho_b) it keeps the cells
    the block covers (this processor's part), their covered fractions
    phi_b,c and covered-part centroids x_c (see solidFraction), and from them

    Solid fraction and mixture density (eq. 5):
    \verbatim
        alpha.solid = min(1, sum_b phi_b)
        rhoSolid    = sum_b rho_b phi_b
        rho         = (1 - alpha.solid) rho_l + rhoSolid       (solver)
    \endverbatim

    Hydrodynamic force and torque (eq. 9-11), with the change of the
    mixture velocity over the flow step as Du/Dt:
    \verbatim
        w_c   = rho_b phi_b,c V_c,         M_b = sum w_c   (discrete mass)
        a_c   = (U_c - U0_c)/dt - g
        P_b   = sum w_c a_c,               L_b = sum w_c (x_c - x_d) ^ a_c
        I_d   = sum w_c (|r|^2 I - r r),   r = x_c - x_d,  x_d = discrete
                                           centre of mass
        F_ext = m_b P_b/M_b - Fc_b         (m_b: the DEM's geometric mass)
        T_ext = I_b (I_d^-1 L_b) - Tc_b    (I_b: the DEM's inertia, world)
    \endverbatim
    U0_c is (velocityReference block, the default) the block's own rigid
    velocity u_b^n(x_c) at the start of the step, so that the block's new
    velocity is the mass-weighted mean of the mixture velocity over its
    cells, v^(n+1) = <U>_b (Sharma & Patankar's projection). With
    velocityReference mixture (the default until 2026-12-16, kept for
    comparison) it is the rigid-corrected mixture field Urigid
    (the blend phi u_b + (1 - phi) U of the partly covered cells): then
    v^(n+1) = v^n + <U - Urigid>_b, and every overwrite puts the momentum
    sum_c rho_b phi (1 - phi)(u_b - U_l,c) V_c into the liquid of the partly
    covered cells without the block paying for it: the liquid next to the
    surface is dragged along for free and the drag is too low (settling
    disk at d/8: 0.657 u_ref against 0.605 with block, reference 0.570).
    Both keep the pressure impulse of the solver's re-projection on the
    solid in the next force (it is part of U - U0). The DEM
    adds m_b g, which cancels the -m_b g in F_ext exactly, so the block's
    velocity changes by the mass-weighted mean change of the mixture
    velocity over its cells (and its angular velocity by the discrete
    angular-momentum change), plus what the contacts do. Fc_b, Tc_b are the
    mean contact force and torque of the previous DEM advance, which the
    flow step already applied as a body force (Sharma & Patankar, below), so
    they are taken out of F_ext, T_ext and the DEM applies only the new
    contact forces on top. Sums are reduced over processors.

    Contact body force in the momentum equation (Sharma & Patankar 2005):
    the last contact force of block b, as an acceleration
    a_b = Fc_b/m_b and an angular acceleration dw_b = I_b^-1 Tc_b, is applied
    to the mixture in the block's cells, face-based like interFoam's
    gravity term so that a heavy block resting on the bed balances its
    submerged weight exactly (no spurious currents). Each block's
    translational part is the potential form of its own uniform
    acceleration about its own centre, summed over the blocks:
    \verbatim
        fContact_f = sum_b -(a_b & (C_f - x_b)) snGrad(rho_b phi_b)
                   + interpolate(sum_b rho_b phi_b dw_b ^ (x_c - x_b)) & n_f
                   = -(snGrad(rhoSolidA) & C_f) + snGrad(rhoSolidAx)
                   + interpolate(...) & n_f,
        rhoSolidA  = sum_b rho_b phi_b a_b,
        rhoSolidAx = sum_b rho_b phi_b (a_b & x_b)
    \endverbatim
    Per block, -(a_b & (x - x_b)) grad(rho_b phi_b) = rho_b phi_b a_b minus
    an exact discrete gradient that p_rgh takes up, so two blocks in contact
    with opposite accelerations each get their own force (one acceleration
    blended over the faces between them would leave a spurious force there
    that grows with the distance from the origin). For a resting block,
    rho_b a_b = -(rho_b - rho_l) g and the first term cancels the solver's
    -(g & C_f) snGrad(rho) face by face, up to that gradient.

    Rigid-body velocity (eq. 16) after the DEM step. With partialCells
    rigid (the default) every covered cell, partly covered or not, takes
    its blocks' rigid velocity, and each block carries the momentum of the
    liquid of its cells: its share E_c = (rho_c - rhoSolid_c) V_c
    phi_b,c/sum_b phi_b,c of each cell's liquid is set to u_b at the
    liquid's centroid x_l (from the cell centre and the covered parts'
    centroids x_c), and the block's velocity and angular velocity change by
    dv, dw such that the momentum and angular momentum of block plus that
    liquid are conserved:
    \verbatim
        (m_b + Me) dv + dw ^ S         = Q,    Me = sum E_c,  S = sum E_c r
        S ^ dv + (I_b + J) dw          = K,    J  = sum E_c (|r|^2 I - r r)
        Q = sum E_c (U_c - u_b(x_l)),  K = sum E_c r ^ (U_c - u_b(x_l))
        U_c = (sum_b rho_b phi_b,c u_b(x_c) + rho_l,c sum_b (phi_b,c/
              sum_b phi_b,c) u_b(x_l)) / rho_c,    rho_l,c = rho_c - rhoSolid_c
    \endverbatim
    (r = x_l - x_b; the cell's momentum is then that of the rigid motion of
    its solid and its liquid). With partialCells solidPart (the default until
    2026-12-16) only the solid part of a partly covered cell takes the
    rigid velocity (velocityReference block: mass-weighted, the liquid part
    keeps U, which conserves momentum with v = <U>_b; mixture: volume
    weighted as printed in the paper):
    \verbatim
        block:   U_c = sum_b (rho_b phi_b,c/rho_c) u_b(x_c)
                     + (1 - sum_b rho_b phi_b,c/rho_c) U_c
        mixture: U_c = sum_b phi_b,c u_b(x_c) + (1 - alpha.solid_c) U_c
    \endverbatim
    Why rigid: with solidPart the liquid of a partly covered cell is pulled
    towards u_b by the fraction phi per step while the viscous flux pulls
    it back at the rate nu/h^2, so where the no-slip surface effectively
    sits depends on the diffusion number nu dt/h^2 (= maxBlockCourant/Re_h
    for a block-limited step), which grows as the mesh is refined at a fixed
    Courant number: the settling disk fell too fast by 6.3, 5.0, 3.8 % at
    d/8, 16, 32 and by 4.6 and 3.3 % at d/8 with 2 and 4 times smaller
    steps. A rigid cell puts that surface at its centre, whatever the step:
    between the cells of a block's edge it is on average where the geometry
    is (tutorials/validation/settlingDisk/README.md has the measurements).

    (the solver then re-projects the face fluxes, see blockSettlingFoam).

    Time-step limit from the blocks: a block (speed |v| + |omega| R) moves at
    most maxBlockCourant times the smallest cell size it covers per step.

    Checks: an element narrower than two cells across gives a warning naming
    the block, element and resolution; narrower than one cell is a fatal
    error. A mixture velocity above maxVelocity, or a non-finite block
    state, stops the run with a FatalError naming what diverged.

    Output: postProcessing/blockCoupling/<startTime>/blocks.dat (master):
    time, block, x, v, omega, F_flow (= F_ext + Fc, the hydrodynamic force
    without gravity), T_flow, discrete/geometric mass.

Usage
    constant/couplingProperties:
    \verbatim
    nSubSample        8;      // sub-samples per edge (2D: n^2 per triangle)
    maxBlockCourant   0.1;    // block displacement per step / cell size
    maxVelocity       1;      // [m/s] |U| above this: divergence
    muSolid           0;      // [Pa s] solid viscosity of eq. (5)
    contactBodyForce  true;   // Sharma & Patankar contact body force
    nRigidCorrectors  1;      // rigid overwrite + re-projection passes
    velocityReference block;  // U0 of Du/Dt: block (u_b^n) or mixture
    rigidFlux         increment; // phi after the overwrite (***)
    partialCells      rigid;  // rigid or solidPart, see above
    nReport           5;      // blocks reported in the log each step
    \endverbatim

    \table
        Property         | Description                          | Required | Default
        nSubSample       | sub-samples per triangle/tet edge    | no  | 8 (2D), 4 (3D)
        maxBlockCourant  | block motion per step / cell size    | no  | 0.1
        maxVelocity      | divergence bound on mag(U) [m/s]     | yes |
        muSolid          | solid viscosity [Pa s] (*)           | no  | 0
        contactBodyForce | apply last contact force in the flow | no  | true
        nRigidCorrectors | rigid overwrite + pcorr passes (**)  | no  | 1
        velocityReference| U0 of Du/Dt: block or mixture        | no  | block
        rigidFlux        | increment or interpolate (***)       | no  | increment
        partialCells     | rigid or solidPart (see above)       | no  | rigid
        nReport          | blocks listed in the log per step    | no  | 5
    \endtable

    (*) The paper's mu_p = 0 is the default. A rigid motion has no strain, so
    mu_p only acts on the faces between solid and liquid cells, where
    mu_p = 0 halves the (linearly interpolated) face viscosity and the drag
    with it; the validation cases set muSolid to the liquid's mu (settling
    disk at d/8: 0.66 instead of 0.97 u_ref).

    (**) Passes after the first add the re-projection's impulse on the
    solid to the blocks' velocities (absorbCorrection) before the next
    overwrite, see blockSettlingFoam's correctRigid.H.

    (***) The face fluxes that the re-projection (pcorr) makes solenoidal
    after the overwrite. increment: phi + flux(U_rigid - U_flow), the flow
    step's conservative flux (with its pressure-weighted interpolation)
    changed only on the faces of the overwritten cells. interpolate:
    flux(U_rigid) on every face, which replaces the flow step's flux by the
    linear interpolate of U everywhere, each step (the default until
    2026-12-16; see tutorials/validation/settlingDisk/README.md for what
    each gives).

SourceFiles
    blockCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef blockCoupling_H
#define blockCoupling_H

#include "blockSystem.H"
#include "solidFraction.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "uniformDimensionedFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class blockCoupling Declaration
\*---------------------------------------------------------------------------*/

class blockCoupling
{
    // Private data

        const fvMesh& mesh_;

        blockSystem& blocks_;

        //- constant/couplingProperties
        IOdictionary dict_;

        //- Covered fractions
        solidFraction fraction_;

        scalar maxBlockCourant_;

        scalar maxVelocity_;

        dimensionedScalar muSolid_;

        bool contactBodyForce_;

        //- Rigid correction + re-projection passes per step
        label nRigidCorrectors_;

        //- Reference of the velocity change: the blocks' own rigid velocity
        //  (true, velocityReference block) or the rigid-corrected mixture
        //  field Urigid (false, mixture)
        bool blockReference_;

        //- Face fluxes after the rigid overwrite: the flow step's flux plus
        //  the flux of the overwrite's change (true, rigidFlux increment)
        //  or the interpolated overwritten U (false, interpolate)
        bool fluxIncrement_;

        //- Partly covered cells in the rigid overwrite: the whole cell
        //  takes the block's velocity and the block carries the momentum
        //  of its liquid (true, partialCells rigid), or only the solid part
        //  does and the liquid part keeps U (false, solidPart)
        bool rigidCells_;

        label nReport_;


        // Per block, this processor's part

            List<labelList> cells_;
            List<scalarField> phi_;
            List<pointField> centroids_;

            //- The pose (centre, quaternion w x y z) the covered cells were
            //  computed for: a block that has not moved since (fixed, or
            //  asleep) keeps them (coverValid_ false: not computed yet)
            List<vector> coverX_;
            List<FixedList<scalar, 4>> coverQ_;
            boolList coverValid_;


        // Per block, reduced over processors

            //- Discrete mass sum rho_b phi V
            scalarField massDisc_;

            //- Smallest cell size covered
            scalarField hMin_;

            //- Last hydrodynamic force and torque (without gravity)
            vectorField Fflow_;
            vectorField Tflow_;


        //- Solid fraction (written)
        volScalarField alpha_;

        //- sum_b rho_b phi_b
        volScalarField rhoSolid_;

        //- sum_b rho_b phi_b a_b (contact acceleration)
        volVectorField rhoSolidA_;

        //- sum_b rho_b phi_b (a_b & x_b)
        volScalarField rhoSolidAx_;

        //- Rotational part of the contact body force
        volVectorField fRot_;

        //- Normal component of the contact body force on the faces
        surfaceScalarField fContactf_;

        //- Whether fContactf_ may be non-zero (false: it is zero)
        bool contactActive_;

        //- Velocity after the last rigid correction, before re-projection
        //  (written, so that a restart continues the force evaluation)
        volVectorField Urigid_;

        //- Urigid was read from the start time (a restart)
        bool restarted_;

        //- Time series (master)
        autoPtr<OFstream> outPtr_;


    // Private Member Functions

        //- Density of block b
        scalar density(const label b) const;

        //- Inertia tensor of block b in world axes
        tensor inertiaWorld(const label b) const;

        //- Solve I x = y; on 2D meshes about the empty axis only
        vector solveInertia(const tensor& I, const vector& y) const;

        //- Vector with its empty component removed (2D meshes)
        vector inPlane(const vector& v) const;

        //- Remove out-of-plane components (2D): forces in plane,
        //  torques about the empty axis
        void planar(vector& F, vector& T) const;

        //- Per block: mass-weighted mean of U - U0 over its cells (dv)
        //  and the discrete angular-velocity change about its discrete
        //  centre of mass (dw), reduced over processors
        void meanIncrement
        (
            const volVectorField& U,
            vectorField& dv,
            vectorField& dw
        ) const;

        //- partialCells rigid: add to each free block's velocity and
        //  angular velocity the change that conserves the momentum and
        //  angular momentum of the block and of the liquid of its covered
        //  cells, when that liquid takes the block's rigid velocity
        //  (phiSum: the covered fraction of each cell summed over blocks;
        //  xLiquid: the centroid of each covered cell's liquid part)
        void carryLiquid
        (
            const volVectorField& U,
            const volScalarField& rho,
            const scalarField& phiSum,
            const vectorField& xLiquid
        );

        //- Element resolution checks (warning < 2 cells, error < 1 cell)
        void checkResolution() const;

        //- Open the time-series file
        void openOutput();


public:

    //- Runtime type information
    ClassName("blockCoupling");


    // Constructors

        //- Construct from the mesh and the DEM system; computes the solid
        //  fraction of the initial block positions
        blockCoupling(const fvMesh& mesh, blockSystem& blocks);


    // Member Functions

        // Access

            const blockSystem& blocks() const
            {
                return blocks_;
            }

            const dictionary& dict() const
            {
                return dict_;
            }

            //- Solid fraction alpha.solid
            const volScalarField& alpha() const
            {
                return alpha_;
            }

            //- sum_b rho_b phi_b
            const volScalarField& rhoSolid() const
            {
                return rhoSolid_;
            }

            //- Solid viscosity of eq. (5)
            const dimensionedScalar& muSolid() const
            {
                return muSolid_;
            }

            //- Contact body force, normal component on faces [N/m^3]
            const surfaceScalarField& contactForce() const
            {
                return fContactf_;
            }

            //- Divergence bound on mag(U)
            scalar maxVelocity() const
            {
                return maxVelocity_;
            }

            //- Cells of block b on this processor
            const labelList& cells(const label b) const
            {
                return cells_[b];
            }

            //- Covered fractions of block b's cells
            const scalarField& phi(const label b) const
            {
                return phi_[b];
            }

            //- Discrete mass of block b
            scalar discreteMass(const label b) const
            {
                return massDisc_[b];
            }

            //- Last hydrodynamic force on block b (without gravity)
            const vector& flowForce(const label b) const
            {
                return Fflow_[b];
            }

            //- Last hydrodynamic torque on block b
            const vector& flowTorque(const label b) const
            {
                return Tflow_[b];
            }


        // Steps

            //- Covered cells, alpha.solid, rhoSolid from the blocks' current
            //  positions (step 4); a block that has not moved keeps its
            //  covered cells (the cost follows the moving blocks' cells)
            void update();

            //- Contact body force from the blocks' last contact forces
            //  (step 1, before the flow)
            void updateContactForce();

            //- Hydrodynamic forces from the flow step, set as the blocks'
            //  external forces (step 2), with Du/Dt = (U - U0)/dt
            void setFlowForces
            (
                const volVectorField& U,
                const uniformDimensionedVectorField& g
            );

            //- Rigid-body velocity in covered cells (step 5); keeps the
            //  result as Urigid, the U0 of the next force evaluation
            //  (velocityReference block: mass-weighted blend, with the
            //  updated mixture density rho; mixture: volume-weighted)
            void correctVelocity
            (
                volVectorField& U,
                const volScalarField& rho
            );

            //- Add the mean change of U since the last rigid correction
            //  (a re-projection's impulse on the solid) to the blocks'
            //  velocity and angular velocity (momentum-conserving rigidity
            //  projection without a DEM advance)
            void absorbCorrection(const volVectorField& U);

            //- True if any block covers a cell (on any processor)
            bool covered() const;

            //- Rigid correction + re-projection passes per step
            label nRigidCorrectors() const
            {
                return nRigidCorrectors_;
            }

            //- True if the face fluxes after the rigid overwrite are the
            //  flow step's plus the flux of the change (rigidFlux increment)
            bool fluxIncrement() const
            {
                return fluxIncrement_;
            }

            //- The last rigid-corrected velocity
            const volVectorField& Urigid() const
            {
                return Urigid_;
            }

            //- True if Urigid was read from the start time: a restart,
            //  whose U is already rigid-corrected and re-projected
            bool restarted() const
            {
                return restarted_;
            }

            //- Largest time step the block motion allows
            scalar maxDeltaT() const;

            //- FatalError if U or a block diverged
            void checkDivergence(const volVectorField& U) const;

            //- Per-step log lines and time series
            void report();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
