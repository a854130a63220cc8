/*---------------------------------------------------------------------------*\
  blockSettling project: src/turbulenceModels

Description
    Run-time selection of SmagorinskyCs for incompressible turbulence
    (incompressible::turbulenceModel, as built by pisoFoam-type solvers).

\*---------------------------------------------------------------------------*/

#include "turbulentTransportModels.H"
#include "SmagorinskyCs.H"

makeLESModel(SmagorinskyCs);

// ************************************************************************* //
