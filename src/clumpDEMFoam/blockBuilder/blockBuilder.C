/*---------------------------------------------------------------------------*\
  blockSettling: OpenFOAM layer of the clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "blockBuilder.H"
#include "polyMesh.H"
#include "clumpDEMFoamTools.H"
#include "Random.H"
#include "unitConversion.H"
#include "FixedList.H"
#include "Pstream.H"
#include "surfaceFill.H"
#include "OSspecific.H"

#include <algorithm>
#include <sstream>
#include <fstream>
#include <iomanip>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

std::string str(const clumpDEM::vector& v)
{
    std::ostringstream os;
    os << '(' << v.x() << ' ' << v.y() << ' ' << v.z() << ')';
    return os.str();
}


// A scalar entry that must be > 0, checked before any work
scalar positiveEntry(const dictionary& d, const word& key)
{
    const scalar v = d.get<scalar>(key);
    if (!(v > 0))
    {
        FatalIOErrorInFunction(d)
            << "entry " << key << " = " << v << " must be > 0"
            << exit(FatalIOError);
    }
    return v;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::blockBuilder::blockBuilder
(
    const dictionary& dict,
    label nDim,
    scalar depth,
    scalar midPlaneZ
)
:
    dict_(dict),
    nDim_(nDim),
    depth_(depth),
    midPlaneZ_(midPlaneZ),
    overlapTolerance_
    (
        requiredDict(dict, "dem").getOrDefault<scalar>
        (
            "overlapTolerance",
            clumpDEM::settings().overlapTolerance
        )
    )
{}


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

clumpDEM::settings Foam::blockBuilder::readSettings
(
    const dictionary& dict,
    label nDim,
    scalar depth,
    const vector& g
)
{
    const dictionary& d = requiredDict(dict, "dem");

    clumpDEM::settings s;
    s.nDim = nDim;
    s.depth = depth;
    s.gravity = toDEM(g);
    s.contactModel = d.get<word>("contactModel");
    // 3D: the speed the linear spring is matched to Hertz at; 2D contacts
    // are the line contact, which needs none
    if (nDim == 3)
    {
        if (d.found("referenceVelocity"))
        {
            s.referenceVelocity = positiveEntry(d, "referenceVelocity");
        }
    }
    else if (d.found("referenceVelocity"))
    {
        IOWarningInFunction(d)
            << "referenceVelocity has no effect in 2D (the line contact of"
            << " discs is linear: no matching speed); ignored" << endl;
    }
    s.youngsModulusScale = positiveEntry(d, "youngsModulusScale");
    s.stepFraction = positiveEntry(d, "stepFraction");
    s.fixedStep = d.getOrDefault<scalar>("fixedStep", 0);
    s.overlapTolerance =
        d.getOrDefault<scalar>("overlapTolerance", s.overlapTolerance);
    s.contactMargin = d.getOrDefault<scalar>("contactMargin", s.contactMargin);
    s.sleepVelocity = d.getOrDefault<scalar>("sleepVelocity", s.sleepVelocity);
    s.sleepSteps = d.getOrDefault<label>("sleepSteps", s.sleepSteps);
    s.wakeForce = d.getOrDefault<scalar>("wakeForce", s.wakeForce);

    const std::vector<std::string> models(clumpDEM::contactModel::names());
    if (std::find(models.begin(), models.end(), s.contactModel) == models.end())
    {
        std::string valid;
        for (const std::string& m : models)
        {
            valid += ' ' + m;
        }
        FatalIOErrorInFunction(d)
            << "unknown contactModel " << s.contactModel << "; valid:"
            << valid.c_str() << exit(FatalIOError);
    }
    if (s.youngsModulusScale > 1 || s.fixedStep < 0)
    {
        FatalIOErrorInFunction(d)
            << "youngsModulusScale " << s.youngsModulusScale
            << " must be in (0, 1], fixedStep " << s.fixedStep
            << " must be >= 0" << exit(FatalIOError);
    }
    callDEM(d, "dem", [&]{ s.validate(); });
    return s;
}


std::vector<clumpDEM::wall> Foam::blockBuilder::readWalls() const
{
    std::vector<clumpDEM::wall> walls;
    const dictionary* wallsDict = optionalDict(dict_, "walls");
    if (!wallsDict)
    {
        return walls;
    }
    for (const entry& e : *wallsDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(*wallsDict)
                << "walls: entry " << e.keyword()
                << " is not a dictionary { point (..); normal (..); }"
                << exit(FatalIOError);
        }
        const dictionary& d = e.dict();
        const vector p = d.get<vector>("point");
        const vector n = d.get<vector>("normal");
        if (mag(n) < VSMALL)
        {
            FatalIOErrorInFunction(d)
                << "wall " << e.keyword() << ": normal is zero"
                << exit(FatalIOError);
        }
        clumpDEM::wall wl;
        wl.name = e.keyword();
        wl.point = toDEM(p);
        wl.normal = toDEM(n/mag(n));
        wl.materialI =
            d.found("material") ? lookupIndex(d, "material", materialIndex_) : -1;
        walls.push_back(wl);
    }
    return walls;
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::blockBuilder::addMaterials(clumpDEM::world& w)
{
    const dictionary& mats = requiredDict(dict_, "materials");
    for (const entry& e : mats)
    {
        const dictionary& d = requiredDict(mats, e.keyword());
        clumpDEM::material m;
        m.name = e.keyword();
        m.density = d.get<scalar>("density");
        m.youngsModulus = d.get<scalar>("youngsModulus");
        m.poissonRatio = d.get<scalar>("poissonRatio");
        m.friction = d.get<scalar>("friction");
        m.restitution = d.get<scalar>("restitution");

        materialIndex_.insert
        (
            e.keyword(),
            callDEM
            (
                d, "material " + m.name,
                [&]{ return w.addMaterial(m); }
            )
        );
    }
    if (materialIndex_.empty())
    {
        FatalIOErrorInFunction(mats)
            << "no materials given" << exit(FatalIOError);
    }
}


clumpDEM::shape Foam::blockBuilder::readSurfaceShape(const dictionary& d)
{
    const std::string name = d.dictName();
    if (nDim_ != 3)
    {
        FatalIOErrorInFunction(d)
            << "shape " << name.c_str() << ": type stl fills a surface with"
            << " spheres, for 3D cases; this case is 2D"
            << exit(FatalIOError);
    }
    const fileName given(d.get<fileName>("file"));
    fileName file(given);
    file.expand();
    if (!file.isAbsolute())
    {
        file = fileName(getEnv("FOAM_CASE"))/file;
    }
    if (!isFile(file))
    {
        FatalIOErrorInFunction(d)
            << "shape " << name.c_str() << ": file " << given
            << " not found (" << file << ")" << exit(FatalIOError);
    }
    const scalar spacing = positiveEntry(d, "spacing");
    const scalar maxRadius =
        d.found("maxRadius") ? positiveEntry(d, "maxRadius") : 0;
    const scalar scale = d.found("scale") ? positiveEntry(d, "scale") : 1;

    triSurface surf(file);
    if (scale != 1)
    {
        surf.scalePoints(scale);
    }
    const surfaceFill fill
    (
        surf, spacing, maxRadius,
        d.name() + " (shape " + name + ", file " + given + ")"
    );

    clumpDEM::shape sh = callDEM
    (
        d, "shape " + name,
        [&]{ return clumpDEM::shape(name, fill.elements(), nDim_, depth_); }
    );

    std::ostringstream src;
    src << "stl " << given.c_str() << ", spacing " << spacing;
    if (maxRadius > 0) src << ", maxRadius " << maxRadius;
    if (scale != 1) src << ", scale " << scale;
    shapeSource_.push_back(src.str());
    surfaceVolume_.push_back(fill.surfaceVolume());

    Info<< "blockBuilder: shape " << name.c_str() << ": "
        << sh.elements().size() << " spheres from " << given
        << " (lattice " << spacing << ", " << fill.nLattice()
        << " points): union volume " << sh.volume() << ", surface volume "
        << fill.surfaceVolume() << " ("
        << 100*(sh.volume()/fill.surfaceVolume() - 1) << " %)" << endl;
    return sh;
}


clumpDEM::shape Foam::blockBuilder::readShape(const dictionary& d)
{
    const std::string name = d.dictName();
    const word type = d.get<word>("type");

    if (type == "stl")
    {
        return readSurfaceShape(d);
    }

    // The report's source line of the other types
    {
        std::ostringstream src;
        src << type.c_str();
        for (const char* key : {"nElements", "radius", "spacing", "seed"})
        {
            if (d.found(key))
            {
                src << ", " << key << ' ' << d.get<scalar>(key);
            }
        }
        shapeSource_.push_back(src.str());
        surfaceVolume_.push_back(-1);
    }

    if (type == "elements")
    {
        const List<FixedList<scalar, 4>> list =
            d.get<List<FixedList<scalar, 4>>>("elements");

        if (list.empty())
        {
            FatalIOErrorInFunction(d)
                << "shape " << name.c_str() << " has no elements (entry elements is empty)"
                << exit(FatalIOError);
        }
        std::vector<clumpDEM::element> elements;
        for (const FixedList<scalar, 4>& e : list)
        {
            if (nDim_ == 2 && e[2] != 0)
            {
                FatalIOErrorInFunction(d)
                    << "shape " << name.c_str() << ", elements: ("
                    << e[0] << ' '
                    << e[1] << ' ' << e[2] << ' ' << e[3] << ") has z offset "
                    << e[2] << " in a 2D case (must be 0)"
                    << exit(FatalIOError);
            }
            elements.push_back
            (
                clumpDEM::element{clumpDEM::vector(e[0], e[1], e[2]), e[3]}
            );
        }
        return callDEM
        (
            d, "shape " + name + ", elements",
            [&]{ return clumpDEM::shape(name, elements, nDim_, depth_); }
        );
    }

    // A named kind of the core's table (clumpDEM::shape::kinds());
    // spacing: if given > 0; default (0 to the core): 2 radius
    const clumpDEM::shapeKind* kind = clumpDEM::shape::findKind(type);
    if (!kind)
    {
        FatalIOErrorInFunction(d)
            << "shape " << name.c_str() << ": unknown type " << type
            << "; known shapes: " << clumpDEM::shape::kindNames().c_str()
            << " elements stl" << exit(FatalIOError);
    }

    const scalar radius = d.get<scalar>("radius");
    const scalar spacing = d.found("spacing") ? positiveEntry(d, "spacing") : 0;
    label nElements = 0;
    if (kind->counted)
    {
        nElements = d.get<label>("nElements");
        if (nElements < 1)
        {
            FatalIOErrorInFunction(d)
                << "shape " << name.c_str() << ": nElements " << nElements
                << " must be >= 1 (a block with no elements)"
                << exit(FatalIOError);
        }
    }
    label seed = 1;
    if (kind->seeded)
    {
        seed = d.getOrDefault<label>("seed", 1);
        if (seed < 0)
        {
            FatalIOErrorInFunction(d)
                << "shape " << name.c_str() << ": seed " << seed
                << " must be >= 0" << exit(FatalIOError);
        }
    }
    return callDEM
    (
        d, "shape " + name,
        [&]
        {
            return clumpDEM::shape::named
            (
                type, radius, spacing, nElements, name, nDim_, depth_,
                static_cast<unsigned long>(seed)
            );
        }
    );
}


void Foam::blockBuilder::addShapes(clumpDEM::world& w)
{
    const dictionary& shapesDict = requiredDict(dict_, "shapes");
    for (const entry& e : shapesDict)
    {
        const dictionary& d = requiredDict(shapesDict, e.keyword());
        shapeList_.push_back(readShape(d));
        const clumpDEM::shape& s = shapeList_.back();
        shapeIndex_.insert
        (
            e.keyword(),
            callDEM(d, "shape " + s.name(), [&]{ return w.addShape(s); })
        );
    }
    if (shapeIndex_.empty())
    {
        FatalIOErrorInFunction(shapesDict)
            << "no shapes given" << exit(FatalIOError);
    }
}


Foam::label Foam::blockBuilder::lookupIndex
(
    const dictionary& d,
    const word& key,
    const HashTable<label>& table
) const
{
    const word name = d.get<word>(key);
    const auto iter = table.cfind(name);
    if (!iter.found())
    {
        FatalIOErrorInFunction(d)
            << "unknown " << key << " " << name << "; known: "
            << table.sortedToc() << exit(FatalIOError);
    }
    return *iter;
}


clumpDEM::quaternion Foam::blockBuilder::readOrientation
(
    const dictionary& d
) const
{
    const word qKey(d.found("orientation") ? "orientation" : "quaternion");
    if (d.found(qKey))
    {
        const FixedList<scalar, 4> c = d.get<FixedList<scalar, 4>>(qKey);
        clumpDEM::quaternion q(c[0], c[1], c[2], c[3]);
        if (q.norm() < VSMALL)
        {
            FatalIOErrorInFunction(d)
                << "quaternion is zero" << exit(FatalIOError);
        }
        q.normalize();
        if (nDim_ == 2 && (mag(q.x()) > SMALL || mag(q.y()) > SMALL))
        {
            FatalIOErrorInFunction(d)
                << "2D case: the quaternion must rotate about z only"
                << exit(FatalIOError);
        }
        return q;
    }

    const scalar angle = degToRad(d.getOrDefault<scalar>("angle", 0));
    const vector axis = d.getOrDefault<vector>("axis", vector(0, 0, 1));
    if (mag(axis) < VSMALL)
    {
        FatalIOErrorInFunction(d)
            << "axis is zero" << exit(FatalIOError);
    }
    if (nDim_ == 2 && (mag(axis.x()) > SMALL || mag(axis.y()) > SMALL))
    {
        FatalIOErrorInFunction(d)
            << "2D case: the rotation axis must be z, not " << axis
            << exit(FatalIOError);
    }
    return clumpDEM::quaternion
    (
        Eigen::AngleAxisd(angle, toDEM(axis/mag(axis)))
    );
}


std::string Foam::blockBuilder::placementError
(
    const clumpDEM::world& w,
    const clumpDEM::shape& s,
    const clumpDEM::vector& x,
    const clumpDEM::quaternion& q,
    const polyMesh* mesh,
    const scalar tolerance,
    const scalar gap
) const
{
    const std::vector<clumpDEM::element>& els = s.elements();
    std::vector<clumpDEM::vector> centres;
    for (const clumpDEM::element& el : els)
    {
        centres.push_back(x + q*el.offset);
    }

    std::ostringstream msg;

    for (size_t i = 0; i < els.size(); ++i)
    {
        // Inside the mesh (periodic: the image in the slab of the planes)
        if (mesh)
        {
            clumpDEM::vector c = centres[i];
            for (const clumpDEM::world::periodicity& p : w.periodic())
            {
                const double sp =
                    (c - p.origin).dot(p.translation)
                   /p.translation.squaredNorm();
                c -= std::floor(sp)*p.translation;
            }
            label celli = mesh->findCell(toFoam(c));
            reduce(celli, maxOp<label>());
            if (celli < 0)
            {
                msg << "element " << i << " (centre " << str(centres[i])
                    << ") lies outside the mesh";
                return msg.str();
            }
        }

        // Inside the walls
        for (const clumpDEM::wall& wl : walls_)
        {
            double dist = wl.normal.dot(centres[i] - wl.point);
            if (!wl.polygon.empty())
            {
                // A face: the distance to its closest point; behind its
                // plane by more than the radius is the other side of a
                // non-convex surface
                dist = clumpDEM::wallFace(wl, nDim_).distance
                (
                    centres[i], els[i].radius
                );
                if (dist > 1e299) continue;
            }
            if (dist < els[i].radius*(1 - tolerance - 1e-12) + gap)
            {
                msg << "element " << i << " (centre " << str(centres[i])
                    << ", radius " << els[i].radius << ") is outside wall "
                    << wl.name << " (point " << str(wl.point) << ", normal "
                    << str(wl.normal) << "): distance " << dist
                    << " < radius" << (gap > 0 ? " + contactMargin" : "");
                return msg.str();
            }
        }
    }

    // No overlap with the blocks already placed
    for (int b = 0; b < w.nBlocks(); ++b)
    {
        const clumpDEM::shape& sb = w.shapeOf(b);
        const clumpDEM::vector& xb = w.blockAt(b).x;
        if
        (
            w.minimumImage(xb - x).norm()
         >= s.boundingRadius() + sb.boundingRadius() + gap
        )
        {
            continue;
        }
        for (size_t i = 0; i < els.size(); ++i)
        {
            for (int e = 0; e < static_cast<int>(sb.elements().size()); ++e)
            {
                const clumpDEM::vector cb = w.elementCentre(b, e);
                const double rb = sb.elements()[e].radius;
                const double rSum = els[i].radius + rb + gap;
                const double dist = w.minimumImage(cb - centres[i]).norm();
                if (dist < rSum - (tolerance*min(els[i].radius, rb) + 1e-12*rSum))
                {
                    msg << "it overlaps " << blockNames_[b] << ": its element "
                        << i << " (centre " << str(centres[i]) << ") and "
                        << "element " << e << " of " << blockNames_[b]
                        << " (centre " << str(cb) << ") are " << dist
                        << " apart, less than the sum of radii"
                        << (gap > 0 ? " + contactMargin " : " ") << rSum;
                    return msg.str();
                }
            }
        }
    }

    return std::string();
}


void Foam::blockBuilder::addBlocks
(
    clumpDEM::world& w,
    const polyMesh* mesh
)
{
    if (!dict_.found("blocks"))
    {
        return;
    }
    List<dictionary> blocks(dict_.get<List<dictionary>>("blocks"));
    forAll(blocks, bi)
    {
        // Errors of an entry name the block: <file>.blocks[bi]
        blocks[bi].name() = dict_.name() + ".blocks[" + Foam::name(bi) + "]";
    }

    // Read and check all entries first, then place the blocks
    struct blockEntry
    {
        label shapeI, materialI;
        clumpDEM::vector x, v, omega;
        clumpDEM::quaternion q;
        bool fixed;
        scalar releaseTime;
    };
    std::vector<blockEntry> entries;
    forAll(blocks, bi)
    {
        const dictionary& d = blocks[bi];
        blockEntry entry;
        entry.shapeI = lookupIndex(d, "shape", shapeIndex_);
        entry.materialI = lookupIndex(d, "material", materialIndex_);
        entry.x = toDEM(d.get<vector>("position"));
        entry.v = toDEM(d.getOrDefault<vector>("velocity", Zero));
        entry.omega = toDEM(d.getOrDefault<vector>("omega", Zero));
        entry.q = readOrientation(d);
        entry.fixed = d.getOrDefault<bool>("fixed", false);
        entry.releaseTime = d.getOrDefault<scalar>("releaseTime", 0);
        if (!(entry.releaseTime >= 0))
        {
            FatalIOErrorInFunction(d)
                << "blocks[" << bi << "]: releaseTime " << entry.releaseTime
                << " must be >= 0" << exit(FatalIOError);
        }
        if
        (
            entry.releaseTime > 0
         && (entry.fixed || entry.v.norm() > 0 || entry.omega.norm() > 0)
        )
        {
            FatalIOErrorInFunction(d)
                << "blocks[" << bi << "]: releaseTime " << entry.releaseTime
                << " holds the block at rest until then: it cannot be fixed"
                << " or have a velocity or omega" << exit(FatalIOError);
        }
        if (nDim_ == 2)
        {
            entry.x.z() = midPlaneZ_;
            entry.v.z() = 0;
            entry.omega.x() = 0;
            entry.omega.y() = 0;
        }
        entries.push_back(entry);
    }

    forAll(blocks, bi)
    {
        const blockEntry& entry = entries[bi];
        const std::string name = "blocks[" + std::to_string(bi) + "]";
        const std::string err =
            placementError
            (
                w, shapeList_[entry.shapeI], entry.x, entry.q, mesh, overlapTolerance_
            );
        if (!err.empty())
        {
            FatalIOErrorInFunction(dict_)
                << name.c_str() << " (shape " << blocks[bi].get<word>("shape")
                << ", position " << str(entry.x).c_str() << "): " << err.c_str()
                << exit(FatalIOError);
        }
        const int b = callDEM
        (
            blocks[bi], name,
            [&]
            {
                return w.addBlock
                (
                    entry.shapeI, entry.materialI, entry.x, entry.q, entry.v, entry.omega
                );
            }
        );
        w.blockAt(b).fixed = entry.fixed;
        if (entry.releaseTime > 0)
        {
            callDEM(blocks[bi], name, [&]{ w.holdUntil(b, entry.releaseTime); });
        }
        blockNames_.push_back(name);
    }
}


void Foam::blockBuilder::generate
(
    clumpDEM::world& w,
    const polyMesh* mesh
)
{
    const dictionary* generateDict = optionalDict(dict_, "generate");
    if (!generateDict)
    {
        return;
    }
    const dictionary& d = *generateDict;

    // One shape, or a list of shapes of which each block takes one at random
    labelList shapeIndices;
    if (d.found("shapes"))
    {
        const wordList names(d.get<wordList>("shapes"));
        if (names.empty())
        {
            FatalIOErrorInFunction(d)
                << "generate: the shapes list is empty" << exit(FatalIOError);
        }
        shapeIndices.setSize(names.size());
        forAll(names, i)
        {
            const auto iter = shapeIndex_.cfind(names[i]);
            if (!iter.found())
            {
                FatalIOErrorInFunction(d)
                    << "generate: unknown shape " << names[i] << " in shapes;"
                    << " known: " << shapeIndex_.sortedToc() << exit(FatalIOError);
            }
            shapeIndices[i] = *iter;
        }
    }
    else
    {
        if (!d.found("shape"))
        {
            FatalIOErrorInFunction(d)
                << "generate: neither shape (one shape) nor shapes (a list"
                << " of shapes) is given" << exit(FatalIOError);
        }
        shapeIndices = labelList(1, lookupIndex(d, "shape", shapeIndex_));
    }
    const label materialI = lookupIndex(d, "material", materialIndex_);
    const label number = d.get<label>("number");
    vector boxMin = d.get<vector>("boxMin");
    vector boxMax = d.get<vector>("boxMax");
    const label seed = d.getOrDefault<label>("seed", 1);
    const label maxAttempts =
        d.getOrDefault<label>("maxAttempts", 1000*max(number, label(1)));
    const vector v = d.getOrDefault<vector>("velocity", Zero);
    const scalar releaseInterval =
        d.getOrDefault<scalar>("releaseInterval", 0);
    if (!(releaseInterval >= 0) || (releaseInterval > 0 && mag(v) > 0))
    {
        FatalIOErrorInFunction(d)
            << "generate: releaseInterval " << releaseInterval
            << " must be >= 0, and 0 with a velocity (a held block is"
            << " released from rest)" << exit(FatalIOError);
    }
    const label firstBlock = w.nBlocks();

    // angle: the word random, or a number [deg] (read by readOrientation)
    bool randomAngle = false;
    if (d.found("angle"))
    {
        ITstream& is = d.lookup("angle");
        const token t(is);
        is.rewind();
        randomAngle = (t.isWord() && t.wordToken() == "random");
        if (t.isWord() && !randomAngle)
        {
            FatalIOErrorInFunction(d)
                << "generate: angle " << t.wordToken()
                << " is neither random nor a number [deg]"
                << exit(FatalIOError);
        }
    }
    clumpDEM::quaternion fixedOrientation = clumpDEM::quaternion::Identity();
    if (!randomAngle)
    {
        fixedOrientation = readOrientation(d);
    }

    if (nDim_ == 2)
    {
        boxMin.z() = midPlaneZ_;
        boxMax.z() = midPlaneZ_;
    }
    if (number < 1 || maxAttempts < 1)
    {
        FatalIOErrorInFunction(d)
            << "generate: number " << number << " and maxAttempts "
            << maxAttempts << " must be >= 1" << exit(FatalIOError);
    }
    for (direction c = 0; c < 3; ++c)
    {
        if (boxMin[c] > boxMax[c])
        {
            FatalIOErrorInFunction(d)
                << "generate: boxMin " << boxMin << " is not below boxMax "
                << boxMax << exit(FatalIOError);
        }
    }

    Random random(seed);
    label placed = 0;
    label attempt = 0;
    std::string lastError;
    while (placed < number && attempt < maxAttempts)
    {
        ++attempt;
        const label shapeI =
            shapeIndices.size() == 1
          ? shapeIndices[0]
          : shapeIndices[min(label(random.sample01<scalar>()*shapeIndices.size()), shapeIndices.size() - 1)];
        const clumpDEM::shape& s = shapeList_[shapeI];
        vector x;
        for (direction c = 0; c < 3; ++c)
        {
            x[c] =
                boxMin[c] + random.sample01<scalar>()*(boxMax[c] - boxMin[c]);
        }

        clumpDEM::quaternion q = fixedOrientation;
        if (randomAngle && nDim_ == 2)
        {
            const scalar a =
                constant::mathematical::twoPi*random.sample01<scalar>();
            q = clumpDEM::quaternion
            (
                Eigen::AngleAxisd(a, clumpDEM::vector::UnitZ())
            );
        }
        else if (randomAngle)
        {
            // Uniform random rotation (Shoemake 1992)
            const scalar u1 = random.sample01<scalar>();
            const scalar twoPi = constant::mathematical::twoPi;
            const scalar u2 = twoPi*random.sample01<scalar>();
            const scalar u3 = twoPi*random.sample01<scalar>();
            q = clumpDEM::quaternion
            (
                sqrt(u1)*cos(u3),
                sqrt(1 - u1)*sin(u2),
                sqrt(1 - u1)*cos(u2),
                sqrt(u1)*sin(u3)
            );
        }

        lastError = placementError
        (
            w, s, toDEM(x), q, mesh, 0, w.config().contactMargin
        );
        if (!lastError.empty())
        {
            continue;
        }

        const std::string name = "generate[" + std::to_string(placed) + "]";
        const clumpDEM::vector zero(clumpDEM::vector::Zero());
        clumpDEM::vector vel(toDEM(v));
        if (nDim_ == 2)
        {
            vel.z() = 0;
        }
        callDEM
        (
            d, name,
            [&]{ return w.addBlock(shapeI, materialI, toDEM(x), q, vel, zero); }
        );
        blockNames_.push_back(name);
        ++placed;
    }

    if (placed < number)
    {
        FatalIOErrorInFunction(d)
            << "generate: placed only " << placed << " of " << number
            << " blocks without overlap in " << attempt << " attempts"
            << " (maxAttempts " << maxAttempts << ") inside boxMin " << boxMin
            << " boxMax " << boxMax << "; last rejection: "
            << lastError.c_str() << exit(FatalIOError);
    }

    // Staged release, as through a barge's opening: the lowest block (along
    // gravity) first, then one every releaseInterval; the others are held
    // at rest where they were placed until their turn
    if (releaseInterval > 0)
    {
        const clumpDEM::vector down = w.config().gravity.normalized();
        std::vector<label> order(number);
        for (label i = 0; i < number; ++i)
        {
            order[i] = firstBlock + i;
        }
        std::stable_sort
        (
            order.begin(), order.end(),
            [&](label a, label b)
            {
                return w.blockAt(a).x.dot(down) > w.blockAt(b).x.dot(down);
            }
        );
        for (label k = 1; k < number; ++k)
        {
            const label b = order[k];
            callDEM
            (
                d, blockNames_[b],
                [&]{ w.holdUntil(b, k*releaseInterval); }
            );
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::blockBuilder::build
(
    clumpDEM::world& w,
    const std::vector<clumpDEM::wall>& meshWallList,
    const polyMesh* mesh
)
{
    addMaterials(w);
    addShapes(w);

    // Walls: the mesh's (optional material: meshWalls.material), then the
    // listed planes
    const dictionary* meshWallsPtr = optionalDict(dict_, "meshWalls");
    const dictionary& meshWallsDict =
        meshWallsPtr ? *meshWallsPtr : dictionary::null;
    const label meshWallMaterial =
    (
        meshWallsDict.found("material")
      ? lookupIndex(meshWallsDict, "material", materialIndex_)
      : -1
    );
    walls_ = meshWallList;
    for (clumpDEM::wall& wl : walls_)
    {
        wl.materialI = meshWallMaterial;
    }
    for (const clumpDEM::wall& wl : readWalls())
    {
        walls_.push_back(wl);
    }
    for (const clumpDEM::wall& wl : walls_)
    {
        callDEM(dict_, "wall " + wl.name, [&]{ w.addWall(wl); });
    }

    addBlocks(w, mesh);
    generate(w, mesh);

    if (w.nBlocks() == 0)
    {
        // An explicit empty list (blocks ();) is a flow without blocks, e.g.
        // to compare with pisoFoam; a dictionary with neither entry is an
        // input error (generate places at least one block or fails)
        if (!dict_.found("blocks"))
        {
            FatalIOErrorInFunction(dict_)
                << "no blocks: give a blocks list and/or a generate"
                << " dictionary (blocks (); for a run without blocks)"
                << exit(FatalIOError);
        }
        Info<< "blockBuilder: blocks () is empty: a flow without blocks"
            << endl;
    }

    callDEM(dict_, "check of the initial blocks", [&]{ w.check(); });
}


// ************************************************************************* //


std::vector<std::pair<std::string, std::string>>
Foam::blockBuilder::shapeReports(const clumpDEM::world& w) const
{
    std::vector<std::pair<std::string, std::string>> reports;

    for (size_t i = 0; i < shapeList_.size(); ++i)
    {
        const clumpDEM::shape& sh = shapeList_[i];
        std::ostringstream os;
        os << std::setprecision(10);
        const std::string vUnit = nDim_ == 2 ? "m3 (area x depth)" : "m3";
        os  << "# shape " << sh.name() << ": " << shapeSource_[i] << '\n'
            << "# nDim " << nDim_ << ", elements " << sh.elements().size()
            << '\n'
            << "# volume " << sh.volume() << ' ' << vUnit
            << " (the union of the elements, what the flow sees)\n";
        if (surfaceVolume_[i] > 0)
        {
            os  << "# surfaceVolume " << surfaceVolume_[i] << " m3 (union "
                << 100*(sh.volume()/surfaceVolume_[i] - 1) << " %)\n";
        }
        const clumpDEM::vector& c = sh.originalCentre();
        const clumpDEM::tensor& J = sh.inertiaPerDensity();
        os  << "# centre " << c.x() << ' ' << c.y() << ' ' << c.z()
            << " (of the union, in the given coordinates; the elements below"
            << " are about it)\n"
            << "# boundingRadius " << sh.boundingRadius() << " m\n"
            << "# inertiaPerDensity xx yy zz xy xz yz " << J(0, 0) << ' '
            << J(1, 1) << ' ' << J(2, 2) << ' ' << J(0, 1) << ' '
            << J(0, 2) << ' ' << J(1, 2) << " m5\n";

        // Mass and inertia with each material that blocks of it use
        std::vector<int> used;
        for (int b = 0; b < w.nBlocks(); ++b)
        {
            if (w.shapeOf(b).name() != sh.name()) continue;
            const int m = w.blockAt(b).materialI;
            if (std::find(used.begin(), used.end(), m) == used.end())
            {
                used.push_back(m);
                const clumpDEM::material& mat = w.materialOf(b);
                os  << "# material " << mat.name << " (density "
                    << mat.density << "): mass " << mat.density*sh.volume()
                    << " kg, inertia xx yy zz " << mat.density*J(0, 0)
                    << ' ' << mat.density*J(1, 1) << ' '
                    << mat.density*J(2, 2) << " kg m2\n";
            }
        }
        os << "# x y z radius\n";
        for (const clumpDEM::element& e : sh.elements())
        {
            os  << e.offset.x() << ' ' << e.offset.y() << ' ' << e.offset.z()
                << ' ' << e.radius << '\n';
        }
        reports.emplace_back(sh.name() + ".dat", os.str());
    }

    // Which shape and material each block is (the block index of the
    // tables, postProcessing/blocks/<t>/blockState.dat)
    std::ostringstream os;
    os << std::setprecision(10) << "# block shape material mass\n";
    for (int b = 0; b < w.nBlocks(); ++b)
    {
        os  << b << ' ' << w.shapeOf(b).name() << ' '
            << w.materialOf(b).name << ' ' << w.blockAt(b).mass << '\n';
    }
    reports.emplace_back("blocks.dat", os.str());
    return reports;
}


void Foam::blockBuilder::writeReports
(
    const std::vector<std::pair<std::string, std::string>>& reports,
    const fileName& dir
)
{
    if (!Pstream::master())
    {
        return;
    }
    mkDir(dir);
    for (const auto& r : reports)
    {
        std::ofstream os(dir/r.first);
        os << r.second;
    }
}
