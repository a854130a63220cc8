/*---------------------------------------------------------------------------*\
  blockSettling project: library blockFunctionObjects
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "blockScales.H"
#include "uniformDimensionedFields.H"
#include "dictionaryTools.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::blockScales::blockScales()
:
    rhoLiquid_(0),
    referenceBlock_(0),
    givenL_(-1),
    givenU_(-1),
    L_(1),
    U_(1),
    W_(1),
    rhoP_(0),
    magG_(0),
    g_(Zero)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::functionObjects::blockScales::read(const dictionary& dict)
{
    rhoLiquid_ = -1;
    if (dict.readIfPresent("rhoLiquid", rhoLiquid_) && !(rhoLiquid_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry rhoLiquid: must be > 0, got " << rhoLiquid_
            << exit(FatalIOError);
    }
    referenceBlock_ = dict.getOrDefault<label>("referenceBlock", 0);

    givenL_ = -1;
    givenU_ = -1;
    dictionaryTools::readNumberOrAutomatic(dict, "lengthScale", givenL_, true);
    dictionaryTools::readNumberOrAutomatic
    (
        dict, "velocityScale", givenU_, true
    );
}


const Foam::blockSystem& Foam::functionObjects::blockScales::lookupBlocks
(
    const fvMesh& mesh,
    const word& owner,
    const dictionary& dict
)
{
    const blockSystem* ptr = mesh.findObject<blockSystem>("blockSystem");
    if (!ptr)
    {
        FatalIOErrorInFunction(dict)
            << "Function object " << owner << ": no blockSystem in the mesh "
            << "database (the solver must construct one, e.g. "
            << "blockSettlingFoam)" << exit(FatalIOError);
    }
    return *ptr;
}


Foam::vector Foam::functionObjects::blockScales::gravity(const fvMesh& mesh)
{
    const uniformDimensionedVectorField* gPtr =
        mesh.findObject<uniformDimensionedVectorField>("g");
    if (gPtr)
    {
        return gPtr->value();
    }
    const uniformDimensionedVectorField g
    (
        IOobject
        (
            "g",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    return g.value();
}


Foam::scalar Foam::functionObjects::blockScales::extent
(
    const clumpDEM::shape& s
)
{
    scalar e = 0;
    for (const auto& el : s.elements())
    {
        e = max(e, scalar(el.offset.norm() + el.radius));
    }
    return e;
}


void Foam::functionObjects::blockScales::update
(
    const fvMesh& mesh,
    const blockSystem& blocks,
    const dictionary& dict
)
{
    g_ = gravity(mesh);
    magG_ = mag(g_);

    if (!(rhoLiquid_ > 0))
    {
        // The liquid density of the case: constant/transportProperties rho
        const IOobject io
        (
            "transportProperties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        );
        const IOdictionary* registered =
            mesh.findObject<IOdictionary>("transportProperties");
        const IOdictionary tp
        (
            registered ? IOdictionary(*registered) : IOdictionary(io)
        );
        if (!tp.readIfPresent("rho", rhoLiquid_) || !(rhoLiquid_ > 0))
        {
            FatalIOErrorInFunction(dict)
                << "Entry rhoLiquid missing, and no positive rho in "
                << tp.objectPath() << exit(FatalIOError);
        }
    }

    const clumpDEM::world& w = blocks.world();
    if (referenceBlock_ < 0 || referenceBlock_ >= w.nBlocks())
    {
        FatalIOErrorInFunction(dict)
            << "Entry referenceBlock: " << referenceBlock_ << " but there are "
            << w.nBlocks() << " blocks" << exit(FatalIOError);
    }
    const clumpDEM::shape& s = w.shapeOf(referenceBlock_);
    rhoP_ = w.materialOf(referenceBlock_).density;

    L_ = (givenL_ > 0 ? givenL_ : 2*extent(s));

    if (givenU_ > 0)
    {
        U_ = givenU_;
    }
    else
    {
        const scalar r = rhoP_/rhoLiquid_ - 1;
        if (!(r > 0) || !(magG_ > 0))
        {
            FatalIOErrorInFunction(dict)
                << "Automatic velocityScale sqrt((rho_p/rho_l - 1) |g| L) "
                << "needs rho_p > rho_l and g != 0: rho_p = " << rhoP_
                << " (block " << referenceBlock_ << "), entry rhoLiquid = "
                << rhoLiquid_ << ", |g| = " << magG_
                << "; give velocityScale instead" << exit(FatalIOError);
        }
        U_ = Foam::sqrt(r*magG_*L_);
    }

    W_ = mag(rhoP_ - rhoLiquid_)*magG_*s.volume();
    if (!(W_ > 0))
    {
        W_ = rhoP_*magG_*s.volume();    // neutrally buoyant: the weight
    }
}


void Foam::functionObjects::blockScales::writeHeader
(
    const writeFile& wf,
    Ostream& os
) const
{
    wf.writeHeader
    (
        os,
        "Scales: L = 2 max(|offset| + radius) of the reference block's"
        " elements [m], U = sqrt((rho_p/rho_l - 1) |g| L) [m/s], T = L/U [s],"
        " W = (rho_p - rho_l) |g| V_block [N]"
    );
    wf.writeHeaderValue(os, "L", L_);
    wf.writeHeaderValue(os, "U", U_);
    wf.writeHeaderValue(os, "T", L_/U_);
    wf.writeHeaderValue(os, "W", W_);
    wf.writeHeaderValue(os, "rho_p", rhoP_);
    wf.writeHeaderValue(os, "rho_l", rhoLiquid_);
    wf.writeHeaderValue(os, "magG", magG_);
    wf.writeHeaderValue(os, "referenceBlock", referenceBlock_);
}


// ************************************************************************* //
