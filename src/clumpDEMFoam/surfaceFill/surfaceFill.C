/*---------------------------------------------------------------------------*\
  blockSettling project: src/clumpDEMFoam
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "surfaceFill.H"
#include "triSurfaceSearch.H"
#include "boundBox.H"

#include <algorithm>

// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::surfaceFill::enclosedVolume(const triSurface& surf)
{
    const pointField& p = surf.points();
    scalar V = 0;
    for (const labelledTri& t : surf)
    {
        V += (p[t[0]] & (p[t[1]] ^ p[t[2]]))/6;
    }
    return V;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::surfaceFill::surfaceFill
(
    const triSurface& surf,
    const scalar spacing,
    const scalar maxRadius,
    const string& what
)
:
    elements_(),
    surfaceVolume_(0),
    nLattice_(0)
{
    if (surf.empty())
    {
        FatalErrorInFunction
            << what.c_str() << ": the surface has no triangles"
            << exit(FatalError);
    }

    // Closed: every edge shared by exactly two triangles
    const labelListList& edgeFaces = surf.edgeFaces();
    label nOpen = 0;
    for (const labelList& ef : edgeFaces)
    {
        nOpen += (ef.size() != 2);
    }
    if (nOpen)
    {
        FatalErrorInFunction
            << what.c_str() << ": the surface is not closed (" << nOpen
            << " of " << edgeFaces.size() << " edges are not shared by two"
            << " triangles); a block needs a closed surface"
            << exit(FatalError);
    }

    surfaceVolume_ = enclosedVolume(surf);
    if (!(surfaceVolume_ > 0))
    {
        FatalErrorInFunction
            << what.c_str() << ": the surface encloses the volume "
            << surfaceVolume_ << " (its normals point inwards, or it is"
            << " degenerate); orient the triangles outwards"
            << exit(FatalError);
    }

    // The lattice, centred on the bounding box
    const boundBox bb(surf.points());
    const vector span = bb.span();
    Vector<label> n;
    point start;
    for (direction d = 0; d < 3; ++d)
    {
        n[d] = label(span[d]/spacing) + 1;
        start[d] = bb.min()[d] + 0.5*(span[d] - (n[d] - 1)*spacing);
    }
    nLattice_ = n.x()*n.y()*n.z();

    pointField lattice(nLattice_);
    label k = 0;
    for (label iz = 0; iz < n.z(); ++iz)
    {
        for (label iy = 0; iy < n.y(); ++iy)
        {
            for (label ix = 0; ix < n.x(); ++ix)
            {
                lattice[k++] =
                    start + spacing*vector(scalar(ix), scalar(iy), scalar(iz));
            }
        }
    }

    const triSurfaceSearch search(surf);
    const boolList inside(search.calcInside(lattice));
    const vector searchSpan(span + vector::one*spacing);
    const scalar minRadius = 0.25*spacing;

    // Candidates: the largest sphere inside about each lattice point
    std::vector<clumpDEM::element> candidates;
    forAll(lattice, i)
    {
        if (!inside[i])
        {
            continue;
        }
        const pointIndexHit hit = search.nearest(lattice[i], searchSpan);
        if (!hit.hit())
        {
            continue;
        }
        scalar r = mag(hit.hitPoint() - lattice[i]);
        if (r < minRadius)
        {
            continue;
        }
        if (maxRadius > 0)
        {
            r = min(r, maxRadius);
        }
        const point& c = lattice[i];
        candidates.push_back
        (
            clumpDEM::element{clumpDEM::vector(c.x(), c.y(), c.z()), r}
        );
    }

    // Largest first; a candidate that lies inside a kept sphere (to 1e-6
    // of the spacing) adds nothing to the union and is left out: where the
    // largest spheres touch the surface, those nearer the surface on the
    // same normal are nested in them
    std::stable_sort
    (
        candidates.begin(), candidates.end(),
        [](const clumpDEM::element& a, const clumpDEM::element& b)
        {
            return a.radius > b.radius;
        }
    );
    for (const clumpDEM::element& e : candidates)
    {
        bool covered = false;
        for (const clumpDEM::element& k : elements_)
        {
            if
            (
                (e.offset - k.offset).norm() + e.radius
             <= k.radius + 1e-6*spacing
            )
            {
                covered = true;
                break;
            }
        }
        if (!covered)
        {
            elements_.push_back(e);
        }
    }

    if (elements_.empty())
    {
        FatalErrorInFunction
            << what.c_str() << ": no point of the lattice of spacing "
            << spacing << " lies a quarter spacing inside the surface"
            << " (bounding box " << bb << "); use a finer spacing"
            << exit(FatalError);
    }
}


// ************************************************************************* //
