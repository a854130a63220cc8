/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
-------------------------------------------------------------------------------
Description
    Uniform cell list (bins) for the neighbour search: O(N) counting sort of
    points into cubic cells of side >= the largest contact distance, over the
    bounding box of the points (cell count capped near 2 N by enlarging the
    cells when the points are spread out).  A point's contacts can only be
    with points of its own and the 3^nDim - 1 neighbouring cells.  Used to
    build the world's neighbour list; the arrays are reused (no heap
    allocation once warm).
\*---------------------------------------------------------------------------*/

#ifndef clumpDEMCellList_H
#define clumpDEMCellList_H

#include "clumpDEMTypes.H"
#include <vector>

namespace clumpDEM
{

class cellList
{
    int nDim_ = 3;
    vector origin_ = vector::Zero();
    double invH_ = 1;
    int n_[3] = {1, 1, 1};
    std::vector<int> start_;   // nCells + 1
    std::vector<int> items_;   // point indices sorted by cell
    std::vector<int> cellOf_;  // cell of each point
    std::vector<int> scratch_;

public:

    //- Bin the points; minSize: smallest cell side allowed
    void build(const std::vector<vector>& pts, double minSize, int nDim);

    int nx() const { return n_[0]; }
    int ny() const { return n_[1]; }
    int nz() const { return n_[2]; }

    //- Cell index of point i and its integer coordinates
    int cellOf(int i) const { return cellOf_[i]; }
    void ijk(int c, int& i, int& j, int& k) const
    {
        i = c % n_[0];
        j = (c / n_[0]) % n_[1];
        k = c / (n_[0]*n_[1]);
    }
    int index(int i, int j, int k) const
    {
        return i + n_[0]*(j + n_[1]*k);
    }

    //- Points of cell c: items()[start(c)] .. items()[start(c+1) - 1]
    int start(int c) const { return start_[c]; }
    const std::vector<int>& items() const { return items_; }
};

} // End namespace clumpDEM

#endif
