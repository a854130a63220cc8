/*---------------------------------------------------------------------------*\
  blockSettling project
-------------------------------------------------------------------------------
Application
    blockSettlingFoam

Group
    grpIncompressibleSolvers

Description
    Transient solver for rigid blocks (clumps of discs in 2D, spheres in 3D)
    settling in a liquid: one-fluid solid-liquid mixture with LES (or
    laminar) on a fixed mesh, coupled to the DEM of the blocks (clumpDEM),
    after Harada, Gotoh & Tsuruta (see docs/method.md). PISO structure of
    pisoFoam, variable-density momentum of interFoam.

    One time step:
    1. flow: momentum predictor and PISO correctors of the mixture with
       rho, mu of eq. (5), nu_t of the selected turbulence model (zero in the
       solid: muEff = (1 - alpha)(mu_l + rho_l nu_t) + alpha mu_p), gravity
       in p_rgh form and the blocks' last contact forces as a body force;
    2. hydrodynamic force and torque of every block from the change of the
       mixture velocity over its cells since the step's start, relative to
       the block's own rigid velocity (eq. 9-11, blockCoupling), set as the
       DEM's external forces;
    3. DEM advance over dt (sub-steps, contacts, gravity);
    4. solid fraction alpha.solid from the new element positions, rho, mu;
    5. rigid-body velocity in the covered cells (eq. 16), phi = flux(U) and
       re-projection (pcorr), before
       the time index advances (skipped when no block covers a cell); the
       pressure impulse of the re-projection on the solid becomes part of
       the next step's hydrodynamic force, so that momentum is conserved.

    Fields: U, p_rgh, p (= p_rgh + rho g.h), alpha.solid (written).
    Dictionaries: constant/transportProperties (transportModel, nu, rho of
    the liquid), constant/turbulenceProperties (laminar or LES, e.g.
    SmagorinskyCs), constant/g, constant/blockProperties (blockSystem),
    constant/couplingProperties (blockCoupling), system/fvSolution PISO
    (nCorrectors, nNonOrthogonalCorrectors, momentumPredictor, pRefCell,
    pRefValue) and solvers for p_rgh, p_rghFinal, pcorr and U.
    controlDict: adjustTimeStep, maxCo, maxDeltaT (the blocks' own limit is
    maxBlockCourant of couplingProperties).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "pisoControl.H"
#include "fvOptions.H"
#include "blockSystem.H"
#include "blockCoupling.H"
#include "faceReconstruction.H"
#include "cpuTime.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient solver for rigid blocks settling in a liquid:"
        " solid-liquid mixture LES (PISO) coupled to a DEM of rigid clumps."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "createTimeControls.H"
    #include "createFields.H"
    #include "initContinuityErrs.H"

    turbulence->validate();

    // Initial state: rigid velocity in the blocks, projected fluxes (a
    // restart reads the corrected U, phi and Urigid of its start time)
    if (!coupling.restarted())
    {
        #include "correctRigid.H"
    }
    muEff =
        (1 - alphaSolid)*rhoLiquid*(laminarTransport.nu() + turbulence->nut())
      + alphaSolid*coupling.muSolid();

    blocks.writeOutput();

    cpuTime clock;
    scalar cpuFlowSum = 0;
    scalar cpuCouplingSum = 0;
    scalar cpuDEMSum = 0;

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        #include "CourantNo.H"
        #include "setBlockDeltaT.H"

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        clock.cpuTimeIncrement();

        // 1. Mixture flow with the blocks' last contact forces
        coupling.updateContactForce();
        rhoPhi = fvc::interpolate(rho)*phi;

        {
            #include "UEqn.H"

            while (piso.correct())
            {
                #include "pEqn.H"
            }
        }

        laminarTransport.correct();
        turbulence->correct();

        const scalar cpuFlow = clock.cpuTimeIncrement();

        // 2. Hydrodynamic forces on the blocks, from the change of U since the
        //    last rigid correction
        coupling.setFlowForces(U, g);

        scalar cpuCoupling = clock.cpuTimeIncrement();

        // 3. DEM
        blocks.advance(runTime.deltaTValue());

        const scalar cpuDEM = clock.cpuTimeIncrement();

        // 4. Solid fraction, density, viscosity at the new positions
        coupling.update();
        rho = (1 - alphaSolid)*rhoLiquid + coupling.rhoSolid();

        // p_rgh = p - rho g.h moves with the blocks: the pressure p is
        // continuous, the hydrostatic jump rho g.h of p_rgh is where the
        // solid now is. (Kept from the flow step, p_rgh would carry the jump
        // of the old positions, and the next momentum predictor would feel
        // a force (g.h) grad(rho_new - rho_old) that depends on where g.h
        // is zero: the settling disk fell 10 % slower at d/16 with hRef at
        // the bottom than with hRef at the release height.)
        p_rgh = p - rho*gh;

        // 5. Rigid velocity and flux re-projection
        #include "correctRigid.H"

        muEff =
            (1 - alphaSolid)*rhoLiquid
           *(laminarTransport.nu() + turbulence->nut())
          + alphaSolid*coupling.muSolid();

        coupling.checkDivergence(U);
        coupling.report();

        cpuCoupling += clock.cpuTimeIncrement();

        runTime.write();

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

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
