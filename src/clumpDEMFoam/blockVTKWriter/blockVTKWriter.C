/*---------------------------------------------------------------------------*\
  blockSettling: OpenFOAM layer of the clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "blockVTKWriter.H"
#include "float64AsciiFormatter.H"
#include "foamVtkOutput.H"
#include "foamVtkSeriesWriter.H"
#include "clumpDEMFoamTools.H"
#include "DynamicField.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "Pstream.H"
#include "mathematicalConstants.H"

#include <fstream>
#include <limits>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- One DataArray of a point or field data section
template<class Type, direction nComp = 1, int nTuple = 0>
void writeDataArray
(
    vtk::formatter& format,
    const word& name,
    const UList<Type>& values
)
{
    format.beginDataArray<double, nComp, nTuple>(name);
    vtk::writeList(format, values);
    format.flush();
    format.endDataArray();
}


//- A label DataArray (Int32 or Int64, as label)
void writeLabelArray
(
    vtk::formatter& format,
    const word& name,
    const labelUList& values
)
{
    format.beginDataArray<label>(name);
    vtk::writeList(format, values);
    format.flush();
    format.endDataArray();
}


//- Verts or Polys: connectivity and offsets
void writeCells
(
    vtk::formatter& format,
    const vtk::fileTag tag,
    const labelUList& connectivity,
    const labelUList& offsets
)
{
    format.tag(tag);
    writeLabelArray
    (
        format,
        vtk::dataArrayAttrNames[vtk::dataArrayAttr::CONNECTIVITY],
        connectivity
    );
    writeLabelArray
    (
        format,
        vtk::dataArrayAttrNames[vtk::dataArrayAttr::OFFSETS],
        offsets
    );
    format.endTag(tag);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::blockVTKWriter::blockVTKWriter
(
    const fileName& dir,
    double startTime,
    label circleSegments
)
:
    dir_(dir),
    circleSegments_(circleSegments)
{
    if (Pstream::master())
    {
        // Restart: the entries of times before the start
        series_.reset(new vtk::seriesWriter);
        series_->load(dir_/"blocks.vtp.series", false, startTime);
    }
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::blockVTKWriter::~blockVTKWriter()
{}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::blockVTKWriter::writeSeries() const
{
    // vtk::seriesWriter's JSON, with the times at full precision
    OFstream os(dir_/"blocks.vtp.series");
    os.precision(std::numeric_limits<double>::max_digits10);
    series_->print(os);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::blockVTKWriter::write
(
    const clumpDEM::world& w,
    label nDim,
    label timeIndex,
    double time
)
{
    if (!Pstream::master())
    {
        return;
    }
    mkDir(dir_);

    const label nSegments = (nDim == 2 ? circleSegments_ : 0);

    // Points: every element centre, then (2D) its rim points
    DynamicField<vector> points;
    DynamicField<scalar> radius;
    DynamicList<label> blockId, elementId;
    DynamicField<vector> velocity;
    DynamicList<label> centres;

    for (int b = 0; b < w.nBlocks(); ++b)
    {
        const std::vector<clumpDEM::element>& els = w.shapeOf(b).elements();
        for (int e = 0; e < static_cast<int>(els.size()); ++e)
        {
            const clumpDEM::vector c = w.elementCentre(b, e);
            centres.append(points.size());
            for (label k = -1; k < nSegments; ++k)
            {
                clumpDEM::vector p = c;
                if (k >= 0)
                {
                    const double a =
                        constant::mathematical::twoPi*k/nSegments;
                    p += els[e].radius*clumpDEM::vector(cos(a), sin(a), 0);
                }
                points.append(toFoam(p));
                radius.append(els[e].radius);
                blockId.append(b);
                elementId.append(e);
                velocity.append(toFoam(w.velocityAt(b, p)));
            }
        }
    }
    const label nElements = centres.size();

    // Verts: the centres; Polys (2D): the rims
    labelList vertOffsets(nElements);
    labelList polyConnectivity(nElements*nSegments);
    labelList polyOffsets(nSegments > 0 ? nElements : 0);
    forAll(centres, i)
    {
        vertOffsets[i] = i + 1;
        for (label k = 0; k < nSegments; ++k)
        {
            polyConnectivity[i*nSegments + k] = centres[i] + k + 1;
        }
        if (nSegments > 0)
        {
            polyOffsets[i] = (i + 1)*nSegments;
        }
    }

    const word name("blocks_" + Foam::name(timeIndex) + ".vtp");

    {
        std::ofstream os(dir_/name);
        vtk::float64AsciiFormatter format(os);

        format.xmlHeader().beginVTKFile<vtk::fileTag::POLY_DATA>();

        format.beginFieldData();
        writeDataArray<scalar, 1, 1>
        (
            format, "TimeValue", scalarList(1, time)
        );
        format.endFieldData();

        format.tag
        (
            vtk::fileTag::PIECE,
            vtk::fileAttr::NUMBER_OF_POINTS, points.size(),
            vtk::fileAttr::NUMBER_OF_VERTS, nElements,
            vtk::fileAttr::NUMBER_OF_LINES, 0,
            vtk::fileAttr::NUMBER_OF_POLYS, polyOffsets.size()
        );

        format.openTag
        (
            vtk::fileTag::POINT_DATA,
            "Scalars", "radius",
            "Vectors", "velocity"
        ).closeTag();
        writeDataArray(format, "radius", radius);
        writeLabelArray(format, "blockId", blockId);
        writeLabelArray(format, "elementId", elementId);
        writeDataArray<vector, 3>(format, "velocity", velocity);
        format.endPointData();

        format.tag(vtk::fileTag::POINTS);
        writeDataArray<vector, 3>
        (
            format,
            vtk::dataArrayAttrNames[vtk::dataArrayAttr::POINTS],
            points
        );
        format.endTag(vtk::fileTag::POINTS);

        writeCells(format, vtk::fileTag::VERTS, centres, vertOffsets);
        if (nSegments > 0)
        {
            writeCells
            (
                format, vtk::fileTag::POLYS, polyConnectivity, polyOffsets
            );
        }

        format.endPiece();
        format.endTag(vtk::fileTag::POLY_DATA).endVTKFile();
    }

    // Replace the entries at or after this time (rewrite after a restart)
    series_->removeNewer(time);
    series_->append(time, name);
    writeSeries();
}


// ************************************************************************* //
