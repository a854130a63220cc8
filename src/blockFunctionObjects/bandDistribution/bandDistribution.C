/*---------------------------------------------------------------------------*\
  blockSettling project: library blockFunctionObjects
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "bandDistribution.H"
#include "error.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::bandDistribution::bandDistribution
(
    const label nBands,
    const scalar min,
    const scalar max,
    const bool logarithmic
)
:
    edges_(),
    logarithmic_(logarithmic)
{
    if (nBands < 1 || !(max > min) || (logarithmic && !(min > 0)))
    {
        FatalErrorInFunction
            << "Invalid bands: nBands " << nBands << ", min " << min
            << ", max " << max
            << (logarithmic ? " (logarithmic bands need 0 < min < max)" : "")
            << exit(FatalError);
    }

    edges_.setSize(nBands + 1);
    forAll(edges_, i)
    {
        const scalar f = scalar(i)/nBands;
        edges_[i] =
            logarithmic
          ? min*Foam::pow(max/min, f)
          : min + (max - min)*f;
    }
    // Exact end values (no round-off in pow)
    edges_.first() = min;
    edges_.last() = max;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::bandDistribution::bin(const scalar value) const
{
    if (!(value >= edges_.first()))
    {
        return 0;           // below (and NaN)
    }
    if (value >= edges_.last())
    {
        return nBands() + 1;
    }

    // Bisection: largest i with edges_[i] <= value
    label lo = 0;
    label hi = nBands();
    while (hi - lo > 1)
    {
        const label mid = (lo + hi)/2;
        if (edges_[mid] <= value)
        {
            lo = mid;
        }
        else
        {
            hi = mid;
        }
    }
    return lo + 1;
}


Foam::scalarField Foam::bandDistribution::binWeights
(
    const scalarField& values,
    const scalarField& weights
) const
{
    if (values.size() != weights.size())
    {
        FatalErrorInFunction
            << "values (" << values.size() << ") and weights ("
            << weights.size() << ") differ in size" << exit(FatalError);
    }

    scalarField sums(nBands() + 2, Zero);
    forAll(values, i)
    {
        sums[bin(values[i])] += weights[i];
    }
    return sums;
}


void Foam::bandDistribution::normalise(scalarField& binWeights)
{
    const scalar total = sum(binWeights);
    if (total > 0)
    {
        binWeights /= total;
    }
}


// ************************************************************************* //
