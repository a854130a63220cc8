/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Description
    unionIntegrator: moments of the union of discs and of spheres
    (method in unionIntegrator.H).
\*---------------------------------------------------------------------------*/

#include "unionIntegrator.H"
#include <algorithm>
#include <cmath>
#include <map>

namespace
{

using clumpDEM::element;

const double pi = 3.14159265358979323846;

//- Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n), cached
const std::pair<std::vector<double>, std::vector<double>>& gauss(int n)
{
    static std::map<int, std::pair<std::vector<double>, std::vector<double>>>
        cache;
    auto it = cache.find(n);
    if (it != cache.end()) return it->second;

    std::vector<double> x(n), w(n);
    for (int i = 0; i < n; ++i)
    {
        double z = std::cos(pi*(i + 0.75)/(n + 0.5));
        double dp = 1;
        for (int iter = 0; iter < 100; ++iter)
        {
            double p0 = 1, p1 = z;
            for (int k = 2; k <= n; ++k)
            {
                const double p2 = ((2*k - 1)*z*p1 - (k - 1)*p0)/k;
                p0 = p1;
                p1 = p2;
            }
            dp = n*(z*p1 - p0)/(z*z - 1);
            const double dz = p1/dp;
            z -= dz;
            if (std::abs(dz) < 1e-16) break;
        }
        x[i] = z;
        w[i] = 2/((1 - z*z)*dp*dp);
    }
    return cache[n] = {x, w};
}

//- Integrate f(y) (an array of N values) over [a, b] with
//  y = (a+b)/2 - (b-a)/2 cos t, Gauss-Legendre in t, order doubled until the
//  change relative to scale[k] is below relTol
template<int N, class F>
std::array<double, N> integrate
(
    double a, double b, const F& f, const std::array<double, N>& scale,
    double relTol
)
{
    std::array<double, N> prev{};
    const double m = 0.5*(a + b), hw = 0.5*(b - a);
    for (int n = 8; ; n *= 2)
    {
        const auto& g = gauss(n);
        std::array<double, N> sum{};
        for (int i = 0; i < n; ++i)
        {
            const double t = 0.5*pi*(g.first[i] + 1);
            const double wt = 0.5*pi*g.second[i]*hw*std::sin(t);
            const std::array<double, N> v = f(m - hw*std::cos(t));
            for (int k = 0; k < N; ++k) sum[k] += wt*v[k];
        }
        double err = 0;
        for (int k = 0; k < N; ++k)
        {
            err = std::max(err, std::abs(sum[k] - prev[k])/scale[k]);
        }
        if (n > 8 && (err < relTol || n >= 1024)) return sum;
        prev = sum;
    }
}

void addBreak(std::vector<double>& br, double v, double lo, double hi)
{
    if (v > lo && v < hi) br.push_back(v);
}

//- Sorted breakpoints with near duplicates removed
std::vector<double> tidy(std::vector<double> br, double tol)
{
    std::sort(br.begin(), br.end());
    std::vector<double> out;
    for (double v : br)
    {
        if (out.empty() || v - out.back() > tol) out.push_back(v);
    }
    return out;
}

struct disc { double x, y, r; };

//- Area, int x, int y, int xx, int yy, int xy of a union of discs
std::array<double, 6> discUnion
(
    const std::vector<disc>& ds, double relTol,
    std::vector<std::pair<double, double>>& work
)
{
    double lo = 1e300, hi = -1e300, L = 0;
    for (const disc& d : ds)
    {
        lo = std::min(lo, d.y - d.r);
        hi = std::max(hi, d.y + d.r);
        L = std::max(L, d.r);
    }
    std::vector<double> br{lo, hi};
    for (const disc& d : ds)
    {
        addBreak(br, d.y - d.r, lo, hi);
        addBreak(br, d.y + d.r, lo, hi);
    }
    for (size_t i = 0; i < ds.size(); ++i)
    {
        for (size_t j = i + 1; j < ds.size(); ++j)
        {
            const double dx = ds[j].x - ds[i].x, dy = ds[j].y - ds[i].y;
            const double d = std::sqrt(dx*dx + dy*dy);
            if (d >= ds[i].r + ds[j].r || d <= std::abs(ds[i].r - ds[j].r))
            {
                continue;
            }
            const double a =
                (d*d + ds[i].r*ds[i].r - ds[j].r*ds[j].r)/(2*d);
            const double h = std::sqrt(std::max(0.0, ds[i].r*ds[i].r - a*a));
            const double cy = ds[i].y + a*dy/d;
            addBreak(br, cy + h*dx/d, lo, hi);
            addBreak(br, cy - h*dx/d, lo, hi);
        }
    }
    br = tidy(br, 1e-14*(hi - lo));

    double cx = 0;
    for (const disc& d : ds) cx += d.x/ds.size();
    const double A0 = pi*L*L;
    const double ext = (hi - lo) + std::abs(cx) + std::abs(0.5*(hi + lo));
    const std::array<double, 6> scale
        {A0, A0*ext, A0*ext, A0*ext*ext, A0*ext*ext, A0*ext*ext};

    auto slice = [&](double y) -> std::array<double, 6>
    {
        work.clear();
        for (const disc& d : ds)
        {
            const double s2 = d.r*d.r - (y - d.y)*(y - d.y);
            if (s2 > 0)
            {
                const double s = std::sqrt(s2);
                work.push_back({d.x - s, d.x + s});
            }
        }
        std::sort(work.begin(), work.end());
        double len = 0, mx = 0, mxx = 0;
        size_t k = 0;
        while (k < work.size())
        {
            const double a = work[k].first;
            double b = work[k].second;
            ++k;
            while (k < work.size() && work[k].first <= b)
            {
                b = std::max(b, work[k].second);
                ++k;
            }
            len += b - a;
            mx += 0.5*(b*b - a*a);
            mxx += (b*b*b - a*a*a)/3;
        }
        return {len, mx, y*len, mxx, y*y*len, y*mx};
    };

    std::array<double, 6> total{};
    for (size_t p = 0; p + 1 < br.size(); ++p)
    {
        const auto part =
            integrate<6>(br[p], br[p + 1], slice, scale, relTol);
        for (int k = 0; k < 6; ++k) total[k] += part[k];
    }
    return total;
}

} // End anonymous namespace


clumpDEM::unionIntegrator::moments clumpDEM::unionIntegrator::discs
(
    const std::vector<element>& els, double relTol
)
{
    std::vector<disc> ds;
    for (const element& e : els) ds.push_back({e.offset.x(), e.offset.y(), e.radius});
    std::vector<std::pair<double, double>> work;
    const std::array<double, 6> m = discUnion(ds, relTol, work);
    return {m[0], m[1], m[2], 0, m[3], m[4], 0, m[5], 0, 0};
}


clumpDEM::unionIntegrator::moments clumpDEM::unionIntegrator::spheres
(
    const std::vector<element>& els, double relTol
)
{
    double lo = 1e300, hi = -1e300, R = 0;
    vector c0 = vector::Zero();
    for (const element& e : els)
    {
        lo = std::min(lo, e.offset.z() - e.radius);
        hi = std::max(hi, e.offset.z() + e.radius);
        R = std::max(R, e.radius);
        c0 += e.offset/els.size();
    }
    std::vector<double> br{lo, hi};
    const size_t n = els.size();
    for (size_t i = 0; i < n; ++i)
    {
        const vector& ci = els[i].offset;
        const double ri = els[i].radius;
        addBreak(br, ci.z() - ri, lo, hi);
        addBreak(br, ci.z() + ri, lo, hi);
        for (size_t j = i + 1; j < n; ++j)
        {
            const vector dv = els[j].offset - ci;
            const double d = dv.norm(), rj = els[j].radius;
            if (d >= ri + rj || d <= std::abs(ri - rj)) continue;
            const vector u = dv/d;
            const double a = (d*d + ri*ri - rj*rj)/(2*d);
            const double rho = std::sqrt(std::max(0.0, ri*ri - a*a));
            const double cz = ci.z() + a*u.z();
            const double ez = rho*std::sqrt(std::max(0.0, 1 - u.z()*u.z()));
            addBreak(br, cz + ez, lo, hi);
            addBreak(br, cz - ez, lo, hi);

            // Points where three spheres meet
            for (size_t k = j + 1; k < n; ++k)
            {
                const vector ex = u;
                const vector ck = els[k].offset - ci;
                const double ii = ex.dot(ck);
                vector ey = ck - ii*ex;
                const double ny = ey.norm();
                if (ny < 1e-12*d) continue;
                ey /= ny;
                const double jj = ey.dot(ck);
                const vector ezv = ex.cross(ey);
                const double rk = els[k].radius;
                const double x = (ri*ri - rj*rj + d*d)/(2*d);
                const double y = (ri*ri - rk*rk + ii*ii + jj*jj)/(2*jj) - ii*x/jj;
                const double z2 = ri*ri - x*x - y*y;
                if (z2 <= 0) continue;
                const vector p = ci + x*ex + y*ey;
                const double z = std::sqrt(z2);
                addBreak(br, p.z() + z*ezv.z(), lo, hi);
                addBreak(br, p.z() - z*ezv.z(), lo, hi);
            }
        }
    }
    br = tidy(br, 1e-14*(hi - lo));

    const double V0 = 4.0/3.0*pi*R*R*R;
    const double ext =
        (hi - lo) + std::abs(c0.x()) + std::abs(c0.y()) + std::abs(c0.z()) + 2*R;
    std::array<double, 10> scale;
    scale[0] = V0;
    for (int k = 1; k < 4; ++k) scale[k] = V0*ext;
    for (int k = 4; k < 10; ++k) scale[k] = V0*ext*ext;

    std::vector<disc> ds;
    std::vector<std::pair<double, double>> work;
    auto slice = [&](double z) -> std::array<double, 10>
    {
        ds.clear();
        for (const element& e : els)
        {
            const double s2 =
                e.radius*e.radius - (z - e.offset.z())*(z - e.offset.z());
            if (s2 > 0)
            {
                ds.push_back({e.offset.x(), e.offset.y(), std::sqrt(s2)});
            }
        }
        if (ds.empty()) return {};
        const std::array<double, 6> m = discUnion(ds, 0.01*relTol, work);
        return {m[0], m[1], m[2], z*m[0], m[3], m[4], z*z*m[0], m[5], z*m[1], z*m[2]};
    };

    moments total{};
    for (size_t p = 0; p + 1 < br.size(); ++p)
    {
        const auto part = integrate<10>(br[p], br[p + 1], slice, scale, relTol);
        for (int k = 0; k < 10; ++k) total[k] += part[k];
    }
    return total;
}


clumpDEM::unionIntegrator::moments clumpDEM::unionIntegrator::spheresOnLines
(
    const std::vector<element>& els, int n
)
{
    vector lo = els[0].offset, hi = els[0].offset;
    for (const element& e : els)
    {
        lo = lo.cwiseMin(e.offset - vector::Constant(e.radius));
        hi = hi.cwiseMax(e.offset + vector::Constant(e.radius));
    }
    const double hy = (hi.y() - lo.y())/n, hz = (hi.z() - lo.z())/n;
    const double dA = hy*hz;

    // The spheres by the rows of lines (y index) they reach
    std::vector<std::vector<int>> rows(n);
    for (size_t i = 0; i < els.size(); ++i)
    {
        const element& e = els[i];
        const int j0 = std::max(0, int((e.offset.y() - e.radius - lo.y())/hy));
        const int j1 = std::min(n - 1, int((e.offset.y() + e.radius - lo.y())/hy));
        for (int j = j0; j <= j1; ++j) rows[j].push_back(int(i));
    }

    moments m{};
    std::vector<std::pair<double, double>> chords;
    for (int j = 0; j < n; ++j)
    {
        const double y = lo.y() + (j + 0.5)*hy;
        for (int k = 0; k < n; ++k)
        {
            const double z = lo.z() + (k + 0.5)*hz;
            chords.clear();
            for (const int i : rows[j])
            {
                const element& e = els[i];
                const double w2 =
                    e.radius*e.radius
                  - (y - e.offset.y())*(y - e.offset.y())
                  - (z - e.offset.z())*(z - e.offset.z());
                if (w2 > 0)
                {
                    const double w = std::sqrt(w2);
                    chords.emplace_back(e.offset.x() - w, e.offset.x() + w);
                }
            }
            if (chords.empty()) continue;
            std::sort(chords.begin(), chords.end());

            // The merged chords' length and x, x^2 moments
            double L = 0, X = 0, XX = 0;
            double a = chords[0].first, b = chords[0].second;
            auto close = [&]()
            {
                L += b - a;
                X += (b*b - a*a)/2;
                XX += (b*b*b - a*a*a)/3;
            };
            for (size_t c = 1; c < chords.size(); ++c)
            {
                if (chords[c].first > b)
                {
                    close();
                    a = chords[c].first;
                    b = chords[c].second;
                }
                else
                {
                    b = std::max(b, chords[c].second);
                }
            }
            close();

            m[0] += L*dA;
            m[1] += X*dA;
            m[2] += y*L*dA;
            m[3] += z*L*dA;
            m[4] += XX*dA;
            m[5] += y*y*L*dA;
            m[6] += z*z*L*dA;
            m[7] += y*X*dA;
            m[8] += z*X*dA;
            m[9] += y*z*L*dA;
        }
    }
    return m;
}
