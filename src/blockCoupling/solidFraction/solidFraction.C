/*---------------------------------------------------------------------------*\
  blockSettling project: src/blockCoupling
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "solidFraction.H"
#include "Random.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

bool Foam::solidFraction::inside
(
    const point& p,
    const UList<point>& centres,
    const UList<scalar>& radii,
    const labelUList& ids
) const
{
    for (const label i : ids)
    {
        if (magSqr(inPlane(p - centres[i])) < sqr(radii[i]))
        {
            return true;
        }
    }
    return false;
}


Foam::label Foam::solidFraction::emptyFace(const label celli) const
{
    const cell& c = mesh_.cells()[celli];
    const vectorField& Sf = mesh_.faceAreas();

    for (const label facei : c)
    {
        const vector& S = Sf[facei];
        if (mag(S[emptyDir_]) > 0.99*mag(S))
        {
            return facei;
        }
    }
    return -1;
}


Foam::scalar Foam::solidFraction::sample
(
    const label celli,
    const UList<point>& centres,
    const UList<scalar>& radii,
    const labelUList& ids,
    point& centroid
) const
{
    const pointField& pts = mesh_.points();
    const scalar n = nSub_;

    scalar wTotal = 0;
    scalar wIn = 0;
    vector moment(Zero);

    // One sample point p of weight w
    const auto add = [&](const point& p, const scalar w)
    {
        wTotal += w;
        if (inside(p, centres, radii, ids))
        {
            wIn += w;
            moment += w*p;
        }
    };

    const label facei = twoD_ ? emptyFace(celli) : -1;

    if (facei >= 0)
    {
        // 2D: regular subdivision of the fan triangles of the in-plane face
        const face& f = mesh_.faces()[facei];
        const point& fc = mesh_.faceCentres()[facei];

        forAll(f, pi)
        {
            const point& a = fc;
            const vector e1 = pts[f[pi]] - a;
            const vector e2 = pts[f.nextLabel(pi)] - a;
            const scalar w = 0.5*mag(e1 ^ e2)/sqr(n);

            for (label i = 0; i < nSub_; ++i)
            {
                for (label j = 0; j < nSub_ - i; ++j)
                {
                    // Upward sub-triangle
                    add(a + ((i + 1.0/3.0)/n)*e1 + ((j + 1.0/3.0)/n)*e2, w);
                    // Downward sub-triangle
                    if (i + j < nSub_ - 1)
                    {
                        add(a + ((i + 2.0/3.0)/n)*e1 + ((j + 2.0/3.0)/n)*e2, w);
                    }
                }
            }
        }

        if (wIn > 0)
        {
            centroid = moment/wIn;
            // Mid-plane of the cell in the empty direction
            centroid[emptyDir_] = mesh_.cellCentres()[celli][emptyDir_];
        }
    }
    else
    {
        // 3D: tetrahedra (cell centre, face centre, edge), Duffy midpoint rule
        const cell& c = mesh_.cells()[celli];
        const point& cc = mesh_.cellCentres()[celli];

        for (const label fI : c)
        {
            const face& f = mesh_.faces()[fI];
            const point& fc = mesh_.faceCentres()[fI];

            forAll(f, pi)
            {
                const point& a = cc;
                const point& b = fc;
                const point& p2 = pts[f[pi]];
                const point& p3 = pts[f.nextLabel(pi)];

                const scalar V = mag(((b - a) ^ (p2 - a)) & (p3 - a))/6.0;
                if (V < VSMALL)
                {
                    continue;
                }

                forAll(duffyWeights_, q)
                {
                    const vector& n = duffyNodes_[q];
                    add
                    (
                        a + n.x()*(b - a) + n.x()*n.y()*(p2 - b)
                      + n.x()*n.y()*n.z()*(p3 - p2),
                        V*duffyWeights_[q]
                    );
                }
            }
        }

        if (wIn > 0)
        {
            centroid = moment/wIn;
        }
    }

    if (wTotal <= 0)
    {
        return 0;
    }

    return min(max(wIn/wTotal, scalar(0)), scalar(1));
}


const Foam::treeBoundBoxList& Foam::solidFraction::cellBb() const
{
    if (!cellBbPtr_.valid())
    {
        const pointField& pts = mesh_.points();
        const labelListList& cellPoints = mesh_.cellPoints();

        cellBbPtr_.reset(new treeBoundBoxList(mesh_.nCells()));
        treeBoundBoxList& bbs = cellBbPtr_();
        forAll(bbs, celli)
        {
            bbs[celli] = treeBoundBox(boundBox(pts, cellPoints[celli], false));
        }
    }
    return cellBbPtr_();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidFraction::solidFraction(const fvMesh& mesh, const label nSubSample)
:
    mesh_(mesh),
    nSub_(max(nSubSample, label(1))),
    emptyDir_(0),
    twoD_(mesh.nGeometricD() == 2)
{
    // The Duffy midpoint rule on the unit cube (u, v, w), weights u^2 v
    // normalised to 1: the nodes of the tetrahedra's sub-samples in 3D
    const label nSub3 = nSub_*nSub_*nSub_;
    duffyNodes_.setSize(nSub3);
    duffyWeights_.setSize(nSub3);
    {
        const scalar n = nSub_;
        scalar sumW = 0;
        label q = 0;
        for (label i = 0; i < nSub_; ++i)
        {
            const scalar u = (i + 0.5)/n;
            for (label j = 0; j < nSub_; ++j)
            {
                const scalar v = (j + 0.5)/n;
                for (label k = 0; k < nSub_; ++k)
                {
                    duffyNodes_[q] = vector(u, v, (k + 0.5)/n);
                    duffyWeights_[q] = sqr(u)*v;
                    sumW += duffyWeights_[q];
                    ++q;
                }
            }
        }
        duffyWeights_ /= sumW;
    }

    if (twoD_)
    {
        const Vector<label>& gD = mesh.geometricD();
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (gD[d] < 0)
            {
                emptyDir_ = d;
            }
        }
    }

    // Built here, on all processors together (the tet decomposition of the
    // inside test may communicate)
    tree();
    cellBb();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::indexedOctree<Foam::treeDataCell>&
Foam::solidFraction::tree() const
{
    if (!treePtr_.valid())
    {
        // The tet base points of the CELL_TETS inside test: built before
        // any search since their construction is collective (as in
        // polyMesh::findCell)
        (void)mesh_.tetBasePtIs();

        // Overall box, random extension and octree parameters of
        // polyMesh::cellTree(), but with the cell boxes cached
        treeBoundBox overallBb(mesh_.points());
        const scalar thickness = overallBb.span()[emptyDir_];
        Random rndGen(261782);
        overallBb = overallBb.extend(rndGen, 1e-4);
        overallBb.min() -= point(ROOTVSMALL, ROOTVSMALL, ROOTVSMALL);
        overallBb.max() += point(ROOTVSMALL, ROOTVSMALL, ROOTVSMALL);

        if (twoD_)
        {
            // An octree also halves the empty direction at every level:
            // with the box of the one-cell-thick slab, every cell is in
            // both halves, the duplicity limit stops the refinement after
            // two or three levels and each leaf holds thousands of cells
            // (0.5 ms per findInside at 102,400 cells). Stretched so that
            // the slab stays in the lower half down to the deepest level
            // (2^maxLevel*thickness/4 above it), only the plane is divided.
            const scalar zmin = overallBb.min()[emptyDir_];
            overallBb.max()[emptyDir_] =
                zmin + pow(scalar(2), maxTreeLevel_ + 2)*thickness;
        }

        treePtr_.reset
        (
            new indexedOctree<treeDataCell>
            (
                treeDataCell(true, mesh_, polyMesh::CELL_TETS),
                overallBb,
                maxTreeLevel_,
                10,     // leafsize
                5.0     // duplicity
            )
        );
    }
    return treePtr_();
}


Foam::label Foam::solidFraction::findCell(const point& p) const
{
    if (mesh_.nCells() == 0)
    {
        return -1;
    }
    return tree().findInside(p);
}


void Foam::solidFraction::clearOut()
{
    treePtr_.clear();
    cellBbPtr_.clear();
}


Foam::scalar Foam::solidFraction::cellSize(const label celli) const
{
    if (twoD_)
    {
        const label facei = emptyFace(celli);
        if (facei >= 0)
        {
            return sqrt(mag(mesh_.faceAreas()[facei]));
        }
    }
    return cbrt(mesh_.V()[celli]);
}


void Foam::solidFraction::cover
(
    const UList<point>& centres,
    const UList<scalar>& radii,
    DynamicList<label>& cells,
    DynamicList<scalar>& fraction,
    DynamicList<point>& centroids,
    const bool cachedBoxes
) const
{
    cells.clear();
    fraction.clear();
    centroids.clear();

    if (centres.empty())
    {
        return;
    }

    const boundBox& meshBb = mesh_.bounds();

    // Bounding box of the union
    boundBox bb;
    forAll(centres, i)
    {
        const vector r(radii[i], radii[i], radii[i]);
        bb.add(centres[i] - r);
        bb.add(centres[i] + r);
    }
    if (twoD_)
    {
        bb.min()[emptyDir_] = meshBb.min()[emptyDir_] - 1;
        bb.max()[emptyDir_] = meshBb.max()[emptyDir_] + 1;
    }
    if (!bb.overlaps(meshBb))
    {
        return;
    }

    // Candidates in ascending order (independent of the search tree)
    labelList candidates
    (
        cachedBoxes
      ? tree().findBox(treeBoundBox(bb))
      : mesh_.cellTree().findBox(treeBoundBox(bb))
    );
    Foam::sort(candidates);

    const pointField& pts = mesh_.points();
    const labelListList& cellPoints = mesh_.cellPoints();
    const pointField& C = mesh_.cellCentres();
    const treeBoundBoxList* bbsPtr = cachedBoxes ? &cellBb() : nullptr;

    DynamicList<label> ids(centres.size());

    for (const label celli : candidates)
    {
        const labelList& cp = cellPoints[celli];

        // Cell bounding box
        const boundBox cbb
        (
            bbsPtr ? boundBox((*bbsPtr)[celli]) : boundBox(pts, cp, false)
        );

        // Elements whose ball overlaps the cell's box; full cover test
        ids.clear();
        bool full = false;
        forAll(centres, i)
        {
            const point& x = centres[i];
            const scalar r2 = sqr(radii[i]);

            // Distance from x to the box (in plane)
            vector d(Zero);
            for (direction k = 0; k < vector::nComponents; ++k)
            {
                if (x[k] < cbb.min()[k]) d[k] = cbb.min()[k] - x[k];
                else if (x[k] > cbb.max()[k]) d[k] = x[k] - cbb.max()[k];
            }
            if (magSqr(inPlane(d)) >= r2)
            {
                continue;
            }
            ids.append(i);

            if (!full)
            {
                bool all = true;
                for (const label pi : cp)
                {
                    if (magSqr(inPlane(pts[pi] - x)) > r2)
                    {
                        all = false;
                        break;
                    }
                }
                full = all;
            }
        }

        if (ids.empty())
        {
            continue;
        }

        if (full)
        {
            cells.append(celli);
            fraction.append(1);
            centroids.append(C[celli]);
            continue;
        }

        point centroid(C[celli]);
        const scalar f = sample(celli, centres, radii, ids, centroid);
        if (f > 0)
        {
            cells.append(celli);
            fraction.append(f);
            centroids.append(centroid);
        }
    }
}


// ************************************************************************* //
