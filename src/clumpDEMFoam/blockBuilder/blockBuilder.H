/*---------------------------------------------------------------------------*\
  blockSettling: OpenFOAM layer of the clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE

Class
    Foam::blockBuilder

Description
    Reads the blockProperties dictionary into a clumpDEM::world: DEM
    settings, materials, shapes, extra wall planes, the listed blocks and the
    random generator.  Every entry is read and checked before any block is
    placed; a bad or missing entry is a FatalIOError naming the file, the
    entry and the block.  Errors of the core (clumpDEM::inputError, e.g. a
    non-positive radius or density, a Poisson ratio outside (-1, 0.5), a
    restitution outside (0, 1], a negative friction) are turned into a
    FatalIOError with the file name and the sub-dictionary concerned.

    Placement checks, each naming the block(s) (blocks[i] for the list,
    generate[j] for the generator):
    - an element whose centre is outside the mesh (when a mesh is given), or
      that reaches through a wall plane: distance to the plane < r (1 - tol);
    - two blocks that overlap: |c_a - c_b| < r_a + r_b - tol min(r_a, r_b)
      for an element of each;
    with tol = dem.overlapTolerance for listed blocks (as the core's
    world::check) and tol = 0 for generated ones.

    The generator draws positions uniformly in [boxMin, boxMax] (the block's
    centre of mass) and orientations (a uniform angle about z in 2D, a
    uniform random rotation in 3D, or the given angle) from OpenFOAM's
    Random(seed), the same sequence on every processor, and keeps a draw
    when it passes the placement checks; it stops with a FatalIOError after
    maxAttempts draws.

Usage
    constant/blockProperties:
    \verbatim
    dem
    {
        contactModel        linearSpringDashpot; // or hertzMindlin (3D)
        referenceVelocity   1;      // optional [m/s] 3D: Hertz-matched
                                    // linear spring (default 1; 2D: not
                                    // used, warned)
        youngsModulusScale  1e-3;   // reduced modulus (<= 1) for speed
        stepFraction        0.02;   // sub-step / shortest contact time
        fixedStep           0;      // optional: > 0 user's sub-step [s]
        overlapTolerance    0.02;   // optional: allowed initial overlap
                                    // / smaller radius
        contactMargin       0;      // optional [m]: contacts start at this
                                    // gap (roughness; about a flow cell)
        sleepVelocity       0.005;  // optional [m/s]: blocks at rest with
                                    // balanced forces sleep (default 0: off)
        sleepSteps          10;     // optional: calm steps before sleeping
        wakeForce           0.05;   // optional: balance tolerance / weight
    }

    meshWalls                       // optional, see meshWalls.H
    {
        use         true;
        // material concrete;           // default: rigid walls
    }

    walls                           // optional extra planes
    {
        ramp { point (0 0 0); normal (-0.5 1 0); }  // normal into domain
        // optional: material concrete;  (default: rigid wall)
    }

    materials
    {
        concrete
        {
            density         2300;   // [kg/m3]
            youngsModulus   3e10;   // [Pa]
            poissonRatio    0.2;    // (-1, 0.5)
            friction        0.5;    // >= 0
            restitution     0.5;    // (0, 1]
        }
    }

    shapes
    {
        plate4 { type plate; nElements 4; radius 0.005; spacing 0.01; }
        sq     { type square; radius 0.005; }     // 2x2 elements
        custom { type elements; elements ((0 0 0 0.005) (0.008 0 0 0.005)); }
                                            // (x y z radius) in the shape frame
    }

    blocks
    (
        {
            shape       plate4;
            material    concrete;
            position    (0 0.1 0);      // centre of mass; 2D: z := mid-plane
            angle       5;              // [deg] about axis (default z)
            // axis     (0 0 1);        // 3D only
            // quaternion (1 0 0 0);    // 3D: (w x y z) instead of angle
                                        // (keyword orientation also read)
            velocity    (0 0 0);        // optional
            omega       (0 0 0);        // optional [rad/s]
            fixed       false;          // optional: never moves
            releaseTime 0;              // optional [s]: > 0 holds it at
                                        // rest where it is until then
        }
    );                              // blocks (); alone: a flow without blocks

    generate                        // optional
    {
        shape       plate4;         // or: shapes (plate4 sq tri); each
                                    // block takes one of them at random
        material    concrete;
        number      50;
        boxMin      (-0.1 0.05 0);
        boxMax      ( 0.1 0.30 0);
        seed        1;
        angle       random;         // or a value [deg]
        maxAttempts 100000;         // optional, default 1000*number
        releaseInterval 0;          // optional [s]: > 0 releases them one
                                    // at a time, the lowest (along g)
                                    // first at t = 0, the next after this
                                    // interval; the rest held at rest
    }
    \endverbatim

    Top-level entries:
    \table
        Property    | Description                            | Required | Default
        dem         | DEM settings (clumpDEM::settings, settings.H) | yes |
        meshWalls   | the mesh's wall patches as walls (meshWalls.H) | no |
        walls       | extra wall planes: point, normal, material | no   |
        materials   | density, youngsModulus, poissonRatio, friction, restitution | yes |
        shapes      | type elements or a named type, with radius, spacing, nElements | yes |
        blocks      | the listed blocks                      | no*      |
        generate    | the random generator                   | no*      |
    \endtable
    (*) at least one of blocks and generate; blocks (); alone is a flow
    without blocks.

    Shape entries: type is elements (its own list of (x y z radius)), stl
    (3D: a closed surface filled with spheres, surfaceFill.H: file,
    spacing, optional maxRadius and scale) or a named kind of the core's
    table clumpDEM::shape::kinds() (src/clumpDEM/shape/shapeKinds.C, one
    entry per kind with its description; the error message of an unknown
    type lists them), with radius, optional spacing (centre distance,
    default 2 radius: touching), for the counted kinds nElements (plate:
    elements; cube: per edge; tetrapod: per leg; xUnit: per arm; rock:
    spheres) and for rock an optional seed (default 1).  The 3D kinds:
    \verbatim
        cubeUnit  { type cube;     radius 0.01; spacing 0.015; nElements 3; }
        tetrapod  { type tetrapod; radius 0.01; spacing 0.015; nElements 3; }
        xUnit     { type xUnit;    radius 0.01; spacing 0.015; nElements 2; }
        rock      { type rock;     radius 0.01; spacing 0.012; nElements 20;
                    seed 4; }
        fromCAD   { type stl; file "constant/triSurface/unit.stl";
                    spacing 0.01; }
    \endverbatim
    With its first output the solver writes postProcessing/blockShapes/
    <shape>.dat for every shape and blocks.dat (shapeReports).

SourceFiles
    blockBuilder.C

\*---------------------------------------------------------------------------*/

#ifndef blockBuilder_H
#define blockBuilder_H

#include "dictionary.H"
#include "HashTable.H"
#include "vector.H"
#include "world.H"

#include <string>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

// Forward Declarations
class polyMesh;

/*---------------------------------------------------------------------------*\
                        Class blockBuilder Declaration
\*---------------------------------------------------------------------------*/

class blockBuilder
{
    // Private Data

        //- The blockProperties dictionary
        const dictionary& dict_;

        //- Problem dimension (2 or 3)
        const label nDim_;

        //- 2D: depth that masses are per
        const scalar depth_;

        //- 2D: z of the mid-plane
        const scalar midPlaneZ_;

        //- Allowed initial overlap / smaller radius (dem/overlapTolerance)
        scalar overlapTolerance_;

        //- Index in the world of each materials entry
        HashTable<label> materialIndex_;

        //- Index in the world of each shapes entry
        HashTable<label> shapeIndex_;

        //- The shapes (index as in the world) and walls added
        std::vector<clumpDEM::shape> shapeList_;

        //- Per shape: what it was built from (for the shape report), and
        //- the volume of its surface (stl; -1 for the others)
        std::vector<std::string> shapeSource_;
        std::vector<scalar> surfaceVolume_;
        std::vector<clumpDEM::wall> walls_;

        //- Name of each block, for messages
        std::vector<std::string> blockNames_;


    // Private Member Functions

        //- Read the materials into the world
        void addMaterials(clumpDEM::world& w);

        //- Read the shapes into the world
        void addShapes(clumpDEM::world& w);

        //- Construct one shape from its dictionary (appends its source
        //- and surface volume)
        clumpDEM::shape readShape(const dictionary& d);

        //- A shape filled from a closed STL surface (type stl, surfaceFill)
        clumpDEM::shape readSurfaceShape(const dictionary& d);

        //- Index of the named shape/material, FatalIOError if unknown
        label lookupIndex
        (
            const dictionary& d,
            const word& key,
            const HashTable<label>& table
        ) const;

        //- Orientation from angle [deg] (+ axis) or quaternion entries
        clumpDEM::quaternion readOrientation(const dictionary& d) const;

        //- Placement problem of a candidate block, empty if none.
        //  Checks walls, the mesh (if given) and the blocks already added;
        //  gap: the clearance required between surfaces (the generator
        //  keeps the DEM's contactMargin, so that no block starts in
        //  contact)
        std::string placementError
        (
            const clumpDEM::world& w,
            const clumpDEM::shape& s,
            const clumpDEM::vector& x,      // centre of mass
            const clumpDEM::quaternion& q,  // orientation
            const polyMesh* mesh,           // nullptr: no mesh check
            const scalar tolerance,         // allowed overlap / radius
            const scalar gap = 0            // clearance between surfaces
        ) const;

        //- The planes of the walls sub-dictionary
        std::vector<clumpDEM::wall> readWalls() const;

        //- Read and add the listed blocks
        void addBlocks(clumpDEM::world& w, const polyMesh* mesh);

        //- Run the generator
        void generate(clumpDEM::world& w, const polyMesh* mesh);


public:

    // Constructors

        //- Construct from the blockProperties dictionary, problem dimension
        //- and (2D) depth and mid-plane z
        blockBuilder
        (
            const dictionary& dict,
            label nDim,
            scalar depth,
            scalar midPlaneZ
        );


    // Member Functions

        //- DEM settings from the dem sub-dictionary
        static clumpDEM::settings readSettings
        (
            const dictionary& dict,
            label nDim,
            scalar depth,
            const vector& g
        );

        //- Add materials, shapes, the walls (the mesh's given, then the
        //- listed ones) and all blocks to w.
        //  mesh (may be nullptr): element centres must lie inside it.
        void build
        (
            clumpDEM::world& w,
            const std::vector<clumpDEM::wall>& meshWallList,
            const polyMesh* mesh
        );

        //- The walls added to the world
        const std::vector<clumpDEM::wall>& walls() const { return walls_; }

        //- The shape report: per shape (<name>.dat) its source, union
        //- volume, centre, inertia, the mass and inertia with each material
        //- its blocks use, the surface's volume (stl) and the element list
        //- (x y z radius, about the centre of mass), and blocks.dat (block
        //- index, shape, material, mass); as (file name, text) pairs.
        //- blockSystem writes them to postProcessing/blockShapes with its
        //- first output, once all input has been read; tools/shapePicture.py
        //- draws the shapes
        std::vector<std::pair<std::string, std::string>> shapeReports
        (
            const clumpDEM::world& w
        ) const;

        //- Write such reports into dir (master only)
        static void writeReports
        (
            const std::vector<std::pair<std::string, std::string>>& reports,
            const fileName& dir
        );

        //- Name of each block (blocks[i], generate[j])
        const std::vector<std::string>& blockNames() const
        {
            return blockNames_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
