/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Description
    The contact loop of world, templated on the contact law so that the
    law's force() is inlined: element positions, neighbour-list rebuild when
    an element moved more than half the skin, overlap and normal of every
    listed pair, the law's force at the middle of the overlap, its sum into
    the blocks' forces and torques (about their centres of mass).

    Instantiated by contactModelKernel<Law>::computeForces (one per law).
\*---------------------------------------------------------------------------*/

#ifndef clumpDEMWorldContactsTemplates_C
#define clumpDEMWorldContactsTemplates_C

#include "world.H"
#include <cmath>

template<class Law>
inline void clumpDEM::world::contactForce
(
    const Law& law, int bi, int bj, const vector& n, const vector& p,
    const contactCoeffs& cc, contact& c, double h, const vector& shiftJ
)
{
    // Relative velocity of i to j at the contact point; n points from i to j
    const block& ki = blocks_[bi];
    // cc: c's coefficients with the dashpots of its pair group
    vector rel = ki.v + ki.omega.cross(p - ki.x);
    if (bj >= 0)
    {
        const block& kj = blocks_[bj];
        rel -= kj.v + kj.omega.cross(p - shiftJ - kj.x);
    }
    const double vn = rel.dot(n);
    const vector vt = rel - vn*n;

    double Fn;
    vector Ft;
    law.force(cc, c.delta, vn, n, vt, c.xi, h, Fn, Ft);
    ++nContactEvaluations_;

    const vector F = Ft - Fn*n;          // on element i
    force_[bi] += F;
    torque_[bi] += (p - ki.x).cross(F);
    if (bj >= 0)
    {
        force_[bj] -= F;
        torque_[bj] -= (p - shiftJ - blocks_[bj].x).cross(F);
    }
}


inline void clumpDEM::world::lubricationForce
(
    const neighbour& e, const vector& n, const vector& pi, double ri,
    double gap, double Rstar
)
{
    const double c = lubrication_.coefficient(Rstar, gap);
    if (c <= 0) return;
    ++nLubricated_;
    // At the middle of the gap; n from i to j, vn > 0 closing
    const vector p = pi + (ri + 0.5*gap)*n;
    const block& ki = blocks_[e.blockI];
    vector rel = ki.v + ki.omega.cross(p - ki.x);
    if (e.blockJ >= 0)
    {
        const block& kj = blocks_[e.blockJ];
        rel -= kj.v + kj.omega.cross(p - e.shift - kj.x);
    }
    const vector F = -c*rel.dot(n)*n;        // on element i
    force_[e.blockI] += F;
    torque_[e.blockI] += (p - ki.x).cross(F);
    if (e.blockJ >= 0)
    {
        force_[e.blockJ] -= F;
        torque_[e.blockJ] -= (p - e.shift - blocks_[e.blockJ].x).cross(F);
    }
}


template<class Law>
void clumpDEM::world::computeForcesWith(const Law& law, double h)
{
    const int nb = nBlocks();
    const bool twoD = settings_.nDim == 2;

    // Element world positions, once per sub-step, and how far they moved
    // since the neighbour list was built
    const double half = 0.5*skin();
    bool moved = rebuild_ || int(elementPositionAtBuild_.size()) != nElements();
    for (int b = 0; b < nb; ++b)
    {
        force_[b].setZero();
        torque_[b].setZero();
        const tensor& R = rotation_[b];
        const vector& x = blocks_[b].x;
        for (int i = blockStart_[b]; i < blockStart_[b + 1]; ++i)
        {
            elementPosition_[i] = x + R*elementOffset_[i];
        }
    }
    if (!moved)
    {
        for (int i = 0; i < nElements(); ++i)
        {
            if ((elementPosition_[i] - elementPositionAtBuild_[i]).squaredNorm() > half*half)
            {
                moved = true;
                break;
            }
        }
    }
    if (moved) buildNeighbours();
    if (!faces_.empty()) evaluateFaces();

    // Pass 1: overlap, normal and point of every listed pair; the active
    // ones into their pair groups, the film force on those in its range
    const bool lubricating = lubrication_.on();
    const double margin = settings_.contactMargin;
    for (const contactGroup& g : contactGroups_) blockGroups_[g.lo].clear();
    contactGroups_.clear();
    activeNeighbours_.clear();
    if (int(blockGroups_.size()) != nb) blockGroups_.assign(nb, {});
    int nActive = 0;
    for (neighbour& e : neighbours_)
    {
        const vector& pi = elementPosition_[e.i];
        vector n;
        double delta;
        if (e.j >= 0)
        {
            const vector d = elementPosition_[e.j] + e.shift - pi;
            const double d2 = d.squaredNorm();
            if (d2 >= e.contactDistance*e.contactDistance)
            {
                e.active = false;
                if (lubricating)
                {
                    const double dist = std::sqrt(d2);
                    const double ri = elementRadius_[e.i];
                    const double rj = elementRadius_[e.j];
                    lubricationForce
                    (
                        e, d/dist, pi, ri, dist - ri - rj, rStar(ri, rj)
                    );
                }
                continue;
            }
            const double dist = std::sqrt(d2);
            delta = e.contactDistance - dist;
            n = dist > 0 ? vector(d/dist) : vector::UnitX();
        }
        else if (wallFace_[-1 - e.j] >= 0)
        {
            // A wall face: overlap and normal from evaluateFaces
            delta = e.faceDelta;
            if (delta <= 0)
            {
                e.active = false;
                if (lubricating && delta > -1e300)
                {
                    const double ri = elementRadius_[e.i];
                    lubricationForce(e, e.n, pi, ri, margin - delta, ri);
                }
                continue;
            }
            n = e.n;
        }
        else
        {
            const wall& wl = walls_[-1 - e.j];
            delta = e.reachI - (pi - wl.point).dot(wl.normal);
            if (delta <= 0)
            {
                e.active = false;
                if (lubricating)
                {
                    const double ri = elementRadius_[e.i];
                    lubricationForce
                    (
                        e, -wl.normal, pi, ri, margin - delta, ri
                    );
                }
                continue;
            }
            n = -wl.normal;
        }
        const vector p = pi + (e.reachI - 0.5*delta)*n;
        if (!e.active)
        {
            // A new contact: no history; its effective mass from where it
            // starts, kept to its end
            const double mstar = massAt(e.blockI, e.blockJ, n, p, e.shift);
            e.c = contact{e.j, vector::Zero(), 0, mstar, coeffsFor(e.i, e.j, mstar)};
            e.active = true;
        }
        e.c.delta = delta;
        e.n = n;
        e.p = p;
        e.group = groupOf(e);
        activeNeighbours_.push_back(int(&e - neighbours_.data()));
        contactGroup& g = contactGroups_[e.group];
        const double k = e.c.c.kn;
        ++g.n;
        g.K += k;
        // the point as seen from lo (i is hi: lo is j, at its position +
        // shift in this pair)
        g.kp += k*(e.blockI == g.lo ? p : vector(p - e.shift));
        g.kNormal += (e.blockI == g.lo ? k : -k)*n;
        ++nActive;
    }
    nActiveContacts_ = nActive;

    // The contacts between two bodies act in parallel: their dashpots
    // share the pair's effective mass M (at the kn-weighted centre of the
    // points) in proportion to kn, m*_k = M kn_k/K (massPerK = M/K > 0), so
    // that the group's damping ratio is the material's (a plate landing flat
    // rebounds with e). A lone contact keeps its own m* (from its start), and
    // so do contacts whose normals disagree (|sum kn n| < K/2: a block held
    // from opposite sides), which are not in parallel
    for (contactGroup& g : contactGroups_)
    {
        const double kn = g.kNormal.norm();
        if (g.n < 2 || kn < 0.5*g.K) continue;
        const vector nm = g.kNormal/kn;
        const int bj = g.hi >= 0 ? g.hi : -1;
        g.massPerK = massAt(g.lo, bj, nm, g.kp/g.K, g.shiftHi)/g.K;
    }

    // Pass 2: the forces
    for (const int k : activeNeighbours_)
    {
        neighbour& e = neighbours_[k];
        const contactGroup& g = contactGroups_[e.group];
        if (!(g.massPerK > 0))
        {
            contactForce(law, e.blockI, e.blockJ, e.n, e.p, e.c.c, e.c, h, e.shift);
            continue;
        }
        contactCoeffs cc = e.c.c;
        const double f = std::sqrt(g.massPerK*cc.kn/e.c.mass);
        cc.cn *= f;
        cc.ct *= f;
        contactForce(law, e.blockI, e.blockJ, e.n, e.p, cc, e.c, h, e.shift);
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

#endif
