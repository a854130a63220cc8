/*---------------------------------------------------------------------------*\
  blockSettling project: library blockFunctionObjects
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "depositGeometry.H"

#include <algorithm>
#include <cmath>
#include <stdexcept>

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::depositGeometry::heightMap Foam::depositGeometry::mapHeights
(
    const std::vector<sphere>& spheres,
    const double ds
)
{
    if (!(ds > 0))
    {
        throw std::invalid_argument("depositGeometry::mapHeights: need ds > 0");
    }
    heightMap m;
    m.ds = ds;
    if (spheres.empty())
    {
        return m;
    }
    double sMax = -1e300, tMax = -1e300;
    m.sMin = m.tMin = 1e300;
    for (const sphere& c : spheres)
    {
        m.sMin = std::min(m.sMin, c.s - c.r);
        m.tMin = std::min(m.tMin, c.t - c.r);
        sMax = std::max(sMax, c.s + c.r);
        tMax = std::max(tMax, c.t + c.r);
    }
    m.ns = std::max(1, int(std::ceil((sMax - m.sMin)/ds - 1e-9)));
    m.nt = std::max(1, int(std::ceil((tMax - m.tMin)/ds - 1e-9)));
    m.H.assign(size_t(m.ns)*m.nt, 0.0);
    for (const sphere& c : spheres)
    {
        // Only the cells under this sphere
        const int k0 = std::max(0, int(std::floor((c.s - c.r - m.sMin)/ds)));
        const int k1 = std::min(m.ns - 1, int(std::ceil((c.s + c.r - m.sMin)/ds)));
        const int l0 = std::max(0, int(std::floor((c.t - c.r - m.tMin)/ds)));
        const int l1 = std::min(m.nt - 1, int(std::ceil((c.t + c.r - m.tMin)/ds)));
        for (int k = k0; k <= k1; ++k)
        {
            const double a = m.s(k) - c.s;
            for (int l = l0; l <= l1; ++l)
            {
                const double b = m.t(l) - c.t;
                const double q = c.r*c.r - a*a - b*b;
                if (q >= 0)
                {
                    double& H = m.H[size_t(k)*m.nt + l];
                    H = std::max(H, c.h + std::sqrt(q));
                }
            }
        }
    }
    int nCovered = 0;
    for (int k = 0; k < m.ns; ++k)
    {
        for (int l = 0; l < m.nt; ++l)
        {
            const double H = m.at(k, l);
            if (H > 0) ++nCovered;
            if (H > m.peakHeight)
            {
                m.peakHeight = H;
                m.peakS = m.s(k);
                m.peakT = m.t(l);
            }
        }
    }
    m.area = nCovered*ds*ds;
    return m;
}


Foam::depositGeometry::profile Foam::depositGeometry::envelope
(
    const std::vector<circle>& circles,
    const double sMin,
    const double sMax,
    const double ds
)
{
    if (!(ds > 0) || !(sMax > sMin))
    {
        throw std::invalid_argument
        (
            "depositGeometry::envelope: need ds > 0 and sMax > sMin"
        );
    }

    profile p;
    p.sMin = sMin;
    p.ds = ds;
    const int n = std::max(1, int(std::ceil((sMax - sMin)/ds - 1e-9)));
    p.s.resize(n);
    p.H.assign(n, 0.0);
    for (int k = 0; k < n; ++k)
    {
        p.s[k] = sMin + (k + 0.5)*ds;
    }

    for (const circle& c : circles)
    {
        // Only the samples under this circle
        const int k0 = std::max(0, int(std::floor((c.s - c.r - sMin)/ds)));
        const int k1 = std::min(n - 1, int(std::ceil((c.s + c.r - sMin)/ds)));
        for (int k = k0; k <= k1; ++k)
        {
            const double d = p.s[k] - c.s;
            const double q = c.r*c.r - d*d;
            if (q >= 0)
            {
                p.H[k] = std::max(p.H[k], c.h + std::sqrt(q));
            }
        }
    }
    return p;
}


Foam::depositGeometry::flankFit Foam::depositGeometry::lineFit
(
    const std::vector<double>& x,
    const std::vector<double>& y
)
{
    flankFit f;
    f.nPoints = int(x.size());
    if (x.size() < 2 || x.size() != y.size())
    {
        f.angleDeg = -1;
        return f;
    }

    // Centred sums (better conditioned than raw ones)
    double mx = 0, my = 0;
    for (size_t i = 0; i < x.size(); ++i)
    {
        mx += x[i];
        my += y[i];
    }
    mx /= x.size();
    my /= x.size();
    double sxx = 0, sxy = 0;
    for (size_t i = 0; i < x.size(); ++i)
    {
        sxx += (x[i] - mx)*(x[i] - mx);
        sxy += (x[i] - mx)*(y[i] - my);
    }
    if (!(sxx > 0))
    {
        f.angleDeg = -1;
        return f;
    }
    f.slope = sxy/sxx;
    f.intercept = my - f.slope*mx;
    f.angleDeg = std::atan(std::abs(f.slope))*180.0/M_PI;
    return f;
}


std::vector<std::pair<double, double>> Foam::depositGeometry::footprints
(
    const std::vector<circle>& circles,
    const double gap
)
{
    std::vector<std::pair<double, double>> iv;
    iv.reserve(circles.size());
    for (const circle& c : circles)
    {
        iv.emplace_back(c.s - c.r, c.s + c.r);
    }
    std::sort(iv.begin(), iv.end());

    std::vector<std::pair<double, double>> merged;
    for (const auto& i : iv)
    {
        if (!merged.empty() && i.first <= merged.back().second + gap)
        {
            merged.back().second = std::max(merged.back().second, i.second);
        }
        else
        {
            merged.push_back(i);
        }
    }
    return merged;
}


Foam::depositGeometry::moundShape Foam::depositGeometry::measure
(
    const std::vector<circle>& circles,
    const double ds,
    const double gap,
    const double fitLow,
    const double fitHigh,
    profile& prof
)
{
    moundShape m;
    prof = profile();
    if (circles.empty())
    {
        return m;
    }
    if (!(fitHigh > fitLow) || fitLow < 0 || fitHigh > 1)
    {
        throw std::invalid_argument
        (
            "depositGeometry::measure: need 0 <= fitLow < fitHigh <= 1"
        );
    }

    // The piece of the footprint holding the highest point
    const auto pieces = footprints(circles, gap);
    double topH = -1;
    double topS = 0;
    for (const circle& c : circles)
    {
        if (c.h + c.r > topH)
        {
            topH = c.h + c.r;
            topS = c.s;
        }
    }
    std::pair<double, double> fp = pieces.front();
    for (const auto& p : pieces)
    {
        if (topS >= p.first && topS <= p.second)
        {
            fp = p;
        }
    }
    m.footprintLeft = fp.first;
    m.footprintRight = fp.second;
    m.width = fp.second - fp.first;

    std::vector<circle> inside;
    for (const circle& c : circles)
    {
        if (c.s >= fp.first && c.s <= fp.second)
        {
            inside.push_back(c);
        }
    }
    m.nCircles = int(inside.size());

    prof = envelope(inside, fp.first, fp.second, ds);

    // Peak
    int kPeak = 0;
    for (size_t k = 0; k < prof.H.size(); ++k)
    {
        if (prof.H[k] > prof.H[kPeak])
        {
            kPeak = int(k);
        }
    }
    m.peakHeight = prof.H[kPeak];
    m.peakPosition = prof.s[kPeak];

    // Flank fits
    const double lo = fitLow*m.peakHeight;
    const double hi = fitHigh*m.peakHeight;
    std::vector<double> xl, yl, xr, yr;
    for (size_t k = 0; k < prof.H.size(); ++k)
    {
        const double H = prof.H[k];
        if (H < lo || H > hi)
        {
            continue;
        }
        if (int(k) < kPeak)
        {
            xl.push_back(prof.s[k]);
            yl.push_back(H);
        }
        else if (int(k) > kPeak)
        {
            xr.push_back(prof.s[k]);
            yr.push_back(H);
        }
    }
    m.left = lineFit(xl, yl);
    m.right = lineFit(xr, yr);

    if (m.left.angleDeg >= 0 && m.right.angleDeg >= 0)
    {
        m.reposeAngleDeg = 0.5*(m.left.angleDeg + m.right.angleDeg);
    }
    else if (m.left.angleDeg >= 0)
    {
        m.reposeAngleDeg = m.left.angleDeg;
    }
    else if (m.right.angleDeg >= 0)
    {
        m.reposeAngleDeg = m.right.angleDeg;
    }
    return m;
}


// ************************************************************************* //
