/*---------------------------------------------------------------------------*\
  blockSettling project: src/blockCoupling
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Class
    Foam::contactBodyForce

Description
    The blocks' contact forces as a body force of the mixture momentum
    equation (Sharma & Patankar 2005): the last contact force of block b,
    as an acceleration a_b = Fc_b/m_b and an angular acceleration
    dw_b = I_b^-1 Tc_b, acts on the mixture in the block's cells. It is
    face based, like the solver's gravity term, so that a heavy block
    resting on the bed balances its submerged weight exactly (no spurious
    currents). Each block's translational part is the potential form of its
    own uniform acceleration about its own centre, summed over the blocks:
    \verbatim
        f_f = sum_b -(a_b & (C_f - x_b)) snGrad(rho_b phi_b)
            + interpolate(sum_b rho_b phi_b dw_b ^ (x_c - x_b)) & n_f
            = -(snGrad(rhoSolidA) & C_f) + snGrad(rhoSolidAx)
            + interpolate(fRotation) & n_f,
        rhoSolidA  = sum_b rho_b phi_b a_b,
        rhoSolidAx = sum_b rho_b phi_b (a_b & x_b)
    \endverbatim
    Per block, -(a_b & (x - x_b)) grad(rho_b phi_b) = rho_b phi_b a_b minus
    an exact discrete gradient that p_rgh takes up, so two blocks in contact
    with opposite accelerations each get their own force. For a resting
    block, rho_b a_b = -(rho_b - rho_l) g and the first term cancels the
    solver's -(g & C_f) snGrad(rho) face by face, up to that gradient.

    When no block has a contact force (or the force is switched off) the
    face field is zero and nothing is computed.

SourceFiles
    contactBodyForce.C

\*---------------------------------------------------------------------------*/

#ifndef contactBodyForce_H
#define contactBodyForce_H

#include "blockCoverage.H"
#include "blockMotion.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class contactBodyForce Declaration
\*---------------------------------------------------------------------------*/

class contactBodyForce
{
    // Private data

        const fvMesh& mesh_;

        const clumpDEM::world& world_;

        const blockCoverage& coverage_;

        const blockMotion& motion_;

        //- contactBodyForce entry: apply the contact forces in the flow
        const bool enabled_;

        //- sum_b rho_b phi_b a_b
        volVectorField rhoSolidA_;

        //- sum_b rho_b phi_b (a_b & x_b)
        volScalarField rhoSolidAx_;

        //- Rotational part, sum_b rho_b phi_b dw_b ^ (x_c - x_b)
        volVectorField fRotation_;

        //- Normal component of the body force on the faces [N/m^3]
        surfaceScalarField force_;

        //- force_ may be non-zero
        bool active_;


public:

    // Constructors

        contactBodyForce
        (
            const fvMesh& mesh,
            const clumpDEM::world& world,
            const blockCoverage& coverage,
            const blockMotion& motion,
            const bool enabled
        );


    // Member Functions

        //- True if the contact forces act in the flow (contactBodyForce)
        bool enabled() const
        {
            return enabled_;
        }

        //- The body force from the blocks' last contact forces
        void update();

        //- Normal component of the body force on the faces [N/m^3]
        const surfaceScalarField& force() const
        {
            return force_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
