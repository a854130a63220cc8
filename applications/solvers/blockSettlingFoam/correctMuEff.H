// Effective viscosity of the mixture, eq. (5):
// muEff = (1 - alpha)(mu_l + rho_l nu_t) + alpha mu_s
muEff =
    (1 - alphaSolid)*rhoLiquid*(laminarTransport.nu() + turbulence->nut())
  + alphaSolid*coupling.muSolid();
