/*---------------------------------------------------------------------------*\
  blockSettling: OpenFOAM layer of the clumpDEM core

Class
    Foam::blockVTKWriter

Description
    Writes the elements of all blocks as VTK XML polydata (ASCII .vtp), one
    file per written time, <dir>/blocks_<timeIndex>.vtp, and keeps the
    ParaView file series <dir>/blocks.vtp.series (JSON) listing them with
    their times, so ParaView plays them over time.

    Each element is a vertex at its centre.  In 2D, with circleSegments > 0,
    each disc is also a filled polygon of circleSegments points on its rim
    (so the discs show without glyphs).  Point arrays (on centres and rim
    points alike):
    \table
        Array     | Meaning
        radius    | element radius [m]
        blockId   | block index
        elementId | element index in its block
        velocity  | rigid-body velocity v + omega x (p - x) at the point [m/s]
    \endtable
    In 3D use a Glyph filter (sphere, scale by radius, factor 2) on the
    vertices.

    On a restart the series keeps the entries of earlier times (those before
    the start time) read from the existing series file.

    Only the master writes (callers must call it on all processors alike).

Usage
    \verbatim
    blockVTKWriter vtk(runTime.globalPath()/"VTK"/"blocks", startTime, 24);
    vtk.write(world, nDim, runTime.timeIndex(), runTime.value());
    \endverbatim

SourceFiles
    blockVTKWriter.C

\*---------------------------------------------------------------------------*/

#ifndef blockVTKWriter_H
#define blockVTKWriter_H

#include "fileName.H"
#include "label.H"
#include "world.H"

#include <string>
#include <utility>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class blockVTKWriter Declaration
\*---------------------------------------------------------------------------*/

class blockVTKWriter
{
    // Private Data

        //- Output directory
        fileName dir_;

        //- Number of rim points of a 2D disc polygon (0: vertices only)
        label circleSegments_;

        //- Series entries: file name, time
        std::vector<std::pair<std::string, double>> series_;


    // Private Member Functions

        //- Rewrite the .series file
        void writeSeries() const;


public:

    // Constructors

        //- Construct for the directory; keep existing series entries with
        //- time < startTime
        blockVTKWriter
        (
            const fileName& dir,
            double startTime,
            label circleSegments
        );


    // Member Functions

        //- Write the elements at this time (master only)
        void write
        (
            const clumpDEM::world& w,
            label nDim,
            label timeIndex,
            double time
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
