/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Description
    world: contact coefficients of a new contact, the neighbour list (built
    with the cell list, histories handed over by key) and the dispatch of
    the contact forces to the law's contact loop (worldContactsTemplates.C).
\*---------------------------------------------------------------------------*/

#include "world.H"
#include <algorithm>
#include <cmath>

clumpDEM::contactCoeffs clumpDEM::world::coeffsFor
(
    int i, int j, double mstar
) const
{
    const int mi = blocks_[elementBlock_[i]].materialI;
    if (j < 0)
    {
        return model_->coeffs
        (
            wallPairOf(mi, -1 - j), elementRadius_[i], mstar
        );
    }
    return model_->coeffs
    (
        pairOf(mi, blocks_[elementBlock_[j]].materialI),
        rStar(elementRadius_[i], elementRadius_[j]),
        mstar
    );
}


double clumpDEM::world::massAt
(
    int bi, int bj, const vector& n, const vector& p, const vector& shiftJ
) const
{
    double inv = 0;
    for (const int b : {bi, bj})
    {
        if (b < 0) continue;
        const body& k = bodies_[b];
        if (k.inverseMass == 0) continue;       // fixed
        const vector arm = b == bi ? vector(p - k.x) : vector(p - shiftJ - k.x);
        const vector w = arm.cross(n);
        inv += k.inverseMass + w.dot(k.inverseInertia*w);
    }
    // Two fixed blocks never form a pair; a fixed block on a wall neither
    return 1/inv;
}


double clumpDEM::world::skin() const
{
    return std::max(settings_.neighbourSkin*maxRadius_, lubrication_.range());
}


void clumpDEM::world::setLubrication
(
    double mu, double range, double roughness
)
{
    lubrication_.set(mu, range, roughness, settings_.nDim, settings_.depth);
    rebuild_ = true;
}


int clumpDEM::world::groupOf(const neighbour& e)
{
    int lo = e.blockI, hi = e.blockJ >= 0 ? e.blockJ : -1 - wallGroup_[-1 - e.j];
    if (hi >= 0 && hi < lo) std::swap(lo, hi);
    // The entries of a pair of bodies mostly follow each other in the list
    if (!contactGroups_.empty())
    {
        const contactGroup& last = contactGroups_.back();
        if (last.lo == lo && last.hi == hi)
        {
            return int(contactGroups_.size()) - 1;
        }
    }
    for (const int g : blockGroups_[lo])
    {
        if (contactGroups_[g].hi == hi) return g;
    }
    blockGroups_[lo].push_back(int(contactGroups_.size()));
    contactGroups_.push_back
    (
        contactGroup
        {
            lo, hi, 0, 0, vector::Zero(), vector::Zero(), 0,
            e.blockI == lo ? e.shift : vector(-e.shift), -1, groupStamp_
        }
    );
    return blockGroups_[lo].back();
}


bool clumpDEM::world::carried(int i, int j, contact& c) const
{
    // The pair's history, stored under i or (the owner is the element first
    // in cell order, which can change) under j with the spring seen from j
    if (i < int(historyBegin_.size()))
    {
        for (int k = historyBegin_[i]; k < historyEnd_[i]; ++k)
        {
            if (histories_[k].j == j)
            {
                c = histories_[k];
                return true;
            }
        }
    }
    if (j >= 0 && j < int(historyBegin_.size()))
    {
        for (int k = historyBegin_[j]; k < historyEnd_[j]; ++k)
        {
            if (histories_[k].j == i)
            {
                c = histories_[k];
                c.j = j;
                c.xi = -c.xi;
                return true;
            }
        }
    }
    return false;
}


void clumpDEM::world::gatherActive()
{
    // Active contacts of the neighbour list -> by owner (counting sort)
    const int nEl = nElements();
    historyBegin_.assign(nEl, 0);
    historyEnd_.assign(nEl, 0);
    for (const neighbour& e : neighbours_)
    {
        if (e.active) ++historyEnd_[e.i];
    }
    int sum = 0;
    for (int i = 0; i < nEl; ++i)
    {
        historyBegin_[i] = sum;
        sum += historyEnd_[i];
        historyEnd_[i] = historyBegin_[i];
    }
    histories_.resize(sum);
    for (const neighbour& e : neighbours_)
    {
        if (e.active) histories_[historyEnd_[e.i]++] = e.c;
    }
}


std::vector<clumpDEM::world::contact> clumpDEM::world::contacts() const
{
    if (historiesGathered_) return histories_;
    std::vector<contact> cs;
    for (const neighbour& e : neighbours_)
    {
        if (e.active) cs.push_back(e.c);
    }
    return cs;
}


void clumpDEM::world::buildNeighbours()
{
    // Pairs within the skin: elements of different blocks (not both fixed)
    // and elements near walls; each pair once, owned by the element first in
    // cell order.  Histories come from the active contacts (gathered).
    const int nEl = nElements();
    const bool twoD = settings_.nDim == 2;
    const double skin = this->skin();
    // Contacts start at a gap of m (settings.contactMargin): a wall contact
    // at ri + m from the plane, a pair at ri + rj + m apart (each element's
    // contact point half the margin out)
    const double m = settings_.contactMargin;

    if (!historiesGathered_) gatherActive();
    historiesGathered_ = false;
    const double cellSize = 2*maxRadius_ + m + skin;
    // Periodic images of the elements near a periodic plane, for the
    // shifts of imageShifts_ (an element within cellSize of the first plane
    // for a + sign, of the second for a - sign)
    const std::vector<vector>* search = &elementPosition_;
    imageElement_.clear();
    imageShift_.clear();
    if (!periodic_.empty())
    {
        searchPosition_ = elementPosition_;
        for (int e = 0; e < nEl; ++e)
        {
            for (size_t k = 0; k < imageShifts_.size(); ++k)
            {
                bool near = true;
                for (size_t d = 0; d < periodic_.size() && near; ++d)
                {
                    const int sg = imageSigns_[k][d];
                    if (sg == 0) continue;
                    const periodicity& p = periodic_[d];
                    const double L = p.translation.norm();
                    const double s = (elementPosition_[e] - p.origin).dot(p.translation)/L;
                    near = sg > 0 ? s < cellSize : s > L - cellSize;
                }
                if (!near) continue;
                searchPosition_.push_back(elementPosition_[e] + imageShifts_[k]);
                imageElement_.push_back(e);
                imageShift_.push_back(imageShifts_[k]);
            }
        }
        search = &searchPosition_;
    }
    const int nSearch = int(search->size());
    cells_.build(*search, cellSize, settings_.nDim);
    const std::vector<int>& items = cells_.items();
    sortedPosition_.resize(nSearch);
    sortedRadius_.resize(nSearch);
    sortedBlock_.resize(nSearch);
    for (int s = 0; s < nSearch; ++s)
    {
        const int k = items[s];
        const int e = k < nEl ? k : imageElement_[k - nEl];
        sortedPosition_[s] = (*search)[k];
        sortedRadius_[s] = elementRadius_[e];
        sortedBlock_[s] = blocks_[elementBlock_[e]].fixed ? -1 - elementBlock_[e] : elementBlock_[e];
    }

    neighbours_.clear();
    const int nw = int(walls_.size());
    const int nz = twoD ? 0 : 1;
    const int nx = cells_.nx(), ny = cells_.ny(), nzc = cells_.nz();
    auto add = [this]
    (
        int i, int j, int bi, int bj, double ri, double rs,
        const vector& shift
    )
    {
        neighbour e
        {
            i, j, bi, bj, ri, rs, false, contact(), 0, shift,
            vector::Zero(), vector::Zero(), -1, -1
        };
        e.active = carried(i, j, e.c);
        neighbours_.push_back(e);
    };
    const vector noShift = vector::Zero();
    std::vector<vector> shifts;
    if (!faces_.empty()) buildFaceGrid(maxRadius_ + m + skin);

    for (int a = 0; a < nSearch; ++a)
    {
        const int i = items[a];
        if (i >= nEl) continue;             // images own no pairs
        const int bi = elementBlock_[i];
        const vector& pi = sortedPosition_[a];
        const double ri = sortedRadius_[a];
        const bool fixedI = sortedBlock_[a] < 0;

        if (!fixedI)
        {
            for (int w = 0; w < nw; ++w)
            {
                const wall& wl = walls_[w];
                if (wallFace_[w] < 0 && (pi - wl.point).dot(wl.normal) < ri + m + skin)
                {
                    add(i, -1 - w, bi, -1, ri + m, ri + m, noShift);
                }
            }
            // The faces near it, in the order of the faces; periodic:
            // also those near its images across the planes it is near
            // (the entry's shift: of the element's image)
            if (!faces_.empty())
            {
                faceShifts(pi, cellSize, shifts);
                const double reach = ri + m + skin;
                for (const vector& S : shifts)
                {
                    const vector pImage = pi + S;
                    const int* f0;
                    const int* f1;
                    facesNear(pImage, f0, f1);
                    for (const int* f = f0; f != f1; ++f)
                    {
                        const wallFace& fc = faces_[*f];
                        const double h = fc.height(pImage);
                        if (h < -reach || h > reach) continue;
                        if
                        (
                            (fc.closest(pImage).x - pImage).squaredNorm()
                         >= reach*reach
                         && h > 0
                        )
                        {
                            continue;
                        }
                        const int w = faceWall_[*f];
                        add(i, -1 - w, bi, -1, ri + m, ri + m, S);
                    }
                }
            }
        }

        int ci, cj, ck;
        cells_.ijk(cells_.cellOf(i), ci, cj, ck);
        const int k0 = std::max(ck - nz, 0), k1 = std::min(ck + nz, nzc - 1);
        const int j0 = std::max(cj - 1, 0), j1 = std::min(cj + 1, ny - 1);
        const int i0 = std::max(ci - 1, 0), i1 = std::min(ci + 1, nx - 1);
        for (int kk = k0; kk <= k1; ++kk)
        for (int jj = j0; jj <= j1; ++jj)
        {
            const int sStart = cells_.start(cells_.index(i0, jj, kk));
            const int s0 = imageElement_.empty() ? std::max(sStart, a + 1) : sStart;
            const int s1 = cells_.start(cells_.index(i1, jj, kk) + 1);
            for (int s = s0; s < s1; ++s)
            {
                // Elements after this one in cell order; images all
                const int k = items[s];
                if (k < nEl && s <= a) continue;
                const int sb = sortedBlock_[s];
                if ((k < nEl && sb == bi) || (fixedI && sb < 0)) continue;
                if (k < nEl && sb == -1 - bi) continue;
                const double rs = ri + sortedRadius_[s] + m;
                const double rc = rs + skin;
                if ((sortedPosition_[s] - pi).squaredNorm() >= rc*rc) continue;
                const int j = k < nEl ? k : imageElement_[k - nEl];
                const int bj = sb < 0 ? -1 - sb : sb;
                if (bj == bi) continue;     // a block never meets its image
                add
                (
                    i, j, bi, bj, ri + 0.5*m, rs,
                    k < nEl ? noShift : imageShift_[k - nEl]
                );
            }
        }
    }

    // The pair group of every entry: its two bodies are fixed until the
    // next build, so each entry finds its group here once, not at every
    // evaluation; and the group's last entry
    if (int(blockGroups_.size()) != nBlocks())
    {
        blockGroups_.assign(nBlocks(), {});
    }
    else
    {
        for (const contactGroup& g : contactGroups_) blockGroups_[g.lo].clear();
    }
    contactGroups_.clear();
    for (int k = 0; k < int(neighbours_.size()); ++k)
    {
        neighbour& e = neighbours_[k];
        e.group = groupOf(e);
        contactGroups_[e.group].last = k;
    }
    for (neighbour& e : neighbours_) e.groupLast = contactGroups_[e.group].last;

    elementPositionAtBuild_ = elementPosition_;
    rebuild_ = false;
}


void clumpDEM::world::computeForces(double h)
{
    // The law's own instance of the contact loop (contactModelKernel<Law>)
    model_->computeForces(*this, h);
}


void clumpDEM::world::buildFaceGrid(double reach)
{
    if (reach == faceGridReach_) return;
    faceGridReach_ = reach;
    vector lo = vector::Constant(1e300), hi = vector::Constant(-1e300);
    for (const wallFace& f : faces_)
    {
        vector a, b;
        f.bounds(a, b);
        lo = lo.cwiseMin(a);
        hi = hi.cwiseMax(b);
    }
    lo.array() -= reach;
    hi.array() += reach;
    const int nd = settings_.nDim;
    // Cells of at least the reach, at most 256 along an axis
    double cell = reach;
    for (int d = 0; d < nd; ++d)
    {
        cell = std::max(cell, (hi[d] - lo[d])/256);
    }
    faceGridOrigin_ = lo;
    faceGridCell_ = cell;
    for (int d = 0; d < 3; ++d)
    {
        faceGridN_[d] =
            d < nd ? std::max(1, int(std::ceil((hi[d] - lo[d])/cell))) : 1;
    }
    const int nx = faceGridN_[0], ny = faceGridN_[1], nz = faceGridN_[2];
    std::vector<int> count(size_t(nx)*ny*nz + 1, 0);
    // Each face in every cell that its box grown by the reach meets
    auto range = [&](const wallFace& f, int i0[3], int i1[3])
    {
        vector a, b;
        f.bounds(a, b);
        for (int d = 0; d < 3; ++d)
        {
            if (d >= nd)
            {
                i0[d] = i1[d] = 0;
                continue;
            }
            i0[d] = std::max(0, int(std::floor((a[d] - reach - lo[d])/cell)));
            i1[d] = std::min(faceGridN_[d] - 1, int(std::floor((b[d] + reach - lo[d])/cell)));
        }
    };
    for (int pass = 0; pass < 2; ++pass)
    {
        if (pass == 1)
        {
            int sum = 0;
            for (size_t c = 0; c + 1 < count.size(); ++c)
            {
                const int k = count[c];
                count[c] = sum;
                sum += k;
            }
            count.back() = sum;
            faceGridStart_ = count;
            faceGridItems_.assign(sum, -1);
        }
        for (int fi = 0; fi < int(faces_.size()); ++fi)
        {
            int i0[3], i1[3];
            range(faces_[fi], i0, i1);
            for (int k = i0[2]; k <= i1[2]; ++k)
            for (int j = i0[1]; j <= i1[1]; ++j)
            for (int i = i0[0]; i <= i1[0]; ++i)
            {
                const size_t c = (size_t(k)*ny + j)*nx + i;
                if (pass == 0) ++count[c];
                else faceGridItems_[count[c]++] = fi;
            }
        }
    }
}


void clumpDEM::world::faceShifts
(
    const vector& p, double reach, std::vector<vector>& shifts
) const
{
    // No shift, and every combination of the translations that bring p
    // across the planes it is within reach of (+T near the first plane,
    // -T near the second)
    shifts.assign(1, vector::Zero());
    for (const periodicity& per : periodic_)
    {
        const double L = per.translation.norm();
        const double s = (p - per.origin).dot(per.translation)/L;
        int sign = 0;
        if (s < reach) sign = 1;
        else if (s > L - reach) sign = -1;
        if (sign == 0) continue;
        const size_t n = shifts.size();
        for (size_t k = 0; k < n; ++k)
        {
            shifts.push_back(shifts[k] + sign*per.translation);
        }
    }
}


void clumpDEM::world::facesNear
(
    const vector& p, const int*& begin, const int*& end
) const
{
    begin = end = nullptr;
    if (faces_.empty() || faceGridStart_.empty()) return;
    int ijk[3];
    for (int d = 0; d < 3; ++d)
    {
        if (faceGridN_[d] == 1)
        {
            ijk[d] = 0;
            continue;
        }
        const double x = (p[d] - faceGridOrigin_[d])/faceGridCell_;
        if (!(x >= 0) || x >= faceGridN_[d]) return;
        ijk[d] = int(x);
    }
    const size_t c =
        (size_t(ijk[2])*faceGridN_[1] + ijk[1])*faceGridN_[0] + ijk[0];
    begin = faceGridItems_.data() + faceGridStart_[c];
    end = faceGridItems_.data() + faceGridStart_[c + 1];
}


void clumpDEM::world::evaluateFaces()
{
    // Runs of face-wall neighbours of one element (built one after the
    // other by buildNeighbours)
    const double notTaken = -1e300;
    const int nn = int(neighbours_.size());
    std::vector<int> run, taken;
    std::vector<vector> points;
    struct candidate { int k; vector x; double dist; bool inside; };
    std::vector<candidate> cs;
    for (int k = 0; k < nn; )
    {
        neighbour& e0 = neighbours_[k];
        if (e0.j >= 0 || wallFace_[-1 - e0.j] < 0)
        {
            ++k;
            continue;
        }
        run.clear();
        for (; k < nn; ++k)
        {
            const neighbour& e = neighbours_[k];
            if (e.i != e0.i || e.j >= 0 || wallFace_[-1 - e.j] < 0) break;
            run.push_back(k);
        }
        const double ri = elementRadius_[e0.i];
        const double tol = 1e-6*ri;

        // Closest points: inside contacts first, then features by distance.
        // Each entry sees the face from the element's image (its shift);
        // points are compared in the element's own frame (x - shift)
        cs.clear();
        for (const int q : run)
        {
            neighbour& e = neighbours_[q];
            e.faceDelta = notTaken;
            const vector pi = elementPosition_[e0.i] + e.shift;
            const wallFace& f = faces_[wallFace_[-1 - e.j]];
            const double h = f.height(pi);
            const wallFace::point c = f.closest(pi);
            if (c.inside ? h <= -e.reachI : h <= 0) continue;
            cs.push_back
            (
                candidate
                {
                    q, vector(c.x - e.shift),
                    c.inside ? h : (c.x - pi).norm(), c.inside
                }
            );
        }
        std::stable_sort
        (
            cs.begin(), cs.end(),
            [](const candidate& a, const candidate& b)
            {
                return a.inside != b.inside ? a.inside : a.dist < b.dist;
            }
        );
        taken.clear();
        points.clear();
        for (const candidate& c : cs)
        {
            bool seen = false;
            for (const vector& x : points)
            {
                if ((c.x - x).norm() <= tol) { seen = true; break; }
            }
            if (!seen && !c.inside)
            {
                for (const int t : taken)
                {
                    const neighbour& et = neighbours_[t];
                    const wallFace& ft = faces_[wallFace_[-1 - et.j]];
                    if
                    (
                        et.faceDelta > notTaken
                     && ft.contains(vector(c.x + et.shift), tol)
                    )
                    {
                        seen = true;
                        break;
                    }
                }
            }
            if (seen) continue;
            neighbour& e = neighbours_[c.k];
            const wallFace& f = faces_[wallFace_[-1 - e.j]];
            e.faceDelta = e.reachI - c.dist;
            e.n = c.inside
              ? vector(-f.normal())
              : vector((c.x - elementPosition_[e0.i])/c.dist);
            if (c.inside) taken.push_back(c.k);
            points.push_back(c.x);
        }

        // Histories: a contact of this element with a face of a surface
        // that ends now, and one with another face of the same surface that
        // starts now, are one contact moving over the faces
        for (const int q : run)
        {
            neighbour& r = neighbours_[q];
            if (r.active || !(r.faceDelta > 0)) continue;
            int best = -1;
            double bestDot = -2;
            for (const int d : run)
            {
                const neighbour& dn = neighbours_[d];
                if
                (
                    !dn.active || dn.faceDelta > 0
                 || wallGroup_[-1 - dn.j] != wallGroup_[-1 - r.j]
                )
                {
                    continue;
                }
                const double dot = r.n.dot(dn.n);
                if (dot > bestDot)
                {
                    bestDot = dot;
                    best = d;
                }
            }
            if (best >= 0)
            {
                neighbour& dn = neighbours_[best];
                r.c = dn.c;
                r.c.j = r.j;
                r.active = true;
                dn.active = false;
            }
        }
    }
}
