/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core (plain C++17 + Eigen, no OpenFOAM)
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Description
    Basic types of the clumpDEM core: vector, quaternion, tensor (Eigen), the
    exception clumpDEM::inputError (thrown on bad input; what() names the
    block/element/entry concerned), and the element of a shape.

    2D (settings::nDim == 2): vectors keep z constant (the mid-plane),
    rotations are about z only.

Usage
    clumpDEM::element e{clumpDEM::vector(0.01, 0, 0), 0.005};
    clumpDEM::wall floor{"floor", clumpDEM::vector::Zero(),
                         clumpDEM::vector(0, 1, 0)};
    throw clumpDEM::inputError("shape plate4: radius must be > 0");
\*---------------------------------------------------------------------------*/

#ifndef clumpDEMTypes_H
#define clumpDEMTypes_H

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <stdexcept>
#include <string>
#include <vector>

namespace clumpDEM
{

typedef Eigen::Vector3d    vector;
typedef Eigen::Quaterniond quaternion;
typedef Eigen::Matrix3d    tensor;

//- Thrown on bad input; what() names the block/element/entry concerned
class inputError
:
    public std::runtime_error
{
public:
    explicit inputError(const std::string& msg)
    :
        std::runtime_error(msg)
    {}
};

//- One disc (2D) or sphere (3D) of a shape, in the shape's frame
struct element
{
    vector offset;
    double radius;
};

//- Planar wall: point on the plane and the unit normal INTO the domain.
//  materialI < 0 (default): a rigid wall (infinite modulus) that takes the
//  element's own friction and restitution; >= 0: a world material index.
//  polygon empty (default): the infinite plane.  Otherwise a face of a
//  surface (a mesh face of a curved or non-convex wall patch): the planar
//  polygon of these vertices (star-shaped about point, the face centre;
//  in 2D the segment between its extreme points in the plane); surface
//  names the faces that form one body (contacts with them are grouped
//  like those with one wall).
struct wall
{
    std::string name;
    vector point;
    vector normal;
    int materialI = -1;
    std::vector<vector> polygon{};
    std::string surface{};
};

} // End namespace clumpDEM

#endif
