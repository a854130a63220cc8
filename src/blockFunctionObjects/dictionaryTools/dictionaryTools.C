/*---------------------------------------------------------------------------*\
  blockSettling project: library blockFunctionObjects
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "dictionaryTools.H"
#include "token.H"
#include "ITstream.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

bool Foam::dictionaryTools::readNumberOrAutomatic
(
    const dictionary& dict,
    const word& key,
    scalar& value,
    const bool positive
)
{
    if (!dict.found(key))
    {
        return true;
    }
    ITstream& is = dict.lookup(key);
    token t(is);
    if (t.isWord() && t.wordToken() == "automatic")
    {
        return true;
    }
    if (t.isNumber() && (!positive || t.number() > 0))
    {
        value = t.number();
        return false;
    }
    FatalIOErrorInFunction(dict)
        << "Entry " << key << ": expected a" << (positive ? " positive" : "")
        << " number or 'automatic', got " << t.info() << exit(FatalIOError);
    return true;
}


// ************************************************************************* //
