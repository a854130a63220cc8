/*---------------------------------------------------------------------------*\
  blockSettling project: library blockFunctionObjects
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::blockKinematics

Group
    grpBlockFunctionObjects

Description
    The motion of each block of the DEM (the "blockSystem" object in the
    mesh database) in the paper's dimensionless units: the analysis of its
    Fig. 3 (trajectory sequence of a falling block, leaf motion).

    The dimensional state of every block (centre, angle about z or
    quaternion, v, omega, hydrodynamic and contact force and torque) is
    blockSystem's table, postProcessing/blocks/<startTime>/blockState.dat
    (see Foam::blockSystem; blockSettlingFoam writes it every step,
    clumpDEMFoam at write times or with -tableEveryStep every step), and so
    is the tilt (angle or quaternion, dimensionless already); this table
    holds only the dimensionless forms,
    one row per block per call of write() (default: every time step) in
    postProcessing/<name>/<startTime>/blockKinematics.dat, columns

      2D: Time block tStar xStar yStar zStar vxStar vyStar vzStar
          omega_zStar Fhydro_xStar Fhydro_yStar Fhydro_zStar
          Fcontact_xStar Fcontact_yStar Fcontact_zStar
      3D: as 2D with omega_xStar omega_yStar omega_zStar in place of
          omega_zStar, and then the orientation: qw qx qy qz (the unit
          quaternion, blockState.dat's) and yaw pitch roll [deg], its
          z-y'-x'' angles (R = Rz(yaw) Ry(pitch) Rx(roll); pitch in
          [-90, 90])
    (each the column of blockState.dat of the same name without Star, made
    dimensionless)

    with the scales of blockScales written in the file header:
        t* = t/T,  x* = x/L,  v* = v/U,  w* = omega T,  F* = F/W
    x: centre of mass, v: velocity, omega: angular velocity; Fh: the
    hydrodynamic force (the external force fExt the DEM held over its last
    advance, blockState.dat's Fhydro), Fc: the mean contact force of the
    last advance (fContact, blockState.dat's Fcontact); in 2D forces are
    per the mesh depth as the DEM's are.
    L = 2 max(|offset| + radius) over the reference block's elements (the
    block length), U = sqrt((rho_p/rho_l - 1) |g| L), T = L/U,
    W = (rho_p - rho_l) |g| V_block (submerged weight). The dimensional
    values are the Star columns times these scales, or blockState.dat's.

    The header also lists every written block's elements (offset in the body
    frame and radius, lines "# element <block> <element> ox oy oz r"), so
    that outlines can be drawn with blockState.dat's poses
    (tools/plotBlockSettling.py, tools/blockTables.py).

Usage
    Example of function object specification (system/controlDict):
    \verbatim
    blockKinematics1
    {
        type            blockKinematics;
        libs            ("libblockFunctionObjects.so");
        writeControl    timeStep;
        writeInterval   1;
        // rhoLiquid    1000;   // default: constant/transportProperties rho
        // referenceBlock 0;  lengthScale 0.04;  velocityScale automatic;
        // blocks       (0 3 7);
    }
    \endverbatim

    Where the entries comprise:
    \table
        Property       | Description                        | Required | Default
        type           | type name: blockKinematics         | yes      |
        libs           | libblockFunctionObjects.so         | yes      |
        rhoLiquid      | liquid density [kg/m3]   | no | rho of constant/transportProperties
        referenceBlock | block that defines L, rho_p, W      | no       | 0
        lengthScale    | L [m] or automatic                 | no       | automatic
        velocityScale  | U [m/s] or automatic               | no       | automatic
        blocks         | indices of the blocks to write     | no       | all
    \endtable
    and the writeFile entries (writePrecision, writeToFile) and the usual
    function object controls.  Needs a solver that registers a blockSystem
    (blockSettlingFoam, clumpDEMFoam); elsewhere it is a FatalError.

See also
    Foam::blockSystem
    Foam::functionObjects::blockScales
    Foam::functionObjects::depositProfile

SourceFiles
    blockKinematics.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_blockKinematics_H
#define functionObjects_blockKinematics_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "blockScales.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                       Class blockKinematics Declaration
\*---------------------------------------------------------------------------*/

class blockKinematics
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private data

        //- Copy of the dictionary (for messages)
        dictionary dict_;

        //- The scales
        blockScales scales_;

        //- Blocks to write (empty: all)
        labelList selected_;

        //- Scales computed?
        bool scalesSet_;


    // Private Member Functions

        //- Write the header (scales, the elements of the listed blocks,
        //- column names)
        void writeFileHeader
        (
            Ostream& os,
            const blockSystem& bs,
            const labelList& list
        );

        //- No copy construct
        blockKinematics(const blockKinematics&) = delete;

        //- No copy assignment
        void operator=(const blockKinematics&) = delete;


public:

    //- Runtime type information
    TypeName("blockKinematics");


    // Constructors

        //- Construct from Time and dictionary
        blockKinematics
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~blockKinematics() = default;


    // Member Functions

        //- Read the entries
        virtual bool read(const dictionary& dict);

        //- Nothing
        virtual bool execute();

        //- Append the rows of the current time
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
