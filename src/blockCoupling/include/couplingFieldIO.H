/*---------------------------------------------------------------------------*\
  blockSettling project: src/blockCoupling
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Description
    couplingFieldIO(mesh, name, wOpt): the IOobject of a field that the
    coupling computes (never read) at the mesh's current time, written or
    not.

\*---------------------------------------------------------------------------*/

#ifndef couplingFieldIO_H
#define couplingFieldIO_H

#include "fvMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

inline IOobject couplingFieldIO
(
    const fvMesh& mesh,
    const word& name,
    const IOobject::writeOption wOpt = IOobject::NO_WRITE
)
{
    return IOobject(name, mesh.time().timeName(), mesh, IOobject::NO_READ, wOpt);
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
