/*---------------------------------------------------------------------------*\
  blockSettling project: src/blockCoupling
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Class
    Foam::blockCoverage

Description
    Which cells each block covers, and how much: for block b (a rigid clump
    of elements, density rho_b) the cells c it touches on this processor,
    their covered fractions phi_b,c and the centroids x_c of their covered
    parts (solidFraction, by sub-sampling), and from them the solid fraction
    and the solid density of the mixture (paper eq. 5-6):
    \verbatim
        alpha.solid = min(1, sum_b phi_b)
        rhoSolid    = sum_b rho_b phi_b
        M_b         = sum_c rho_b phi_b,c V_c      (discrete mass, reduced)
        h_b         = min_c (cell size)            (reduced)
    \endverbatim
    The mixture density is then rho = (1 - alpha.solid) rho_l + rhoSolid.

    A block that has not moved since its cells were computed (fixed, held or
    asleep) keeps them: the cost follows the moving blocks' cells, not the
    mesh size times the block count.

    Resolution check, at construction: an element narrower than two cells
    across gives a warning naming the block, element and resolution;
    narrower than one cell is a FatalIOError on constant/blockProperties.

SourceFiles
    blockCoverage.C

\*---------------------------------------------------------------------------*/

#ifndef blockCoverage_H
#define blockCoverage_H

#include "blockSystem.H"
#include "solidFraction.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class blockCoverage Declaration
\*---------------------------------------------------------------------------*/

class blockCoverage
{
    // Private data

        const fvMesh& mesh_;

        const blockSystem& blocks_;

        //- Geometric sub-sampling of the cells by the elements
        solidFraction solidFraction_;


        // Per block, this processor's part

            List<labelList> cells_;
            List<scalarField> fractions_;
            List<pointField> centroids_;

            //- The pose (centre, quaternion w x y z) the cells were computed
            //  for (cached_ false: not computed yet)
            List<vector> cachedCentre_;
            List<FixedList<scalar, 4>> cachedOrientation_;

            //- Periodic directions: the shifts of a block's images (every
            //  combination of -1, 0, +1 translations but none)
            DynamicList<vector> imageShifts_;
            boolList cached_;


        // Per block, reduced over processors

            scalarField discreteMass_;

            scalarField minCellSize_;


        //- Solid fraction (written)
        volScalarField alpha_;

        //- sum_b rho_b phi_b
        volScalarField rhoSolid_;


    // Private Member Functions

        //- Element resolution checks (warning < 2 cells, error < 1 cell)
        void checkResolution() const;

        //- The image shifts from the DEM's periodic directions
        void setImageShifts();


public:

    // Constructors

        //- Construct for the mesh and the blocks, with nSubSample samples per
        //  triangle or tetrahedron edge; checks the resolution and covers
        //  the initial positions
        blockCoverage
        (
            const fvMesh& mesh,
            const blockSystem& blocks,
            const label nSubSample
        );


    // Member Functions

        //- Covered cells, alpha.solid, rhoSolid at the blocks' current poses
        void update();

        //- True if any block covers a cell (on any processor)
        bool covered() const;

        //- The sub-sampler
        const solidFraction& sampler() const
        {
            return solidFraction_;
        }

        //- Cells of block b on this processor
        const labelList& cells(const label b) const
        {
            return cells_[b];
        }

        //- Covered fractions phi_b,c of block b's cells
        const scalarField& fractions(const label b) const
        {
            return fractions_[b];
        }

        //- Call visit(c, phi_b,c, x_c) for every cell c block b covers on
        //  this processor, with its covered fraction and the centroid of
        //  its covered part
        template<class Visitor>
        void forEachCell(const label b, const Visitor& visit) const
        {
            const labelList& cells = cells_[b];
            const scalarField& frac = fractions_[b];
            const pointField& cents = centroids_[b];
            forAll(cells, i)
            {
                visit(cells[i], frac[i], cents[i]);
            }
        }

        //- Centroids of the covered parts of block b's cells
        const pointField& centroids(const label b) const
        {
            return centroids_[b];
        }

        //- Discrete mass of block b, sum rho_b phi V
        scalar discreteMass(const label b) const
        {
            return discreteMass_[b];
        }

        //- Smallest cell size block b covers
        scalar minCellSize(const label b) const
        {
            return minCellSize_[b];
        }

        //- Solid fraction alpha.solid
        const volScalarField& alpha() const
        {
            return alpha_;
        }

        //- Solid density sum_b rho_b phi_b
        const volScalarField& rhoSolid() const
        {
            return rhoSolid_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
