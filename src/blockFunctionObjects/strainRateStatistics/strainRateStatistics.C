/*---------------------------------------------------------------------------*\
  blockSettling project: library blockFunctionObjects
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "strainRateStatistics.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(strainRateStatistics, 0);
    addToRunTimeSelectionTable
    (
        functionObject,
        strainRateStatistics,
        dictionary
    );
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::strainRateStatistics::writeFileHeader(Ostream& os)
{
    writeHeader(os, "Region averages of |S| = sqrt(2 S:S), S = symm(grad U)");
    writeHeader(os, "weights: V (1 - solid fraction)");
    writeHeaderValue
    (
        os,
        "region",
        word(zoneName_.empty() ? word("all cells") : "cellZone " + zoneName_)
    );
    writeHeaderValue(os, "U", fields_.UName());
    writeHeaderValue(os, "nut", fields_.nutName());
    writeHeaderValue
    (
        os,
        "alpha",
        word(fields_.alphaPtr() ? fields_.alphaName() : word("none"))
    );
    writeCommented(os, "Time");
    writeTabbed(os, "fluidVolume");
    writeTabbed(os, "mean(magS)");
    writeTabbed(os, "max(magS)");
    writeTabbed(os, "mean(nut)");
    writeTabbed(os, "mean(PkSGS)");
    os  << endl;

    writtenHeader_ = true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::strainRateStatistics::strainRateStatistics
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    fields_(name, mesh_),
    zoneName_(),
    cells_()
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::strainRateStatistics::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);
    fields_.read(dict);

    zoneName_ = dict.getOrDefault<word>("cellZone", word::null);
    if (zoneName_.empty())
    {
        cells_ = identity(mesh_.nCells());
    }
    else
    {
        const label zonei = mesh_.cellZones().findZoneID(zoneName_);
        if (zonei < 0)
        {
            FatalIOErrorInFunction(dict)
                << "Entry cellZone: no cellZone " << zoneName_
                << " in the mesh; zones are " << mesh_.cellZones().names()
                << exit(FatalIOError);
        }
        cells_ = mesh_.cellZones()[zonei];
    }

    return true;
}


bool Foam::functionObjects::strainRateStatistics::execute()
{
    return true;
}


bool Foam::functionObjects::strainRateStatistics::write()
{
    const volSymmTensorField S(fields_.S());
    const volScalarField* nut = fields_.nutPtr();
    const scalarField w(fields_.fluidWeight());
    const scalarField& V = mesh_.V();

    scalar sumW = 0, sumMagS = 0, sumNut = 0, sumP = 0;
    scalar maxMagS = 0;
    for (const label celli : cells_)
    {
        const scalar wV = w[celli]*V[celli];
        const scalar SS = magSqr(S[celli]);
        const scalar magS = Foam::sqrt(2*SS);
        sumW += wV;
        sumMagS += wV*magS;
        if (w[celli] > 0)
        {
            maxMagS = max(maxMagS, magS);
        }
        if (nut)
        {
            const scalar nutc = (*nut)[celli];
            sumNut += wV*nutc;
            sumP += wV*2*nutc*SS;
        }
    }
    reduce(sumW, sumOp<scalar>());
    reduce(sumMagS, sumOp<scalar>());
    reduce(sumNut, sumOp<scalar>());
    reduce(sumP, sumOp<scalar>());
    reduce(maxMagS, maxOp<scalar>());

    const scalar denom = (sumW > 0 ? sumW : 1);
    const scalar meanMagS = sumMagS/denom;
    const scalar meanNut = sumNut/denom;
    const scalar meanP = sumP/denom;

    if (writeToFile())
    {
        if (!writtenHeader_)
        {
            writeFileHeader(file());
        }
        writeCurrentTime(file());
        file()
            << tab << setw(charWidth()) << sumW
            << tab << setw(charWidth()) << meanMagS
            << tab << setw(charWidth()) << maxMagS
            << tab << setw(charWidth()) << meanNut
            << tab << setw(charWidth()) << meanP
            << endl;
    }

    Log << type() << " " << name() << " write:" << nl
        << "    mean(magS) = " << meanMagS << ", max(magS) = " << maxMagS
        << ", mean(nut) = " << meanNut << endl;

    return true;
}


// ************************************************************************* //
