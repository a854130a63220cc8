/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
-------------------------------------------------------------------------------
Description
    Run-time settings of a clumpDEM::world.

    | entry              | meaning                                   | default |
    |--------------------|-------------------------------------------|---------|
    | nDim               | 2: discs in the x-y plane, 3: spheres     | 3       |
    | depth              | 2D: thickness masses/stiffness are per    | 1       |
    | gravity            | acceleration of gravity [m/s^2]           | (0 -9.81 0) |
    | contactModel       | linearSpringDashpot or hertzMindlin       | linearSpringDashpot |
    | referenceVelocity  | impact velocity the linear spring is matched to Hertz at; hertzMindlin: lowest impact speed assumed for the stable step | 1 |
    | youngsModulusScale | factor (0,1] on every Young's modulus (reduced stiffness for speed) | 1 |
    | stepFraction       | sub-step = fraction of the shortest contact time | 0.02 |
    | fixedStep          | > 0: user's sub-step (warned if above the stable step) | 0 |
    | overlapTolerance   | allowed initial overlap / smaller radius (check()) | 0.01 |
    | neighbourSkin      | neighbour-list skin / largest radius       | 0.2     |

    youngsModulusScale: E is replaced by youngsModulusScale*E in E* and G*
    (Poisson ratio kept).  Contact times grow as scale^(-2/5) (Hertz) and the
    overlaps as scale^(-2/5); restitution and friction are unchanged.  Use it
    to cut the number of sub-steps, with overlaps kept well below the radii.
\*---------------------------------------------------------------------------*/

#ifndef clumpDEMSettings_H
#define clumpDEMSettings_H

#include "clumpDEMTypes.H"

namespace clumpDEM
{

struct settings
{
    int nDim = 3;
    double depth = 1;
    vector gravity = vector(0, -9.81, 0);
    std::string contactModel = "linearSpringDashpot";
    double referenceVelocity = 1;
    double youngsModulusScale = 1;
    double stepFraction = 0.02;
    double fixedStep = 0;
    double overlapTolerance = 0.01;
    double neighbourSkin = 0.2;

    //- Throw inputError naming the entry if a value is out of range
    void validate() const;
};

} // End namespace clumpDEM

#endif
