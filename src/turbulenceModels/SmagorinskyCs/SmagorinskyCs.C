/*---------------------------------------------------------------------------*\
  blockSettling project: src/turbulenceModels
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "SmagorinskyCs.H"
#include "fvOptions.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

template<class BasicTurbulenceModel>
void Foam::LESModels::SmagorinskyCs<BasicTurbulenceModel>::checkCs() const
{
    if (Cs_.value() <= 0)
    {
        FatalIOErrorInFunction(this->coeffDict_)
            << "Entry Cs = " << Cs_.value() << " in "
            << this->coeffDict_.name() << " of file "
            << this->objectPath() << " must be positive"
            << exit(FatalIOError);
    }
}


template<class BasicTurbulenceModel>
Foam::scalar Foam::LESModels::SmagorinskyCs<BasicTurbulenceModel>::Ck() const
{
    return pow(Cs_.value(), 4.0/3.0)*cbrt(this->Ce_.value());
}


template<class BasicTurbulenceModel>
void Foam::LESModels::SmagorinskyCs<BasicTurbulenceModel>::correctNut()
{
    const volSymmTensorField S(symm(fvc::grad(this->U_)));

    this->nut_ = sqr(Cs_*this->delta())*sqrt(2*magSqr(S));
    this->nut_.correctBoundaryConditions();
    fv::options::New(this->mesh_).correct(this->nut_);

    BasicTurbulenceModel::correctNut();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class BasicTurbulenceModel>
Foam::LESModels::SmagorinskyCs<BasicTurbulenceModel>::SmagorinskyCs
(
    const alphaField& alpha,
    const rhoField& rho,
    const volVectorField& U,
    const surfaceScalarField& alphaRhoPhi,
    const surfaceScalarField& phi,
    const transportModel& transport,
    const word& propertiesName,
    const word& type
)
:
    LESeddyViscosity<BasicTurbulenceModel>
    (
        type,
        alpha,
        rho,
        U,
        alphaRhoPhi,
        phi,
        transport,
        propertiesName
    ),
    Cs_
    (
        dimensioned<scalar>::lookupOrAddToDict
        (
            "Cs",
            this->coeffDict_,
            0.1
        )
    )
{
    checkCs();

    if (type == typeName)
    {
        this->printCoeffs(type);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class BasicTurbulenceModel>
bool Foam::LESModels::SmagorinskyCs<BasicTurbulenceModel>::read()
{
    if (LESeddyViscosity<BasicTurbulenceModel>::read())
    {
        Cs_.readIfPresent(this->coeffDict());
        checkCs();
        return true;
    }

    return false;
}


template<class BasicTurbulenceModel>
Foam::tmp<Foam::volScalarField>
Foam::LESModels::SmagorinskyCs<BasicTurbulenceModel>::k() const
{
    return tmp<volScalarField>::New
    (
        IOobject
        (
            IOobject::groupName("k", this->alphaRhoPhi_.group()),
            this->runTime_.timeName(),
            this->mesh_
        ),
        sqr(this->nut_/(Ck()*this->delta()))
    );
}


template<class BasicTurbulenceModel>
Foam::tmp<Foam::volScalarField>
Foam::LESModels::SmagorinskyCs<BasicTurbulenceModel>::epsilon() const
{
    const volScalarField k(this->k());

    return tmp<volScalarField>::New
    (
        IOobject
        (
            IOobject::groupName("epsilon", this->alphaRhoPhi_.group()),
            this->runTime_.timeName(),
            this->mesh_
        ),
        this->Ce_*k*sqrt(k)/this->delta()
    );
}


template<class BasicTurbulenceModel>
void Foam::LESModels::SmagorinskyCs<BasicTurbulenceModel>::correct()
{
    LESeddyViscosity<BasicTurbulenceModel>::correct();
    correctNut();
}


// ************************************************************************* //
