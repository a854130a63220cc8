// Copyright (C) 2026 the blockSettling authors. GPL-3.0-or-later: part of
// blockSettling, free software under the GNU GPL version 3 or later (LICENSE).

// The step's CPU times by part, and the totals
cpuFlowSum += cpuFlow;
cpuCouplingSum += cpuCoupling;
cpuDEMSum += cpuDEM;

Info<< "CPU time: flow = " << cpuFlow
    << " s, coupling = " << cpuCoupling
    << " s, DEM = " << cpuDEM
    << " s (" << blocks.world().lastSubSteps() << " sub-steps";
if (blocks.world().config().sleepVelocity > 0)
{
    Info<< ", " << blocks.world().nAsleep() << " blocks asleep";
}
if (const label nHeld = blocks.world().nHeld())
{
    Info<< ", " << nHeld << " blocks held";
}
Info<< ");"
    << " totals: flow = " << cpuFlowSum
    << " s, coupling = " << cpuCouplingSum
    << " s, DEM = " << cpuDEMSum << " s" << nl;
