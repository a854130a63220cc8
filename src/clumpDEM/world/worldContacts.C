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


clumpDEM::world::contact clumpDEM::world::carried(int i, int j) const
{
    // The pair's history of the last sub-step, stored under i or (when the
    // cell order made j the owner) under j with the spring seen from j
    if (i < int(cBeginOld_.size()))
    {
        for (int k = cBeginOld_[i]; k < cEndOld_[i]; ++k)
        {
            if (contactsOld_[k].j == j) return contactsOld_[k];
        }
        if (j >= 0)
        {
            for (int k = cBeginOld_[j]; k < cEndOld_[j]; ++k)
            {
                if (contactsOld_[k].j == i)
                {
                    contact c = contactsOld_[k];
                    c.j = j;
                    c.xi = -c.xi;
                    return c;
                }
            }
        }
    }
    return contact{j, vector::Zero(), 0, coeffsFor(i, j)};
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
    const int nEl = nElements();
    const int nb = nBlocks();
    const bool twoD = settings_.nDim == 2;

    // Element world positions, once per sub-step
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

    cells_.build(elPos_, 2*maxRadius_, settings_.nDim);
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

    contacts_.swap(contactsOld_);
    cBegin_.swap(cBeginOld_);
    cEnd_.swap(cEndOld_);
    contacts_.clear();
    cBegin_.resize(nEl);
    cEnd_.resize(nEl);

    const int nw = int(walls_.size());
    const int nz = twoD ? 0 : 1;
    const int nx = cells_.nx(), ny = cells_.ny(), nzc = cells_.nz();

    // Elements in cell order: neighbours' data is near in memory
    for (int a = 0; a < nEl; ++a)
    {
        const int i = items[a];
        cBegin_[i] = int(contacts_.size());
        const int bi = elBlock_[i];
        const vector pi = sPos_[a];
        const double ri = sRad_[a];
        const bool fixedI = sBlock_[a] < 0;

        // Walls
        if (!fixedI)
        {
            for (int w = 0; w < nw; ++w)
            {
                const wall& wl = walls_[w];
                const double d = (pi - wl.point).dot(wl.normal);
                const double delta = ri - d;
                if (delta <= 0) continue;
                contacts_.push_back(carried(i, -1 - w));
                contact& c = contacts_.back();
                c.delta = delta;
                const vector n = -wl.normal;
                const vector p = pi + (ri - 0.5*delta)*n;
                contactForce(law, bi, -1, n, p, c, h);
            }
        }

        // Other blocks' elements in this and the neighbouring cells; each
        // pair once, owned by the element first in cell order (s > a)
        int ci, cj, ck;
        cells_.ijk(cells_.cellOf(i), ci, cj, ck);
        const int k0 = std::max(ck - nz, 0), k1 = std::min(ck + nz, nzc - 1);
        const int j0 = std::max(cj - 1, 0), j1 = std::min(cj + 1, ny - 1);
        const int i0 = std::max(ci - 1, 0), i1 = std::min(ci + 1, nx - 1);
        for (int kk = k0; kk <= k1; ++kk)
        for (int jj = j0; jj <= j1; ++jj)
        {
            const int s0 = std::max(cells_.start(cells_.index(i0, jj, kk)), a + 1);
            const int s1 = cells_.start(cells_.index(i1, jj, kk) + 1);
            for (int s = s0; s < s1; ++s)
            {
                const int sb = sBlock_[s];
                if (sb == bi || (fixedI && sb < 0) || sb == -1 - bi) continue;
                const vector d = sPos_[s] - pi;
                const double rs = ri + sRad_[s];
                const double d2 = d.squaredNorm();
                if (d2 >= rs*rs) continue;
                const int bj = sb < 0 ? -1 - sb : sb;

                const double dist = std::sqrt(d2);
                contacts_.push_back(carried(i, items[s]));
                contact& c = contacts_.back();
                c.delta = rs - dist;
                const vector n = dist > 0 ? vector(d/dist) : vector::UnitX();
                const vector p = pi + (ri - 0.5*c.delta)*n;
                contactForce(law, bi, bj, n, p, c, h);
            }
        }
        cEnd_[i] = int(contacts_.size());
    }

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
