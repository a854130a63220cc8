/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
-------------------------------------------------------------------------------
Description
    Nonlinear Hertz normal + Mindlin (no-slip) tangential contact with
    Tsuji/Cundall-type damping, no tension, Coulomb slider.

        Sn = 2 E* sqrt(R* delta),  St = 8 G* sqrt(R* delta)
        Fn = max(0, (4/3) E* sqrt(R*) delta^(3/2) + gamma sqrt(m* Sn) vn)
        Ft = -St xi - gamma sqrt(m* St) vt,  |Ft| <= mu Fn (slider)

    With this damping the restitution does not depend on the impact speed:
    scaled by delta0 = (m* v^2/((4/3) E* sqrt(R*)))^(2/5), t0 = delta0/v
    the normal contact is X'' = -X^(3/2) - sqrt(3/2) gamma X^(1/4) X',
    whose no-tension restitution e(gamma) is integrated numerically (RK4)
    and inverted by bisection for the input (real) restitution, once per
    distinct e.  gamma is limited to 50 (e >= 3.3e-4; lower targets throw
    inputError naming the materials).

    2D discs: the sphere formulas with the element radius and the masses of
    the slab of thickness depth (as linearSpringDashpot; no 2D Hertz law of
    this form exists).  Stable step: stiffness Sn at the maximum overlap of
    an impact at max(referenceVelocity, current speeds).
\*---------------------------------------------------------------------------*/

#ifndef clumpDEMHertzMindlin_H
#define clumpDEMHertzMindlin_H

#include "contactModelKernel.H"

namespace clumpDEM
{

class hertzMindlin final
:
    public contactModelKernel<hertzMindlin>
{
public:

    //- Name in the table (settings::contactModel)
    static constexpr const char* typeName = "hertzMindlin";

    explicit hertzMindlin(const settings& s)
    :
        contactModelKernel<hertzMindlin>(s)
    {}

    static double restitution(double gamma);

    double dampingFor(double e) const override;
    double restitutionFor(double gamma) const override
    {
        return restitution(gamma);
    }

    double dampingRatio(double gamma) const override
    {
        return 0.5*gamma;
    }

    contactCoeffs coeffs
    (
        const materialPair& mp, double Rstar, double mstar
    ) const override;

    void force
    (
        const contactCoeffs& c, double delta, double vn, const vector& n,
        const vector& vt, vector& xi, double h, double& Fn, vector& Ft
    ) const override;

    double energy
    (
        const contactCoeffs& c, double delta, const vector& xi
    ) const override;

    double maxStiffness
    (
        const materialPair& mp, double Rstar, double mstarStiff, double v
    ) const override;
};

} // End namespace clumpDEM

// Inline: called per contact from the world's contact loop
// (contactModelKernel)
inline void clumpDEM::hertzMindlin::force
(
    const contactCoeffs& c, double delta, double vn, const vector& n,
    const vector& vt, vector& xi, double h, double& Fn, vector& Ft
) const
{
    const double s = std::sqrt(delta), q = std::sqrt(s);
    Fn = c.kn*delta*s + c.cn*q*vn;
    if (Fn < 0) Fn = 0;
    Ft = tangential(n, vt, xi, h, c.kt*s, c.ct*q, c.mu, Fn);
}

#endif
