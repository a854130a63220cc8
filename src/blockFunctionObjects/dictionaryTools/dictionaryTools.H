/*---------------------------------------------------------------------------*\
  blockSettling project: library blockFunctionObjects
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Namespace
    Foam::dictionaryTools

Description
    Small readers of function object entries that the library's classes
    share; bad input is a FatalIOError naming the dictionary and the entry.

    - readNumberOrAutomatic: an entry that is a number or the word
      "automatic" (missing = automatic);
    - readEnum: a word entry, one of the names of an OpenFOAM Enum.

Usage
    \verbatim
    scalar maxValue = 0;
    const bool automatic =
        dictionaryTools::readNumberOrAutomatic(dict, "max", maxValue, true);
    const bandSpacing bands =
        dictionaryTools::readEnum
        (
            bandSpacingNames, dict, "bands", bandSpacing::logarithmic
        );
    \endverbatim

    \table
        Function              | Entry read                  | Returns
        readNumberOrAutomatic | a number or automatic       | true if automatic or missing
        readEnum              | a name of the Enum (default) | its enumeration value
    \endtable
    Anything else is a FatalIOError naming the dictionary and the entry.

SourceFiles
    dictionaryTools.C

\*---------------------------------------------------------------------------*/

#ifndef dictionaryTools_H
#define dictionaryTools_H

#include "dictionary.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace dictionaryTools
{

//- Read key as a number into value and return false, or return true when
//  it is "automatic" or missing (value unchanged).  With positive, a number
//  <= 0 is an error.
bool readNumberOrAutomatic
(
    const dictionary& dict,
    const word& key,
    scalar& value,
    const bool positive = false
);

//- Read key (default deflt) as one of the names; any other word is an
//  error naming the dictionary, the entry and the names
template<class EnumType>
EnumType readEnum
(
    const Enum<EnumType>& names,
    const dictionary& dict,
    const word& key,
    const EnumType deflt
)
{
    const word w(dict.getOrDefault<word>(key, names[deflt]));
    if (!names.found(w))
    {
        FatalIOErrorInFunction(dict)
            << "Entry " << key << ": one of " << names.toc() << ", got " << w
            << exit(FatalIOError);
    }
    return names[w];
}

} // End namespace dictionaryTools
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
