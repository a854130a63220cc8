/*---------------------------------------------------------------------------*\
  blockSettling project: library blockFunctionObjects
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::blockScales

Description
    The scales that make the block outputs dimensionless, as the paper does
    (Fig. 3, 7: time by the settling-velocity scale and the block length):

    \f[
        L = 2 \max_e (|x_e| + r_e), \qquad
        U = \sqrt{(\rho_p/\rho_l - 1)\,|g|\,L}, \qquad
        T = L/U, \qquad
        W = (\rho_p - \rho_l)\,|g|\,V_b
    \f]

    L: block length, twice the largest extent of the reference block's
    elements from its centre of mass (x_e element offsets in the shape's
    frame, r_e radii); for a plate of n discs of radius r at spacing a:
    (n - 1) a + 2 r.  rho_p the reference block's material density, rho_l
    the liquid density (entry rhoLiquid, default the entry rho of
    constant/transportProperties, as blockSettlingFoam reads it), g from the database ("g") or
    constant/g.  W is the submerged weight of the reference block (V_b the
    shape's union volume; in 2D area x depth, the same depth as the DEM's
    forces), the scale of the forces.  L and U can be given instead
    (entries lengthScale, velocityScale).

    Entries (in the dictionary of the function object that uses it):
    \table
        Property       | Description                      | Required | Default
        rhoLiquid      | liquid density [kg/m3]           | no  | rho of constant/transportProperties
        referenceBlock | block whose shape/material set L, rho_p | no | 0
        lengthScale    | L [m] instead of the automatic one | no     | automatic
        velocityScale  | U [m/s] instead of the automatic one | no   | automatic
    \endtable

Usage
    Not a function object of its own: the entries go in the dictionary of
    blockKinematics or depositProfile, e.g.
    \verbatim
    blockKinematics1
    {
        type            blockKinematics;
        libs            ("libblockFunctionObjects.so");
        rhoLiquid       1000;       // [kg/m3]
        referenceBlock  0;
        lengthScale     automatic;  // or L [m]
        velocityScale   automatic;  // or U [m/s]
    }
    \endverbatim
    The scales L, U, T, W and their formulas are written as header lines of
    the table.

    In code:
    \verbatim
    blockScales scales;
    scales.read(dict);
    scales.update(mesh, blockScales::lookupBlocks(mesh, name(), dict), dict);
    const scalar tStar = t/scales.T();
    \endverbatim

SourceFiles
    blockScales.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_blockScales_H
#define functionObjects_blockScales_H

#include "blockSystem.H"
#include "writeFile.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                         Class blockScales Declaration
\*---------------------------------------------------------------------------*/

class blockScales
{
    // Private data

        scalar rhoLiquid_;
        label referenceBlock_;
        scalar givenL_;         // <= 0: automatic
        scalar givenU_;         // <= 0: automatic

        // Computed by update()
        scalar L_, U_, W_, rhoP_, magG_;
        vector g_;


public:

    // Constructors

        blockScales();


    // Member Functions

        //- Read the entries (FatalIOError on bad values)
        void read(const dictionary& dict);

        //- Compute the scales for the blocks (FatalIOError naming
        //- referenceBlock when it does not exist, or rho_p <= rho_l with
        //- automatic U)
        void update
        (
            const fvMesh& mesh,
            const blockSystem& blocks,
            const dictionary& dict
        );

        //- The DEM registered as "blockSystem" in the mesh database;
        //- FatalIOError (naming the function object) when there is none
        static const blockSystem& lookupBlocks
        (
            const fvMesh& mesh,
            const word& owner,
            const dictionary& dict
        );

        //- Gravity: the database's "g" (registered by the solver), else
        //- read from constant/g
        static vector gravity(const fvMesh& mesh);

        //- Largest extent of a block's elements from its centre of mass
        static scalar extent(const clumpDEM::shape& s);

        scalar L() const { return L_; }
        scalar U() const { return U_; }
        scalar T() const { return L_/U_; }
        scalar W() const { return W_; }
        scalar rhoP() const { return rhoP_; }
        scalar rhoLiquid() const { return rhoLiquid_; }
        const vector& g() const { return g_; }

        //- Write the scales as header lines
        void writeHeader(const writeFile& wf, Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
