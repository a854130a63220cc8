/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
-------------------------------------------------------------------------------
Description
    shape: the union properties of its elements, shape::named and the
    lookup of the table of named kinds (shapeKinds.C).
\*---------------------------------------------------------------------------*/

#include "shape.H"
#include "unionIntegrator.H"
#include <cmath>

clumpDEM::shape::shape
(
    const std::string& name,
    std::vector<element> elements,
    int nDim,
    double depth
)
:
    name_(name),
    elements_(std::move(elements)),
    nDim_(nDim),
    depth_(depth)
{
    if (nDim_ != 2 && nDim_ != 3)
    {
        throw inputError
        (
            "shape " + name_ + ": nDim " + std::to_string(nDim_)
          + " must be 2 or 3"
        );
    }
    if (!(depth_ > 0))
    {
        throw inputError("shape " + name_ + ": depth must be > 0");
    }
    if (elements_.empty())
    {
        throw inputError("shape " + name_ + " has no elements");
    }
    for (size_t i = 0; i < elements_.size(); ++i)
    {
        const element& e = elements_[i];
        if (!(e.radius > 0))
        {
            throw inputError
            (
                "shape " + name_ + ": element " + std::to_string(i)
              + " has radius " + std::to_string(e.radius) + " (must be > 0)"
            );
        }
        if (!e.offset.allFinite())
        {
            throw inputError
            (
                "shape " + name_ + ": element " + std::to_string(i)
              + " has a non-finite offset"
            );
        }
        if (nDim_ == 2 && e.offset.z() != 0)
        {
            throw inputError
            (
                "shape " + name_ + ": element " + std::to_string(i)
              + " has z offset " + std::to_string(e.offset.z())
              + " in 2D (must be 0)"
            );
        }
    }

    // Exact in 2D and for up to 64 spheres; above, the exact integrator's
    // breakpoints (every triple of spheres) cost too much, and the union is
    // integrated on lines (about 1e-5)
    const unionIntegrator::moments m =
        nDim_ == 2
      ? unionIntegrator::discs(elements_)
      : (
            elements_.size() <= exactSpheres
          ? unionIntegrator::spheres(elements_)
          : unionIntegrator::spheresOnLines(elements_)
        );

    const double V = m[0];
    const vector c(m[1]/V, m[2]/V, m[3]/V);

    // Second moments about the centre of mass
    double xx = m[4] - V*c.x()*c.x();
    double yy = m[5] - V*c.y()*c.y();
    double zz = m[6] - V*c.z()*c.z();
    double xy = m[7] - V*c.x()*c.y();
    double xz = m[8] - V*c.x()*c.z();
    double yz = m[9] - V*c.y()*c.z();

    if (nDim_ == 2)
    {
        // Slab of thickness depth: per unit area int z^2 = depth^2/12
        const double D = depth_;
        volume_ = V*D;
        xx *= D;  yy *= D;  xy *= D;
        zz = V*D*D*D/12;
        xz = 0;  yz = 0;
    }
    else
    {
        volume_ = V;
    }

    inertia_ <<
        yy + zz, -xy, -xz,
        -xy, xx + zz, -yz,
        -xz, -yz, xx + yy;

    originalCentre_ = nDim_ == 2 ? vector(c.x(), c.y(), 0) : c;
    boundingRadius_ = 0;
    minRadius_ = elements_[0].radius;
    for (element& e : elements_)
    {
        e.offset -= originalCentre_;
        boundingRadius_ = std::max(boundingRadius_, e.offset.norm() + e.radius);
        minRadius_ = std::min(minRadius_, e.radius);
    }
}


clumpDEM::shape clumpDEM::shape::named
(
    const std::string& kind,
    double radius,
    double spacing,
    int n,
    const std::string& name,
    int nDim,
    double depth,
    unsigned long seed
)
{
    if (!(radius > 0))
    {
        throw inputError
        (
            "shape " + name + ": radius " + std::to_string(radius)
          + " must be > 0"
        );
    }
    const shapeKind* k = findKind(kind);
    if (!k)
    {
        throw inputError
        (
            "shape " + name + ": unknown kind " + kind
          + "; valid: " + kindNames()
        );
    }
    if (k->counted && n < 1)
    {
        throw inputError
        (
            "shape " + name + ": " + k->name + " of " + std::to_string(n)
          + " elements (a block with no elements)"
        );
    }
    if (k->nDim == 3 && nDim == 2)
    {
        throw inputError
        (
            "shape " + name + ": " + k->name + " is a 3D shape (spheres), and"
            " this case is 2D; the planar kinds are " + kindNames(0)
        );
    }
    const double s = spacing > 0 ? spacing : 2*radius;
    std::vector<element> els;
    std::vector<vector> centres;
    try
    {
        centres = k->centres(s, n, seed);
    }
    catch (const inputError& e)
    {
        throw inputError("shape " + name + ": " + k->name + ": " + e.what());
    }
    for (const vector& c : centres)
    {
        els.push_back({c, radius});
    }
    return shape(name, els, nDim, depth);
}


const clumpDEM::shapeKind* clumpDEM::shape::findKind(const std::string& kind)
{
    for (const shapeKind& k : kinds())
    {
        if (k.name == kind) return &k;
        for (const std::string& a : k.aliases)
        {
            if (a == kind) return &k;
        }
    }
    return nullptr;
}


std::string clumpDEM::shape::kindNames(int nDim)
{
    std::string names;
    for (const shapeKind& k : kinds())
    {
        if (nDim < 0 || k.nDim == nDim)
        {
            names += (names.empty() ? "" : " ") + k.name;
        }
    }
    return names;
}
