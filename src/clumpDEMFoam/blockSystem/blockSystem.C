/*---------------------------------------------------------------------------*\
  blockSettling: OpenFOAM layer of the clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "blockSystem.H"
#include "blockBuilder.H"
#include "meshWalls.H"
#include "cyclicPolyPatch.H"
#include "processorCyclicPolyPatch.H"
#include "clumpDEMFoamTools.H"
#include "uniformDimensionedFields.H"
#include <ctime>
#include "Pstream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(blockSystem, 0);
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

// blockProperties vtk/circleSegments: 0 (no rim polygons) or at least 3
label readCircleSegments(const dictionary& dict)
{
    const dictionary* vtk = optionalDict(dict, "vtk");
    const label n = vtk ? vtk->getOrDefault<label>("circleSegments", 24) : 24;
    if (n != 0 && n < 3)
    {
        FatalIOErrorInFunction(*vtk)
            << "entry circleSegments = " << n << " must be 0 (no rim"
            << " polygons) or at least 3" << exit(FatalIOError);
    }
    return n;
}

} // End anonymous namespace


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::vector Foam::blockSystem::readGravity() const
{
    IOobject io
    (
        "g",
        mesh_.time().constant(),
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false           // not registered: the solver may have its own g
    );
    if (!io.typeHeaderOk<uniformDimensionedVectorField>(true))
    {
        FatalErrorInFunction
            << "constant/g is missing: the DEM needs the gravity vector"
            << " (file " << io.objectPath() << ")" << exit(FatalError);
    }
    return uniformDimensionedVectorField(io).value();
}


void Foam::blockSystem::setDimensions()
{
    const boundBox& bb = mesh_.bounds();

    if (mesh_.nSolutionD() == 3)
    {
        nDim_ = 3;
        depth_ = 1;
        zMid_ = 0;
        return;
    }

    if (mesh_.nSolutionD() != 2 || mesh_.solutionD()[vector::Z] != -1)
    {
        FatalErrorInFunction
            << "the DEM runs in 3D or in 2D with z as the empty direction;"
            << " this mesh has " << mesh_.nSolutionD()
            << " solution directions, solutionD " << mesh_.solutionD()
            << exit(FatalError);
    }

    // One cell thick in z: every point on the front or back plane
    const scalar zMin = bb.min().z();
    const scalar zMax = bb.max().z();
    const scalar tol = 1e-6*(zMax - zMin);
    label nOff = 0;
    for (const point& p : mesh_.points())
    {
        if (mag(p.z() - zMin) > tol && mag(p.z() - zMax) > tol)
        {
            ++nOff;
        }
    }
    reduce(nOff, sumOp<label>());
    if (nOff > 0)
    {
        FatalErrorInFunction
            << "2D case: the mesh must be one cell thick in z, but " << nOff
            << " points lie between z = " << zMin << " and z = " << zMax
            << exit(FatalError);
    }

    nDim_ = 2;
    depth_ = zMax - zMin;
    zMid_ = 0.5*(zMin + zMax);
}


Foam::fileName Foam::blockSystem::statePath(const word& timeName) const
{
    return mesh_.time().path()/timeName/"uniform"/"blockState";
}


bool Foam::blockSystem::readState()
{
    const fileName path(statePath(mesh_.time().timeName()));

    // The master reads, every processor gets the same text
    bool found = false;
    string text;
    if (Pstream::master())
    {
        std::ifstream is(path);
        if (is.good())
        {
            found = true;
            text.assign
            (
                std::istreambuf_iterator<char>(is),
                std::istreambuf_iterator<char>()
            );
        }
    }
    Pstream::scatter(found);
    if (!found)
    {
        // A time written by this solver has its blocks' state beside its
        // fields: without it the blocks would restart from blockProperties
        // under a flow that has moved on, and overwrite the later times
        const fileName timeDir(mesh_.time().path()/mesh_.time().timeName());
        bool written = false;
        if (Pstream::master())
        {
            written =
                isFile(timeDir/"alpha.solid") && isFile(timeDir/"uniform"/"time");
        }
        Pstream::scatter(written);
        if (written)
        {
            FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, path)
                << "the blocks' state of time " << mesh_.time().timeName()
                << " is missing: " << path << " is not there, but the time"
                << " was written by blockSettlingFoam (alpha.solid and"
                << " uniform/time are). Restart from a time that has its"
                << " uniform/blockState; to start the blocks from "
                << dict_.name() << " under these fields, remove this time's"
                << " alpha.solid" << exit(FatalIOError);
        }
        return false;
    }
    Pstream::scatter(text);

    std::istringstream is(text);
    try
    {
        world_->read(is);
    }
    catch (const std::exception& e)
    {
        FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, path)
            << "cannot restore the blocks from " << path << ": " << e.what()
            << " (a file cut short or changed: restart from an earlier"
            << " time; nothing has been written)" << exit(FatalIOError);
    }
    if (world_->nBlocks() != label(blockNames_.size()))
    {
        FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, path)
            << path << " holds " << world_->nBlocks() << " blocks but "
            << dict_.name() << " defines " << blockNames_.size()
            << exit(FatalIOError);
    }
    const scalar t = mesh_.time().value();
    if (mag(world_->time() - t) > 1e-9*max(mag(t), mesh_.time().deltaTValue()))
    {
        FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, path)
            << "the state in " << path << " is of time " << world_->time()
            << ", the run starts at " << t << " (a state copied from another"
            << " time?)" << exit(FatalIOError);
    }
    return true;
}


void Foam::blockSystem::addPeriodic()
{
    // Each pair of cyclic patches: the area-weighted centres of its two
    // sides (their faces, and those of the processorCyclic patches that a
    // decomposition made of them), summed over the processors
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    const label nP = patches.size();
    List<vector> areaCentre(nP, Zero);
    scalarList area(nP, Zero);
    forAll(patches, patchi)
    {
        const polyPatch& pp = patches[patchi];
        label cyclici = -1;
        if (isA<processorCyclicPolyPatch>(pp))
        {
            // The flow coupling corrects its contact body force on the
            // cyclic faces from the matching face of the other side
            FatalErrorInFunction
                << "patch " << pp.name() << ": a cyclic pair split across"
                << " processors; keep each pair on one processor"
                << " (decomposeParDict: preservePatches (<both patches>);)"
                << exit(FatalError);
        }
        else if (isA<cyclicPolyPatch>(pp))
        {
            cyclici = patchi;
        }
        if (cyclici < 0)
        {
            continue;
        }
        const scalarField a(mag(pp.faceAreas()));
        area[cyclici] += sum(a);
        areaCentre[cyclici] += sum(a*pp.faceCentres());
    }
    Pstream::listCombineGather(area, plusEqOp<scalar>());
    Pstream::listCombineScatter(area);
    Pstream::listCombineGather(areaCentre, plusEqOp<vector>());
    Pstream::listCombineScatter(areaCentre);

    forAll(patches, patchi)
    {
        if (!isA<cyclicPolyPatch>(patches[patchi]))
        {
            continue;
        }
        const cyclicPolyPatch& cp =
            refCast<const cyclicPolyPatch>(patches[patchi]);
        if (!cp.owner())
        {
            continue;
        }
        const label nbr = cp.neighbPatchID();
        if (!cp.parallel() || !(area[patchi] > 0) || !(area[nbr] > 0))
        {
            FatalErrorInFunction
                << "cyclic patches " << cp.name() << " and "
                << patches[nbr].name() << ": only translational cyclics"
                << " are periodic directions of the blocks (a rotational"
                << " one is not supported)" << exit(FatalError);
        }
        const vector o(areaCentre[patchi]/area[patchi]);
        const vector T(areaCentre[nbr]/area[nbr] - o);
        callDEM
        (
            dict_, "periodic patches " + cp.name() + " - " + patches[nbr].name(),
            [&]{ world_->addPeriodic({toDEM(o), toDEM(T)}); }
        );
        Info<< "blockSystem: periodic direction from cyclic patch "
            << cp.name() << " to " << patches[nbr].name() << ": translation "
            << T << endl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::blockSystem::blockSystem(const fvMesh& mesh)
:
    regIOobject
    (
        IOobject
        (
            "blockSystem",
            mesh.time().timeName(),
            "uniform",
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE,
            true
        )
    ),
    mesh_(mesh),
    dict_
    (
        IOobject
        (
            "blockProperties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    ),
    nDim_(3),
    depth_(1),
    zMid_(0),
    cpuTime_(0),
    restarted_(false),
    startTimeName_(mesh.time().timeName()),
    vtk_
    (
        mesh.time().globalPath()/"VTK"/"blocks",
        mesh.time().value(),
        readCircleSegments(dict_)
    ),
    tableIndex_(-1),
    vtkIndex_(-1)
{
    setDimensions();
    const vector g(readGravity());

    // Everything is read and checked before the first block is placed
    const clumpDEM::settings s
    (
        blockBuilder::readSettings(dict_, nDim_, depth_, g)
    );
    const dictionary* meshWallsDict = optionalDict(dict_, "meshWalls");
    const std::vector<clumpDEM::wall> meshWallList
    (
        meshWalls::planes
        (
            mesh_, meshWallsDict ? *meshWallsDict : dictionary::null
        )
    );

    world_ = callDEM
    (
        requiredDict(dict_, "dem"), "DEM settings",
        [&]{ return std::unique_ptr<clumpDEM::world>(new clumpDEM::world(s)); }
    );

    world_->setWarningHandler
    (
        [](const std::string& msg)
        {
            WarningInFunction << "clumpDEM: " << msg.c_str() << endl;
        }
    );

    addPeriodic();

    blockBuilder builder(dict_, nDim_, depth_, zMid_);
    builder.build(*world_, meshWallList, &mesh_);
    walls_ = builder.walls();
    if (walls_.empty())
    {
        WarningInFunction
            << "no DEM walls: the mesh has no planar wall patches and "
            << dict_.name() << " lists no walls" << endl;
    }
    blockNames_ = builder.blockNames();
    // Written with the first output, once all input has been read (a run
    // that stops on bad input leaves nothing)
    shapeReports_ = builder.shapeReports(*world_);

    restarted_ = readState();
    const bool restarted = restarted_;
    if (!restarted)
    {
        // Release times are times of the run
        world_->setTime(mesh_.time().value());
    }

    Info<< "blockSystem: " << world_->nBlocks() << " blocks, "
        << (nDim_ == 2 ? "2D (depth " : "3D") ;
    if (nDim_ == 2)
    {
        Info<< depth_ << " m, mid-plane z = " << zMid_ << ")";
    }
    // The planes by name, the faces by surface
    label nPlanes = 0;
    for (const clumpDEM::wall& w : walls_)
    {
        nPlanes += w.polygon.empty();
    }
    Info<< ", " << nPlanes << " wall planes:";
    std::vector<std::pair<std::string, label>> surfaces;
    for (const clumpDEM::wall& w : walls_)
    {
        if (w.polygon.empty())
        {
            Info<< ' ' << w.name.c_str();
        }
        else if (surfaces.empty() || surfaces.back().first != w.surface)
        {
            surfaces.emplace_back(w.surface, 1);
        }
        else
        {
            ++surfaces.back().second;
        }
    }
    for (const auto& sf : surfaces)
    {
        Info<< nl << "    wall faces: " << sf.second << " of surface "
            << sf.first.c_str();
    }
    Info<< nl
        << "    contact model " << s.contactModel.c_str()
        << ", stable DEM step " << world_->stableStep() << " s" << nl
        << "    state " << (restarted ? "restored from " : "from ")
        << (restarted ? statePath(mesh_.time().timeName()) : dict_.objectPath())
        << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::blockSystem::advance(scalar dt)
{
    const std::clock_t start = std::clock();
    world_->advance(dt);
    cpuTime_ = scalar(std::clock() - start)/CLOCKS_PER_SEC;
}


Foam::scalar Foam::blockSystem::maxOverlap() const
{
    const clumpDEM::world& w = *world_;
    scalar maxDelta = 0;

    for (int a = 0; a < w.nBlocks(); ++a)
    {
        const clumpDEM::shape& sa = w.shapeOf(a);
        const std::vector<clumpDEM::element>& ea = sa.elements();

        // Element-wall
        for (int i = 0; i < static_cast<int>(ea.size()); ++i)
        {
            const clumpDEM::vector ca = w.elementCentre(a, i);
            for (label wi = 0; wi < label(walls_.size()); ++wi)
            {
                const scalar d = w.wallDistance(wi, ca, ea[i].radius);
                maxDelta = max(maxDelta, ea[i].radius - d);
            }
        }

        // Element-element of blocks whose bounding circles/spheres meet
        for (int b = a + 1; b < w.nBlocks(); ++b)
        {
            const clumpDEM::shape& sb = w.shapeOf(b);
            if
            (
                (w.blockAt(b).x - w.blockAt(a).x).norm()
             >= sa.boundingRadius() + sb.boundingRadius()
            )
            {
                continue;
            }
            const std::vector<clumpDEM::element>& eb = sb.elements();
            for (int i = 0; i < static_cast<int>(ea.size()); ++i)
            {
                const clumpDEM::vector ca = w.elementCentre(a, i);
                for (int j = 0; j < static_cast<int>(eb.size()); ++j)
                {
                    const clumpDEM::vector cb = w.elementCentre(b, j);
                    maxDelta = max
                    (
                        maxDelta,
                        ea[i].radius + eb[j].radius - (cb - ca).norm()
                    );
                }
            }
        }
    }
    return maxDelta;
}


Foam::scalar Foam::blockSystem::kineticEnergy() const
{
    return world_->kineticEnergy();
}


Foam::scalar Foam::blockSystem::maxSpeed() const
{
    scalar u = 0;
    for (int b = 0; b < world_->nBlocks(); ++b)
    {
        u = max(u, scalar(world_->blockAt(b).v.norm()));
    }
    return u;
}


// ************************************************************************* //
