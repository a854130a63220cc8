/*---------------------------------------------------------------------------*\
  blockSettling project: src/blockCoupling
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Class
    Foam::hydrodynamicForce

Description
    Hydrodynamic force and torque on every block (paper eq. 9-11) from the
    momentum balance of the cells it covers, with the change of the mixture
    velocity over the flow step as Du/Dt:
    \verbatim
        w_c   = rho_b phi_b,c V_c,           M_b = sum w_c   (discrete mass)
        a_c   = (U_c - u_b(x_c))/dt - g
        P_b   = sum w_c a_c,                 L_b = sum w_c (x_c - x_d) ^ a_c
        I_d   = sum w_c (|r|^2 I - r r),     r = x_c - x_d,  x_d the discrete
                                             centre of mass
        F_b   = m_b P_b/M_b - Fc_b           (m_b: the DEM's mass)
        T_b   = I_b (I_d^-1 L_b) - Tc_b      (I_b: the DEM's inertia)
    \endverbatim
    u_b(x_c) is the block's own rigid velocity at the start of the step, at
    the centroid of the covered part of the cell, so that the block's new
    velocity is the mass-weighted mean of the mixture velocity over its
    cells, v^(n+1) = <U>_b (Sharma & Patankar's rigidity projection). The
    pressure impulse of the solver's flux re-projection on the solid is part
    of U - u_b, so it enters the next force and momentum is conserved.

    F_b and T_b are the hydrodynamic force and torque (pressure and viscous,
    without gravity and contacts). They are the DEM's external force and
    torque (clumpDEM::world::setExternal; the blocks' table reports them as
    Fhydro, Thydro). The DEM adds m_b g, which cancels the -m_b g in F_b,
    so the block's velocity changes by the mass-weighted mean change of the
    mixture velocity over its cells plus what the contacts do. Fc_b, Tc_b
    are the mean contact force and torque of the previous DEM advance; with
    the contact body force on (contactBodyForce) the flow step has already
    applied them, so they are taken out of F_b, T_b. Sums are reduced over
    processors. A block that covers no cell, or is held for a staged
    release, gets no force; a fixed block gets its force computed and
    reported (the force on a body held in a flow), and the DEM does not
    move it.

SourceFiles
    hydrodynamicForce.C

\*---------------------------------------------------------------------------*/

#ifndef hydrodynamicForce_H
#define hydrodynamicForce_H

#include "blockCoverage.H"
#include "blockMotion.H"
#include "uniformDimensionedFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class hydrodynamicForce Declaration
\*---------------------------------------------------------------------------*/

class hydrodynamicForce
{
    // Private data

        const fvMesh& mesh_;

        blockSystem& blocks_;

        const blockCoverage& coverage_;

        const blockMotion& motion_;

        //- The flow step applied the last contact forces (contact body
        //  force on): take them out of the hydrodynamic force
        const bool contactsInFlow_;


public:

    // Constructors

        hydrodynamicForce
        (
            const fvMesh& mesh,
            blockSystem& blocks,
            const blockCoverage& coverage,
            const blockMotion& motion,
            const bool contactsInFlow
        );


    // Member Functions

        //- Per block: the mass-weighted mean of U - u_b over its cells (dv)
        //  and the discrete angular-velocity change about its discrete
        //  centre of mass (dw), reduced over processors
        void meanIncrement
        (
            const volVectorField& U,
            vectorField& dv,
            vectorField& dw
        ) const;

        //- Hydrodynamic force and torque of every block from the flow step,
        //  set as the DEM's external forces
        void apply
        (
            const volVectorField& U,
            const uniformDimensionedVectorField& g
        );

        //- Add the mean change of U relative to the blocks' rigid motion to
        //  their velocities (a re-projection's impulse on the solid, taken
        //  up without a DEM advance)
        void absorb(const volVectorField& U);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
