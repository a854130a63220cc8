/*---------------------------------------------------------------------------*\
  blockSettling: OpenFOAM layer of the clumpDEM core
\*---------------------------------------------------------------------------*/

#include "blockVTKWriter.H"
#include "OSspecific.H"
#include "Pstream.H"
#include "mathematicalConstants.H"

#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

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
    if (!Pstream::master())
    {
        return;
    }

    // Keep earlier entries of an existing series (restart).  The file is
    // the one this class writes: one entry per line,
    //     { "name" : "blocks_10.vtp", "time" : 0.1 },
    std::ifstream is(dir_/"blocks.vtp.series");
    std::string line;
    while (std::getline(is, line))
    {
        const auto n0 = line.find("\"name\"");
        const auto t0 = line.find("\"time\"");
        if (n0 == std::string::npos || t0 == std::string::npos)
        {
            continue;
        }
        const auto q1 = line.find('"', line.find(':', n0) + 1);
        const auto q2 = line.find('"', q1 + 1);
        const double t = std::stod(line.substr(line.find(':', t0) + 1));
        if (t < startTime)
        {
            series_.emplace_back(line.substr(q1 + 1, q2 - q1 - 1), t);
        }
    }
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::blockVTKWriter::writeSeries() const
{
    std::ofstream os(dir_/"blocks.vtp.series");
    os << std::setprecision(std::numeric_limits<double>::max_digits10);
    os << "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
    for (size_t i = 0; i < series_.size(); ++i)
    {
        os  << "    { \"name\" : \"" << series_[i].first << "\", \"time\" : "
            << series_[i].second << " }"
            << (i + 1 < series_.size() ? "," : "") << '\n';
    }
    os << "  ]\n}\n";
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

    const label nSeg = (nDim == 2 ? circleSegments_ : 0);

    // Points: every element centre, then (2D) its rim points
    std::vector<clumpDEM::vector> pts;
    std::vector<double> radius;
    std::vector<int> blockId, elementId;
    std::vector<clumpDEM::vector> vel;
    std::vector<label> polyStart;

    for (int b = 0; b < w.nBlocks(); ++b)
    {
        const std::vector<clumpDEM::element>& els = w.shapeOf(b).elements();
        for (int e = 0; e < static_cast<int>(els.size()); ++e)
        {
            const clumpDEM::vector c = w.elementCentre(b, e);
            const label start = pts.size();
            for (label k = -1; k < nSeg; ++k)
            {
                clumpDEM::vector p = c;
                if (k >= 0)
                {
                    const double a = constant::mathematical::twoPi*k/nSeg;
                    p += els[e].radius*clumpDEM::vector(cos(a), sin(a), 0);
                }
                pts.push_back(p);
                radius.push_back(els[e].radius);
                blockId.push_back(b);
                elementId.push_back(e);
                vel.push_back(w.velocityAt(b, p));
            }
            polyStart.push_back(start);
        }
    }
    const label nEl = polyStart.size();

    std::ostringstream name;
    name << "blocks_" << timeIndex << ".vtp";

    std::ofstream os(dir_/name.str());
    os << std::setprecision(std::numeric_limits<double>::max_digits10);
    os  << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PolyData\" version=\"1.0\""
        << " byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
        << "<PolyData>\n"
        << "<FieldData>\n"
        << "<DataArray type=\"Float64\" Name=\"TimeValue\""
        << " NumberOfTuples=\"1\" format=\"ascii\">" << time
        << "</DataArray>\n"
        << "</FieldData>\n"
        << "<Piece NumberOfPoints=\"" << pts.size() << "\" NumberOfVerts=\""
        << nEl << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\""
        << " NumberOfPolys=\"" << (nSeg > 0 ? nEl : 0) << "\">\n";

    os  << "<PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
    os  << "<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
    for (const double r : radius) os << r << '\n';
    os  << "</DataArray>\n";
    os  << "<DataArray type=\"Int32\" Name=\"blockId\" format=\"ascii\">\n";
    for (const int i : blockId) os << i << '\n';
    os  << "</DataArray>\n";
    os  << "<DataArray type=\"Int32\" Name=\"elementId\" format=\"ascii\">\n";
    for (const int i : elementId) os << i << '\n';
    os  << "</DataArray>\n";
    os  << "<DataArray type=\"Float64\" Name=\"velocity\""
        << " NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const clumpDEM::vector& u : vel)
    {
        os << u.x() << ' ' << u.y() << ' ' << u.z() << '\n';
    }
    os  << "</DataArray>\n</PointData>\n";

    os  << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\""
        << " format=\"ascii\">\n";
    for (const clumpDEM::vector& p : pts)
    {
        os << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
    os  << "</DataArray>\n</Points>\n";

    // Vertices: the centres
    os  << "<Verts>\n<DataArray type=\"Int64\" Name=\"connectivity\""
        << " format=\"ascii\">\n";
    for (const label s : polyStart) os << s << '\n';
    os  << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\""
        << " format=\"ascii\">\n";
    for (label i = 1; i <= nEl; ++i) os << i << '\n';
    os  << "</DataArray>\n</Verts>\n";

    // Polygons: the rims (2D)
    if (nSeg > 0)
    {
        os  << "<Polys>\n<DataArray type=\"Int64\" Name=\"connectivity\""
            << " format=\"ascii\">\n";
        for (const label s : polyStart)
        {
            for (label k = 1; k <= nSeg; ++k) os << s + k << ' ';
            os << '\n';
        }
        os  << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\""
            << " format=\"ascii\">\n";
        for (label i = 1; i <= nEl; ++i) os << i*nSeg << '\n';
        os  << "</DataArray>\n</Polys>\n";
    }

    os  << "</Piece>\n</PolyData>\n</VTKFile>\n";

    // Replace an entry of the same time (rewrite after a restart)
    while (!series_.empty() && series_.back().second >= time)
    {
        series_.pop_back();
    }
    series_.emplace_back(name.str(), time);
    writeSeries();
}


// ************************************************************************* //
