/*---------------------------------------------------------------------------*\
  blockSettling project: library blockFunctionObjects
-------------------------------------------------------------------------------
License
    Copyright (C) 2026 the blockSettling authors. This file is part of
    blockSettling, free software under the GNU General Public License,
    version 3 or (at your option) any later version; see LICENSE.
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::blockKinematics

Group
    grpBlockFunctionObjects

Description
    Time series of the motion of each block of the DEM (the "blockSystem"
    object in the mesh database): the paper's Fig. 3 (trajectory sequence
    of a falling block, leaf motion, tilt angle).

    One row per block per call of write() (default: every time step) in
    postProcessing/<name>/<startTime>/blockKinematics.dat, columns

      2D: Time block x y z angle vx vy vz wx wy wz Fhx Fhy Fhz Fcx Fcy Fcz
          tStar xStar yStar zStar vxStar vyStar vzStar wzStar
          FhxStar FhyStar FhzStar FcxStar FcyStar FczStar
      3D: as 2D with qw qx qy qz in place of angle and wxStar wyStar wzStar
          in place of wzStar

    x: centre of mass [m]; angle: rotation about z [deg], continuous in time
    (unwrapped: successive rows never jump by 360); q: unit quaternion
    body -> world; v [m/s], w (omega) [1/s]; Fh: hydrodynamic force (the
    external force fExt the DEM held over its last advance) [N], Fc: mean
    contact force of the last advance (fContact) [N]; in 2D forces are per
    the mesh depth as the DEM's are.

    The header also lists every written block's elements (offset in the body
    frame and radius, lines "# element <block> <element> ox oy oz r"), so
    that outlines can be drawn from the table alone
    (tools/plotBlockSettling.py).

    Dimensionless forms ("Star"), with the scales of blockScales written in
    the file header:
        t* = t/T,  x* = x/L,  v* = v/U,  w* = w T,  F* = F/W
    L = 2 max(|offset| + radius) over the reference block's elements (the
    block length), U = sqrt((rho_p/rho_l - 1) |g| L), T = L/U,
    W = (rho_p - rho_l) |g| V_block (submerged weight).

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
    (blockSettlingFoam); elsewhere it is a FatalError.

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

        //- Last angle per block [deg] (for unwrapping), NaN: none yet
        scalarList lastAngle_;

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

        //- The continuous 2D angle [deg] nearest to previous whose value
        //- modulo 360 is angle (previous NaN: angle itself)
        static scalar unwrap(const scalar angle, const scalar previous);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
