// Copyright (C) 2026 the blockSettling authors. GPL-3.0-or-later: part of
// blockSettling, free software under the GNU GPL version 3 or later (LICENSE).

// Adjustable time step: flow Courant number (maxCo, like setDeltaT.H) and
// the blocks' motion (maxBlockCourant of constant/couplingProperties)
if (adjustTimeStep)
{
    const scalar maxDeltaTFact = maxCo/(CoNum + SMALL);
    const scalar deltaTFact =
        min(min(maxDeltaTFact, 1.0 + 0.1*maxDeltaTFact), 1.2);

    runTime.setDeltaT
    (
        min
        (
            min(deltaTFact*runTime.deltaTValue(), maxDeltaT),
            coupling.maxDeltaT()
        )
    );

    Info<< "deltaT = " << runTime.deltaTValue() << endl;
}
