/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Description
    The geometry of a wall face (a wall with a polygon: a mesh face of a
    curved or non-convex wall patch), for the contacts of elements with it.

    3D: the planar polygon v_0..v_n-1, star-shaped about the face centre C
    (the wall's point), with the unit normal N into the domain (the wall's
    normal).  The point p projects to q = p - ((p - C).N) N; if q lies in one
    of the triangles (C, v_k, v_k+1) the closest point is q and lies inside
    the face (a contact with the face's plane), else it is the closest point
    of the polygon's edges (an edge or a vertex: a contact with a feature).
    2D: the segment a-b in the plane z = p.z, the closest point inside it or
    an end point.

    Which contacts an element makes with a surface of such faces
    (world::evaluateFaces): every inside contact, and a feature contact
    only where its point lies on no face that the element touches inside,
    and at no point already taken: the element on a flat bed of many faces
    touches one face, on a convex ridge its edge once, in a concave fold
    both faces.

Usage
    clumpDEM::wallFace f(wl, nDim);      // wl.polygon not empty
    clumpDEM::wallFace::point c = f.closest(p);
    if (c.inside) ... c.x ...
\*---------------------------------------------------------------------------*/

#ifndef clumpDEMWallFace_H
#define clumpDEMWallFace_H

#include "clumpDEMTypes.H"
#include <vector>

namespace clumpDEM
{

class wallFace
{
    vector centre_, normal_;
    std::vector<vector> v_;     // 3D: the polygon; 2D: the two end points
    bool twoD_;
    double size_;               // largest distance of a vertex to the centre

public:

    //- The closest point of the face to a point
    struct point
    {
        vector x;
        bool inside;            // the projection onto the face's plane
    };

    //- From a wall with its polygon (throws inputError if it has fewer
    //  than 3 vertices in 3D, or no extent in 2D)
    wallFace(const wall& wl, int nDim);

    const vector& centre() const { return centre_; }
    const vector& normal() const { return normal_; }
    double size() const { return size_; }
    //- 2D: the segment's end points; 3D: the polygon
    const std::vector<vector>& vertices() const { return v_; }

    //- Signed distance of p from the face's plane (> 0 on the domain side)
    double height(const vector& p) const
    {
        return (p - centre_).dot(normal_);
    }

    //- The closest point of the face to p
    point closest(const vector& p) const;

    //- Distance from p to the face (height over the plane if p projects
    //  inside it, else to the closest point of its boundary); 1e300 where
    //  an element of radius r at p cannot touch it from the domain side
    //  (more than r behind the plane, or behind it and beside the face)
    double distance(const vector& p, double r) const;

    //- Whether x (a point on or near the plane) lies on the face, within
    //  tol of its plane and at most tol outside its boundary
    bool contains(const vector& x, double tol) const;

    //- Bounding box of the face
    void bounds(vector& lo, vector& hi) const;
};

} // End namespace clumpDEM

#endif
