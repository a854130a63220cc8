/*---------------------------------------------------------------------------*\
  blockSettling project: tests/unit/blockCouplingSolidFraction
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE

Description
    meshCase: a blockMesh case in a temporary folder (unit square or cube,
    [0,L]^2 x [0,dz] one cell thick with empty front and back, or [0,L]^3),
    with its Time and fvMesh, removed on destruction. Shared by the
    blockCoupling unit tests.

\*---------------------------------------------------------------------------*/

#ifndef blockCouplingMeshCase_H
#define blockCouplingMeshCase_H

#include "fvCFD.H"

#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>

namespace blockCouplingTest
{

using namespace Foam;

//- A blockMesh case in /tmp: unit square (or cube) [0,L]^2 x [0,dz]
struct meshCase
{
    std::string dir;
    std::unique_ptr<Time> runTime;
    std::unique_ptr<fvMesh> mesh;

    meshCase
    (
        const std::string& name,
        int nx, int ny, int nz,
        double L, double dz,
        const std::string& grading = "(1 1 1)",
        bool threeD = false
    )
    {
        char tmpl[] = "/tmp/solidFractionXXXXXX";
        dir = std::string(mkdtemp(tmpl)) + "/" + name;
        std::system(("mkdir -p " + dir + "/system " + dir + "/constant").c_str());

        const char* hdr =
            "FoamFile { version 2.0; format ascii; class dictionary; object ";
        {
            std::ofstream f(dir + "/system/controlDict");
            f << hdr << "controlDict; }\n"
              << "application none; startFrom startTime; startTime 0;"
              << " stopAt endTime; endTime 1; deltaT 1; writeControl timeStep;"
              << " writeInterval 1;\n";
        }
        {
            std::ofstream f(dir + "/system/fvSchemes");
            f << hdr << "fvSchemes; }\n"
              << "ddtSchemes{default Euler;} gradSchemes{default Gauss linear;}"
              << " divSchemes{default none;}"
              << " laplacianSchemes{default Gauss linear corrected;}"
              << " interpolationSchemes{default linear;}"
              << " snGradSchemes{default corrected;}\n";
        }
        {
            std::ofstream f(dir + "/system/fvSolution");
            f << hdr << "fvSolution; }\n";
        }
        {
            const double z = threeD ? L : dz;
            std::ofstream f(dir + "/system/blockMeshDict");
            f << hdr << "blockMeshDict; }\n"
              << "vertices ((0 0 0) (" << L << " 0 0) (" << L << " " << L
              << " 0) (0 " << L << " 0) (0 0 " << z << ") (" << L << " 0 "
              << z << ") (" << L << " " << L << " " << z << ") (0 " << L
              << " " << z << "));\n"
              << "blocks (hex (0 1 2 3 4 5 6 7) (" << nx << " " << ny << " "
              << nz << ") simpleGrading " << grading << ");\n"
              << "boundary ( walls { type wall; faces ((0 4 7 3) (1 2 6 5)"
              << " (0 1 5 4) (3 7 6 2)"
              << (threeD ? " (0 3 2 1) (4 5 6 7)) ; }" : "); }")
              << (threeD ? "" : " frontAndBack { type empty; faces ((0 3 2 1)"
                  " (4 5 6 7)); }")
              << ");\n";
        }
        const int rc = std::system
        (
            ("blockMesh -case " + dir + " > " + dir + "/log.blockMesh 2>&1")
           .c_str()
        );
        EXPECT_EQ(rc, 0) << "blockMesh failed in " << dir;

        const fileName root(fileName(dir).path());
        const fileName caseName(fileName(dir).name());
        runTime.reset(new Time(Time::controlDictName, root, caseName));
        mesh.reset
        (
            new fvMesh
            (
                IOobject
                (
                    fvMesh::defaultRegion,
                    runTime->timeName(),
                    *runTime,
                    IOobject::MUST_READ
                )
            )
        );
    }

    ~meshCase()
    {
        mesh.reset();
        runTime.reset();
        std::system(("rm -rf " + fileName(dir).path()).c_str());
    }
};


} // namespace blockCouplingTest

#endif
