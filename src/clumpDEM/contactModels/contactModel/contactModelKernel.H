/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
-------------------------------------------------------------------------------
Description
    CRTP base of every contact law: implements contactModel::type() from
    Law::typeName and contactModel::computeForces() by running the world's
    contact loop (world::computeForcesWith, worldContactsTemplates.C)
    instantiated for the concrete Law, so that Law::force is called
    directly (inlined) for every contact.  The sub-step makes one virtual
    call; nothing lists the laws.

Usage
    \verbatim
    class myLaw final : public contactModelKernel<myLaw>
    {
    public:
        static constexpr const char* typeName = "myLaw";
        explicit myLaw(const settings& s) : contactModelKernel<myLaw>(s) {}
        ...
    };
    \endverbatim
    and addContactModelToTable(myLaw); in myLaw.C (see contactModel.H).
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

    void computeForces(world& w, double h) const override
    {
        w.computeForcesWith(static_cast<const Law&>(*this), h);
    }
};

} // End namespace clumpDEM

#endif
