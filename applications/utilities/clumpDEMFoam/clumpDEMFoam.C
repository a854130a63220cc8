/*---------------------------------------------------------------------------*\
  blockSettling
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE

Application
    clumpDEMFoam

Group
    grpBlockSettlingUtilities

Description
    Dry DEM of rigid clumps (blocks of discs/spheres): runs the blocks of
    constant/blockProperties alone, without fluid, in the walls of the mesh
    (its planar wall patches, e.g. a blockMesh box) and/or the walls listed
    in blockProperties, under the gravity of constant/g.

    Time control from system/controlDict (startFrom/startTime, endTime,
    deltaT, writeControl/writeInterval); each time step is one
    blockSystem::advance(deltaT), with the DEM's own sub-steps.  At write
    times it writes <time>/uniform/blockState (restart), the VTK files
    VTK/blocks/blocks_<timeIndex>.vtp (+ blocks.vtp.series) and rows of
    postProcessing/blocks/<startTime>/blockState.dat (see blockSystem.H).
    A run started from a time with uniform/blockState continues from it.

    Log per time step:
    \verbatim
    Time = 0.01

    DEM: sub-steps 25, max overlap 1.2e-06 m, kinetic energy 0.03 J,
         max speed 0.4 m/s, cpu 0.0001 s
    \endverbatim

Usage
    \verbatim
    clumpDEMFoam [-case dir] [-tableEveryStep] [-parallel]
    \endverbatim

    -tableEveryStep: table rows at every time step, not only at write times.

    Parallel: every processor runs the whole DEM (see blockSystem.H); the
    mesh is only needed for the walls.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "blockSystem.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Dry DEM of rigid clumps of discs/spheres in the walls of the mesh"
        " (constant/blockProperties, constant/g)"
    );
    argList::addBoolOption
    (
        "tableEveryStep",
        "write the block table at every time step, not only at write times"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const bool tableEveryStep = args.found("tableEveryStep");

    blockSystem blocks(mesh);

    // The initial state, for the table and ParaView
    blocks.writeOutput();

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.loop())
    {
        Info<< "Time = " << runTime.timeName() << nl << endl;

        blocks.advance(runTime.deltaTValue());

        Info<< "DEM: sub-steps " << blocks.world().lastSubSteps()
            << ", max overlap " << blocks.maxOverlap() << " m"
            << ", kinetic energy " << blocks.kineticEnergy() << " J"
            << ", max speed " << blocks.maxSpeed() << " m/s"
            << ", cpu " << blocks.cpuTime() << " s" << endl;

        runTime.write();

        if (tableEveryStep)
        {
            blocks.writeTable();
        }

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
