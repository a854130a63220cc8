/*---------------------------------------------------------------------------*\
  blockSettling project: src/turbulenceModels
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Class
    Foam::LESModels::SmagorinskyCs

Group
    grpLESTurbulence

Description
    Smagorinsky SGS model written with the Smagorinsky constant Cs itself,
    as in the paper's eq. (4):

    \verbatim
        nu_t = (Cs Delta)^2 (2 S:S)^(1/2),    S = symm(grad U)

        k    = (nu_t/(Ck Delta))^2,           Ck = Cs^(4/3) Ce^(1/3)
        eps  = Ce k^(3/2)/Delta
    \endverbatim

    OpenFOAM's own Smagorinsky model is written with Ck and Ce and is
    equivalent (for a solenoidal velocity) to the formula above with
    Cs^2 = Ck sqrt(Ck/Ce); its defaults Ck = 0.094, Ce = 1.048 give
    Cs = 0.168. This model takes Cs directly (default 0.1, the paper's
    value); Ce only enters k and epsilon, which are reported but not used
    by nu_t. The strain used is the full symmetric gradient, as printed in
    eq. (4), also where the blended mixture velocity of partly covered cells
    is not exactly solenoidal.

    The filter width Delta comes from the usual LES delta selection; for 2D
    (one cell thick) meshes use cubeRootVol, which in v1912 takes
    sqrt(V/thickness) so that the mesh depth does not enter.

Usage
    constant/turbulenceProperties:
    \verbatim
    simulationType  LES;
    LES
    {
        LESModel        SmagorinskyCs;
        delta           cubeRootVol;
        SmagorinskyCsCoeffs
        {
            Cs      0.1;      // optional, default 0.1
            Ce      1.048;    // optional, default 1.048 (k, epsilon only)
        }
        cubeRootVolCoeffs { deltaCoeff 1; }
    }
    \endverbatim

    \table
        Property | Description                                | Required | Default
        Cs       | Smagorinsky constant (> 0)                 | no       | 0.1
        Ce       | dissipation constant (k, epsilon only)     | no       | 1.048
    \endtable

SourceFiles
    SmagorinskyCs.C
    makeSmagorinskyCs.C

\*---------------------------------------------------------------------------*/

#ifndef SmagorinskyCs_H
#define SmagorinskyCs_H

#include "LESeddyViscosity.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace LESModels
{

/*---------------------------------------------------------------------------*\
                        Class SmagorinskyCs Declaration
\*---------------------------------------------------------------------------*/

template<class BasicTurbulenceModel>
class SmagorinskyCs
:
    public LESeddyViscosity<BasicTurbulenceModel>
{
    // Private Member Functions

        //- No copy construct
        SmagorinskyCs(const SmagorinskyCs&) = delete;

        //- No copy assignment
        void operator=(const SmagorinskyCs&) = delete;

        //- Check that Cs is positive (FatalIOError naming the entry)
        void checkCs() const;


protected:

    // Protected data

        //- Smagorinsky constant
        dimensionedScalar Cs_;


    // Protected Member Functions

        //- Ck equivalent to Cs with the current Ce: Cs^(4/3) Ce^(1/3)
        scalar Ck() const;

        //- Update the SGS eddy viscosity
        virtual void correctNut();


public:

    typedef typename BasicTurbulenceModel::alphaField alphaField;
    typedef typename BasicTurbulenceModel::rhoField rhoField;
    typedef typename BasicTurbulenceModel::transportModel transportModel;


    //- Runtime type information
    TypeName("SmagorinskyCs");


    // Constructors

        //- Construct from components
        SmagorinskyCs
        (
            const alphaField& alpha,
            const rhoField& rho,
            const volVectorField& U,
            const surfaceScalarField& alphaRhoPhi,
            const surfaceScalarField& phi,
            const transportModel& transport,
            const word& propertiesName = turbulenceModel::propertiesName,
            const word& type = typeName
        );


    //- Destructor
    virtual ~SmagorinskyCs() = default;


    // Member Functions

        //- Read model coefficients if they have changed
        virtual bool read();

        //- Smagorinsky constant
        const dimensionedScalar& Cs() const
        {
            return Cs_;
        }

        //- Return SGS kinetic energy
        virtual tmp<volScalarField> k() const;

        //- Return sub-grid dissipation rate
        virtual tmp<volScalarField> epsilon() const;

        //- Correct eddy viscosity
        virtual void correct();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace LESModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "SmagorinskyCs.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
