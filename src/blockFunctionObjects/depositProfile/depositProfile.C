/*---------------------------------------------------------------------------*\
  blockSettling project: library blockFunctionObjects
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "depositProfile.H"
#include "addToRunTimeSelectionTable.H"
#include "OFstream.H"
#include "HashSet.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(depositProfile, 0);
    addToRunTimeSelectionTable(functionObject, depositProfile, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::depositProfile::writeFileHeader(Ostream& os)
{
    writeHeader(os, "Deposit (mound) of the blocks at rest");
    writeHeader
    (
        os,
        "at rest: |v| + |omega| R_block < restSpeed; s along the bed, H above"
        " it; angles = atan(|slope|) of line fits of the flanks [deg], -1: n/a"
    );
    writeHeaderValue(os, "restSpeed", restSpeed_);
    writeHeaderValue(os, "bedPoint", bedPoint_);
    writeHeaderValue(os, "up", up_);
    writeHeaderValue(os, "direction", direction_);
    writeHeaderValue(os, "fitLow", fitLow_);
    writeHeaderValue(os, "fitHigh", fitHigh_);
    if (withScales_)
    {
        scales_.writeHeader(*this, os);
    }
    writeCommented(os, "Time");
    for
    (
        const word& c
      : wordList
        ({
            "nBlocks", "nAtRest", "nInMound", "peakHeight", "peakPosition",
            "footprintLeft", "footprintRight", "width",
            "leftAngle", "rightAngle", "reposeAngle"
        })
    )
    {
        writeTabbed(os, c);
    }
    os  << endl;
    writtenHeader_ = true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::depositProfile::depositProfile
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    dict_(dict),
    restSpeed_(0),
    bedPoint_(Zero),
    upGiven_(false),
    up_(0, 1, 0),
    direction_(1, 0, 0),
    resolution_(-1),
    gap_(-1),
    fitLow_(0.2),
    fitHigh_(0.8),
    withScales_(false),
    scales_(),
    scalesSet_(false)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::depositProfile::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);
    dict_ = dict;

    restSpeed_ = dict.get<scalar>("restSpeed");
    if (!(restSpeed_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry restSpeed: must be > 0, got " << restSpeed_
            << exit(FatalIOError);
    }
    bedPoint_ = dict.getOrDefault<point>("bedPoint", point::zero);
    upGiven_ = dict.readIfPresent("up", up_);
    direction_ = dict.getOrDefault<vector>("direction", vector(1, 0, 0));
    resolution_ = dict.getOrDefault<scalar>("resolution", -1);
    gap_ = dict.getOrDefault<scalar>("gap", -1);
    if (dict.found("resolution") && !(resolution_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry resolution: must be > 0, got " << resolution_
            << exit(FatalIOError);
    }
    const Pair<scalar> fr
    (
        dict.getOrDefault<Pair<scalar>>("fitRange", Pair<scalar>(0.2, 0.8))
    );
    fitLow_ = fr.first();
    fitHigh_ = fr.second();
    if (!(fitLow_ >= 0 && fitHigh_ <= 1 && fitHigh_ > fitLow_))
    {
        FatalIOErrorInFunction(dict)
            << "Entry fitRange: need 0 <= low < high <= 1, got " << fr
            << exit(FatalIOError);
    }

    withScales_ = dict.getOrDefault<bool>("scales", true);
    if (withScales_)
    {
        scales_.read(dict);
    }
    scalesSet_ = false;
    return true;
}


bool Foam::functionObjects::depositProfile::execute()
{
    return true;
}


bool Foam::functionObjects::depositProfile::write()
{
    const blockSystem& bs = blockScales::lookupBlocks(mesh_, name(), dict_);
    const clumpDEM::world& w = bs.world();

    if (!scalesSet_)
    {
        if (withScales_)
        {
            scales_.update(mesh_, bs, dict_);
        }
        if (!upGiven_)
        {
            up_ = -blockScales::gravity(mesh_);
        }
        if (mag(up_) < VSMALL)
        {
            FatalIOErrorInFunction(dict_)
                << "Entry up: zero vector (or g = 0 without up)"
                << exit(FatalIOError);
        }
        up_ /= mag(up_);
        direction_ -= (direction_ & up_)*up_;
        if (mag(direction_) < VSMALL)
        {
            FatalIOErrorInFunction(dict_)
                << "Entry direction: parallel to up " << up_
                << exit(FatalIOError);
        }
        direction_ /= mag(direction_);
        scalesSet_ = true;
    }

    // Circles of the elements of the blocks at rest (and in 3D the spheres
    // of the height map, t across the bed)
    const bool threeD = mesh_.nSolutionD() == 3;
    const vector across(direction_ ^ up_);
    std::vector<depositGeometry::sphere> spheres;
    std::vector<depositGeometry::circle> circles;
    std::vector<label> circleBlock;
    label nAtRest = 0;
    scalar rMin = GREAT;
    for (label b = 0; b < w.nBlocks(); ++b)
    {
        const clumpDEM::world::block& blk = w.blockAt(b);
        const clumpDEM::shape& s = w.shapeOf(b);
        const scalar speed =
            blk.v.norm() + blk.omega.norm()*blockScales::extent(s);
        // Not yet released (held until releaseTime): not part of the deposit
        if (blk.held() || !(speed < restSpeed_))
        {
            continue;
        }
        ++nAtRest;
        const auto& els = s.elements();
        for (size_t e = 0; e < els.size(); ++e)
        {
            const clumpDEM::vector c = w.elementCentre(b, label(e));
            const vector d(c.x() - bedPoint_.x(), c.y() - bedPoint_.y(),
                           c.z() - bedPoint_.z());
            circles.push_back({d & direction_, d & up_, els[e].radius});
            if (threeD)
            {
                spheres.push_back
                ({
                    d & direction_, d & across, d & up_, els[e].radius
                });
            }
            circleBlock.push_back(b);
            rMin = min(rMin, scalar(els[e].radius));
        }
    }

    const scalar ds = (resolution_ > 0 ? resolution_ : 0.25*rMin);
    const scalar gap = (gap_ >= 0 ? gap_ : ds);

    depositGeometry::profile prof;
    const depositGeometry::moundShape m =
        circles.empty()
      ? depositGeometry::moundShape()
      : depositGeometry::measure(circles, ds, gap, fitLow_, fitHigh_, prof);

    // Blocks with an element in the footprint
    labelHashSet inMound;
    for (size_t i = 0; i < circles.size(); ++i)
    {
        if
        (
            m.nCircles > 0
         && circles[i].s >= m.footprintLeft
         && circles[i].s <= m.footprintRight
        )
        {
            inMound.insert(circleBlock[i]);
        }
    }

    if (!writeToFile())
    {
        return true;
    }

    if (!writtenHeader_)
    {
        writeFileHeader(file());
    }
    OFstream& os = file();
    writeCurrentTime(os);
    for
    (
        const scalar x
      : scalarList
        ({
            scalar(w.nBlocks()), scalar(nAtRest), scalar(inMound.size()),
            m.peakHeight, m.peakPosition, m.footprintLeft, m.footprintRight,
            m.width, m.left.angleDeg, m.right.angleDeg, m.reposeAngleDeg
        })
    )
    {
        os  << tab << setw(charWidth()) << x;
    }
    os  << endl;

    if (mesh_.time().writeTime() || functionObject::postProcess)
    {
        const fileName dir(baseTimeDir());
        mkDir(dir);
        OFstream pf(dir/"profile.dat");
        const scalar L = (withScales_ ? scales_.L() : 1);
        writeHeader(pf, "Deposit envelope of the blocks at rest");
        writeHeaderValue(pf, "L", L);
        writeCommented(pf, "s");
        writeTabbed(pf, "H");
        writeTabbed(pf, "sStar");
        writeTabbed(pf, "HStar");
        pf  << nl;
        for (size_t k = 0; k < prof.s.size(); ++k)
        {
            pf  << prof.s[k] << tab << prof.H[k] << tab
                << prof.s[k]/L << tab << prof.H[k]/L << nl;
        }
        if (threeD)
        {
            writeHeightMap(dir, depositGeometry::mapHeights(spheres, ds));
        }
    }

    Log << type() << " " << name() << " write: " << nAtRest << " of "
        << w.nBlocks() << " blocks at rest; peak " << m.peakHeight
        << ", width " << m.width << ", repose angle " << m.reposeAngleDeg
        << endl;

    return true;
}


void Foam::functionObjects::depositProfile::writeHeightMap
(
    const fileName& dir,
    const depositGeometry::heightMap& m
)
{
    OFstream mf(dir/"heightMap.dat");
    writeHeader(mf, "Height map of the blocks at rest (cells with H > 0)");
    writeHeaderValue(mf, "ds", m.ds);
    writeHeaderValue(mf, "area", m.area);
    writeHeaderValue(mf, "peakHeight", m.peakHeight);
    writeHeaderValue(mf, "peakS", m.peakS);
    writeHeaderValue(mf, "peakT", m.peakT);
    writeCommented(mf, "s");
    writeTabbed(mf, "t");
    writeTabbed(mf, "H");
    mf  << nl;
    for (int k = 0; k < m.ns; ++k)
    {
        for (int l = 0; l < m.nt; ++l)
        {
            if (m.at(k, l) > 0)
            {
                mf  << m.s(k) << tab << m.t(l) << tab << m.at(k, l) << nl;
            }
        }
    }

    // The section across the bed through the highest point
    OFstream cf(dir/"crossSection.dat");
    writeHeader(cf, "Section of the height map across the bed at its peak");
    writeHeaderValue(cf, "s", m.peakS);
    writeCommented(cf, "t");
    writeTabbed(cf, "H");
    cf  << nl;
    const int kPeak =
        m.ns > 0 ? min(m.ns - 1, max(0, int((m.peakS - m.sMin)/m.ds))) : -1;
    for (int l = 0; kPeak >= 0 && l < m.nt; ++l)
    {
        cf  << m.t(l) << tab << m.at(kPeak, l) << nl;
    }
    Log << type() << " " << name() << " height map: area " << m.area
        << ", peak " << m.peakHeight << " at (s t) = (" << m.peakS << " "
        << m.peakT << ")" << endl;
}


// ************************************************************************* //
