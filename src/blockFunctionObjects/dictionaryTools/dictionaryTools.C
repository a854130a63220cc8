/*---------------------------------------------------------------------------*\
  blockSettling project: library blockFunctionObjects
-------------------------------------------------------------------------------
License
    Copyright (C) 2026 the blockSettling authors. This file is part of
    blockSettling, free software under the GNU General Public License,
    version 3 or (at your option) any later version; see LICENSE.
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
