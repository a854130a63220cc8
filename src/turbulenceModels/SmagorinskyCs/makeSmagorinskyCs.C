/*---------------------------------------------------------------------------*\
  blockSettling project: src/turbulenceModels
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE

Description
    Run-time selection of SmagorinskyCs for incompressible turbulence
    (incompressible::turbulenceModel, as built by pisoFoam-type solvers).

\*---------------------------------------------------------------------------*/

#include "turbulentTransportModels.H"
#include "SmagorinskyCs.H"

makeLESModel(SmagorinskyCs);

// ************************************************************************* //
