/*---------------------------------------------------------------------------*\
  blockSettling: OpenFOAM layer of the clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE

Class
    Foam::vtk::float64AsciiFormatter

Description
    A vtk::formatter for XML inline ASCII (format="ascii") that writes
    floating-point values at full double precision (max_digits10 digits),
    for DataArrays declared Float64 (beginDataArray<double>).  v1912's
    vtk::asciiFormatter converts every double to float; this one keeps the
    DEM's values as they are.  Six values per line, as vtk::asciiFormatter.

Usage
    \verbatim
    std::ofstream os(file);
    vtk::float64AsciiFormatter format(os);
    format.xmlHeader().beginVTKFile<vtk::fileTag::POLY_DATA>();
    format.beginDataArray<double>("radius");
    vtk::writeList(format, radius);
    format.flush();
    format.endDataArray();
    \endverbatim

SourceFiles
    float64AsciiFormatter.C

\*---------------------------------------------------------------------------*/

#ifndef float64AsciiFormatter_H
#define float64AsciiFormatter_H

#include "foamVtkFormatter.H"
#include "foamVtkOutputOptions.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace vtk
{

/*---------------------------------------------------------------------------*\
                   Class vtk::float64AsciiFormatter Declaration
\*---------------------------------------------------------------------------*/

class float64AsciiFormatter
:
    public vtk::formatter
{
    // Private Data

        //- Values written on the current line
        unsigned short valuesOnLine_;


    // Private Member Functions

        //- Separator before the next value: a space, or a newline after six
        inline void next();

        //- End the current line of values
        inline void endLine();


public:

    // Constructors

        //- Attach to an output stream (its precision is set to max_digits10)
        explicit float64AsciiFormatter(std::ostream& os);


    //- Destructor: ends the current line of values
    virtual ~float64AsciiFormatter();


    // Member Functions

        //- Format type / output options: XML inline ASCII
        virtual const outputOptions& opts() const;

        //- Name for the XML output type ("ascii")
        virtual const char* name() const;

        //- Name for the XML append encoding (unused by inline formats)
        virtual const char* encoding() const;

        //- No leading size in ASCII: returns false
        virtual bool writeSize(const uint64_t numbytes);

        virtual void write(const uint8_t val);
        virtual void write(const label val);
        virtual void write(const float val);

        //- A double at full precision
        virtual void write(const double val);

        //- End the current line of values
        virtual void flush();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace vtk
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
