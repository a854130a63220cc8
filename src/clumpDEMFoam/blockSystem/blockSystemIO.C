/*---------------------------------------------------------------------------*\
  blockSettling: OpenFOAM layer of the clumpDEM core
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE

Description
    Output of blockSystem: blockState, VTK, table (see blockSystem.H).

\*---------------------------------------------------------------------------*/

#include "blockSystem.H"
#include "blockBuilder.H"
#include "OSspecific.H"
#include "Pstream.H"
#include "unitConversion.H"

#include <iomanip>
#include <limits>
#include <sstream>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::blockSystem::writeData(Ostream& os) const
{
    std::ostringstream state;
    world_->write(state);
    os.writeQuoted(state.str(), false);
    return os.good();
}


bool Foam::blockSystem::writeObject
(
    IOstream::streamFormat,
    IOstream::versionNumber,
    IOstream::compressionType,
    const bool
) const
{
    const Time& runTime = mesh_.time();

    if (Pstream::master())
    {
        // Written beside and then renamed over the state, so that a write
        // cut short (a full disk) never leaves a truncated blockState
        const fileName path(statePath(runTime.timeName()));
        const fileName part(path + ".part");
        mkDir(path.path());
        {
            std::ofstream os(part);
            world_->write(os);
            os.flush();
            if (!os.good())
            {
                FatalErrorInFunction
                    << "cannot write " << part << " (disk full?); "
                    << path << " is left as it was" << exit(FatalError);
            }
        }
        if (!Foam::mv(part, path))
        {
            FatalErrorInFunction
                << "cannot rename " << part << " to " << path
                << exit(FatalError);
        }
    }

    writeOutput();
    return true;
}


void Foam::blockSystem::writeOutput() const
{
    const Time& runTime = mesh_.time();

    if (!shapeReports_.empty())
    {
        blockBuilder::writeReports
        (
            shapeReports_, runTime.globalPath()/"postProcessing"/"blockShapes"
        );
        shapeReports_.clear();
    }

    if (vtkIndex_ != runTime.timeIndex())
    {
        vtk_.write(*world_, nDim_, runTime.timeIndex(), runTime.value());
        vtkIndex_ = runTime.timeIndex();
    }
    writeTable();
}


void Foam::blockSystem::writeTable() const
{
    const Time& runTime = mesh_.time();

    if (tableIndex_ == runTime.timeIndex())
    {
        return;
    }
    tableIndex_ = runTime.timeIndex();

    if (!Pstream::master())
    {
        return;
    }

    if (!table_)
    {
        const fileName dir
        (
            runTime.globalPath()/"postProcessing"/"blocks"/startTimeName_
        );
        mkDir(dir);
        table_.reset(new std::ofstream(dir/"blockState.dat"));
        std::ofstream& os = *table_;
        os  << "# time block x y z "
            << (nDim_ == 2 ? "angle" : "qw qx qy qz")
            << " vx vy vz omega_x omega_y omega_z"
            << " Fhydro_x Fhydro_y Fhydro_z Thydro_x Thydro_y Thydro_z"
            << " Fcontact_x Fcontact_y Fcontact_z"
            << " Tcontact_x Tcontact_y Tcontact_z" << nl;
        os << std::setprecision(std::numeric_limits<double>::max_digits10);
    }

    std::ofstream& os = *table_;
    const auto put = [&os](const clumpDEM::vector& v)
    {
        os << ' ' << v.x() << ' ' << v.y() << ' ' << v.z();
    };

    for (int b = 0; b < world_->nBlocks(); ++b)
    {
        const clumpDEM::world::block& k = world_->blockAt(b);
        os << runTime.value() << ' ' << b;
        put(k.x);
        if (nDim_ == 2)
        {
            // The core's continuous angle about z (counts whole turns)
            os << ' ' << radToDeg(k.angle);
        }
        else
        {
            os  << ' ' << k.q.w() << ' ' << k.q.x() << ' ' << k.q.y()
                << ' ' << k.q.z();
        }
        put(k.v);
        put(k.omega);
        put(k.fExt);
        put(k.tExt);
        put(k.fContact);
        put(k.tContact);
        os << '\n';
    }
    os.flush();
}


// ************************************************************************* //
