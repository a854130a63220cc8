/*---------------------------------------------------------------------------*\
  blockSettling project: library blockFunctionObjects
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "flowFieldLookup.H"
#include "fvcGrad.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::flowFieldLookup::flowFieldLookup
(
    const word& owner,
    const fvMesh& mesh
)
:
    mesh_(mesh),
    owner_(owner),
    UName_("U"),
    nutName_("nut"),
    nutRequired_(false),
    alphaName_("alpha.solid"),
    alphaRequired_(false),
    warnedLaminar_(false),
    dict_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::functionObjects::flowFieldLookup::read(const dictionary& dict)
{
    dict_ = dict;
    UName_ = dict.getOrDefault<word>("U", "U");
    nutRequired_ = dict.found("nut");
    nutName_ = dict.getOrDefault<word>("nut", "nut");
    alphaRequired_ = dict.found("alpha");
    alphaName_ = dict.getOrDefault<word>("alpha", "alpha.solid");
    if (alphaName_ == "none")
    {
        alphaRequired_ = false;
    }
}


const Foam::volVectorField&
Foam::functionObjects::flowFieldLookup::U() const
{
    const volVectorField* ptr = mesh_.findObject<volVectorField>(UName_);
    if (!ptr)
    {
        FatalIOErrorInFunction(dict_)
            << "Function object " << owner_ << ": entry U: no velocity field "
            << UName_ << " in the database" << exit(FatalIOError);
    }
    return *ptr;
}


Foam::tmp<Foam::volSymmTensorField>
Foam::functionObjects::flowFieldLookup::S() const
{
    return symm(fvc::grad(U()));
}


const Foam::volScalarField*
Foam::functionObjects::flowFieldLookup::nutPtr() const
{
    const volScalarField* ptr = mesh_.findObject<volScalarField>(nutName_);
    if (!ptr)
    {
        if (nutRequired_)
        {
            FatalIOErrorInFunction(dict_)
                << "Function object " << owner_ << ": entry nut: no field "
                << nutName_ << " in the database" << exit(FatalIOError);
        }
        if (!warnedLaminar_)
        {
            WarningInFunction
                << "Function object " << owner_ << ": no field " << nutName_
                << ": taken as laminar (nu_t = 0)" << endl;
            warnedLaminar_ = true;
        }
    }
    return ptr;
}


const Foam::volScalarField*
Foam::functionObjects::flowFieldLookup::alphaPtr() const
{
    if (alphaName_ == "none")
    {
        return nullptr;
    }
    const volScalarField* ptr = mesh_.findObject<volScalarField>(alphaName_);
    if (!ptr && alphaRequired_)
    {
        FatalIOErrorInFunction(dict_)
            << "Function object " << owner_ << ": entry alpha: no field "
            << alphaName_ << " in the database (use 'alpha none;' for "
            << "a case without solid)" << exit(FatalIOError);
    }
    return ptr;
}


Foam::tmp<Foam::scalarField>
Foam::functionObjects::flowFieldLookup::fluidWeight() const
{
    tmp<scalarField> tw(new scalarField(mesh_.nCells(), 1.0));
    const volScalarField* alpha = alphaPtr();
    if (alpha)
    {
        scalarField& w = tw.ref();
        forAll(w, celli)
        {
            w[celli] = min(max(1 - (*alpha)[celli], scalar(0)), scalar(1));
        }
    }
    return tw;
}


// ************************************************************************* //
