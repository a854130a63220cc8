// Copyright (C) 2026 the blockSettling authors. GPL-3.0-or-later: part of
// blockSettling, free software under the GNU GPL version 3 or later (LICENSE).

// Steps 4 and 5: the mixture at the blocks' new positions
//
// 4. solid fraction alpha.solid and rhoSolid, mixture density eq. (5);
//    p_rgh = p - rho g.h moves with the blocks: the pressure p is
//    continuous, the hydrostatic jump rho g.h of p_rgh is where the solid
//    now is (kept from the flow step, p_rgh would carry the jump of the old
//    positions and the next momentum predictor would feel a force
//    (g.h) grad(rho_new - rho_old) that depends on where g.h is zero);
// 5. rigid-body velocity in the covered cells (eq. 16) and flux
//    re-projection, before the time index advances, so that U.oldTime()
//    and phi.oldTime() of the next step are the corrected fields;
// then the viscosity and the divergence check.

coupling.updateCoverage();
rho = (1 - alphaSolid)*rhoLiquid + coupling.rhoSolid();
p_rgh = p - rho*gh;

coupling.correctRigid(U, phi, rho, piso, pRefCell);

#include "correctMuEff.H"

coupling.checkDivergence(U);
coupling.report();
