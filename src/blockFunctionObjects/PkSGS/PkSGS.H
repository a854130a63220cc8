/*---------------------------------------------------------------------------*\
  blockSettling project: library blockFunctionObjects
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::PkSGS

Group
    grpBlockFunctionObjects

Description
    Production of SGS turbulence energy (the energy the SGS stress takes out
    of the resolved flow; the paper's P_kSGS, Fig. 5 and 6):

    \f[
        P = 2 \nu_t S:S, \qquad S = \frac{1}{2}(\nabla U + \nabla U^T)
    \f]

    with nu_t the SGS viscosity field (looked up by name, default "nut"; a
    case without it is taken as laminar, P = 0) and grad U from the case's
    gradSchemes entry for grad(U).

    The field P is stored in the database as \c result (default "PkSGS") at
    every execution and written with the fields (at write times, and always
    in -postProcess mode).

    At every call of write() the distribution of P over the cells is appended
    to postProcessing/<name>/<startTime>/PkSGSDistribution.dat: one row per
    time, columns
        Time  below  band1 ... bandN  above
    where band i holds the weight of the cells with e_(i-1) <= P < e_i, the
    column "below" the cells with P < e_0 (this includes all cells with
    P = 0, e.g. a laminar or quiescent region), and "above" the cells with
    P >= e_N.  The weights are normalised so that every row sums to 1.
    The band edges e_0..e_N are written in the file header.

    Weight of a cell (entry \c weighting times the solid rule \c solid):
        weighting cells:  1        (fraction of cells, as in the paper)
        weighting volume: V        (fraction of volume)
        solid weight:     x (1 - phi)   (phi = solid fraction, alpha.solid)
        solid exclude:    x 0 where phi >= solidThreshold, else x 1
    Without a solid fraction field every cell is fluid.

    Bands: logarithmic (default) or linear; \c min and \c max are numbers or
    the word \c automatic.  Automatic bounds are set at the first write at
    which some counted cell has P > 0: max = headroom x the largest P of the
    counted cells (headroom default 10, one decade), min = max 10^(-decades)
    for logarithmic bands or the smallest counted P for linear ones.  Rows
    written before that (P = 0 everywhere, e.g. a laminar run) have all
    their weight in "below"; if P stays 0 to the end the file holds only
    those rows under a header without bands.  The edges are kept while they
    hold the field: when a counted cell reaches the automatic max (weight in
    "above"), the bands are set again from the current field and a new
    header (after a "# ===" line, OpenFOAM's writeBreak) with the new edges
    starts; the rows after a header use its edges.  With both bounds given
    the edges never change.

Usage
    Example of function object specification (system/controlDict):
    \verbatim
    PkSGS1
    {
        type            PkSGS;
        libs            ("libblockFunctionObjects.so");
        writeControl    timeStep;   // distribution every time step;
        writeInterval   1;          // the field goes out at write times
        nBands          20;
        bands           logarithmic;
        min             automatic;  // or a value [m2/s3]
        max             automatic;
        decades         6;
        headroom        10;
        weighting       cells;
        solid           weight;
    }
    \endverbatim

    Where the entries comprise:
    \table
        Property      | Description                          | Required | Default
        type          | type name: PkSGS                     | yes      |
        libs          | libblockFunctionObjects.so           | yes      |
        U             | velocity field                       | no       | U
        nut           | SGS viscosity field                  | no       | nut
        alpha         | solid fraction field, or none        | no       | alpha.solid
        result        | name of the P field                  | no       | PkSGS
        nBands        | number of bands                      | no       | 20
        bands         | logarithmic or linear                | no       | logarithmic
        min           | lowest band edge or automatic        | no       | automatic
        max           | highest band edge or automatic       | no       | automatic
        decades       | automatic log range max/min = 10^decades | no   | 6
        headroom      | automatic max / largest P when set (> 1) | no   | 10
        weighting     | cells or volume                      | no       | cells
        solid         | weight, exclude or ignore            | no       | weight
        solidThreshold| phi at or above which exclude drops a cell | no | 0.5
    \endtable
    and the writeFile entries (writePrecision, writeToFile) and the usual
    function object controls (writeControl, executeControl, ...).

See also
    Foam::functionObjects::strainRateStatistics
    Foam::bandDistribution
    Foam::functionObjects::flowFieldLookup

SourceFiles
    PkSGS.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_PkSGS_H
#define functionObjects_PkSGS_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "volFields.H"
#include "flowFieldLookup.H"
#include "bandDistribution.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                            Class PkSGS Declaration
\*---------------------------------------------------------------------------*/

class PkSGS
:
    public fvMeshFunctionObject,
    public writeFile
{
public:

    //- How the solid fraction enters the cell weights
    enum class solidRule { weight, exclude, ignore };

    //- Names of the solid rules
    static const Enum<solidRule> solidRuleNames;

    //- Spacing of the bands
    enum class bandSpacing { linear, logarithmic };

    //- Names of the band spacings
    static const Enum<bandSpacing> bandSpacingNames;

    //- What a cell counts with in the distribution
    enum class cellWeighting { volume, cells };

    //- Names of the cell weightings
    static const Enum<cellWeighting> cellWeightingNames;


private:

    // Private data

        //- U, nut, alpha
        flowFieldLookup fields_;

        //- Name of the result field
        word resultName_;

        //- Number of bands
        label nBands_;

        //- Spacing of the bands (entry bands)
        bandSpacing bands_;

        //- Given bounds (automatic: not set)
        bool autoMin_, autoMax_;
        scalar min_, max_;

        //- Automatic logarithmic range (decades)
        scalar decades_;

        //- Automatic max / largest P
        scalar headroom_;

        //- Cell weighting (entry weighting)
        cellWeighting weighting_;

        //- Solid rule and threshold
        solidRule solid_;
        scalar solidThreshold_;

        //- The bands, once known
        autoPtr<bandDistribution> bandsPtr_;

        //- Times written before the automatic bounds were known
        DynamicList<scalar> pendingTimes_;


    // Private Member Functions

        //- Cell weights of the distribution
        tmp<scalarField> cellWeights() const;

        //- Fix the bands (automatic bounds from the counted cells' P);
        //  false when automatic and no counted cell has P > 0 yet
        bool setBands(const scalarField& P, const scalarField& w);

        //- Write the header (band edges) once the bands are known; a
        //- writeBreak before it when it is not the first
        void writeFileHeader(Ostream& os);

        //- Write the header of a table without bands and the pending rows
        //- (P = 0 in every counted cell so far)
        void writePendingWithoutBands(Ostream& os);

        //- Write one row
        void writeRow(Ostream& os, const scalar t, const scalarField& f);

        //- No copy construct
        PkSGS(const PkSGS&) = delete;

        //- No copy assignment
        void operator=(const PkSGS&) = delete;


public:

    //- Runtime type information
    TypeName("PkSGS");


    // Constructors

        //- Construct from Time and dictionary
        PkSGS
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~PkSGS() = default;


    // Member Functions

        //- Read the entries
        virtual bool read(const dictionary& dict);

        //- Compute and store the field P
        virtual bool execute();

        //- Write the field (at write times) and a row of the distribution
        virtual bool write();

        //- Write the pending rows if the bands were never set
        virtual bool end();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
