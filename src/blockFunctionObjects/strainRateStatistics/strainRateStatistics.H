/*---------------------------------------------------------------------------*\
  blockSettling project: library blockFunctionObjects
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::strainRateStatistics

Group
    grpBlockFunctionObjects

Description
    Time series of the region-averaged magnitude of the resolved
    (grid-scale) strain rate and of the SGS viscosity: the input of the
    paper's Fig. 4 (power spectrum of the domain-averaged |S|, with and
    without the Smagorinsky model).

    \f[
        |S| = \sqrt{2 S:S}, \qquad S = \frac{1}{2}(\nabla U + \nabla U^T)
    \f]
    \f[
        \langle q \rangle = \frac{\sum_c w_c V_c q_c}{\sum_c w_c V_c}
    \f]

    over the cells c of the region (the whole mesh, or the cellZone given),
    with the fluid weight w_c = 1 - phi_c (phi = solid fraction field
    alpha.solid when present, else w = 1).  Solid cells therefore do not
    count, partly covered cells count by their fluid part.

    One row per call of write() (by default every time step) in
    postProcessing/<name>/<startTime>/strainRateStatistics.dat:
        Time  fluidVolume  mean(magS)  max(magS)  mean(nut)  mean(PkSGS)
    with fluidVolume = sum(w V) [m3], max(magS) over the region's cells with
    w > 0, mean(PkSGS) = <2 nu_t S:S>.  nu_t is the field "nut" (entry nut);
    when there is none the case is laminar and the nut and PkSGS columns are
    0 (a warning says so).

Usage
    Example of function object specification (system/controlDict):
    \verbatim
    strainRate1
    {
        type            strainRateStatistics;
        libs            ("libblockFunctionObjects.so");
        writeControl    timeStep;
        writeInterval   1;
        // cellZone     wake;       // optional region
    }
    \endverbatim

    Where the entries comprise:
    \table
        Property     | Description                         | Required | Default
        type         | type name: strainRateStatistics     | yes      |
        libs         | libblockFunctionObjects.so          | yes      |
        U            | velocity field                      | no       | U
        nut          | SGS viscosity field                 | no       | nut
        alpha        | solid fraction field, or none       | no       | alpha.solid
        cellZone     | region to average over              | no       | all cells
    \endtable
    and the writeFile entries (writePrecision, writeToFile) and the usual
    function object controls.

See also
    Foam::functionObjects::PkSGS
    Foam::functionObjects::flowFieldLookup

SourceFiles
    strainRateStatistics.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_strainRateStatistics_H
#define functionObjects_strainRateStatistics_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "flowFieldLookup.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                    Class strainRateStatistics Declaration
\*---------------------------------------------------------------------------*/

class strainRateStatistics
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private data

        //- U, nut, alpha
        flowFieldLookup fields_;

        //- Name of the cellZone (empty: all cells)
        word zoneName_;

        //- Cells of the region
        labelList cells_;


    // Private Member Functions

        //- Write the column header
        void writeFileHeader(Ostream& os);

        //- No copy construct
        strainRateStatistics(const strainRateStatistics&) = delete;

        //- No copy assignment
        void operator=(const strainRateStatistics&) = delete;


public:

    //- Runtime type information
    TypeName("strainRateStatistics");


    // Constructors

        //- Construct from Time and dictionary
        strainRateStatistics
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~strainRateStatistics() = default;


    // Member Functions

        //- Read the entries
        virtual bool read(const dictionary& dict);

        //- Nothing (the averages are computed in write)
        virtual bool execute();

        //- Compute the averages and append a row
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
