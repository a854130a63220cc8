/*---------------------------------------------------------------------------*\
  blockSettling: OpenFOAM layer of the clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE

Class
    Foam::blockVTKWriter

Description
    Writes the elements of all blocks of a clumpDEM::world as VTK XML
    polydata, one file per written time, <dir>/blocks_<timeIndex>.vtp, and
    keeps the ParaView file series <dir>/blocks.vtp.series listing them with
    their times, so ParaView plays them over time.  The polydata are written
    with OpenFOAM's vtk::formatter interface (float64AsciiFormatter: inline
    ASCII, Float64 at full precision), the series with vtk::seriesWriter.

    Each element is a vertex at its centre.  In 2D, with circleSegments > 0,
    each disc is also a filled polygon of circleSegments points on its rim
    (so the discs show without glyphs).  Field data: TimeValue.  Point
    arrays (on centres and rim points alike):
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
    the start time) read from the existing series file; an entry at or after
    a written time is replaced.

    Only the master writes (callers must call it on all processors alike).

Usage
    \verbatim
    blockVTKWriter vtk(runTime.globalPath()/"VTK"/"blocks", startTime, 24);
    vtk.write(world, nDim, runTime.timeIndex(), runTime.value());
    \endverbatim

    circleSegments is the blockProperties entry vtk/circleSegments (read by
    blockSystem, default 24).

SourceFiles
    blockVTKWriter.C

\*---------------------------------------------------------------------------*/

#ifndef blockVTKWriter_H
#define blockVTKWriter_H

#include "fileName.H"
#include "label.H"
#include "autoPtr.H"
#include "world.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

namespace vtk
{
    class seriesWriter;
}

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

        //- The file series: file name and time of every written file
        //  (master only)
        autoPtr<vtk::seriesWriter> series_;


    // Private Member Functions

        //- Rewrite <dir>/blocks.vtp.series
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

        //- No copy construct
        blockVTKWriter(const blockVTKWriter&) = delete;

        //- No copy assignment
        void operator=(const blockVTKWriter&) = delete;


    //- Destructor
    ~blockVTKWriter();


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
