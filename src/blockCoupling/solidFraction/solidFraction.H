/*---------------------------------------------------------------------------*\
  blockSettling project: src/blockCoupling
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Class
    Foam::solidFraction

Description
    Covered part of the cells of a mesh by the union of a set of elements
    (spheres in 3D; discs, i.e. cylinders across the one-cell depth, on 2D
    meshes), for the solid fraction phi of the paper's eq. (5)-(6).

    For one union of elements (one block) it returns the cells it touches,
    the covered fraction of each (area fraction on 2D meshes, volume
    fraction in 3D)

    \verbatim
        phi_c = |cell c  intersected with  union_i B(x_i, r_i)| / |cell c|
    \endverbatim

    and the centroid of the covered part (the lever arm of eq. 11 and the
    point where the rigid velocity of eq. 16 is taken).

    Method (works on any mesh; uses the cell's own points and faces, no
    assumption of a hex or uniform spacing):
    - candidate cells: the cells whose bounding boxes overlap the bounding
      box of the union, from a cell octree owned by this class and built
      once at construction with cached cell bounding boxes (polyMesh's own
      cellTree() recomputes the box of every cell it visits from its faces
      and points, and on a 2D mesh stops refining after a few levels since
      each cell straddles the halving of the empty direction), taken in
      ascending cell order, so the cost grows with the number of cells near
      the block, not with the mesh size times the number of elements; the
      same cached boxes serve the per-cell element tests. The mesh is assumed
      static: a moving or topo-changing mesh would need the boxes and the
      tree rebuilt (call clearOut() after the mesh changes);
    - a cell whose points all lie inside one element (convex) is fully
      covered (phi = 1, centroid = cell centre); a cell that no element's
      ball overlaps is left out;
    - any other cell is sub-sampled: on a 2D mesh its face on the empty
      side is split into triangles (face centre + edge), each into
      nSubSample^2 congruent sub-triangles whose centroids are tested (equal
      weights, total weight = exact face area); in 3D the cell is split into
      tetrahedra (cell centre, face centre, edge) sampled by a collapsed-cube
      (Duffy) midpoint rule with nSubSample^3 points per tetrahedron,
      weights normalised to the tetrahedron's volume.
    The fraction is a ratio of sample weights, hence bounded in [0, 1]; its
    error is of order (cell size / nSubSample) times the perimeter
    (surface) fraction of the cell.

    On 2D meshes (one cell across, empty front and back) distances are
    measured in the mesh plane (the empty direction is projected out).

SourceFiles
    solidFraction.C

\*---------------------------------------------------------------------------*/

#ifndef solidFraction_H
#define solidFraction_H

#include "fvMesh.H"
#include "volMesh.H"
#include "DynamicList.H"
#include "treeBoundBoxList.H"
#include "indexedOctree.H"
#include "treeDataCell.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class solidFraction Declaration
\*---------------------------------------------------------------------------*/

class solidFraction
{
    // Private data

        //- Depth of the cell octree (that of polyMesh::cellTree())
        static constexpr label maxTreeLevel_ = 8;

        //- The mesh
        const fvMesh& mesh_;

        //- Sub-samples per edge of a triangle (2D) / tetrahedron (3D)
        label nSub_;

        //- Empty direction (component index) of a 2D mesh, -1 in 3D
        direction emptyDir_;

        //- True on a 2D (one cell thick) mesh
        bool twoD_;

        //- 3D: nodes (u, v, w) and weights of the Duffy rule, nSubSample^3
        List<vector> duffyNodes_;
        scalarField duffyWeights_;

        //- Bounding box of each cell (from its points), built on demand
        mutable autoPtr<treeBoundBoxList> cellBbPtr_;

        //- Cell octree with cached cell boxes, built on demand
        mutable autoPtr<indexedOctree<treeDataCell>> treePtr_;


    // Private Member Functions

        //- Vector in the mesh plane (empty component removed on 2D meshes)
        inline vector inPlane(const vector& v) const
        {
            vector w(v);
            if (twoD_)
            {
                w[emptyDir_] = 0;
            }
            return w;
        }

        //- Is p inside the union of the elements listed in ids?
        bool inside
        (
            const point& p,
            const UList<point>& centres,
            const UList<scalar>& radii,
            const labelUList& ids
        ) const;

        //- Sub-sampled covered fraction and covered centroid of celli
        scalar sample
        (
            const label celli,
            const UList<point>& centres,
            const UList<scalar>& radii,
            const labelUList& ids,
            point& centroid
        ) const;

        //- 2D: face of celli on the empty side (-1 if none)
        label emptyFace(const label celli) const;

        //- Bounding boxes of all cells
        const treeBoundBoxList& cellBb() const;


public:

    // Constructors

        //- Construct for a mesh and a number of sub-samples (>= 1)
        solidFraction(const fvMesh& mesh, const label nSubSample);


    // Member Functions

        //- True on a 2D mesh
        bool twoD() const
        {
            return twoD_;
        }

        //- Number of sub-samples per edge
        label nSubSample() const
        {
            return nSub_;
        }

        //- Linear cell size: sqrt(area) of the in-plane face on 2D meshes,
        //  cube root of the volume in 3D
        scalar cellSize(const label celli) const;

        //- Cell octree (all cells, cached boxes, CELL_TETS inside test),
        //  with the parameters of polyMesh::cellTree() except, on 2D
        //  meshes, a box stretched in the empty direction so that only the
        //  plane is subdivided; built at construction
        const indexedOctree<treeDataCell>& tree() const;

        //- Cell (of this processor) containing p, -1 if none; same result
        //  as polyMesh::findCell(p) (CELL_TETS) without polyMesh's tree
        label findCell(const point& p) const;

        //- Drop the cached boxes and tree (to call after the mesh moved or
        //  changed; they are rebuilt at the next use)
        void clearOut();

        //- Cells (of this processor) covered by the union of the elements,
        //  their covered fraction in (0, 1] and covered-part centroids.
        //  cachedBoxes = false takes the candidates from polyMesh::cellTree()
        //  and recomputes the cell boxes (the former method, kept to check
        //  that both give the same cells, fractions and centroids)
        void cover
        (
            const UList<point>& centres,
            const UList<scalar>& radii,
            DynamicList<label>& cells,
            DynamicList<scalar>& fraction,
            DynamicList<point>& centroids,
            const bool cachedBoxes = true
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
