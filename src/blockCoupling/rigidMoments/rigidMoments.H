/*---------------------------------------------------------------------------*\
  blockSettling project: src/blockCoupling
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Class
    Foam::rigidMoments

Description
    Per block, the sums over a set of weighted points (the covered cells,
    or the liquid of the covered cells) that the rigid-body momentum
    balances need:
    \verbatim
        mass     = sum w
        first    = sum w r
        inertia  = sum w (|r|^2 I - r r)
        momentum = sum w du
        angular  = sum w r ^ du
    \endverbatim
    with w the point's mass, r its position relative to the block's centre
    and du its velocity relative to the block's rigid motion; reduce() sums
    over the processors.

SourceFiles
    rigidMoments.H

\*---------------------------------------------------------------------------*/

#ifndef rigidMoments_H
#define rigidMoments_H

#include "tensorField.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class rigidMoments Declaration
\*---------------------------------------------------------------------------*/

class rigidMoments
{
public:

    // Public data

        scalarField mass;
        vectorField first;
        tensorField inertia;
        vectorField momentum;
        vectorField angular;


    // Constructors

        //- Zero sums for nBlocks blocks
        explicit rigidMoments(const label nBlocks)
        :
            mass(nBlocks, 0),
            first(nBlocks, Zero),
            inertia(nBlocks, Zero),
            momentum(nBlocks, Zero),
            angular(nBlocks, Zero)
        {}


    // Member Functions

        //- Add a point of mass w at r moving at du relative to block b
        void add
        (
            const label b,
            const scalar w,
            const vector& r,
            const vector& du
        )
        {
            mass[b] += w;
            first[b] += w*r;
            momentum[b] += w*du;
            angular[b] += w*(r ^ du);
            inertia[b] += w*(magSqr(r)*tensor::I - sqr(r));
        }

        //- Sum over the processors
        void reduce()
        {
            Foam::reduce(mass, sumOp<scalarField>());
            Foam::reduce(first, sumOp<vectorField>());
            Foam::reduce(momentum, sumOp<vectorField>());
            Foam::reduce(angular, sumOp<vectorField>());
            Foam::reduce(inertia, sumOp<tensorField>());
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
