#include "world.H"
#include "linearSpringDashpot.H"
#include "hertzMindlin.H"
#include <cmath>

clumpDEM::contactCoeffs clumpDEM::world::coeffsFor(int i, int j) const
{
    const int bi = elBlock_[i];
    const int mi = blocks_[bi].materialI;
    if (j < 0)
    {
        return model_->coeffs
        (
            wallPairOf(mi, -1 - j), elRadius_[i], massStar(bi, -1)
        );
    }
    const int bj = elBlock_[j];
    return model_->coeffs
    (
        pairOf(mi, blocks_[bj].materialI),
        rStar(elRadius_[i], elRadius_[j]),
        massStar(bi, bj)
    );
}


bool clumpDEM::world::carried(int i, int j, contact& c) const
{
    // The pair's history, stored under i or (the owner is the element first
    // in cell order, which can change) under j with the spring seen from j
    if (i < int(cBeginOld_.size()))
    {
        for (int k = cBeginOld_[i]; k < cEndOld_[i]; ++k)
        {
            if (contactsOld_[k].j == j)
            {
                c = contactsOld_[k];
                return true;
            }
        }
    }
    if (j >= 0 && j < int(cBeginOld_.size()))
    {
        for (int k = cBeginOld_[j]; k < cEndOld_[j]; ++k)
        {
            if (contactsOld_[k].j == i)
            {
                c = contactsOld_[k];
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
    cBeginOld_.assign(nEl, 0);
    cEndOld_.assign(nEl, 0);
    for (const neighbour& e : nbr_)
    {
        if (e.active) ++cEndOld_[e.i];
    }
    int sum = 0;
    for (int i = 0; i < nEl; ++i)
    {
        cBeginOld_[i] = sum;
        sum += cEndOld_[i];
        cEndOld_[i] = cBeginOld_[i];
    }
    contactsOld_.resize(sum);
    for (const neighbour& e : nbr_)
    {
        if (e.active) contactsOld_[cEndOld_[e.i]++] = e.c;
    }
}


std::vector<clumpDEM::world::contact> clumpDEM::world::contacts() const
{
    if (gathered_) return contactsOld_;
    std::vector<contact> cs;
    for (const neighbour& e : nbr_)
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
    const double skin = settings_.neighbourSkin*maxRadius_;
    // Contacts start at a gap of m (settings.contactMargin): a wall contact
    // at ri + m from the plane, a pair at ri + rj + m apart (each element's
    // contact point half the margin out)
    const double m = settings_.contactMargin;

    if (!gathered_) gatherActive();
    gathered_ = false;
    cells_.build(elPos_, 2*maxRadius_ + m + skin, settings_.nDim);
    const std::vector<int>& items = cells_.items();
    sPos_.resize(nEl);
    sRad_.resize(nEl);
    sBlock_.resize(nEl);
    for (int s = 0; s < nEl; ++s)
    {
        const int e = items[s];
        sPos_[s] = elPos_[e];
        sRad_[s] = elRadius_[e];
        sBlock_[s] = blocks_[elBlock_[e]].fixed ? -1 - elBlock_[e] : elBlock_[e];
    }

    nbr_.clear();
    const int nw = int(walls_.size());
    const int nz = twoD ? 0 : 1;
    const int nx = cells_.nx(), ny = cells_.ny(), nzc = cells_.nz();
    auto add = [this](int i, int j, int bi, int bj, double ri, double rs)
    {
        neighbour e{i, j, bi, bj, ri, rs, false, contact()};
        e.active = carried(i, j, e.c);
        nbr_.push_back(e);
    };

    for (int a = 0; a < nEl; ++a)
    {
        const int i = items[a];
        const int bi = elBlock_[i];
        const vector& pi = sPos_[a];
        const double ri = sRad_[a];
        const bool fixedI = sBlock_[a] < 0;

        if (!fixedI)
        {
            for (int w = 0; w < nw; ++w)
            {
                const wall& wl = walls_[w];
                if ((pi - wl.point).dot(wl.normal) < ri + m + skin)
                {
                    add(i, -1 - w, bi, -1, ri + m, ri + m);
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
            const int s0 =
                std::max(cells_.start(cells_.index(i0, jj, kk)), a + 1);
            const int s1 = cells_.start(cells_.index(i1, jj, kk) + 1);
            for (int s = s0; s < s1; ++s)
            {
                const int sb = sBlock_[s];
                if (sb == bi || (fixedI && sb < 0) || sb == -1 - bi) continue;
                const double rs = ri + sRad_[s] + m;
                const double rc = rs + skin;
                if ((sPos_[s] - pi).squaredNorm() >= rc*rc) continue;
                add(i, items[s], bi, sb < 0 ? -1 - sb : sb, ri + 0.5*m, rs);
            }
        }
    }
    elPosBuild_ = elPos_;
    rebuild_ = false;
}


template<class Law>
inline void clumpDEM::world::contactForce
(
    const Law& law, int bi, int bj, const vector& n, const vector& p,
    contact& c, double h
)
{
    // Relative velocity of i to j at the contact point; n points from i to j
    const block& ki = blocks_[bi];
    vector rel = ki.v + ki.omega.cross(p - ki.x);
    if (bj >= 0)
    {
        const block& kj = blocks_[bj];
        rel -= kj.v + kj.omega.cross(p - kj.x);
    }
    const double vn = rel.dot(n);
    const vector vt = rel - vn*n;

    double Fn;
    vector Ft;
    law.force(c.c, c.delta, vn, n, vt, c.xi, h, Fn, Ft);
    ++nContactEvaluations_;

    const vector F = Ft - Fn*n;          // on element i
    force_[bi] += F;
    torque_[bi] += (p - ki.x).cross(F);
    if (bj >= 0)
    {
        force_[bj] -= F;
        torque_[bj] -= (p - blocks_[bj].x).cross(F);
    }
}


void clumpDEM::world::computeForces(double h)
{
    // Dispatch once per sub-step to the law's inlined force
    if (auto* l = dynamic_cast<const linearSpringDashpot*>(model_.get()))
    {
        computeForcesWith(*l, h);
    }
    else if (auto* l = dynamic_cast<const hertzMindlin*>(model_.get()))
    {
        computeForcesWith(*l, h);
    }
    else
    {
        computeForcesWith(*model_, h);
    }
}


template<class Law>
void clumpDEM::world::computeForcesWith(const Law& law, double h)
{
    const int nb = nBlocks();
    const bool twoD = settings_.nDim == 2;

    // Element world positions, once per sub-step, and how far they moved
    // since the neighbour list was built
    const double half = 0.5*settings_.neighbourSkin*maxRadius_;
    bool moved = rebuild_ || int(elPosBuild_.size()) != nElements();
    for (int b = 0; b < nb; ++b)
    {
        force_[b].setZero();
        torque_[b].setZero();
        const tensor& R = rot_[b];
        const vector& x = blocks_[b].x;
        for (int i = blockStart_[b]; i < blockStart_[b + 1]; ++i)
        {
            elPos_[i] = x + R*elOffset_[i];
        }
    }
    if (!moved)
    {
        for (int i = 0; i < nElements(); ++i)
        {
            if ((elPos_[i] - elPosBuild_[i]).squaredNorm() > half*half)
            {
                moved = true;
                break;
            }
        }
    }
    if (moved) buildNeighbours();

    int nActive = 0;
    for (neighbour& e : nbr_)
    {
        const vector& pi = elPos_[e.i];
        vector n;
        double delta;
        if (e.j >= 0)
        {
            const vector d = elPos_[e.j] - pi;
            const double d2 = d.squaredNorm();
            if (d2 >= e.rs*e.rs)
            {
                e.active = false;
                continue;
            }
            const double dist = std::sqrt(d2);
            delta = e.rs - dist;
            n = dist > 0 ? vector(d/dist) : vector::UnitX();
        }
        else
        {
            const wall& wl = walls_[-1 - e.j];
            delta = e.ri - (pi - wl.point).dot(wl.normal);
            if (delta <= 0)
            {
                e.active = false;
                continue;
            }
            n = -wl.normal;
        }
        if (!e.active)
        {
            // A new contact: no history
            e.c = contact{e.j, vector::Zero(), 0, coeffsFor(e.i, e.j)};
            e.active = true;
        }
        e.c.delta = delta;
        const vector p = pi + (e.ri - 0.5*delta)*n;
        contactForce(law, e.bi, e.bj, n, p, e.c, h);
        ++nActive;
    }
    nActive_ = nActive;

    if (twoD)
    {
        for (int b = 0; b < nb; ++b)
        {
            force_[b].z() = 0;
            torque_[b].x() = 0;
            torque_[b].y() = 0;
        }
    }
}
