/*---------------------------------------------------------------------------*\
  blockSettling project: library blockFunctionObjects
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "PkSGS.H"
#include "addToRunTimeSelectionTable.H"
#include "dictionaryTools.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(PkSGS, 0);
    addToRunTimeSelectionTable(functionObject, PkSGS, dictionary);
}
}

const Foam::Enum<Foam::functionObjects::PkSGS::solidRule>
Foam::functionObjects::PkSGS::solidRuleNames
({
    { solidRule::weight, "weight" },
    { solidRule::exclude, "exclude" },
    { solidRule::ignore, "ignore" },
});


const Foam::Enum<Foam::functionObjects::PkSGS::bandSpacing>
Foam::functionObjects::PkSGS::bandSpacingNames
({
    { bandSpacing::linear, "linear" },
    { bandSpacing::logarithmic, "logarithmic" },
});


const Foam::Enum<Foam::functionObjects::PkSGS::cellWeighting>
Foam::functionObjects::PkSGS::cellWeightingNames
({
    { cellWeighting::volume, "volume" },
    { cellWeighting::cells, "cells" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::tmp<Foam::scalarField>
Foam::functionObjects::PkSGS::cellWeights() const
{
    tmp<scalarField> tw
    (
        weighting_ == cellWeighting::volume
      ? tmp<scalarField>(new scalarField(mesh_.V()))
      : tmp<scalarField>(new scalarField(mesh_.nCells(), 1.0))
    );
    scalarField& w = tw.ref();

    if (solid_ != solidRule::ignore && fields_.alphaPtr())
    {
        const scalarField fluid(fields_.fluidWeight());
        forAll(w, celli)
        {
            if (solid_ == solidRule::weight)
            {
                w[celli] *= fluid[celli];
            }
            else if (1 - fluid[celli] >= solidThreshold_)
            {
                w[celli] = 0;
            }
        }
    }
    return tw;
}


bool Foam::functionObjects::PkSGS::setBands
(
    const scalarField& P,
    const scalarField& w
)
{
    if (bandsPtr_.valid())
    {
        return true;
    }

    // Range of P over the counted cells with P > 0
    scalar pMax = 0;
    scalar pMin = GREAT;
    forAll(P, celli)
    {
        if (w[celli] > 0 && P[celli] > 0)
        {
            pMax = max(pMax, P[celli]);
            pMin = min(pMin, P[celli]);
        }
    }
    reduce(pMax, maxOp<scalar>());
    reduce(pMin, minOp<scalar>());

    scalar lo = min_;
    scalar hi = max_;
    if (autoMax_)
    {
        if (!(pMax > 0))
        {
            return false;
        }
        hi = headroom_*pMax;
    }
    if (autoMin_)
    {
        if (bands_ == bandSpacing::logarithmic)
        {
            lo = hi*Foam::pow(10.0, -decades_);
        }
        else
        {
            lo = (pMax > 0 && pMin < hi) ? pMin : 0;
        }
    }
    if (!(hi > lo))
    {
        if (autoMin_ || autoMax_)
        {
            // Degenerate automatic range (uniform P): widen it
            hi = (hi > 0 ? 2*hi : 1);
            lo =
                bands_ == bandSpacing::logarithmic
              ? hi*Foam::pow(10.0, -decades_)
              : 0;
        }
        // else: bandDistribution reports the bad bounds
    }

    bandsPtr_.reset
    (
        new bandDistribution
        (
            nBands_, lo, hi, bands_ == bandSpacing::logarithmic
        )
    );
    return true;
}


void Foam::functionObjects::PkSGS::writeFileHeader(Ostream& os)
{
    const bandDistribution& bands = bandsPtr_();

    if (writtenHeader_)
    {
        writeBreak(os);
        writeHeader(os, "New bands: the automatic max was reached");
    }
    writeHeader(os, "SGS energy production P = 2 nut S:S, S = symm(grad U)");
    writeHeader(os, "Distribution over the cells: each row sums to 1");
    writeHeaderValue(os, "U", fields_.UName());
    writeHeaderValue(os, "nut", fields_.nutName());
    writeHeaderValue
    (
        os,
        "weighting",
        cellWeightingNames[weighting_]
    );
    writeHeaderValue
    (
        os,
        "solid",
        word
        (
            fields_.alphaPtr()
          ? solidRuleNames[solid_] + " (" + fields_.alphaName() + ")"
          : word("none (no solid fraction field)")
        )
    );
    if (solid_ == solidRule::exclude)
    {
        writeHeaderValue(os, "solidThreshold", solidThreshold_);
    }
    writeHeaderValue
    (
        os,
        "bands",
        word(bands.logarithmic() ? "logarithmic" : "linear")
    );
    writeHeaderValue(os, "nBands", bands.nBands());
    writeHeaderValue(os, "min", bands.edges().first());
    writeHeaderValue(os, "max", bands.edges().last());
    writeHeader
    (
        os,
        "below: P < edge0 (includes P = 0); band i: edge(i-1) <= P < edge(i);"
        " above: P >= edge(nBands)"
    );
    {
        OStringStream edges;
        edges << "edges";
        for (const scalar e : bands.edges())
        {
            edges << ' ' << e;
        }
        writeHeader(os, edges.str());
    }

    writeCommented(os, "Time");
    writeTabbed(os, "below");
    for (label i = 1; i <= bands.nBands(); ++i)
    {
        writeTabbed(os, "band" + Foam::name(i));
    }
    writeTabbed(os, "above");
    os  << endl;

    writtenHeader_ = true;
}


void Foam::functionObjects::PkSGS::writePendingWithoutBands(Ostream& os)
{
    writeHeader(os, "SGS energy production P = 2 nut S:S, S = symm(grad U)");
    writeHeader
    (
        os,
        "P = 0 in every counted cell at every write (laminar or quiescent):"
        " no automatic bands; all weight below"
    );
    writeCommented(os, "Time");
    writeTabbed(os, "below");
    os  << endl;
    for (const scalar t : pendingTimes_)
    {
        os  << setw(charWidth()) << Time::timeName(t) << tab
            << setw(charWidth()) << scalar(1) << nl;
    }
    os.flush();
    pendingTimes_.clear();
    writtenHeader_ = true;
}


void Foam::functionObjects::PkSGS::writeRow
(
    Ostream& os,
    const scalar t,
    const scalarField& f
)
{
    os  << setw(charWidth()) << Time::timeName(t);
    for (const scalar x : f)
    {
        os  << tab << setw(charWidth()) << x;
    }
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::PkSGS::PkSGS
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, "PkSGSDistribution", dict),
    fields_(name, mesh_),
    resultName_("PkSGS"),
    nBands_(20),
    bands_(bandSpacing::logarithmic),
    autoMin_(true),
    autoMax_(true),
    min_(0),
    max_(0),
    decades_(6),
    headroom_(10),
    weighting_(cellWeighting::cells),
    solid_(solidRule::weight),
    solidThreshold_(0.5),
    bandsPtr_(),
    pendingTimes_()
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::PkSGS::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);
    fields_.read(dict);

    resultName_ = dict.getOrDefault<word>("result", "PkSGS");

    nBands_ = dict.getOrDefault<label>("nBands", 20);
    if (nBands_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry nBands: must be >= 1, got " << nBands_
            << exit(FatalIOError);
    }

    bands_ = dictionaryTools::readEnum
    (
        bandSpacingNames, dict, "bands", bandSpacing::logarithmic
    );
    autoMin_ = dictionaryTools::readNumberOrAutomatic(dict, "min", min_);
    autoMax_ = dictionaryTools::readNumberOrAutomatic(dict, "max", max_);
    decades_ = dict.getOrDefault<scalar>("decades", 6);
    if (!(decades_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry decades: must be > 0, got " << decades_
            << exit(FatalIOError);
    }
    headroom_ = dict.getOrDefault<scalar>("headroom", 10);
    if (!(headroom_ > 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry headroom: must be > 1, got " << headroom_
            << exit(FatalIOError);
    }
    if (!autoMin_ && !autoMax_ && !(max_ > min_))
    {
        FatalIOErrorInFunction(dict)
            << "Entries min, max: need min < max, got " << min_ << ", "
            << max_ << exit(FatalIOError);
    }
    if (bands_ == bandSpacing::logarithmic && !autoMin_ && !(min_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry min: logarithmic bands need min > 0, got " << min_
            << exit(FatalIOError);
    }

    weighting_ = dictionaryTools::readEnum
    (
        cellWeightingNames, dict, "weighting", cellWeighting::cells
    );

    solid_ = dictionaryTools::readEnum
    (
        solidRuleNames, dict, "solid", solidRule::weight
    );
    solidThreshold_ = dict.getOrDefault<scalar>("solidThreshold", 0.5);

    // New settings: new bands
    bandsPtr_.clear();

    return true;
}


bool Foam::functionObjects::PkSGS::execute()
{
    const volSymmTensorField S(fields_.S());
    const volScalarField* nut = fields_.nutPtr();

    tmp<volScalarField> tP
    (
        new volScalarField
        (
            IOobject
            (
                resultName_,
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            mesh_,
            dimensionedScalar(sqr(dimVelocity)/dimTime, Zero)
        )
    );
    if (nut)
    {
        tP.ref() = 2*(*nut)*magSqr(S);
    }

    return store(resultName_, tP);
}


bool Foam::functionObjects::PkSGS::write()
{
    const volScalarField* Pptr = findObject<volScalarField>(resultName_);
    if (!Pptr)
    {
        return false;
    }
    const volScalarField& P = *Pptr;

    if (mesh_.time().writeTime() || functionObject::postProcess)
    {
        Log << type() << " " << name() << " write: writing field "
            << resultName_ << endl;
        P.write();
    }

    const scalarField w(cellWeights());
    const scalar t = mesh_.time().timeOutputValue();

    if (!setBands(P.primitiveField(), w))
    {
        // Automatic bounds not known yet: P = 0 in all counted cells
        pendingTimes_.append(t);
        return true;
    }

    auto distribution = [&]()
    {
        scalarField f(bandsPtr_->binWeights(P.primitiveField(), w));
        Pstream::listCombineGather(f, plusEqOp<scalar>());
        Pstream::listCombineScatter(f);
        bandDistribution::normalise(f);
        return f;
    };
    scalarField f(distribution());

    bool newHeader = !writtenHeader_;
    if (autoMax_ && f.last() > 0)
    {
        // The automatic max was reached: new bands from the current field
        bandsPtr_.clear();
        setBands(P.primitiveField(), w);
        f = distribution();
        newHeader = true;
    }

    if (writeToFile())
    {
        if (newHeader)
        {
            writeFileHeader(file());
        }
        // Rows of the times before the bounds were known: all below
        scalarField allBelow(f.size(), Zero);
        allBelow[0] = 1;
        for (const scalar tp : pendingTimes_)
        {
            writeRow(file(), tp, allBelow);
        }
        writeRow(file(), t, f);
    }
    pendingTimes_.clear();

    Log << type() << " " << name() << " write:" << nl
        << "    max(" << resultName_ << ") = " << gMax(P.primitiveField())
        << ", fraction below/above the bands = " << f.first() << " / "
        << f.last() << endl;

    return true;
}


bool Foam::functionObjects::PkSGS::end()
{
    if (!pendingTimes_.empty() && writeToFile() && !writtenHeader_)
    {
        writePendingWithoutBands(file());
    }
    return fvMeshFunctionObject::end();
}


// ************************************************************************* //
