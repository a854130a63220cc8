/*---------------------------------------------------------------------------*\
  blockSettling project: src/turbulenceModels
-------------------------------------------------------------------------------
License
    Copyright (C) 2026 the blockSettling authors. This file is part of
    blockSettling, free software under the GNU General Public License,
    version 3 or (at your option) any later version; see LICENSE.

Description
    Run-time selection of SmagorinskyCs for incompressible turbulence
    (incompressible::turbulenceModel, as built by pisoFoam-type solvers).

\*---------------------------------------------------------------------------*/

#include "turbulentTransportModels.H"
#include "SmagorinskyCs.H"

makeLESModel(SmagorinskyCs);

// ************************************************************************* //
