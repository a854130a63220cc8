/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
-------------------------------------------------------------------------------
Description
    The paper's Voigt contact: linear spring + dashpot in the normal and the
    tangential direction, no tension, Coulomb slider.

        Fn = max(0, kn delta + cn vn)
        Ft = -kt xi - ct vt,  |Ft| <= mu Fn (slider, spring truncated)

    kn from Hertz at the reference impact velocity V (settings), matching
    Hertz's maximum overlap (method.md section 5):
        kn = (16/15) sqrt(R*) E* (15 m* V^2 / (16 sqrt(R*) E*))^(1/5)
    kt = 4 kn G* / E* (Mindlin's tangential/normal stiffness ratio; for equal
    materials 2(1 - nu)/(2 - nu)),
    cn = 2 zeta sqrt(m* kn), ct = 2 zeta sqrt(m* kt).

    zeta is chosen so that the REAL restitution of the no-tension contact is
    the input e: the contact ends when kn delta + cn vn = 0, before the
    overlap does, and (omega0 = 1, a = sqrt(1 - zeta^2))
        zeta < 1: s* = pi - atan2(2 zeta a, 1 - 2 zeta^2),
                  e = -exp(-zeta s* / a) (cos s* - zeta/a sin s*)
        zeta = 1: e = exp(-2) = 0.1353 (the underdamped limit)
        zeta > 1: r1,2 = -zeta +- sqrt(zeta^2 - 1), A = 1 + 2 zeta r,
                  t* = ln(A2/A1)/(r1 - r2),
                  e = -(r1 exp(r1 t*) - r2 exp(r2 t*))/(r1 - r2)
    e(zeta) decreases monotonically from 1 to 0, so any e in (0, 1] is
    reached; targets below 0.135 use an overdamped dashpot (zeta > 1),
    e.g. e = 0.05 -> zeta = 1.96.  zeta is found by bisection.

    2D discs: the same sphere formulas with the element radius in R* and the
    disc masses of the slab of thickness depth in m* (so the contact time and
    restitution are those of a sphere contact with that mass; the law has no
    other 2D form).  Only the maximum overlap at V equals Hertz's; the peak
    force is 4/5 of Hertz's and the contact time 1.069 times longer.
\*---------------------------------------------------------------------------*/

#ifndef clumpDEMLinearSpringDashpot_H
#define clumpDEMLinearSpringDashpot_H

#include "contactModelKernel.H"

namespace clumpDEM
{

class linearSpringDashpot final
:
    public contactModelKernel<linearSpringDashpot>
{
public:

    //- Name in the table (settings::contactModel)
    static constexpr const char* typeName = "linearSpringDashpot";

    explicit linearSpringDashpot(const settings& s)
    :
        contactModelKernel<linearSpringDashpot>(s)
    {}

    //- Real restitution of the no-tension contact (formulas above)
    static double restitution(double zeta);

    double dampingFor(double e) const override;
    double restitutionFor(double zeta) const override
    {
        return restitution(zeta);
    }

    //- The Hertz-matched spring constant
    double stiffness(double Estar, double Rstar, double mstar) const;

    double dampingRatio(double zeta) const override
    {
        return zeta;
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
inline void clumpDEM::linearSpringDashpot::force
(
    const contactCoeffs& c, double delta, double vn, const vector& n,
    const vector& vt, vector& xi, double h, double& Fn, vector& Ft
) const
{
    Fn = c.kn*delta + c.cn*vn;
    if (Fn < 0) Fn = 0;
    Ft = tangential(n, vt, xi, h, c.kt, c.ct, c.mu, Fn);
}

#endif
