/*---------------------------------------------------------------------------*\
  blockSettling: OpenFOAM layer of the clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "meshWalls.H"
#include "polyMesh.H"
#include "dictionary.H"
#include "wallPolyPatch.H"
#include "wordRes.H"
#include "SubField.H"

#include <algorithm>
#include <cmath>
#include <tuple>
#include "Pstream.H"
#include "clumpDEMFoamTools.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// One planar piece: accumulated area, area x normal, area x centre
struct piece
{
    Foam::label patchi;
    Foam::scalar area;
    Foam::vector areaNormal;
    Foam::vector areaCentre;

    Foam::vector normal() const { return areaNormal/Foam::mag(areaNormal); }
    Foam::vector centre() const { return areaCentre/area; }

    //- A plane of normal n and offset d of patch patchj is this piece's
    bool holds
    (
        const Foam::label patchj,
        const Foam::vector& n,
        const Foam::scalar d,
        const Foam::scalar normalTol,
        const Foam::scalar offsetTol
    ) const
    {
        const Foam::vector nq(normal());
        return
            patchi == patchj
         && 1 - (n & nq) < normalTol
         && Foam::mag(d - (nq & centre())) < offsetTol;
    }
};


// Add a face (or a processor's piece) to the matching piece of the list
void addTo
(
    std::vector<piece>& pieces,
    const piece& p,
    const Foam::scalar normalTol,
    const Foam::scalar offsetTol
)
{
    const Foam::vector n(p.normal());
    const Foam::scalar d = n & p.centre();

    for (piece& q : pieces)
    {
        if (q.holds(p.patchi, n, d, normalTol, offsetTol))
        {
            q.area += p.area;
            q.areaNormal += p.areaNormal;
            q.areaCentre += p.areaCentre;
            return;
        }
    }
    pieces.push_back(p);
}

} // End anonymous namespace


namespace Foam
{

// The faces of curved patches and of non-convex planar pieces as DEM
// walls (wall faces), the same list on every processor
static void addFaceWalls
(
    const polyMesh& mesh,
    const boolList& curved,
    const std::vector<piece>& nonConvex,
    const scalar normalTol,
    const scalar offsetTol,
    const wordRes& selected,
    const bool useSelection,
    std::vector<clumpDEM::wall>& walls
)
{
    // This processor's faces of curved patches and of non-convex planar
    // pieces: patch, number of points, centre, normal, points
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    const pointField& pts = mesh.points();
    DynamicList<scalar> data;
    forAll(patches, patchi)
    {
        const polyPatch& pp = patches[patchi];
        if
        (
            !isA<wallPolyPatch>(pp)
         || (useSelection && !selected.match(pp.name()))
        )
        {
            continue;
        }
        const vectorField Sfs(pp.faceAreas());
        const vectorField Cfs(pp.faceCentres());
        forAll(pp, facei)
        {
            const scalar a = mag(Sfs[facei]);
            if (a < VSMALL)
            {
                continue;
            }
            bool take = curved[patchi];
            if (!take)
            {
                const vector n(-Sfs[facei]/a);
                const scalar d = n & Cfs[facei];
                for (const piece& q : nonConvex)
                {
                    if (q.holds(patchi, n, d, normalTol, offsetTol))
                    {
                        take = true;
                        break;
                    }
                }
            }
            if (!take)
            {
                continue;
            }
            const face& f = pp[facei];
            data.append(patchi);
            data.append(f.size());
            for (direction d = 0; d < 3; ++d) data.append(Cfs[facei][d]);
            for (direction d = 0; d < 3; ++d) data.append(-Sfs[facei][d]/a);
            for (const label pointi : f)
            {
                for (direction d = 0; d < 3; ++d) data.append(pts[pointi][d]);
            }
        }
    }

    List<List<scalar>> allData(Pstream::nProcs());
    allData[Pstream::myProcNo()].transfer(data);
    Pstream::gatherList(allData);
    Pstream::scatterList(allData);

    // Every processor orders them alike: by patch and centre (rounded to
    // 1e-9 of the mesh size), whatever the decomposition
    const scalar L = mesh.bounds().mag();
    std::vector<std::tuple<label, long long, long long, long long, clumpDEM::wall>> all;
    for (const List<scalar>& list : allData)
    {
        for (label i = 0; i < list.size(); )
        {
            const label patchi = label(list[i] + 0.5);
            const label n = label(list[i + 1] + 0.5);
            const vector c(list[i + 2], list[i + 3], list[i + 4]);
            const vector nf(list[i + 5], list[i + 6], list[i + 7]);
            i += 8;
            clumpDEM::wall w;
            w.point = toDEM(c);
            w.normal = toDEM(nf);
            w.surface = patches[patchi].name();
            for (label k = 0; k < n; ++k, i += 3)
            {
                w.polygon.push_back
                (
                    clumpDEM::vector(list[i], list[i + 1], list[i + 2])
                );
            }
            all.emplace_back
            (
                patchi,
                std::llround(c.x()/L*1e9), std::llround(c.y()/L*1e9),
                std::llround(c.z()/L*1e9), w
            );
        }
    }
    std::stable_sort
    (
        all.begin(), all.end(),
        [](const auto& a, const auto& b)
        {
            return
                std::make_tuple(std::get<0>(a), std::get<1>(a), std::get<2>(a), std::get<3>(a))
              < std::make_tuple(std::get<0>(b), std::get<1>(b), std::get<2>(b), std::get<3>(b));
        }
    );
    labelList nFaces(patches.size(), Zero);
    for (auto& t : all)
    {
        clumpDEM::wall& w = std::get<4>(t);
        const label patchi = std::get<0>(t);
        w.name = patches[patchi].name() + "_face" + Foam::name(nFaces[patchi]++);
        walls.push_back(w);
    }
    forAll(nFaces, patchi)
    {
        if (nFaces[patchi])
        {
            Info<< "meshWalls: " << nFaces[patchi] << " faces of wall patch "
                << patches[patchi].name() << " are contact surfaces ("
                << (curved[patchi] ? "curved" : "not convex") << ")" << endl;
        }
    }
}

} // End namespace Foam


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::vector<clumpDEM::wall> Foam::meshWalls::planes
(
    const polyMesh& mesh,
    const dictionary& controls
)
{
    std::vector<clumpDEM::wall> walls;

    if (!controls.getOrDefault<bool>("use", true))
    {
        return walls;
    }

    const scalar normalTol = controls.getOrDefault<scalar>("normalTol", 1e-6);
    const scalar L = mesh.bounds().mag();
    const scalar offsetTol =
        controls.getOrDefault<scalar>("offsetTol", 1e-6)*L;
    const label maxPlanes = controls.getOrDefault<label>("maxPlanes", 20);
    wordRes selected;
    const bool useSelection = controls.readIfPresent("patches", selected);

    if (normalTol <= 0 || offsetTol <= 0 || maxPlanes < 1)
    {
        FatalIOErrorInFunction(controls)
            << "normalTol, offsetTol and maxPlanes must be positive"
            << exit(FatalIOError);
    }

    const polyBoundaryMesh& patches = mesh.boundaryMesh();

    // Pieces of this processor's faces; a patch with more than maxPlanes
    // pieces is curved (stop there: no quadratic cost on curved walls)
    std::vector<piece> local;
    boolList curved(patches.size(), false);
    forAll(patches, patchi)
    {
        const polyPatch& pp = patches[patchi];
        if (!isA<wallPolyPatch>(pp))
        {
            continue;
        }
        if (useSelection && !selected.match(pp.name()))
        {
            continue;
        }
        const size_t start = local.size();
        const vectorField Sfs(pp.faceAreas());
        const vectorField Cfs(pp.faceCentres());
        forAll(pp, facei)
        {
            const vector& Sf = Sfs[facei];
            const scalar a = mag(Sf);
            if (a < VSMALL)
            {
                continue;
            }
            addTo
            (
                local,
                piece{patchi, a, -Sf, a*Cfs[facei]},
                normalTol,
                offsetTol
            );
            if (label(local.size() - start) > maxPlanes)
            {
                curved[patchi] = true;
                local.resize(start);
                break;
            }
        }
    }
    Pstream::listCombineGather(curved, orEqOp<bool>());
    Pstream::listCombineScatter(curved);

    // Gather all processors' pieces; every processor merges them alike
    List<List<scalar>> allData(Pstream::nProcs());
    {
        List<scalar>& data = allData[Pstream::myProcNo()];
        data.setSize(8*local.size());
        label i = 0;
        for (const piece& p : local)
        {
            data[i++] = p.patchi;
            data[i++] = p.area;
            for (direction d = 0; d < 3; ++d) data[i++] = p.areaNormal[d];
            for (direction d = 0; d < 3; ++d) data[i++] = p.areaCentre[d];
        }
    }
    Pstream::gatherList(allData);
    Pstream::scatterList(allData);

    std::vector<piece> global;
    for (const List<scalar>& data : allData)
    {
        for (label i = 0; i + 7 < data.size(); i += 8)
        {
            const piece p
            {
                label(data[i] + 0.5),
                data[i + 1],
                vector(data[i + 2], data[i + 3], data[i + 4]),
                vector(data[i + 5], data[i + 6], data[i + 7])
            };
            if (!curved[p.patchi])
            {
                addTo(global, p, normalTol, offsetTol);
            }
        }
    }

    // Order independent of the decomposition: by patch, normal, offset
    // (rounded, so that round-off of the merged sums does not matter)
    const auto key = [L](const piece& p)
    {
        const vector n(p.normal());
        const scalar d = (n & p.centre())/L;
        return std::make_tuple
        (
            p.patchi,
            std::llround(n.x()*1e6), std::llround(n.y()*1e6),
            std::llround(n.z()*1e6), std::llround(d*1e6)
        );
    };
    std::stable_sort
    (
        global.begin(), global.end(),
        [&key](const piece& a, const piece& b) { return key(a) < key(b); }
    );

    // Pieces per patch: too many -> curved, ignored
    labelList nPieces(patches.size(), Zero);
    for (const piece& p : global)
    {
        ++nPieces[p.patchi];
    }
    forAll(nPieces, patchi)
    {
        if (nPieces[patchi] > maxPlanes || curved[patchi])
        {
            curved[patchi] = true;
        }
    }

    // Convexity: the whole mesh must lie on the inner side of each plane
    const pointField& pts = mesh.points();
    labelList count(patches.size(), Zero);
    std::vector<piece> nonConvex;
    for (const piece& p : global)
    {
        if (curved[p.patchi])
        {
            continue;
        }
        const vector n(p.normal());
        const vector c(p.centre());
        scalar minDist = GREAT;
        forAll(pts, pointi)
        {
            minDist = min(minDist, n & (pts[pointi] - c));
        }
        reduce(minDist, minOp<scalar>());

        const word& patchName = patches[p.patchi].name();
        const word name =
        (
            nPieces[p.patchi] == 1
          ? patchName
          : word(patchName + "_" + Foam::name(count[p.patchi]))
        );

        if (minDist < -offsetTol)
        {
            // Not convex there: its faces are the contact surface
            nonConvex.push_back(p);
        }
        else
        {
            walls.push_back(clumpDEM::wall{name, toDEM(c), toDEM(n)});
        }
        ++count[p.patchi];
    }

    addFaceWalls
    (
        mesh, curved, nonConvex, normalTol, offsetTol, selected, useSelection,
        walls
    );
    return walls;
}


// ************************************************************************* //
