/*---------------------------------------------------------------------------*\
  blockSettling: OpenFOAM layer of the clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE

Description
    Small tools of the OpenFOAM layer: conversions between OpenFOAM's vector
    and clumpDEM's Eigen vector, and callDEM(), which calls the core and
    turns its clumpDEM::inputError into a FatalIOError on a dictionary (so
    the message names the file and the entry), and requiredDict() /
    optionalDict(), which find a sub-dictionary and stop with a FatalIOError
    naming the entry when it is missing (required) or is not a dictionary.

Usage
    \verbatim
    const clumpDEM::vector x = toDEM(dict.get<vector>("position"));
    const label m = callDEM(dict, "material " + name,
                            [&]{ return w.addMaterial(mat); });
    const dictionary& dem = requiredDict(dict, "dem");
    const dictionary* gen = optionalDict(dict, "generate");   // or nullptr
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

//- The sub-dictionary key of d, or nullptr when d has no entry key;
//- a FatalIOError naming the entry when it is not a dictionary
inline const dictionary* optionalDict(const dictionary& d, const word& key)
{
    const entry* e = d.findEntry(key, keyType::LITERAL);
    if (e && !e->isDict())
    {
        FatalIOErrorInFunction(d)
            << "entry " << key << " (line " << e->startLineNumber()
            << ") must be a dictionary { ... }, not a value"
            << exit(FatalIOError);
    }
    return e ? &e->dict() : nullptr;
}

//- The sub-dictionary key of d; a FatalIOError naming the entry when it is
//- missing or not a dictionary
inline const dictionary& requiredDict(const dictionary& d, const word& key)
{
    const dictionary* sub = optionalDict(d, key);
    if (!sub)
    {
        FatalIOErrorInFunction(d)
            << "entry " << key << " not found: a dictionary " << key
            << " { ... } is needed" << exit(FatalIOError);
    }
    return *sub;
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
