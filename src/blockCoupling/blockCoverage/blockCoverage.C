/*---------------------------------------------------------------------------*\
  blockSettling project: src/blockCoupling
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "blockCoverage.H"
#include "clumpDEMFoamTools.H"
#include "couplingFieldIO.H"
#include "zeroGradientFvPatchFields.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::blockCoverage::checkResolution() const
{
    const clumpDEM::world& w = blocks_.world();
    const boundBox& bb = mesh_.bounds();

    for (label b = 0; b < w.nBlocks(); ++b)
    {
        const std::vector<clumpDEM::element>& els = w.shapeOf(b).elements();

        for (label e = 0; e < label(els.size()); ++e)
        {
            point x = toFoam(w.elementCentre(b, e));
            if (solidFraction_.twoD())
            {
                // The mesh's mid-plane
                const Vector<label>& gD = mesh_.geometricD();
                for (direction d = 0; d < 3; ++d)
                {
                    if (gD[d] < 0)
                    {
                        x[d] = 0.5*(bb.min()[d] + bb.max()[d]);
                    }
                }
            }

            const label celli = solidFraction_.findCell(x);
            scalar h = (celli >= 0 ? solidFraction_.cellSize(celli) : -1);
            reduce(h, maxOp<scalar>());

            if (h <= 0)
            {
                continue;   // outside the mesh: blockSystem's check
            }

            const scalar d = 2*els[e].radius;
            if (d < h)
            {
                FatalIOErrorInFunction(blocks_.dict())
                    << "constant/blockProperties: block " << b
                    << " (" << blocks_.blockNames()[b] << ", shape "
                    << w.shapeOf(b).name() << "), element "
                    << e << ": diameter " << d << " is smaller than one cell"
                    << " (cell size " << h << " at " << x << ", "
                    << d/h << " cells per diameter). Refine the mesh or"
                    << " enlarge the element." << exit(FatalIOError);
            }
            else if (d < 2*h)
            {
                WarningInFunction
                    << "constant/blockProperties: block " << b
                    << " (" << blocks_.blockNames()[b] << ", shape "
                    << w.shapeOf(b).name() << "), element "
                    << e << ": diameter " << d << " is resolved by only "
                    << d/h << " cells (cell size " << h << "); at least 2"
                    << " and preferably 16 cells per diameter are needed"
                    << " for the forces." << endl;
            }
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::blockCoverage::blockCoverage
(
    const fvMesh& mesh,
    const blockSystem& blocks,
    const label nSubSample
)
:
    mesh_(mesh),
    blocks_(blocks),
    solidFraction_(mesh, nSubSample),
    cells_(blocks.nBlocks()),
    fractions_(blocks.nBlocks()),
    centroids_(blocks.nBlocks()),
    cachedCentre_(blocks.nBlocks(), Zero),
    cachedOrientation_(blocks.nBlocks(), FixedList<scalar, 4>(Zero)),
    cached_(blocks.nBlocks(), false),
    discreteMass_(blocks.nBlocks(), 0),
    minCellSize_(blocks.nBlocks(), GREAT),
    alpha_
    (
        couplingFieldIO(mesh, "alpha.solid", IOobject::AUTO_WRITE),
        mesh,
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    rhoSolid_
    (
        couplingFieldIO(mesh, "rhoSolid"),
        mesh,
        dimensionedScalar(dimDensity, Zero),
        zeroGradientFvPatchScalarField::typeName
    )
{
    setImageShifts();
    checkResolution();
    update();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::blockCoverage::setImageShifts()
{
    // Every combination of -1, 0, +1 translations but none
    const std::vector<clumpDEM::world::periodicity>& per =
        blocks_.world().periodic();
    imageShifts_.clear();
    label total = 1;
    for (size_t k = 0; k < per.size(); ++k) total *= 3;
    for (label code = 0; code < total; ++code)
    {
        vector S(Zero);
        label c = code;
        for (const clumpDEM::world::periodicity& p : per)
        {
            S += scalar(c % 3 - 1)*toFoam(p.translation);
            c /= 3;
        }
        if (mag(S) > 0)
        {
            imageShifts_.append(S);
        }
    }
}


void Foam::blockCoverage::update()
{
    const clumpDEM::world& w = blocks_.world();
    const label nB = w.nBlocks();
    const scalarField& V = mesh_.V();

    scalarField& alpha = alpha_.primitiveFieldRef();
    scalarField& rhoS = rhoSolid_.primitiveFieldRef();
    alpha = 0;
    rhoS = 0;

    DynamicList<label> cells;
    DynamicList<scalar> frac;
    DynamicList<point> cents;

    for (label b = 0; b < nB; ++b)
    {
        const clumpDEM::world::block& B = w.blockAt(b);
        const vector xb(toFoam(B.x));
        const FixedList<scalar, 4> qb({B.q.w(), B.q.x(), B.q.y(), B.q.z()});

        if (!cached_[b] || xb != cachedCentre_[b] || qb != cachedOrientation_[b])
        {
            const std::vector<clumpDEM::element>& els =
                w.shapeOf(b).elements();
            pointField centres(els.size());
            scalarField radii(els.size());
            forAll(centres, e)
            {
                centres[e] = toFoam(w.elementCentre(b, e));
                radii[e] = els[e].radius;
            }

            solidFraction_.cover(centres, radii, cells, frac, cents);
            cells_[b] = cells;
            fractions_[b] = frac;
            centroids_[b] = cents;

            // Periodic directions: the images of the block that reach into
            // the mesh cover their cells too
            forAll(imageShifts_, k)
            {
                const vector& S = imageShifts_[k];
                const boundBox& bb = mesh_.bounds();
                bool reaches = false;
                forAll(centres, e)
                {
                    const point p(centres[e] + S);
                    const vector r(radii[e]*vector::one);
                    if (boundBox(p - r, p + r).overlaps(bb))
                    {
                        reaches = true;
                        break;
                    }
                }
                if (!reaches)
                {
                    continue;
                }
                solidFraction_.cover(centres + S, radii, cells, frac, cents);
                cells_[b].append(cells);
                fractions_[b].append(frac);
                centroids_[b].append(cents);
            }
            cachedCentre_[b] = xb;
            cachedOrientation_[b] = qb;
            cached_[b] = true;
        }

        const labelList& bCells = cells_[b];
        const scalarField& bFrac = fractions_[b];
        const scalar rhob = w.materialOf(b).density;
        scalar M = 0;
        scalar h = GREAT;
        forAll(bCells, i)
        {
            const label c = bCells[i];
            alpha[c] += bFrac[i];
            rhoS[c] += rhob*bFrac[i];
            M += rhob*bFrac[i]*V[c];
            h = min(h, solidFraction_.cellSize(c));
        }
        discreteMass_[b] = M;
        minCellSize_[b] = h;
    }

    reduce(discreteMass_, sumOp<scalarField>());
    Pstream::listCombineGather(minCellSize_, minEqOp<scalar>());
    Pstream::listCombineScatter(minCellSize_);

    alpha = min(alpha, scalar(1));
    alpha_.correctBoundaryConditions();
    rhoSolid_.correctBoundaryConditions();
}


bool Foam::blockCoverage::covered() const
{
    bool any = false;
    forAll(cells_, b)
    {
        if (cells_[b].size())
        {
            any = true;
            break;
        }
    }
    return returnReduce(any, orOp<bool>());
}


// ************************************************************************* //
