/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Description
    The contact loop of world, templated on the contact law so that the
    law's force() is inlined: element positions, neighbour-list rebuild when
    an element moved more than half the skin, overlap and normal of every
    listed pair, the law's force at the middle of the overlap, its sum into
    the blocks' forces and torques (about their centres of mass).  One pass
    over the list: a contact's force follows as soon as its pair group is
    complete (the pass is beyond the group's last entry), in the list's
    order, while the entries are in the cache.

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
    const body& ki = bodies_[bi];
    // cc: c's coefficients with the dashpots of its pair group
    vector rel = ki.v + ki.omega.cross(p - ki.x);
    if (bj >= 0)
    {
        const body& kj = bodies_[bj];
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
        torque_[bj] -= (p - shiftJ - bodies_[bj].x).cross(F);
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
        const block& k = blocks_[b];
        body& kb = bodies_[b];
        kb.x = k.x;
        kb.v = k.v;
        kb.omega = k.omega;
        kb.inverseMass = k.fixed ? 0 : 1/k.mass;
        const tensor& R = rotation_[b];
        const vector& x = k.x;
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

    // One pass over the list: overlap, normal and point of every listed
    // pair, the active ones into their pair groups, the film force on
    // those in its range; and the forces of the active contacts, in the
    // list's order, as soon as the groups they are in are complete (the
    // pass is beyond the group's last entry), while their entries are
    // still in the cache
    const bool lubricating = lubrication_.on();
    const double margin = settings_.contactMargin;
    // (a group's sums are reset by its first active contact of this
    // evaluation: one that has not seen this stamp)
    ++groupStamp_;
    activeNeighbours_.clear();
    int nActive = 0;

    // Overlap, normal and point of entry e; if active, into its group
    auto evaluate = [&](neighbour& e)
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
                // (not written when it is already: the entry stays clean)
                if (e.active) e.active = false;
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
                return;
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
                if (e.active) e.active = false;
                if (lubricating && delta > -1e300)
                {
                    const double ri = elementRadius_[e.i];
                    lubricationForce(e, e.n, pi, ri, margin - delta, ri);
                }
                return;
            }
            n = e.n;
        }
        else
        {
            const wall& wl = walls_[-1 - e.j];
            delta = e.reachI - (pi - wl.point).dot(wl.normal);
            if (delta <= 0)
            {
                if (e.active) e.active = false;
                if (lubricating)
                {
                    const double ri = elementRadius_[e.i];
                    lubricationForce
                    (
                        e, -wl.normal, pi, ri, margin - delta, ri
                    );
                }
                return;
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
        activeNeighbours_.push_back(int(&e - neighbours_.data()));
        contactGroup& g = contactGroups_[e.group];
        if (g.stamp != groupStamp_)
        {
            // The group's first active contact: sums from zero, hi seen
            // from lo through this contact's shift
            g.stamp = groupStamp_;
            g.n = 0;
            g.K = 0;
            g.kp.setZero();
            g.kNormal.setZero();
            g.massPerK = 0;
            g.shiftHi = e.blockI == g.lo ? e.shift : vector(-e.shift);
        }
        const double k = e.c.c.kn;
        ++g.n;
        g.K += k;
        // the point as seen from lo (i is hi: lo is j, at its position +
        // shift in this pair)
        g.kp += k*(e.blockI == g.lo ? p : vector(p - e.shift));
        g.kNormal += (e.blockI == g.lo ? k : -k)*n;
        ++nActive;
    };

    // The contacts between two bodies act in parallel: their dashpots
    // share the pair's effective mass M (at the kn-weighted centre of the
    // points) in proportion to kn, m*_k = M kn_k/K (massPerK = M/K > 0), so
    // that the group's damping ratio is the material's (a plate landing flat
    // rebounds with e). A lone contact keeps its own m* (from its start), and
    // so do contacts whose normals disagree (|sum kn n| < K/2: a block held
    // from opposite sides), which are not in parallel
    auto share = [&](contactGroup& g)
    {
        const double kn = g.kNormal.norm();
        if (g.n < 2 || kn < 0.5*g.K) return;
        const vector nm = g.kNormal/kn;
        const int bj = g.hi >= 0 ? g.hi : -1;
        g.massPerK = massAt(g.lo, bj, nm, g.kp/g.K, g.shiftHi)/g.K;
    };

    // The force of active entry e (its group complete)
    auto contactForceOf = [&](neighbour& e)
    {
        const contactGroup& g = contactGroups_[e.group];
        contactCoeffs cc = e.c.c;
        if (g.massPerK > 0)
        {
            const double f = std::sqrt(g.massPerK*cc.kn/e.c.mass);
            cc.cn *= f;
            cc.ct *= f;
        }
        contactForce(law, e.blockI, e.blockJ, e.n, e.p, cc, e.c, h, e.shift);
    };

    // The film forces are summed into the blocks during the pass: the
    // contact forces then wait for its end, added after them as they
    // always were
    const int nn = int(neighbours_.size());
    int next = 0;
    for (int a = 0; a < nn; ++a)
    {
        neighbour& e = neighbours_[a];
        evaluate(e);
        if (e.groupLast == a)
        {
            contactGroup& g = contactGroups_[e.group];
            if (g.stamp == groupStamp_) share(g);
        }
        if (lubricating) continue;
        while (next < int(activeNeighbours_.size()))
        {
            neighbour& en = neighbours_[activeNeighbours_[next]];
            if (en.groupLast > a) break;
            contactForceOf(en);
            ++next;
        }
    }
    for (; next < int(activeNeighbours_.size()); ++next)
    {
        contactForceOf(neighbours_[activeNeighbours_[next]]);
    }
    nActiveContacts_ = nActive;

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
