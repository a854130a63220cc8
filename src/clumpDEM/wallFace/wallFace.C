/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "wallFace.H"
#include <algorithm>
#include <cmath>

namespace
{

// Closest point of the segment a-b to p, and its parameter t in [0, 1]
clumpDEM::vector onSegment
(
    const clumpDEM::vector& a, const clumpDEM::vector& b,
    const clumpDEM::vector& p, double& t
)
{
    const clumpDEM::vector ab = b - a;
    const double l2 = ab.squaredNorm();
    t = l2 > 0 ? std::min(std::max((p - a).dot(ab)/l2, 0.0), 1.0) : 0.0;
    return a + t*ab;
}

} // End anonymous namespace


clumpDEM::wallFace::wallFace(const wall& wl, int nDim)
:
    centre_(wl.point),
    normal_(wl.normal.normalized()),
    twoD_(nDim == 2),
    size_(0)
{
    if (twoD_)
    {
        // The two vertices farthest apart in the plane (the face's two
        // edges along z collapse to its end points)
        double best = -1;
        vector a = vector::Zero(), b = vector::Zero();
        for (const vector& p : wl.polygon)
        {
            for (const vector& q : wl.polygon)
            {
                const double d =
                    std::hypot(p.x() - q.x(), p.y() - q.y());
                if (d > best)
                {
                    best = d;
                    a = p;
                    b = q;
                }
            }
        }
        if (!(best > 0))
        {
            throw inputError("wall face " + wl.name + ": no extent in the plane");
        }
        a.z() = b.z() = 0;
        // Ordered along the tangent t = z x n (independent of the input)
        const vector t = vector::UnitZ().cross(normal_);
        if ((b - a).dot(t) < 0) std::swap(a, b);
        v_ = {a, b};
        centre_.z() = 0;
        normal_.z() = 0;
        normal_.normalize();
    }
    else
    {
        if (wl.polygon.size() < 3)
        {
            throw inputError("wall face " + wl.name + ": fewer than 3 vertices");
        }
        v_ = wl.polygon;
    }
    for (const vector& p : v_)
    {
        size_ = std::max(size_, (p - centre_).norm());
    }
}


clumpDEM::wallFace::point clumpDEM::wallFace::closest(const vector& p) const
{
    if (twoD_)
    {
        vector q(p.x(), p.y(), 0);
        double t;
        vector c = onSegment(v_[0], v_[1], q, t);
        c.z() = p.z();
        return point{c, t > 0 && t < 1};
    }

    const vector q = p - height(p)*normal_;
    const int n = int(v_.size());
    // Inside one triangle of the fan (C, v_k, v_k+1), on either winding
    for (int k = 0; k < n; ++k)
    {
        const vector& a = v_[k];
        const vector& b = v_[(k + 1) % n];
        const double s = (a - centre_).cross(b - centre_).dot(normal_);
        if (s == 0) continue;
        const double e0 = (a - centre_).cross(q - centre_).dot(normal_);
        const double e1 = (b - a).cross(q - a).dot(normal_);
        const double e2 = (centre_ - b).cross(q - b).dot(normal_);
        if (s > 0 ? (e0 >= 0 && e1 >= 0 && e2 >= 0)
                  : (e0 <= 0 && e1 <= 0 && e2 <= 0))
        {
            return point{q, true};
        }
    }
    // Else the closest point of the boundary
    vector best = v_[0];
    double d2 = 1e300;
    for (int k = 0; k < n; ++k)
    {
        double t;
        const vector c = onSegment(v_[k], v_[(k + 1) % n], p, t);
        const double e2 = (c - p).squaredNorm();
        if (e2 < d2)
        {
            d2 = e2;
            best = c;
        }
    }
    return point{best, false};
}


double clumpDEM::wallFace::distance(const vector& p, double r) const
{
    const point c = closest(p);
    const double h = height(p);
    if (c.inside) return h < -r ? 1e300 : h;
    return h <= 0 ? 1e300 : (c.x - p).norm();
}


bool clumpDEM::wallFace::contains(const vector& x, double tol) const
{
    if (std::abs(height(x)) > tol) return false;
    if (twoD_)
    {
        const vector q(x.x(), x.y(), 0);
        double t;
        const vector c = onSegment(v_[0], v_[1], q, t);
        return (c - q).norm() <= tol;
    }
    const point c = closest(x);
    return c.inside || (c.x - (x - height(x)*normal_)).norm() <= tol;
}


void clumpDEM::wallFace::bounds(vector& lo, vector& hi) const
{
    lo = hi = v_[0];
    for (const vector& p : v_)
    {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
}
