/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Description
    cellList::build: the counting sort of the points into cells.
\*---------------------------------------------------------------------------*/

#include "cellList.H"
#include <algorithm>
#include <cmath>

void clumpDEM::cellList::build
(
    const std::vector<vector>& pts, double minSize, int nDim
)
{
    nDim_ = nDim;
    const int np = int(pts.size());
    vector lo = vector::Constant(1e300), hi = vector::Constant(-1e300);
    for (const vector& p : pts)
    {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    if (np == 0)
    {
        lo.setZero();
        hi.setZero();
    }

    // (no elements, or only zero radii: any positive cell size will do)
    double h = minSize > 0 ? minSize : 1.0;
    const long long maxCells = 2LL*np + 64;
    for (;;)
    {
        long long nc = 1;
        for (int d = 0; d < 3; ++d)
        {
            nCells_[d] = d < nDim_ ? int(std::floor((hi[d] - lo[d])/h)) + 1 : 1;
            nc *= nCells_[d];
        }
        if (nc <= maxCells) break;
        h *= 1.5;
    }
    origin_ = lo;
    inverseCellSize_ = 1/h;

    const int nCells = nCells_[0]*nCells_[1]*nCells_[2];
    start_.assign(nCells + 1, 0);
    cellOf_.resize(np);
    items_.resize(np);
    for (int i = 0; i < np; ++i)
    {
        int c[3] = {0, 0, 0};
        for (int d = 0; d < nDim_; ++d)
        {
            c[d] = std::min(nCells_[d] - 1, int((pts[i][d] - origin_[d])*inverseCellSize_));
        }
        const int ci = index(c[0], c[1], c[2]);
        cellOf_[i] = ci;
        ++start_[ci + 1];
    }
    for (int c = 0; c < nCells; ++c) start_[c + 1] += start_[c];
    // Fill (stable: points in increasing index within each cell)
    std::vector<int>& fill = scratch_;
    fill.assign(start_.begin(), start_.end() - 1);
    for (int i = 0; i < np; ++i) items_[fill[cellOf_[i]]++] = i;
}
