/*---------------------------------------------------------------------------*\
  blockSettling project: library blockFunctionObjects
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::depositProfile

Group
    grpBlockFunctionObjects

Description
    The mound that the blocks at rest form on the bed: deposit height along
    the bed, footprint width, peak height and side slopes (an estimate of the
    angle of repose).  Reads the "blockSystem" object.

    At rest: a block whose fastest point moves slower than restSpeed,
        |v| + |omega| R_b < restSpeed,  R_b = max(|offset| + radius) of its
    elements; blocks still held for a staged release (releaseTime in
    blockProperties) are not part of the deposit.

    Geometry (depositGeometry.H): every element of a block at rest is a
    circle (a disc in 2D; a sphere in 3D seen from the side, i.e. projected
    on the vertical plane through the profile direction) with
        s = (c - bedPoint) . d   (along the bed; d = direction made
                                  normal to up),
        h = (c - bedPoint) . up  (height of its centre above the bed),
        r = its radius.
    The deposit height H(s) is the upper envelope of the circles, sampled
    every resolution; the footprint is the connected part of the covered bed
    (gaps < gap bridged) that holds the highest element (stray blocks
    elsewhere do not count); peak = max H; the flank angles are
    atan(|slope|) of least-squares lines through the envelope samples of
    each side with heights in fitRange x peak (default 0.2 .. 0.8); the
    angle of repose estimate is their mean.  A flank without 2 samples in
    range gives -1.

    Output in postProcessing/<name>/<startTime>/depositProfile.dat, one row
    per write:
        Time nBlocks nAtRest nInMound peakHeight peakPosition footprintLeft
        footprintRight width leftAngle rightAngle reposeAngle
    (nInMound: blocks at rest with an element centre in the footprint;
    lengths in m, angles in degrees) with the scales (blockScales, unless
    "scales no;") in the header, and at each write time the envelope
    in postProcessing/<name>/<time>/profile.dat: s H sStar HStar (Star: /L).

    In 3D also, at each write time, the height map over the bed
    (depositGeometry::mapHeights: the spheres' upper surface on a grid of
    spacing resolution, s along direction, t along direction ^ up) in
    postProcessing/<name>/<time>/heightMap.dat: s t H of every covered cell,
    with the covered area, the peak and its position in the header; and the
    section across the bed through the peak in crossSection.dat: t H.

Usage
    Example of function object specification (system/controlDict):
    \verbatim
    mound
    {
        type            depositProfile;
        libs            ("libblockFunctionObjects.so");
        writeControl    writeTime;
        restSpeed       0.005;          // [m/s]
        bedPoint        (0 0 0);
        up              (0 1 0);        // default: -g/|g|
        direction       (1 0 0);
        resolution      0.001;          // [m]
        // rhoLiquid    1000;   // default: constant/transportProperties rho
    }
    \endverbatim

    Where the entries comprise:
    \table
        Property   | Description                             | Required | Default
        type       | type name: depositProfile               | yes      |
        libs       | libblockFunctionObjects.so              | yes      |
        restSpeed  | speed below which a block is at rest [m/s] | yes   |
        bedPoint   | a point on the bed                      | no       | (0 0 0)
        up         | bed normal, upwards                     | no       | -g/abs(g)
        direction  | profile direction along the bed         | no       | (1 0 0)
        resolution | envelope sample spacing [m]             | no       | min radius/4
        gap        | footprint gaps bridged [m]              | no       | resolution
        fitRange   | heights of the flank fit / peak         | no       | (0.2 0.8)
        scales     | write L, U, T, W (blockScales) in the header | no | yes
        rhoLiquid  | liquid density [kg/m3] (blockScales)    | no | transportProperties rho
    \endtable
    and the writeFile entries and the usual function object controls.

See also
    Foam::depositGeometry
    Foam::functionObjects::blockKinematics
    Foam::blockSystem

SourceFiles
    depositProfile.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_depositProfile_H
#define functionObjects_depositProfile_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "blockScales.H"
#include "depositGeometry.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                        Class depositProfile Declaration
\*---------------------------------------------------------------------------*/

class depositProfile
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private data

        //- Copy of the dictionary (for messages)
        dictionary dict_;

        scalar restSpeed_;
        point bedPoint_;
        bool upGiven_;
        vector up_;
        vector direction_;
        scalar resolution_;     // <= 0: automatic
        scalar gap_;            // < 0: = resolution
        scalar fitLow_, fitHigh_;

        //- Scales, unless "scales no"
        bool withScales_;
        blockScales scales_;
        bool scalesSet_;


    // Private Member Functions

        void writeFileHeader(Ostream& os);

        //- Write the 3D height map and its section at the peak into dir
        void writeHeightMap
        (
            const fileName& dir,
            const depositGeometry::heightMap& m
        );

        //- No copy construct
        depositProfile(const depositProfile&) = delete;

        //- No copy assignment
        void operator=(const depositProfile&) = delete;


public:

    //- Runtime type information
    TypeName("depositProfile");


    // Constructors

        depositProfile
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~depositProfile() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);

        //- Nothing
        virtual bool execute();

        //- Measure the mound and write
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
