// Copyright (C) 2026 the blockSettling authors. GPL-3.0-or-later: part of
// blockSettling, free software under the GNU GPL version 3 or later (LICENSE).

// Effective viscosity of the mixture, eq. (5):
// muEff = (1 - alpha)(mu_l + rho_l nu_t) + alpha mu_s
muEff =
    (1 - alphaSolid)*rhoLiquid*(laminarTransport.nu() + turbulence->nut())
  + alphaSolid*coupling.muSolid();
