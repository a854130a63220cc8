/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Description
    CRTP base of every contact law.  From the law's static members it makes
    - type(): Law::typeName;
    - restitutionFor(damping): Law::restitution(damping);
    - force(): Fn = max(0, Law::normalForce(c, delta, vn, kt, ct)) and the
      tangential spring kt, dashpot ct and Coulomb slider (contactModel::
      tangential); inline and not virtual;
    - computeForces(): the world's contact loop (world::computeForcesWith,
      worldContactsTemplates.C) instantiated for the concrete Law, so that
      force() is inlined for every contact.
    The sub-step makes one virtual call; nothing lists the laws.

Usage
    See contactModel.H (a new law) and linearSpringDashpot.H.
\*---------------------------------------------------------------------------*/

#ifndef clumpDEMContactModelKernel_H
#define clumpDEMContactModelKernel_H

#include "contactModel.H"
#include "world.H"
#include "worldContactsTemplates.C"

namespace clumpDEM
{

template<class Law>
class contactModelKernel
:
    public contactModel
{
public:

    explicit contactModelKernel(const settings& s) : contactModel(s) {}

    std::string type() const override { return Law::typeName; }

    //- Law::restitution (a static function of the law's damping)
    double restitutionFor(double damping) const override
    {
        return Law::restitution(damping);
    }

    //- Normal force magnitude (>= 0) and tangential force of a contact
    //  with overlap delta, closing speed vn, normal n (from i to j),
    //  tangential velocity vt; updates the spring xi over the step h
    inline void force
    (
        const contactCoeffs& c, double delta, double vn, const vector& n,
        const vector& vt, vector& xi, double h, double& Fn, vector& Ft
    ) const
    {
        double kt, ct;
        Fn = Law::normalForce(c, delta, vn, kt, ct);
        if (Fn < 0) Fn = 0;
        Ft = tangential(n, vt, xi, h, kt, ct, c.mu, Fn);
    }

    void computeForces(world& w, double h) const override
    {
        w.computeForcesWith(static_cast<const Law&>(*this), h);
    }
};

} // End namespace clumpDEM

#endif
