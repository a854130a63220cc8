/*---------------------------------------------------------------------------*\
  blockSettling project: library blockFunctionObjects
-------------------------------------------------------------------------------
Namespace
    Foam::dictionaryTools

Description
    Small readers of function object entries that the library's classes
    share; bad input is a FatalIOError naming the dictionary and the entry.

    - readNumberOrAutomatic: an entry that is a number or the word
      "automatic" (missing = automatic);
    - readChoice: a word entry that must be one of two words.

Usage
    \verbatim
    scalar maxValue = 0;
    const bool automatic =
        dictionaryTools::readNumberOrAutomatic(dict, "max", maxValue, true);
    const bool logarithmic =
        dictionaryTools::readChoice
        (
            dict, "bands", "logarithmic", "linear", "logarithmic"
        );
    \endverbatim

    \table
        Function              | Entry read                  | Returns
        readNumberOrAutomatic | a number or automatic       | true if automatic or missing
        readChoice            | one of two words (default)  | true for the first word
    \endtable
    Anything else is a FatalIOError naming the dictionary and the entry.

SourceFiles
    dictionaryTools.C

\*---------------------------------------------------------------------------*/

#ifndef dictionaryTools_H
#define dictionaryTools_H

#include "dictionary.H"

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

//- Read key (default deflt) and return true for first, false for second;
//  any other word is an error
bool readChoice
(
    const dictionary& dict,
    const word& key,
    const word& first,
    const word& second,
    const word& deflt
);

} // End namespace dictionaryTools
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
