/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Description
    A block material, and the parameters of the contact where two materials
    (or a material and a rigid wall) meet.

    | entry         | meaning                      | valid        |
    |---------------|------------------------------|--------------|
    | density       | [kg/m^3]                     | > 0          |
    | youngsModulus | E [Pa]                       | > 0          |
    | poissonRatio  | nu                           | (-1, 0.5)    |
    | friction      | Coulomb coefficient mu       | >= 0         |
    | restitution   | REAL normal restitution e    | (0, 1]       |

    Combination rules where materials 1 and 2 meet:
        E* = 1/((1 - nu1^2)/E1 + (1 - nu2^2)/E2)
        G* = 1/((2 - nu1)/G1 + (2 - nu2)/G2),   G = E/(2(1 + nu))
        mu = sqrt(mu1 mu2)   (geometric mean; 0 if either is frictionless)
        e  = sqrt(e1 e2)     (geometric mean)
    A rigid wall (no material) has 1/E = 0 and takes mu and e of the element.
    Contact-geometry parameters per contact:
        R* = R1 R2/(R1 + R2) (wall: R1),  m* = M1 M2/(M1 + M2) of the two
        BLOCK masses (wall: M1).

Usage
    int m = world.addMaterial({"concrete", 2300, 3e10, 0.2, 0.5, 0.5});
    // name, density, youngsModulus, poissonRatio, friction, restitution
    const materialPair& p = world.pairOf(m, m);   // Estar, Gstar, ...
\*---------------------------------------------------------------------------*/

#ifndef clumpDEMMaterial_H
#define clumpDEMMaterial_H

#include "clumpDEMTypes.H"

namespace clumpDEM
{

struct material
{
    std::string name;
    double density;
    double youngsModulus;
    double poissonRatio;
    double friction;
    double restitution;

    //- Throw inputError naming the material and entry if out of range
    void validate() const;
};

//- Parameters where two materials meet (see the combination rules above)
struct materialPair
{
    double Estar;         // effective modulus (youngsModulusScale applied)
    double Gstar;         // effective shear modulus
    double friction;      // combined mu
    double restitution;   // combined target e
    double damping;       // dimensionless damping of the law giving e

    //- Two materials; scale multiplies both Young's moduli
    static materialPair combine
    (
        const material& a, const material& b, double scale
    );

    //- A material against a rigid wall
    static materialPair rigidWall(const material& a, double scale);
};

} // End namespace clumpDEM

#endif
