/*---------------------------------------------------------------------------*\
  blockSettling project: library blockFunctionObjects
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::flowFieldLookup

Description
    Finds, in a mesh database, the fields that the LES post-processing
    function objects (PkSGS, strainRateStatistics) share, with the same
    dictionary entries and the same rules for all of them:

    - the resolved velocity U (entry \c U, default "U"; must exist);
    - the SGS viscosity nu_t (entry \c nut, default "nut").  When the entry is
      not given and no field "nut" is registered, the case is taken to be
      laminar (nu_t = 0) and a warning is printed once; when the entry is
      given explicitly and the field is not there, that is a FatalIOError;
    - the solid fraction phi (entry \c alpha, default "alpha.solid"; the word
      \c none switches it off).  When the entry is not given and no field
      "alpha.solid" is registered, every cell is fluid; when it is given
      explicitly and missing, that is a FatalIOError.

    The fluid weight of a cell is w = 1 - phi (clipped to [0, 1]), or 1 when
    there is no solid field.

    Also: the velocity-gradient strain rate S = symm(grad U) (the gradient
    with the case's gradSchemes entry for grad(U)).

    Entries (in the dictionary of the function object that uses it):
    \table
        Property | Description                           | Required | Default
        U        | name of the velocity field            | no       | U
        nut      | name of the SGS viscosity field       | no       | nut
        alpha    | name of the solid fraction, or none   | no       | alpha.solid
    \endtable

Usage
    The entries go in the dictionary of PkSGS or strainRateStatistics, e.g.
    \verbatim
    PkSGS1
    {
        type    PkSGS;
        libs    ("libblockFunctionObjects.so");
        U       U;
        nut     nut;            // given explicitly: must exist
        alpha   none;           // no solid fraction: every cell fluid
    }
    \endverbatim

    In code:
    \verbatim
    flowFieldLookup fields(name(), mesh);
    fields.read(dict);
    const tmp<volSymmTensorField> S = fields.S();
    const volScalarField* nutPtr = fields.nutPtr();    // nullptr: laminar
    const tmp<scalarField> w = fields.fluidWeight();   // 1 - phi
    \endverbatim

SourceFiles
    flowFieldLookup.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_flowFieldLookup_H
#define functionObjects_flowFieldLookup_H

#include "fvMesh.H"
#include "volFields.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                       Class flowFieldLookup Declaration
\*---------------------------------------------------------------------------*/

class flowFieldLookup
{
    // Private data

        //- The mesh (and its database)
        const fvMesh& mesh_;

        //- Name of the function object using this (for messages)
        word owner_;

        //- Name of the velocity field
        word UName_;

        //- Name of the SGS viscosity field
        word nutName_;

        //- Was the nut entry given explicitly?
        bool nutRequired_;

        //- Name of the solid fraction field ("none": no solid)
        word alphaName_;

        //- Was the alpha entry given explicitly?
        bool alphaRequired_;

        //- Laminar warning already printed?
        mutable bool warnedLaminar_;

        //- Copy of the dictionary (for error messages naming the entry)
        dictionary dict_;


public:

    // Constructors

        //- Construct for the named function object on a mesh
        flowFieldLookup(const word& owner, const fvMesh& mesh);


    // Member Functions

        //- Read the entries U, nut, alpha
        void read(const dictionary& dict);

        //- The velocity field (FatalIOError when missing)
        const volVectorField& U() const;

        //- The strain rate S = symm(grad U)
        tmp<volSymmTensorField> S() const;

        //- The SGS viscosity field, or nullptr when laminar
        const volScalarField* nutPtr() const;

        //- The solid fraction field, or nullptr when there is none
        const volScalarField* alphaPtr() const;

        //- Cell fluid weights w = 1 - phi in [0, 1] (1 without solid)
        tmp<scalarField> fluidWeight() const;

        //- Names (for headers)
        const word& UName() const { return UName_; }
        const word& nutName() const { return nutName_; }
        const word& alphaName() const { return alphaName_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
