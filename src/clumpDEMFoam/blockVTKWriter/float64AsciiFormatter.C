/*---------------------------------------------------------------------------*\
  blockSettling: OpenFOAM layer of the clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "float64AsciiFormatter.H"

#include <limits>

// * * * * * * * * * * * * * * * Local Data  * * * * * * * * * * * * * * * * //

namespace
{
    const char* const asciiName = "ascii";

    const Foam::vtk::outputOptions inlineAscii
    (
        Foam::vtk::formatType::INLINE_ASCII
    );

    const unsigned short valuesPerLine = 6;
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

inline void Foam::vtk::float64AsciiFormatter::next()
{
    if (valuesOnLine_ == valuesPerLine)
    {
        os() << '\n';
        valuesOnLine_ = 0;
    }
    else if (valuesOnLine_)
    {
        os() << ' ';
    }
    ++valuesOnLine_;
}


inline void Foam::vtk::float64AsciiFormatter::endLine()
{
    if (valuesOnLine_)
    {
        os() << '\n';
    }
    valuesOnLine_ = 0;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::vtk::float64AsciiFormatter::float64AsciiFormatter(std::ostream& os)
:
    formatter(os),
    valuesOnLine_(0)
{
    os.precision(std::numeric_limits<double>::max_digits10);
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::vtk::float64AsciiFormatter::~float64AsciiFormatter()
{
    endLine();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::vtk::outputOptions&
Foam::vtk::float64AsciiFormatter::opts() const
{
    return inlineAscii;
}


const char* Foam::vtk::float64AsciiFormatter::name() const
{
    return asciiName;
}


const char* Foam::vtk::float64AsciiFormatter::encoding() const
{
    return asciiName;
}


bool Foam::vtk::float64AsciiFormatter::writeSize(const uint64_t)
{
    return false;
}


void Foam::vtk::float64AsciiFormatter::write(const uint8_t val)
{
    next();
    os() << int(val);
}


void Foam::vtk::float64AsciiFormatter::write(const label val)
{
    next();
    os() << val;
}


void Foam::vtk::float64AsciiFormatter::write(const float val)
{
    next();
    os() << val;
}


void Foam::vtk::float64AsciiFormatter::write(const double val)
{
    next();
    os() << val;
}


void Foam::vtk::float64AsciiFormatter::flush()
{
    endLine();
}


// ************************************************************************* //
