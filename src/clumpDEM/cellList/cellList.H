/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Description
    Uniform cell list (bins) for the neighbour search: O(N) counting sort of
    points into cubic cells of side >= the largest contact distance, over the
    bounding box of the points (cell count capped near 2 N by enlarging the
    cells when the points are spread out).  A point's contacts can only be
    with points of its own and the 3^nDim - 1 neighbouring cells.  Used to
    build the world's neighbour list; the arrays are reused (no heap
    allocation once warm).

Usage
    cellList cells;
    cells.build(positions, 2*maxRadius + skin, nDim);
    int i, j, k;
    cells.ijk(cells.cellOf(p), i, j, k);     // then the 3^nDim cells around
    for (int s = cells.start(c); s < cells.start(c + 1); ++s)
        q = cells.items()[s];                // the points of cell c
\*---------------------------------------------------------------------------*/

#ifndef clumpDEMCellList_H
#define clumpDEMCellList_H

#include "clumpDEMTypes.H"
#include <vector>

namespace clumpDEM
{

class cellList
{
    //- Points of cell c: items_[start_[c]] .. items_[start_[c + 1] - 1]
    std::vector<int> start_;

    //- Point indices sorted by cell
    std::vector<int> items_;

    //- Cell of each point
    std::vector<int> cellOf_;

    //- Work array of the counting sort
    std::vector<int> scratch_;

    //- 2 or 3 (2: one layer of cells in z)
    int nDim_ = 3;

    //- Lower corner of the cells
    vector origin_ = vector::Zero();

    //- 1/(cell side)
    double inverseCellSize_ = 1;

    //- Number of cells in x, y, z
    int nCells_[3] = {1, 1, 1};

public:

    //- Bin the points; minSize: smallest cell side allowed
    void build(const std::vector<vector>& pts, double minSize, int nDim);

    int nx() const { return nCells_[0]; }
    int ny() const { return nCells_[1]; }
    int nz() const { return nCells_[2]; }

    //- Cell index of point i and its integer coordinates
    int cellOf(int i) const { return cellOf_[i]; }
    void ijk(int c, int& i, int& j, int& k) const
    {
        i = c % nCells_[0];
        j = (c / nCells_[0]) % nCells_[1];
        k = c / (nCells_[0]*nCells_[1]);
    }
    int index(int i, int j, int k) const
    {
        return i + nCells_[0]*(j + nCells_[1]*k);
    }

    //- Points of cell c: items()[start(c)] .. items()[start(c+1) - 1]
    int start(int c) const { return start_[c]; }
    const std::vector<int>& items() const { return items_; }
};

} // End namespace clumpDEM

#endif
