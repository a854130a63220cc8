// CPU time of the parts of a step (flow, coupling, DEM) and their totals
cpuTime clock;
scalar cpuFlow = 0;
scalar cpuCoupling = 0;
scalar cpuDEM = 0;
scalar cpuFlowSum = 0;
scalar cpuCouplingSum = 0;
scalar cpuDEMSum = 0;
