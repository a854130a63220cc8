/*---------------------------------------------------------------------------*\
  blockSettling project: library blockFunctionObjects
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Class
    Foam::bandDistribution

Description
    Weighted distribution of a scalar over bands of its value, with two end
    bins, so that the fractions always sum to 1.

    With nBands bands between min and max the edges are
        logarithmic:  e_i = min (max/min)^(i/nBands),   i = 0..nBands
        linear:       e_i = min + (max - min) i/nBands
    and the nBands + 2 bins are
        bin 0             "below":  value <  e_0   (includes 0 and negatives)
        bin i (1..nBands)  band i:  e_(i-1) <= value < e_i
        bin nBands + 1    "above":  value >= e_nBands
    The fraction of bin k is sum(w over its cells)/sum(w over all cells).

    Plain class (no mesh); the caller sums the bin weights across processors
    (binWeights, then normalise).

Usage
    \verbatim
    const bandDistribution bands(20, 1e-6, 1, true);   // 20 log bands
    scalarField w(bands.binWeights(P, cellWeights));   // nBands + 2 bins
    Pstream::listCombineGather(w, plusEqOp<scalar>()); // over processors
    Pstream::listCombineScatter(w);
    bandDistribution::normalise(w);                    // sums to 1
    \endverbatim

    Constructor arguments:
    \table
        Argument    | Description                            | Valid
        nBands      | number of bands between min and max    | >= 1
        min         | lowest band edge e_0                   | > 0 if logarithmic
        max         | highest band edge e_nBands             | > min
        logarithmic | logarithmic (true) or linear (false) spacing |
    \endtable
    Invalid arguments are a FatalError.

SourceFiles
    bandDistribution.C

\*---------------------------------------------------------------------------*/

#ifndef bandDistribution_H
#define bandDistribution_H

#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class bandDistribution Declaration
\*---------------------------------------------------------------------------*/

class bandDistribution
{
    // Private data

        //- Band edges (nBands + 1, increasing)
        scalarField edges_;

        //- Logarithmic spacing?
        bool logarithmic_;


public:

    // Constructors

        //- Construct from the number of bands, range and spacing.
        //  FatalError when nBands < 1, max <= min, or (logarithmic) min <= 0
        bandDistribution
        (
            const label nBands,
            const scalar min,
            const scalar max,
            const bool logarithmic
        );


    // Member Functions

        //- Number of bands (the bins are nBands + 2)
        label nBands() const { return edges_.size() - 1; }

        //- Band edges
        const scalarField& edges() const { return edges_; }

        //- Logarithmic spacing?
        bool logarithmic() const { return logarithmic_; }

        //- Bin of a value: 0 below, 1..nBands the bands, nBands+1 above
        label bin(const scalar value) const;

        //- Summed weights per bin (size nBands + 2), not normalised
        scalarField binWeights
        (
            const scalarField& values,
            const scalarField& weights
        ) const;

        //- Divide by the sum (all zero stays all zero)
        static void normalise(scalarField& binWeights);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
