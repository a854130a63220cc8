/*---------------------------------------------------------------------------*\
  blockSettling project: src/blockCoupling
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "blockMotion.H"
#include "clumpDEMFoamTools.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::blockMotion::blockMotion
(
    const fvMesh& mesh,
    const clumpDEM::world& world
)
:
    mesh_(mesh),
    world_(world),
    twoD_(mesh.nGeometricD() == 2)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::blockMotion::density(const label b) const
{
    return world_.materialOf(b).density;
}


Foam::point Foam::blockMotion::centre(const label b) const
{
    return toFoam(world_.blockAt(b).x);
}


Foam::tensor Foam::blockMotion::inertia(const label b) const
{
    const clumpDEM::world::block& B = world_.blockAt(b);
    const clumpDEM::tensor R = B.q.toRotationMatrix();
    const clumpDEM::tensor I = R*B.inertiaBody*R.transpose();

    tensor T;
    for (direction i = 0; i < 3; ++i)
    {
        for (direction j = 0; j < 3; ++j)
        {
            T(i, j) = I(i, j);
        }
    }
    return T;
}


Foam::vector Foam::blockMotion::arm
(
    const label b,
    const point& p
) const
{
    return inPlane
    (
        toFoam(world_.minimumImage(toDEM(p) - world_.blockAt(b).x))
    );
}


Foam::vector Foam::blockMotion::velocityAt
(
    const label b,
    const point& p
) const
{
    return inPlane(toFoam(world_.velocityAt(b, toDEM(p))));
}


Foam::vector Foam::blockMotion::solveInertia
(
    const tensor& I,
    const vector& L
) const
{
    if (twoD_)
    {
        // Rotation about the empty axis only
        const Vector<label>& gD = mesh_.geometricD();
        vector w(Zero);
        for (direction d = 0; d < 3; ++d)
        {
            if (gD[d] < 0 && mag(I(d, d)) > VSMALL)
            {
                w[d] = L[d]/I(d, d);
            }
        }
        return w;
    }

    if (mag(det(I)) < VSMALL)
    {
        return Zero;
    }
    return inv(I) & L;
}


Foam::vector Foam::blockMotion::inPlane(const vector& v) const
{
    vector w(v);
    if (twoD_)
    {
        const Vector<label>& gD = mesh_.geometricD();
        for (direction d = 0; d < 3; ++d)
        {
            if (gD[d] < 0)
            {
                w[d] = 0;
            }
        }
    }
    return w;
}


void Foam::blockMotion::planar(vector& F, vector& T) const
{
    if (twoD_)
    {
        const Vector<label>& gD = mesh_.geometricD();
        for (direction d = 0; d < 3; ++d)
        {
            if (gD[d] < 0)
            {
                F[d] = 0;
            }
            else
            {
                T[d] = 0;
            }
        }
    }
}


// ************************************************************************* //
