/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Description
    material: validation of the entries and the combination rules of a
    material pair (material.H).
\*---------------------------------------------------------------------------*/

#include "material.H"
#include <cmath>

void clumpDEM::material::validate() const
{
    auto bad = [this](const std::string& entry, double v, const std::string& rule)
    {
        throw inputError
        (
            "material " + name + ": entry " + entry + " = "
          + std::to_string(v) + " must be " + rule
        );
    };
    if (!(density > 0)) bad("density", density, "> 0");
    if (!(youngsModulus > 0)) bad("youngsModulus", youngsModulus, "> 0");
    if (!(poissonRatio > -1 && poissonRatio < 0.5))
    {
        bad("poissonRatio", poissonRatio, "in (-1, 0.5)");
    }
    if (!(friction >= 0)) bad("friction", friction, ">= 0");
    if (!(restitution > 0 && restitution <= 1))
    {
        bad("restitution", restitution, "in (0, 1]");
    }
}


namespace
{
    double compliance(const clumpDEM::material& m, double scale)
    {
        return (1 - m.poissonRatio*m.poissonRatio)/(scale*m.youngsModulus);
    }
    double shearCompliance(const clumpDEM::material& m, double scale)
    {
        const double G = scale*m.youngsModulus/(2*(1 + m.poissonRatio));
        return (2 - m.poissonRatio)/G;
    }
}


clumpDEM::materialPair clumpDEM::materialPair::combine
(
    const material& a, const material& b, double scale
)
{
    materialPair p;
    p.Estar = 1/(compliance(a, scale) + compliance(b, scale));
    p.Gstar = 1/(shearCompliance(a, scale) + shearCompliance(b, scale));
    p.friction = std::sqrt(a.friction*b.friction);
    p.restitution = std::sqrt(a.restitution*b.restitution);
    p.damping = 0;
    return p;
}


clumpDEM::materialPair clumpDEM::materialPair::rigidWall
(
    const material& a, double scale
)
{
    materialPair p;
    p.Estar = 1/compliance(a, scale);
    p.Gstar = 1/shearCompliance(a, scale);
    p.friction = a.friction;
    p.restitution = a.restitution;
    p.damping = 0;
    return p;
}
