// Step 5: rigid-body velocity in the covered cells (eq. 16), then
// re-projection of the face fluxes and of U so that continuity holds again:
//
//     U    = u_b in every covered cell, the block's velocity changed so that
//            block + the liquid of its cells conserve momentum (coupling,
//            partialCells rigid; kept as the rigid field Urigid)
//     phi += flux(U - U_flow)                  (rigidFlux increment)
//     lapl(dt/rho, pcorr) = div(phi)
//     phi -= (dt/rho) snGrad(pcorr) |Sf|,   U -= reconstruct(same)
//
// The correction is the pressure impulse that makes the overwritten field
// solenoidal. Its effect on the solid is not lost: the next step's
// hydrodynamic force uses Du/Dt = (U after the flow - U0)/dt, U0 the
// block's rigid velocity at the step's start, which contains it (without it the body would not pay for pushing the
// fluid it moves into, and the drag would depend on the number of steps).
// With nRigidCorrectors = n > 1 (couplingProperties) the overwrite and the
// re-projection are repeated n times; before each repeat the impulse the
// last re-projection gave the solid is added to the blocks' velocities
// (blockCoupling::absorbCorrection, the same mass-weighted mean as the
// flow force), so that the field ends closer to both rigid in the solid
// and solenoidal while momentum is conserved.
// Skipped when no block covers a cell (a flow without blocks costs what
// the flow step costs).
// Done before the time index advances, so that U.oldTime() and
// phi.oldTime() of the next step are the corrected fields and the ddt flux
// correction sees a flux consistent with U.
if (coupling.covered())
{
    for (label corr = 0; corr < coupling.nRigidCorrectors(); ++corr)
    {
        if (corr > 0)
        {
            coupling.absorbCorrection(U);
        }

        #include "rigidProjection.H"
    }
}
