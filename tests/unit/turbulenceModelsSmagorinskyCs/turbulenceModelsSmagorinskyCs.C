/*---------------------------------------------------------------------------*\
  blockSettling project: tests/unit/turbulenceModelsSmagorinskyCs
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE

Description
    Unit tests of the SmagorinskyCs LES model (src/turbulenceModels), selected at
    run time through incompressible::turbulenceModel::New like a solver does,
    on a uniform simple shear U = (gamma y, 0, 0) of a 2D mesh:
    - nu_t = (Cs Delta)^2 (2 S:S)^(1/2) = (Cs h)^2 gamma (paper eq. 4) with
      Delta = h from cubeRootVol on the one-cell-thick mesh (not the cube
      root of a cell that includes the depth);
    - nu_t scales with Cs^2;
    - k and epsilon are consistent: epsilon = nu_t 2 S:S (equilibrium), with
      Ck = Cs^(4/3) Ce^(1/3);
    - a non-positive Cs is a FatalIOError.

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "meshCase.H"

namespace
{

using namespace Foam;
using blockCouplingTest::meshCase;

const char* foamHeader =
    "FoamFile { version 2.0; format ascii; class dictionary; object ";

void writeCaseFiles(const std::string& dir, double Cs)
{
    {
        std::ofstream f(dir + "/constant/transportProperties");
        f << foamHeader << "transportProperties; }\n"
          << "transportModel Newtonian; nu 1e-5; rho 1000;\n";
    }
    {
        std::ofstream f(dir + "/constant/turbulenceProperties");
        f << foamHeader << "turbulenceProperties; }\n"
          << "simulationType LES;\nLES { LESModel SmagorinskyCs;"
          << " turbulence on; printCoeffs on; delta cubeRootVol;"
          << " cubeRootVolCoeffs { deltaCoeff 1; }"
          << " SmagorinskyCsCoeffs { Cs " << Cs << "; } }\n";
    }
    std::system(("mkdir -p " + dir + "/0").c_str());
    {
        std::ofstream f(dir + "/0/nut");
        f << "FoamFile { version 2.0; format ascii; class volScalarField;"
          << " object nut; }\ndimensions [0 2 -1 0 0 0 0];\n"
          << "internalField uniform 0;\nboundaryField {"
          << " walls { type calculated; value uniform 0; }"
          << " frontAndBack { type empty; } }\n";
    }
}

//- nut, k, epsilon of SmagorinskyCs in a simple shear; interior cells only
struct shearResult
{
    scalar nut, k, eps, h;
};

shearResult runShear(double Cs, double gamma)
{
    const double L = 1, dz = 0.1;
    meshCase mc("shear", 10, 10, 1, L, dz);
    writeCaseFiles(mc.dir, Cs);
    const fvMesh& mesh = *mc.mesh;

    volVectorField U
    (
        IOobject("U", mc.runTime->timeName(), mesh),
        mesh,
        dimensionedVector(dimVelocity, Zero),
        calculatedFvPatchField<vector>::typeName
    );
    forAll(U, i)
    {
        U[i] = vector(gamma*mesh.C()[i].y(), 0, 0);
    }
    forAll(U.boundaryField(), patchi)
    {
        fvPatchVectorField& Up = U.boundaryFieldRef()[patchi];
        const vectorField& Cf = mesh.boundary()[patchi].Cf();
        forAll(Up, i)
        {
            Up[i] = vector(gamma*Cf[i].y(), 0, 0);
        }
    }

    surfaceScalarField phi("phi", fvc::flux(U));
    singlePhaseTransportModel laminarTransport(U, phi);
    autoPtr<incompressible::turbulenceModel> turbulence
    (
        incompressible::turbulenceModel::New(U, phi, laminarTransport)
    );
    EXPECT_EQ(word(turbulence->type()), word("SmagorinskyCs"));
    turbulence->validate();

    const volScalarField nut(turbulence->nut());
    const volScalarField k(turbulence->k());
    const volScalarField eps(turbulence->epsilon());

    // An interior cell (gradient exact there for the linear field)
    const label celli = mesh.findCell(point(0.55, 0.45, 0.5*dz));
    return {nut[celli], k[celli], eps[celli], L/10};
}

} // namespace


TEST(SmagorinskyCs, eddyViscosityOfSimpleShear)
{
    const double Cs = 0.1, gamma = 2.0;
    const shearResult r = runShear(Cs, gamma);
    EXPECT_NEAR(r.nut/(sqr(Cs*r.h)*gamma), 1, 1e-10);
}


TEST(SmagorinskyCs, scalesWithCsSquared)
{
    const shearResult a = runShear(0.1, 1.0);
    const shearResult b = runShear(0.2, 1.0);
    EXPECT_NEAR(b.nut/a.nut, 4, 1e-9);
}


TEST(SmagorinskyCs, equilibriumOfKAndEpsilon)
{
    const double Cs = 0.17, gamma = 3.0;
    const shearResult r = runShear(Cs, gamma);
    // epsilon = Ce k^(3/2)/Delta must equal the production nu_t 2 S:S
    EXPECT_NEAR(r.eps/(r.nut*sqr(gamma)), 1, 1e-9);
    EXPECT_GT(r.k, 0);
}


TEST(SmagorinskyCs, nonPositiveCsIsAnError)
{
    FatalIOError.throwExceptions();
    EXPECT_THROW(runShear(-0.1, 1.0), Foam::error);
    FatalIOError.dontThrowExceptions();
}
