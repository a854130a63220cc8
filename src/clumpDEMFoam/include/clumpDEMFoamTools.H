/*---------------------------------------------------------------------------*\
  blockSettling: OpenFOAM layer of the clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE

Description
    Small tools of the OpenFOAM layer: conversions between OpenFOAM's vector
    and clumpDEM's Eigen vector, and callDEM(), which calls the core and
    turns its clumpDEM::inputError into a FatalIOError on a dictionary (so
    the message names the file and the entry).

Usage
    \verbatim
    const clumpDEM::vector x = toDEM(dict.get<vector>("position"));
    const label m = callDEM(dict, "material " + name,
                            [&]{ return w.addMaterial(mat); });
    \endverbatim

\*---------------------------------------------------------------------------*/

#ifndef clumpDEMFoamTools_H
#define clumpDEMFoamTools_H

#include "vector.H"
#include "dictionary.H"
#include "error.H"
#include "world.H"

#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

inline clumpDEM::vector toDEM(const vector& v)
{
    return clumpDEM::vector(v.x(), v.y(), v.z());
}

inline vector toFoam(const clumpDEM::vector& v)
{
    return vector(v.x(), v.y(), v.z());
}

//- Call f(); a clumpDEM::inputError becomes a FatalIOError on d,
//- prefixed by what (e.g. "material concrete")
template<class Func>
auto callDEM(const dictionary& d, const std::string& what, Func f)
    -> decltype(f())
{
    try
    {
        return f();
    }
    catch (const clumpDEM::inputError& e)
    {
        // The core's message names the item already; else prefix it
        const std::string msg(e.what());
        FatalIOErrorInFunction(d)
            << (msg.find(what) == std::string::npos ? what + ": " : "").c_str()
            << msg.c_str() << exit(FatalIOError);
        throw;
    }
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
