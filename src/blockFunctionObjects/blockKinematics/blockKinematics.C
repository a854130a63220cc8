/*---------------------------------------------------------------------------*\
  blockSettling project: library blockFunctionObjects
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE
\*---------------------------------------------------------------------------*/

#include "blockKinematics.H"
#include "unitConversion.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(blockKinematics, 0);
    addToRunTimeSelectionTable(functionObject, blockKinematics, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::blockKinematics::writeFileHeader
(
    Ostream& os,
    const blockSystem& bs,
    const labelList& list
)
{
    const label nDim = bs.nDim();
    const clumpDEM::world& w = bs.world();

    writeHeader(os, "Block kinematics, dimensionless (blockSystem)");
    writeHeader
    (
        os,
        "Star: t* = t/T, x* = x/L, v* = v/U, w* = omega T, F* = F/W;"
        " x centre of mass, Fh = fExt (hydrodynamic), Fc = fContact (mean of"
        " the last DEM advance)"
    );
    writeHeader
    (
        os,
        "dimensional state (x, angle or q, v, omega, forces, torques):"
        " postProcessing/blocks/<startTime>/blockState.dat"
    );
    writeHeaderValue(os, "nDim", nDim);
    scales_.writeHeader(*this, os);

    // The shapes, so that block outlines can be drawn with the poses of
    // blockState.dat
    writeHeader
    (
        os,
        "element <block> <element> <offset x y z in the body frame> <radius>"
    );
    for (const label b : list)
    {
        const auto& els = w.shapeOf(b).elements();
        for (size_t e = 0; e < els.size(); ++e)
        {
            OStringStream line;
            line.precision(writePrecision_);
            line<< "element " << b << ' ' << label(e) << ' '
                << els[e].offset.x() << ' ' << els[e].offset.y() << ' '
                << els[e].offset.z() << ' ' << els[e].radius;
            writeHeader(os, line.str());
        }
    }

    writeCommented(os, "Time");
    wordList cols
    ({
        "block", "tStar", "xStar", "yStar", "zStar",
        "vxStar", "vyStar", "vzStar"
    });
    if (nDim == 2)
    {
        cols.append("omega_zStar");
    }
    else
    {
        cols.append
        (
            wordList({"omega_xStar", "omega_yStar", "omega_zStar"})
        );
    }
    cols.append
    (
        wordList
        ({
            "Fhydro_xStar", "Fhydro_yStar", "Fhydro_zStar",
            "Fcontact_xStar", "Fcontact_yStar", "Fcontact_zStar"
        })
    );
    if (nDim == 3)
    {
        cols.append(wordList({"qw", "qx", "qy", "qz", "yaw", "pitch", "roll"}));
    }
    for (const word& c : cols)
    {
        writeTabbed(os, c);
    }
    os  << endl;

    writtenHeader_ = true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::blockKinematics::blockKinematics
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, typeName, dict),
    dict_(dict),
    scales_(),
    selected_(),
    scalesSet_(false)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::blockKinematics::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);
    dict_ = dict;
    scales_.read(dict);
    selected_ = dict.getOrDefault<labelList>("blocks", labelList());
    scalesSet_ = false;
    return true;
}


bool Foam::functionObjects::blockKinematics::execute()
{
    return true;
}


bool Foam::functionObjects::blockKinematics::write()
{
    const blockSystem& bs = blockScales::lookupBlocks(mesh_, name(), dict_);
    const clumpDEM::world& w = bs.world();
    const label nDim = bs.nDim();

    if (!scalesSet_)
    {
        scales_.update(mesh_, bs, dict_);
        for (const label b : selected_)
        {
            if (b < 0 || b >= w.nBlocks())
            {
                FatalIOErrorInFunction(dict_)
                    << "Entry blocks: block " << b << " does not exist ("
                    << w.nBlocks() << " blocks)" << exit(FatalIOError);
            }
        }
        scalesSet_ = true;
    }

    const labelList list
    (
        selected_.empty() ? identity(w.nBlocks()) : selected_
    );

    if (!writeToFile())
    {
        return true;
    }
    if (!writtenHeader_)
    {
        writeFileHeader(file(), bs, list);
    }

    const scalar t = mesh_.time().timeOutputValue();
    const scalar L = scales_.L();
    const scalar U = scales_.U();
    const scalar T = scales_.T();
    const scalar W = scales_.W();

    OFstream& os = file();
    auto col = [&os, this](const scalar x)
    {
        os  << tab << setw(charWidth()) << x;
    };
    auto col3 = [&col](const clumpDEM::vector& v, const scalar s)
    {
        col(v.x()*s); col(v.y()*s); col(v.z()*s);
    };

    for (const label b : list)
    {
        const clumpDEM::world::block& blk = w.blockAt(b);

        writeCurrentTime(os);
        os  << tab << setw(charWidth()) << b;
        col(t/T);
        col3(blk.x, 1/L);
        col3(blk.v, 1/U);
        if (nDim == 2)
        {
            col(blk.omega.z()*T);
        }
        else
        {
            col3(blk.omega, T);
        }
        col3(blk.fExt, 1/W);
        col3(blk.fContact, 1/W);
        if (nDim == 3)
        {
            // The orientation: the quaternion and its z-y'-x'' (yaw, pitch,
            // roll) angles [deg], R = Rz(yaw) Ry(pitch) Rx(roll)
            const clumpDEM::quaternion& q = blk.q;
            col(q.w()); col(q.x()); col(q.y()); col(q.z());
            const scalar sp = 2*(q.w()*q.y() - q.z()*q.x());
            col(radToDeg(std::atan2
            (
                2*(q.w()*q.z() + q.x()*q.y()),
                1 - 2*(q.y()*q.y() + q.z()*q.z())
            )));
            col(radToDeg(std::asin(max(scalar(-1), min(scalar(1), sp)))));
            col(radToDeg(std::atan2
            (
                2*(q.w()*q.x() + q.y()*q.z()),
                1 - 2*(q.x()*q.x() + q.y()*q.y())
            )));
        }
        os  << nl;
    }
    os.flush();

    Log << type() << " " << name() << " write: " << list.size()
        << " blocks" << endl;

    return true;
}


// ************************************************************************* //
