/*---------------------------------------------------------------------------*\
  blockSettling project: src/blockCoupling
-------------------------------------------------------------------------------
License
    Copyright (C) 2026 the blockSettling authors. This file is part of
    blockSettling, free software under the GNU General Public License,
    version 3 or (at your option) any later version; see LICENSE.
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
