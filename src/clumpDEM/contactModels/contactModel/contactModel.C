/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Description
    contactModel: the run-time selection table (New, names) and the
    numerical no-tension restitution and its inversion shared by the laws.
\*---------------------------------------------------------------------------*/

#include "contactModel.H"
#include <cmath>

std::map<std::string, clumpDEM::contactModel::constructor>&
clumpDEM::contactModel::table()
{
    static std::map<std::string, constructor> t;
    return t;
}


std::vector<std::string> clumpDEM::contactModel::names()
{
    std::vector<std::string> n;
    for (const auto& kv : table()) n.push_back(kv.first);
    return n;
}


std::unique_ptr<clumpDEM::contactModel> clumpDEM::contactModel::New
(
    const settings& s
)
{
    auto it = table().find(s.contactModel);
    if (it == table().end())
    {
        std::string valid;
        for (const std::string& n : names()) valid += " " + n;
        throw inputError
        (
            "settings: entry contactModel: unknown law " + s.contactModel
          + "; valid:" + valid
        );
    }
    return it->second(s);
}


double clumpDEM::contactModel::integratedRestitution
(
    double p, double q, double g
)
{
    // State (X, V); acceleration -X^p - g X^q V; the contact starts at X = 0
    auto acc = [p, q, g](double X, double V)
    {
        const double Xp = X > 0 ? X : 0;
        return -std::pow(Xp, p) - g*std::pow(Xp, q)*V;
    };
    double X = 0, V = 1, t = 0;
    const double hFine = 1e-5, hCoarse = 2e-4;
    for (long step = 0; step < 100000000L; ++step)
    {
        const double h = t < 0.02 ? hFine : hCoarse;
        const double k1x = V, k1v = acc(X, V);
        const double k2x = V + 0.5*h*k1v, k2v = acc(X + 0.5*h*k1x, V + 0.5*h*k1v);
        const double k3x = V + 0.5*h*k2v, k3v = acc(X + 0.5*h*k2x, V + 0.5*h*k2v);
        const double k4x = V + h*k3v, k4v = acc(X + h*k3x, V + h*k3v);
        const double Xn = X + h/6*(k1x + 2*k2x + 2*k3x + k4x);
        const double Vn = V + h/6*(k1v + 2*k2v + 2*k3v + k4v);
        t += h;
        // Force ends the contact (no tension) or the overlap does
        const double F = -acc(X, V), Fn = Xn > 0 ? -acc(Xn, Vn) : -1;
        if (t > 10*hFine && (Xn <= 0 || Fn <= 0))
        {
            const double theta = Xn <= 0 ? X/(X - Xn) : F/(F - Fn);
            return -(V + theta*(Vn - V));
        }
        X = Xn;
        V = Vn;
    }
    return 0;
}


double clumpDEM::contactModel::invert
(
    const std::function<double(double)>& eOf, double e, double gMax
)
{
    if (e >= 1) return 0;
    if (eOf(gMax) > e)
    {
        throw inputError
        (
            "restitution " + std::to_string(e)
          + " is below the lowest the contact law reaches ("
          + std::to_string(eOf(gMax)) + ")"
        );
    }
    double lo = 0, hi = gMax;
    for (int it = 0; it < 200 && hi - lo > 1e-10*hi; ++it)
    {
        const double mid = 0.5*(lo + hi);
        (eOf(mid) > e ? lo : hi) = mid;
    }
    return 0.5*(lo + hi);
}
