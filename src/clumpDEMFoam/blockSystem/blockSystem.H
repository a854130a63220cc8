/*---------------------------------------------------------------------------*\
  blockSettling: OpenFOAM layer of the clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE

Class
    Foam::blockSystem

Description
    The DEM of rigid clumps (clumpDEM::world) on an OpenFOAM case: reads
    constant/blockProperties and constant/g, takes the walls from the mesh,
    restores and writes the state in the time folders, writes VTK and a
    table.  Registered in the mesh database as "blockSystem", so function
    objects find it with mesh.lookupObject<blockSystem>("blockSystem").

    Construction:
    - constant/blockProperties (see blockBuilder.H for every entry; bad or
      missing entries are FatalIOErrors naming file, entry and block);
    - gravity from constant/g (FatalError if missing);
    - 2D when mesh.nSolutionD() == 2: the empty direction must be z and the
      mesh one cell thick in z (all points on zMin or zMax); then nDim = 2,
      depth = zMax - zMin (masses, inertias and contact stiffnesses are per
      this depth) and every block's z is the mid-plane (zMin + zMax)/2;
    - DEM walls: the planar pieces of the mesh's wall-type patches, normal
      into the domain (meshWalls.H), plus the planes of blockProperties'
      walls dictionary;
    - blocks: if <startTime>/uniform/blockState exists, the full state
      (positions, orientations, velocities, contact histories) is restored
      from it (restart); otherwise they are placed as the dictionary says.
      Blocks outside the mesh or walls, or overlapping (both named), are
      errors.

    Output, at every write time of runTime (regIOobject::writeObject):
    - <time>/uniform/blockState: the full state (clumpDEM::world::write,
      full precision, contact histories) for restarts;
    - <case>/VTK/blocks/blocks_<timeIndex>.vtp and blocks.vtp.series
      (blockVTKWriter.H);
    - the blocks' table, postProcessing/blocks/<startTime>/blockState.dat,
      one row per block each time writeTable() is called (blockSettlingFoam:
      every time step), after one header line of column names:
        time block x y z angle vx vy vz omega_x omega_y omega_z
        Fhydro_x Fhydro_y Fhydro_z Thydro_x Thydro_y Thydro_z
        Fcontact_x Fcontact_y Fcontact_z Tcontact_x Tcontact_y Tcontact_z
      in 2D (angle about z in degrees, continuous: whole turns are counted),
      with qw qx qy qz instead of angle in 3D. Fhydro, Thydro are the
      external (hydrodynamic) force and torque held over the last advance()
      (zero without a flow), Fcontact, Tcontact the mean contact force and
      torque of the last advance(). tools/blockTables.py reads it by column
      name.
    writeOutput() writes the VTK and table rows at any time (e.g. the initial
    state); writeTable() the table rows only (once per time index).

    Parallel: the DEM is small and every processor holds the whole DEM with
    identical state and performs identical operations (the same dictionary,
    the same walls gathered from all processors, the same random sequence,
    the same restart data broadcast from the master).  Files are read and
    written only by the master: blockState in processor0/<time>/uniform
    (decomposePar/reconstructPar copy uniform/ folders), VTK and table in the
    case folder.  External forces set by a solver must be reduced over the
    processors before setExternal so that all processors stay identical.

Usage
    \verbatim
    #include "blockSystem.H"

    blockSystem blocks(mesh);
    while (runTime.loop())
    {
        // blocks.world().setExternal(b, F, T);   // fluid force, reduced
        blocks.advance(runTime.deltaTValue());
        runTime.write();                         // writes the blocks too
        Info<< "DEM: " << blocks.cpuTime() << " s" << endl;
    }
    \endverbatim

    constant/blockProperties (short; blockBuilder.H has all entries):
    \verbatim
    dem
    {
        contactModel        linearSpringDashpot;   // or hertzMindlin
        referenceVelocity   1;
        youngsModulusScale  1e-3;
        stepFraction        0.02;
    }
    materials
    {
        concrete { density 2300; youngsModulus 3e10; poissonRatio 0.2;
                   friction 0.5; restitution 0.5; }
    }
    shapes
    {
        plate4 { type plate; nElements 4; radius 0.005; spacing 0.01; }
        custom { type elements; elements ((0 0 0 0.005) (0.008 0 0 0.005)); }
    }
    blocks
    (
        { shape plate4; material concrete; position (0 0.1 0); angle 5;
          velocity (0 0 0); omega (0 0 0); }
    );
    generate
    {
        shape plate4; material concrete; number 50;
        boxMin (-0.1 0.05 0); boxMax (0.1 0.3 0); seed 1; angle random;
    }
    vtk { circleSegments 24; }      // optional, 2D disc polygons (0: none)
    \endverbatim

SourceFiles
    blockSystem.C
    blockSystemIO.C

\*---------------------------------------------------------------------------*/

#ifndef blockSystem_H
#define blockSystem_H

#include "regIOobject.H"
#include "fvMesh.H"
#include "IOdictionary.H"
#include "autoPtr.H"
#include "world.H"
#include "blockVTKWriter.H"

#include <memory>
#include <fstream>
#include <string>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class blockSystem Declaration
\*---------------------------------------------------------------------------*/

class blockSystem
:
    public regIOobject
{
    // Private Data

        //- The mesh
        const fvMesh& mesh_;

        //- constant/blockProperties
        IOdictionary dict_;

        //- 2 or 3
        label nDim_;

        //- 2D: mesh thickness in z; 3D: 1
        scalar depth_;

        //- 2D: z of the mid-plane
        scalar zMid_;

        //- The DEM
        std::unique_ptr<clumpDEM::world> world_;

        //- The DEM walls (mesh and blockProperties)
        std::vector<clumpDEM::wall> walls_;

        //- Names of the blocks (blocks[i], generate[j]) for messages
        std::vector<std::string> blockNames_;

        //- CPU time of the last advance [s]
        scalar cpuTime_;

        //- The state was restored from the start time's blockState
        bool restarted_;

        //- Time name of the start, for postProcessing/blocks/<startTime>
        word startTimeName_;

        //- VTK writer
        mutable blockVTKWriter vtk_;

        //- Table file (master only, opened on the first row)
        mutable std::unique_ptr<std::ofstream> table_;

        //- Time index of the last table rows written
        mutable label tableIndex_;

        //- Time index of the last VTK file written
        mutable label vtkIndex_;

        //- The shape reports (blockBuilder::shapeReports), written with the
        //- first output and then cleared
        mutable std::vector<std::pair<std::string, std::string>> shapeReports_;


    // Private Member Functions

        //- Read constant/g
        vector readGravity() const;

        //- 2D checks, nDim, depth, mid-plane
        void setDimensions();

        //- The DEM's periodic directions from the mesh's translational
        //  cyclic patches
        void addPeriodic();

        //- Path of <time>/uniform/blockState (processor0's in parallel)
        fileName statePath(const word& timeName) const;

        //- Restore the state from startTime's blockState; false if none
        bool readState();

        //- No copy
        blockSystem(const blockSystem&) = delete;
        void operator=(const blockSystem&) = delete;


public:

    //- Runtime type information
    TypeName("blockSystem");


    // Constructors

        //- Construct for the mesh (see Description)
        explicit blockSystem(const fvMesh& mesh);


    //- Destructor
    virtual ~blockSystem() = default;


    // Member Functions

        // Access

            clumpDEM::world& world() { return *world_; }
            const clumpDEM::world& world() const { return *world_; }

            label nBlocks() const { return world_->nBlocks(); }
            label nDim() const { return nDim_; }
            scalar depth() const { return depth_; }

            //- The blockProperties dictionary
            const dictionary& dict() const { return dict_; }

            //- The DEM walls: mesh wall planes, then blockProperties' walls
            const std::vector<clumpDEM::wall>& walls() const { return walls_; }

            //- True if the state was restored from the start time's
            //  uniform/blockState (a restart)
            bool restarted() const { return restarted_; }

            //- Names of the blocks as given in blockProperties
            const std::vector<std::string>& blockNames() const
            {
                return blockNames_;
            }


        // Evolution

            //- world().advance(dt), timed
            void advance(scalar dt);

            //- CPU time of the DEM in the last advance [s]
            scalar cpuTime() const { return cpuTime_; }


        // Diagnostics

            //- Largest overlap of any element with an element of another
            //- block or with a wall [m] (0 if none)
            scalar maxOverlap() const;

            //- Kinetic energy, translational + rotational [J] (2D: per depth)
            scalar kineticEnergy() const;

            //- Largest block speed |v| [m/s]
            scalar maxSpeed() const;


        // Output

            //- The full state (clumpDEM::world::write)
            virtual bool writeData(Ostream& os) const;

            //- At write times: blockState, VTK, table (see Description)
            virtual bool writeObject
            (
                IOstream::streamFormat fmt,
                IOstream::versionNumber ver,
                IOstream::compressionType cmp,
                const bool valid
            ) const;

            //- VTK and table rows of the current time
            void writeOutput() const;

            //- Table rows of the current time (once per time index)
            void writeTable() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
