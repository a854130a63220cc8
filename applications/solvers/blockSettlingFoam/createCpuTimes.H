// Copyright (C) 2026 the blockSettling authors. GPL-3.0-or-later: part of
// blockSettling, free software under the GNU GPL version 3 or later (LICENSE).

// CPU time of the parts of a step (flow, coupling, DEM) and their totals
cpuTime clock;
scalar cpuFlow = 0;
scalar cpuCoupling = 0;
scalar cpuDEM = 0;
scalar cpuFlowSum = 0;
scalar cpuCouplingSum = 0;
scalar cpuDEMSum = 0;
