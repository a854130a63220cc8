/*---------------------------------------------------------------------------*\
  blockSettling project: library blockFunctionObjects
-------------------------------------------------------------------------------
Namespace
    Foam::dictionaryTools

Description
    Small readers of function object entries that the library's classes
    share; bad input is a FatalIOError naming the dictionary and the entry.

    - readNumberOrAutomatic: an entry that is a number or the word
      "automatic" (missing = automatic).
    (Choices among words are OpenFOAM Enums in the classes that read them.)

Usage
    \verbatim
    scalar maxValue = 0;
    const bool automatic =
        dictionaryTools::readNumberOrAutomatic(dict, "max", maxValue, true);
    \endverbatim

    \table
        Function              | Entry read                  | Returns
        readNumberOrAutomatic | a number or automatic       | true if automatic or missing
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

} // End namespace dictionaryTools
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
