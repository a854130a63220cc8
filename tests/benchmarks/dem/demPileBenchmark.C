/*---------------------------------------------------------------------------*\
  blockSettling: clumpDEM performance benchmark (not a test)
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE

Description
    A dense 2D pile of 2x2 square clumps of discs (touching elements) in a
    box (floor and two side walls), or with -3d a 3D pile of cubes of
    2x2x2 touching spheres in a box (floor and four side walls), released
    from a lattice with gaps of 1e-4 diameter and small random velocities,
    settling under gravity.  Times nSteps DEM sub-steps on one core and prints
        element-steps/s, contact evaluations/s, seconds per sub-step.
    Optionally writes the same initial pile as a LAMMPS data file (atom
    style hybrid sphere bond, one molecule per clump) for the side-by-side
    run of the Allrun script.

Usage
    demPileBenchmark [-n nElements] [-steps nSteps] [-law name] [-3d]
                     [-lammps file.data] [-quiet]

    Prints one line
        nElements N nBlocks B steps S cpuSeconds T wallSeconds W
        elementSteps/s X contacts/s Y secondsPerStep Z meanContacts C h H
    (rates per CPU second of this process: on a shared machine the wall
    time includes waiting for a core)
    and the LAMMPS parameters used (kn, gamman, h) when -lammps is given.
\*---------------------------------------------------------------------------*/

#include "world.H"
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <random>
#include <string>

using namespace clumpDEM;

int main(int argc, char* argv[])
{
    int nElements = 10000;
    long nSteps = 2000;
    std::string law = "linearSpringDashpot", lammpsFile;
    bool threeD = false;
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        if (a == "-n" && i + 1 < argc) nElements = std::atoi(argv[++i]);
        else if (a == "-steps" && i + 1 < argc) nSteps = std::atol(argv[++i]);
        else if (a == "-law" && i + 1 < argc) law = argv[++i];
        else if (a == "-lammps" && i + 1 < argc) lammpsFile = argv[++i];
        else if (a == "-3d") threeD = true;
        else
        {
            std::cerr << "usage: demPileBenchmark [-n nElements] [-steps n]"
                " [-law name] [-3d] [-lammps file.data]\n";
            return 1;
        }
    }

    // Pile parameters (concrete-like, reduced modulus)
    const double r = 0.005, depth = 0.01, gap = 1e-4*2*r;
    const material concrete{"concrete", 2300, 3e10, 0.2, 0.5, 0.5};
    settings s;
    s.nDim = threeD ? 3 : 2;
    s.depth = threeD ? 1 : depth;
    s.contactModel = law;
    s.referenceVelocity = 1;
    s.youngsModulusScale = 1e-3;

    // Blocks on a square (2D) or a square-based (3D) lattice
    const int perBlock = threeD ? 8 : 4;
    const int nBlocks = std::max(1, nElements/perBlock);
    const int nx = std::max
    (
        1, int(threeD ? std::cbrt(double(nBlocks)) : std::sqrt(double(nBlocks)))
    );
    const int nz = threeD ? nx : 1;
    const int ny = (nBlocks + nx*nz - 1)/(nx*nz);
    const double pitch = 4*r + gap;
    const double width = nx*pitch + gap;

    world w(s);
    w.addMaterial(concrete);
    w.addShape
    (
        threeD
      ? shape::named("cube", r, 0, 2, "cube", 3, 1)
      : shape::named("square2x2", r, 0, 0, "square", 2, depth)
    );
    w.addWall({"floor", vector(0, 0, 0), vector(0, 1, 0)});
    w.addWall({"left", vector(0, 0, 0), vector(1, 0, 0)});
    w.addWall({"right", vector(width, 0, 0), vector(-1, 0, 0)});
    if (threeD)
    {
        w.addWall({"back", vector(0, 0, 0), vector(0, 0, 1)});
        w.addWall({"front", vector(0, 0, width), vector(0, 0, -1)});
    }

    std::mt19937 gen(12345);
    std::uniform_real_distribution<double> u(-1, 1);
    int b = 0;
    for (int j = 0; j < ny && b < nBlocks; ++j)
    {
        for (int k = 0; k < nz && b < nBlocks; ++k)
        {
            for (int i = 0; i < nx && b < nBlocks; ++i, ++b)
            {
                const vector x
                (
                    gap + (i + 0.5)*pitch,
                    gap + (j + 0.5)*pitch,
                    threeD ? gap + (k + 0.5)*pitch : 0
                );
                const vector v
                (
                    0.05*u(gen), 0.05*u(gen), threeD ? 0.05*u(gen) : 0
                );
                w.addBlock(0, 0, x, quaternion::Identity(), v, vector(0, 0, 0));
            }
        }
    }
    w.check();

    const double h = w.stableStep();
    const int chunk = 50;

    if (!lammpsFile.empty())
    {
        // Same pile for LAMMPS: one molecule per clump
        std::ofstream os(lammpsFile);
        os.precision(17);
        os << "LAMMPS data file: clumpDEM benchmark pile\n\n"
           << w.nElements() << " atoms\n1 atom types\n\n"
           << "0 " << width << " xlo xhi\n"
           << "0 " << (ny + 2)*pitch*1.5 << " ylo yhi\n";
        if (threeD)
        {
            os << "0 " << width << " zlo zhi\n\nAtoms # hybrid\n\n";
        }
        else
        {
            os << "-0.5 0.5 zlo zhi\n\nAtoms # hybrid\n\n";
        }
        int id = 1;
        for (int k = 0; k < w.nBlocks(); ++k)
        {
            for (int e = 0; e < perBlock; ++e)
            {
                const vector p = w.elementCentre(k, e);
                // LAMMPS sphere style: the density; in 2D the mass it takes
                // is density x the disc's area (per depth 1), so the density
                // per depth; in 3D the sphere's own
                os << id++ << " 1 " << p.x() << ' ' << p.y() << ' '
                   << (threeD ? p.z() : 0.0) << ' ' << 2*r << ' '
                   << (threeD ? concrete.density : concrete.density*depth)
                   << ' ' << k + 1 << '\n';
            }
        }
        os << "\nVelocities\n\n";
        id = 1;
        for (int k = 0; k < w.nBlocks(); ++k)
        {
            for (int e = 0; e < perBlock; ++e)
            {
                const vector v = w.blockAt(k).v;
                os << id++ << ' ' << v.x() << ' ' << v.y() << ' ' << v.z()
                   << " 0 0 0\n";
            }
        }
        // Contact parameters of the same linear law (per element pair)
        const world::block& k0 = w.blockAt(0);
        const materialPair& mp = w.pairOf(0, 0);
        const double mstar = 0.5*k0.mass;
        const double Rs = 0.5*r, sR = std::sqrt(Rs);
        const double kn = 16.0/15.0*sR*mp.Estar
            *std::pow(15*mstar/(16*sR*mp.Estar), 0.2);
        const double zeta = mp.damping;
        // LAMMPS gamman is per unit effective mass: c = gamman m*
        const double gamman = 2*zeta*std::sqrt(kn/mstar);
        std::cout << "lammps kn " << kn << " kt " << kn*4*mp.Gstar/mp.Estar
            << " gamman " << gamman << " mu " << mp.friction
            << " h " << h << " width " << width
            << " massPerElement " << k0.mass/perBlock << '\n';
    }

    const long long ev0 = w.contactEvaluations();
    long done = 0;
    double contactsSum = 0;
    int samples = 0;
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    while (done < nSteps)
    {
        w.advance(chunk*h);
        done += w.lastSubSteps();
        contactsSum += w.nContacts();
        ++samples;
    }
    const auto t1 = std::chrono::steady_clock::now();
    const double wall = std::chrono::duration<double>(t1 - t0).count();
    // CPU time of this process: the per-core figure when the machine is shared
    const double sec = double(std::clock() - c0)/CLOCKS_PER_SEC;
    const long long ev = w.contactEvaluations() - ev0;

    std::cout << "nElements " << w.nElements() << " nBlocks " << w.nBlocks()
        << " steps " << done << " cpuSeconds " << sec << " wallSeconds " << wall
        << " elementSteps/s " << w.nElements()*double(done)/sec
        << " contacts/s " << ev/sec
        << " secondsPerStep " << sec/done
        << " meanContacts " << contactsSum/samples
        << " h " << h << '\n';
    return 0;
}
