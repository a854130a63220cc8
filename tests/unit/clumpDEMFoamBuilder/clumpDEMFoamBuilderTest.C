/*---------------------------------------------------------------------------*\
  blockSettling: unit tests of the blockProperties reading (blockBuilder)
  Copyright (C) 2026 the blockSettling authors; GPL-3.0-or-later, see LICENSE

Description
    blockBuilder on dictionaries given as text (no mesh): settings, named and
    custom shapes, orientations (2D angle, 3D axis-angle and quaternion),
    extra wall planes with a material, the random generator (no overlap,
    inside the walls, reproducible by seed), the FatalIOErrors of bad
    input (each must name the entry or block concerned), and the VTK output
    of the blocks (blockVTKWriter: arrays, full precision, file series and
    its restart).

\*---------------------------------------------------------------------------*/

#include <gtest/gtest.h>

#include "blockBuilder.H"
#include "blockVTKWriter.H"
#include "OSspecific.H"
#include "IStringStream.H"
#include "error.H"
#include "surfaceFill.H"
#include "triSurface.H"
#include "mathematicalConstants.H"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <cmath>
#include <memory>
#include <iomanip>
#include <string>

using namespace Foam;

namespace
{

const char* base2D = R"(
    dem { contactModel linearSpringDashpot;
          youngsModulusScale 1e-3; stepFraction 0.02; }
    materials
    {
        concrete { density 2300; youngsModulus 3e10; poissonRatio 0.2;
                   friction 0.5; restitution 0.5; }
        steel    { density 7800; youngsModulus 2e11; poissonRatio 0.3;
                   friction 0.3; restitution 0.8; }
    }
    shapes
    {
        plate4 { type plate; nElements 4; radius 0.005; spacing 0.01; }
        sq     { type square; radius 0.005; }
        tri    { type triangle; radius 0.005; }
        x5     { type cross; radius 0.005; }
        custom { type elements; elements ((0 0 0 0.005) (0.008 0 0 0.005)); }
    }
)";


// The box walls 0 < x < 1, 0 < y < 1 (normals into the box)
std::vector<clumpDEM::wall> box()
{
    return
    {
        {"left",   clumpDEM::vector(0, 0, 0), clumpDEM::vector(1, 0, 0)},
        {"right",  clumpDEM::vector(1, 0, 0), clumpDEM::vector(-1, 0, 0)},
        {"bottom", clumpDEM::vector(0, 0, 0), clumpDEM::vector(0, 1, 0)},
        {"top",    clumpDEM::vector(0, 1, 0), clumpDEM::vector(0, -1, 0)}
    };
}


dictionary parse(const std::string& text)
{
    IStringStream is(text);
    return dictionary(is);
}


clumpDEM::settings settings2D(const dictionary& d)
{
    return blockBuilder::readSettings(d, 2, 0.01, vector(0, -9.81, 0));
}


// Build a 2D world from base2D + extra text; the builder is returned too
struct built
{
    std::unique_ptr<dictionary> dict;   // on the heap: the builder refers to it
    std::unique_ptr<clumpDEM::world> w;
    std::unique_ptr<blockBuilder> b;
};

built build2D(const std::string& extra)
{
    built r;
    r.dict.reset(new dictionary(parse(std::string(base2D) + extra)));
    r.w.reset(new clumpDEM::world(settings2D(*r.dict)));
    r.b.reset(new blockBuilder(*r.dict, 2, 0.01, 0.005));
    r.b->build(*r.w, box(), nullptr);
    return r;
}


// Build a 3D world (unit cube walls) from the whole text
built build3D(const std::string& text)
{
    built r;
    r.dict.reset(new dictionary(parse(text)));
    r.w.reset
    (
        new clumpDEM::world
        (
            blockBuilder::readSettings(*r.dict, 3, 1, vector(0, 0, -9.81))
        )
    );
    r.b.reset(new blockBuilder(*r.dict, 3, 1, 0));
    std::vector<clumpDEM::wall> walls(box());
    walls.push_back({"back", clumpDEM::vector(0, 0, 0), clumpDEM::vector(0, 0, 1)});
    walls.push_back({"front", clumpDEM::vector(0, 0, 1), clumpDEM::vector(0, 0, -1)});
    r.b->build(*r.w, walls, nullptr);
    return r;
}


// The FatalIOError or FatalError message of build(text) ("" if none)
std::string errorOfBuild(built (*build)(const std::string&), const std::string& text)
{
    FatalIOError.throwExceptions();
    FatalError.throwExceptions();
    try
    {
        build(text);
    }
    catch (const Foam::error& e)
    {
        return e.message();
    }
    return "";
}


// The message of building base2D + extra ("" if none)
std::string errorOf(const std::string& extra)
{
    return errorOfBuild(build2D, extra);
}


double minGap(const clumpDEM::world& w, int a, int b)
{
    double gap = 1e300;
    const auto& ea = w.shapeOf(a).elements();
    const auto& eb = w.shapeOf(b).elements();
    for (int i = 0; i < int(ea.size()); ++i)
    {
        for (int j = 0; j < int(eb.size()); ++j)
        {
            gap = std::min
            (
                gap,
                (w.elementCentre(a, i) - w.elementCentre(b, j)).norm()
              - ea[i].radius - eb[j].radius
            );
        }
    }
    return gap;
}

} // End anonymous namespace


TEST(clumpDEMFoamBuilder, settings)
{
    const dictionary d(parse(base2D));
    const clumpDEM::settings s(settings2D(d));
    EXPECT_EQ(s.nDim, 2);
    EXPECT_DOUBLE_EQ(s.depth, 0.01);
    EXPECT_DOUBLE_EQ(s.gravity.y(), -9.81);
    EXPECT_EQ(s.contactModel, "linearSpringDashpot");
    EXPECT_DOUBLE_EQ(s.youngsModulusScale, 1e-3);
    EXPECT_DOUBLE_EQ(s.stepFraction, 0.02);
    EXPECT_DOUBLE_EQ(s.referenceVelocity, 1);   // 2D: not read, default
}


TEST(clumpDEMFoamBuilder, namedAndCustomShapes)
{
    built r = build2D
    (
        "blocks ("
        "{ shape plate4; material concrete; position (0.2 0.2 7); }"
        "{ shape sq; material concrete; position (0.5 0.2 0); }"
        "{ shape tri; material steel; position (0.8 0.2 0); }"
        "{ shape x5; material concrete; position (0.2 0.6 0); }"
        "{ shape custom; material concrete; position (0.6 0.6 0); } );"
    );
    const clumpDEM::world& w = *r.w;
    ASSERT_EQ(w.nBlocks(), 5);
    EXPECT_EQ(w.shapeOf(0).elements().size(), 4u);
    EXPECT_EQ(w.shapeOf(1).elements().size(), 4u);
    EXPECT_EQ(w.shapeOf(2).elements().size(), 3u);
    EXPECT_EQ(w.shapeOf(3).elements().size(), 5u);
    EXPECT_EQ(w.shapeOf(4).elements().size(), 2u);
    EXPECT_EQ(w.materialOf(2).name, "steel");

    // Plate along x, centred on its position, z on the mid-plane
    EXPECT_NEAR(w.elementCentre(0, 0).x(), 0.185, 1e-12);
    EXPECT_NEAR(w.elementCentre(0, 3).x(), 0.215, 1e-12);
    EXPECT_NEAR(w.elementCentre(0, 3).y(), 0.2, 1e-12);
    EXPECT_DOUBLE_EQ(w.blockAt(0).x.z(), 0.005);

    // Custom: offsets shifted to the union's centre of mass (symmetric)
    EXPECT_NEAR(w.elementCentre(4, 0).x(), 0.596, 1e-9);
    EXPECT_NEAR(w.elementCentre(4, 1).x(), 0.604, 1e-9);

    // Mass of the 2D plate: 4 touching discs x depth x density
    EXPECT_NEAR
    (
        w.blockAt(0).mass, 2300*4*M_PI*0.005*0.005*0.01,
        1e-9*w.blockAt(0).mass
    );
    EXPECT_EQ(r.b->blockNames()[3], "blocks[3]");
}


TEST(clumpDEMFoamBuilder, orientation2D)
{
    built r = build2D
    (
        "blocks ({ shape plate4; material concrete; position (0.5 0.5 0);"
        " angle 90; omega (1 2 3); velocity (1 2 3); });"
    );
    const clumpDEM::world& w = *r.w;
    // Rotated by 90 deg: the plate lies along y
    EXPECT_NEAR(w.elementCentre(0, 0).x(), 0.5, 1e-12);
    EXPECT_NEAR(w.elementCentre(0, 0).y(), 0.485, 1e-12);
    EXPECT_NEAR(w.elementCentre(0, 3).y(), 0.515, 1e-12);
    // 2D: no z velocity, no in-plane angular velocity
    EXPECT_DOUBLE_EQ(w.blockAt(0).v.z(), 0);
    EXPECT_DOUBLE_EQ(w.blockAt(0).omega.x(), 0);
    EXPECT_DOUBLE_EQ(w.blockAt(0).omega.z(), 3);
}


TEST(clumpDEMFoamBuilder, orientation3DAxisAngleAndQuaternion)
{
    const std::string text = std::string(base2D) +
        "blocks ("
        "{ shape plate4; material concrete; position (0.3 0.5 0.5);"
        "  axis (0 1 0); angle 90; }"
        "{ shape plate4; material concrete; position (0.7 0.5 0.5);"
        "  orientation (0.7071067811865476 0 0.7071067811865476 0); } );";
    built r = build3D(text);
    const clumpDEM::world& w = *r.w;

    // 90 deg about y takes +x to -z, for both ways of giving it
    for (int k = 0; k < 2; ++k)
    {
        const clumpDEM::vector c0 = w.elementCentre(k, 0);
        const clumpDEM::vector c3 = w.elementCentre(k, 3);
        EXPECT_NEAR(c3.z() - c0.z(), -0.03, 1e-12);
        EXPECT_NEAR(c3.x() - c0.x(), 0, 1e-12);
    }
}


TEST(clumpDEMFoamBuilder, extraWallsWithMaterial)
{
    built r = build2D
    (
        "walls { ramp { point (0 0.1 0); normal (0 2 0); material steel; } }"
        "blocks ({ shape plate4; material concrete; position (0.5 0.5 0); });"
    );
    const std::vector<clumpDEM::wall>& walls = r.b->walls();
    ASSERT_EQ(walls.size(), 5u);
    EXPECT_EQ(walls[4].name, "ramp");
    EXPECT_DOUBLE_EQ(walls[4].normal.y(), 1);     // normalised
    EXPECT_EQ(walls[4].materialI, 1);            // steel
    EXPECT_EQ(walls[0].materialI, -1);           // rigid
}


TEST(clumpDEMFoamBuilder, generatorNoOverlapInsideReproducible)
{
    const std::string gen =
        "generate { shape plate4; material concrete; number 30;"
        " boxMin (0.05 0.05 0); boxMax (0.95 0.95 0); seed 7; angle random; }";
    built a = build2D(gen);
    built b = build2D(gen);
    const clumpDEM::world& w = *a.w;
    ASSERT_EQ(w.nBlocks(), 30);

    for (int i = 0; i < w.nBlocks(); ++i)
    {
        for (int j = i + 1; j < w.nBlocks(); ++j)
        {
            EXPECT_GE(minGap(w, i, j), 0) << "blocks " << i << ", " << j;
        }
        for (int e = 0; e < 4; ++e)
        {
            const clumpDEM::vector c = w.elementCentre(i, e);
            EXPECT_GE(std::min(std::min(c.x(), 1 - c.x()), std::min(c.y(), 1 - c.y())), 0.005);
        }
        // Same seed, same blocks
        EXPECT_EQ(w.blockAt(i).x, b.w->blockAt(i).x);
        EXPECT_EQ(w.blockAt(i).q.coeffs(), b.w->blockAt(i).q.coeffs());
    }
    EXPECT_EQ(a.b->blockNames()[29], "generate[29]");

    // Another seed, other positions; random angles differ
    std::string gen2(gen);
    gen2.replace(gen2.find("seed 7"), 6, "seed 8");
    built c = build2D(gen2);
    EXPECT_NE(w.blockAt(0).x, c.w->blockAt(0).x);
    EXPECT_NE(w.blockAt(0).q.coeffs(), w.blockAt(1).q.coeffs());
}


TEST(clumpDEMFoamBuilder, generatorKeepsTheContactMargin)
{
    // With dem { contactMargin m; } the generated blocks start at least m
    // apart and m from the walls, so that none starts in contact; read
    // into the settings
    std::string text(base2D);
    text.replace(text.find("stepFraction 0.02;"), 18, "stepFraction 0.02; contactMargin 0.004;");
    built r;
    r.dict.reset(new dictionary(parse(text
      + "generate { shape plate4; material concrete; number 40;"
        " boxMin (0.05 0.05 0); boxMax (0.6 0.6 0); seed 3; angle random; }")));
    const clumpDEM::settings s(settings2D(*r.dict));
    EXPECT_DOUBLE_EQ(s.contactMargin, 0.004);
    r.w.reset(new clumpDEM::world(s));
    r.b.reset(new blockBuilder(*r.dict, 2, 0.01, 0.005));
    r.b->build(*r.w, box(), nullptr);
    const clumpDEM::world& w = *r.w;
    ASSERT_EQ(w.nBlocks(), 40);
    double smallest = 1e300;
    for (int i = 0; i < w.nBlocks(); ++i)
    {
        for (int j = i + 1; j < w.nBlocks(); ++j)
        {
            smallest = std::min(smallest, minGap(w, i, j));
        }
        for (int e = 0; e < 4; ++e)
        {
            const clumpDEM::vector c = w.elementCentre(i, e);
            EXPECT_GE(std::min(c.x(), c.y()), 0.005 + 0.004);
        }
    }
    EXPECT_GE(smallest, 0.004);
    // A dense region: without the margin some pairs come closer than it
    built z = build2D
    (
        "generate { shape plate4; material concrete; number 40;"
        " boxMin (0.05 0.05 0); boxMax (0.6 0.6 0); seed 3; angle random; }"
    );
    double smallest0 = 1e300;
    for (int i = 0; i < z.w->nBlocks(); ++i)
    {
        for (int j = i + 1; j < z.w->nBlocks(); ++j)
        {
            smallest0 = std::min(smallest0, minGap(*z.w, i, j));
        }
    }
    EXPECT_LT(smallest0, 0.004);
}


TEST(clumpDEMFoamBuilder, generatorFixedAngleAndEmptySystem)
{
    // angle as a number [deg]: every generated block has that orientation
    built a = build2D
    (
        "generate { shape plate4; material concrete; number 5;"
        " boxMin (0.05 0.05 0); boxMax (0.95 0.95 0); seed 3; angle 30; }"
    );
    ASSERT_EQ(a.w->nBlocks(), 5);
    for (int i = 0; i < a.w->nBlocks(); ++i)
    {
        const clumpDEM::quaternion& q = a.w->blockAt(i).q;
        EXPECT_NEAR(2*std::atan2(q.z(), q.w()), 30*M_PI/180, 1e-12) << i;
    }
    built z = build2D
    (
        "generate { shape plate4; material concrete; number 2;"
        " boxMin (0.05 0.05 0); boxMax (0.95 0.95 0); angle 0; }"
    );
    EXPECT_NEAR(z.w->blockAt(1).q.w(), 1, 1e-15);

    // A word other than random is an error naming the entry
    const std::string err = errorOf
    (
        "generate { shape plate4; material concrete; number 2;"
        " boxMin (0.05 0.05 0); boxMax (0.95 0.95 0); angle sideways; }"
    );
    EXPECT_NE(err.find("angle sideways"), std::string::npos) << err;

    // blocks (); alone: a system without blocks (a flow without blocks)
    built e = build2D("blocks ();");
    EXPECT_EQ(e.w->nBlocks(), 0);
    e.w->advance(1e-3);
    EXPECT_EQ(e.w->nBlocks(), 0);
}


TEST(clumpDEMFoamBuilder, generator3DRandomRotations)
{
    const std::string text = std::string(base2D) +
        "generate { shape x5; material concrete; number 20;"
        " boxMin (0.1 0.1 0.1); boxMax (0.9 0.9 0.9); seed 2; angle random; }";
    built r = build3D(text);
    const clumpDEM::world& w = *r.w;
    ASSERT_EQ(w.nBlocks(), 20);

    // Unit quaternions, spread over all rotations: the mean of the rotated
    // x axis over 20 blocks is well inside the unit ball
    clumpDEM::vector meanAxis(clumpDEM::vector::Zero());
    for (int i = 0; i < w.nBlocks(); ++i)
    {
        EXPECT_NEAR(w.blockAt(i).q.norm(), 1, 1e-12);
        meanAxis += w.blockAt(i).q*clumpDEM::vector::UnitX()/20.0;
        for (int j = i + 1; j < w.nBlocks(); ++j)
        {
            EXPECT_GE(minGap(w, i, j), 0) << "blocks " << i << ", " << j;
        }
    }
    EXPECT_LT(meanAxis.norm(), 0.6);
}


TEST(clumpDEMFoamBuilder, stagedReleaseLowestFirst)
{
    // generate with releaseInterval: the lowest block (gravity -y) free at
    // t = 0, the k-th lowest held until k*interval; an explicit block's
    // releaseTime holds it until then
    built a = build2D
    (
        "generate { shape sq; material concrete; number 12;"
        " boxMin (0.1 0.3 0); boxMax (0.9 0.9 0); seed 3; angle 0;"
        " releaseInterval 0.02; }"
    );
    const clumpDEM::world& w = *a.w;
    ASSERT_EQ(w.nBlocks(), 12);
    EXPECT_EQ(w.nHeld(), 11);
    std::vector<std::pair<double, double>> yt;
    for (int b = 0; b < 12; ++b)
    {
        yt.push_back({w.blockAt(b).x.y(), w.blockAt(b).releaseTime});
        EXPECT_EQ(w.blockAt(b).fixed, w.blockAt(b).releaseTime > 0);
    }
    std::sort(yt.begin(), yt.end());
    for (int k = 0; k < 12; ++k)
    {
        EXPECT_NEAR(yt[k].second, 0.02*k, 1e-15) << k << "-th lowest";
    }

    built b = build2D
    (
        "blocks ({ shape sq; material concrete; position (0.5 0.5 0);"
        " releaseTime 0.3; });"
    );
    EXPECT_EQ(b.w->nHeld(), 1);
    EXPECT_EQ(b.w->blockAt(0).releaseTime, 0.3);

    EXPECT_NE(errorOf("blocks ({ shape sq; material concrete; position (0.5 0.5 0);"
                      " releaseTime -1; });").find("blocks[0]: releaseTime -1"),
        std::string::npos);
    EXPECT_NE(errorOf("blocks ({ shape sq; material concrete; position (0.5 0.5 0);"
                      " releaseTime 1; velocity (1 0 0); });").find("cannot be fixed"),
        std::string::npos);
    EXPECT_NE(errorOf("generate { shape sq; material concrete; number 2;"
                      " boxMin (0.1 0.3 0); boxMax (0.9 0.9 0);"
                      " releaseInterval 0.1; velocity (0 -1 0); }")
        .find("generate: releaseInterval"), std::string::npos);
}


TEST(clumpDEMFoamBuilder, badInputErrors)
{
    const std::string one =
        "blocks ({ shape plate4; material concrete; position (0.5 0.5 0); });";

    EXPECT_NE(errorOf("blocks ({ shape plate9; material concrete; position (0.5 0.5 0); });")
        .find("unknown shape plate9"), std::string::npos);
    EXPECT_NE(errorOf("blocks ({ shape plate4; material wood; position (0.5 0.5 0); });")
        .find("unknown material wood"), std::string::npos);

    const std::string overlap = errorOf
    (
        "blocks ({ shape plate4; material concrete; position (0.5 0.5 0); }"
        "        { shape plate4; material concrete; position (0.52 0.505 0); });"
    );
    EXPECT_NE(overlap.find("blocks[1]"), std::string::npos) << overlap;
    EXPECT_NE(overlap.find("overlaps blocks[0]"), std::string::npos) << overlap;

    const std::string outside = errorOf
    (
        "blocks ({ shape plate4; material concrete; position (0.01 0.5 0); });"
    );
    EXPECT_NE(outside.find("outside wall left"), std::string::npos) << outside;

    EXPECT_NE(errorOf("shapes { plate4 { type plate; nElements 0; radius 0.005; } }" + one)
        .find("nElements"), std::string::npos);
    const std::string unknownType =
        errorOf("shapes { plate4 { type hexagon; radius 0.005; } }" + one);
    EXPECT_NE(unknownType.find("unknown type hexagon"), std::string::npos) << unknownType;
    EXPECT_NE
    (
        unknownType.find
        (
            "known shapes: " + clumpDEM::shape::kindNames() + " elements"
        ),
        std::string::npos
    ) << unknownType;
    EXPECT_NE(errorOf("shapes { plate4 { type elements; elements ((0 0 0.01 0.005)); } }" + one)
        .find("z offset"), std::string::npos);
    EXPECT_NE(errorOf("blocks ({ shape plate4; material concrete; position (0.5 0.5 0); axis (0 1 0); angle 5; });")
        .find("rotation axis must be z"), std::string::npos);
    EXPECT_NE(errorOf("materials { concrete { density -1; youngsModulus 3e10;"
                      " poissonRatio 0.2; friction 0.5; restitution 0.5; } }" + one)
        .find("density"), std::string::npos);
    EXPECT_NE(errorOf("generate { shape plate4; material concrete; number 5;"
                      " boxMin (0.5 0.5 0); boxMax (0.4 0.6 0); }")
        .find("boxMin"), std::string::npos);
    EXPECT_NE(errorOf("").find("no blocks"), std::string::npos);
    EXPECT_EQ(errorOf(one), "");
}


std::string fileText(const fileName& f)
{
    std::ifstream is(f);
    std::ostringstream os;
    os << is.rdbuf();
    return os.str();
}


TEST(clumpDEMFoamBuilder, vtkWriterWritesTheElementsAndTheSeries)
{
    const built b = build2D
    (
        "blocks ({ shape plate4; material concrete; position (0.3 0.5 0);"
        " velocity (0.1 0 0); omega (0 0 2); }"
        " { shape custom; material steel; position (0.7 0.5 0); });"
    );
    const label nSegments = 24;
    const label nElements = b.w->nElements();
    const fileName dir("clumpDEMFoamBuilderTest.VTK");
    rmDir(dir);

    {
        blockVTKWriter vtk(dir, 0, nSegments);
        vtk.write(*b.w, 2, 0, 0);
        vtk.write(*b.w, 2, 7, 0.125);
    }
    ASSERT_TRUE(isFile(dir/"blocks_0.vtp"));
    const std::string vtp = fileText(dir/"blocks_7.vtp");
    for
    (
        const std::string& item :
        {
            "type='PolyData'", "Name='TimeValue'", "Name='radius'",
            "Name='blockId'", "Name='elementId'", "Name='velocity'",
            "Vectors='velocity'", "<Verts>", "<Polys>"
        }
    )
    {
        EXPECT_NE(vtp.find(item), std::string::npos) << item;
    }
    EXPECT_NE
    (
        vtp.find
        (
            "NumberOfPoints='" + std::to_string(nElements*(1 + nSegments))
          + "' NumberOfVerts='" + std::to_string(nElements) + "'"
        ),
        std::string::npos
    ) << vtp.substr(0, 600);
    // Float64 at full precision (not rounded to float)
    EXPECT_NE(vtp.find("0.0050000000000000001"), std::string::npos);

    const std::string series = fileText(dir/"blocks.vtp.series");
    EXPECT_NE(series.find("\"blocks_0.vtp\", \"time\" : 0 }"), std::string::npos) << series;
    EXPECT_NE(series.find("\"blocks_7.vtp\", \"time\" : 0.125 }"), std::string::npos) << series;

    // A restart at 0.125 keeps the earlier entries and replaces the rest
    {
        blockVTKWriter vtk(dir, 0.125, nSegments);
        vtk.write(*b.w, 2, 9, 0.125);
    }
    const std::string restarted = fileText(dir/"blocks.vtp.series");
    EXPECT_NE(restarted.find("blocks_0.vtp"), std::string::npos) << restarted;
    EXPECT_EQ(restarted.find("blocks_7.vtp"), std::string::npos) << restarted;
    EXPECT_NE(restarted.find("blocks_9.vtp"), std::string::npos) << restarted;
    rmDir(dir);
}


// ************************************************************************* //


// ---------------------------------------------------------------------------
// Shapes from STL surfaces (type stl, surfaceFill) and the shape report

namespace
{

typedef FixedList<vector, 3> stlTriangle;

//- An ASCII STL of the triangles
void writeStl(const fileName& f, const std::vector<stlTriangle>& tris)
{
    std::ofstream os(f);
    os << std::setprecision(17) << "solid test\n";
    for (const stlTriangle& t : tris)
    {
        const vector n = normalised((t[1] - t[0]) ^ (t[2] - t[0]));
        os << "facet normal " << n.x() << ' ' << n.y() << ' ' << n.z()
           << "\n outer loop\n";
        for (const vector& p : t)
        {
            os << "  vertex " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
        }
        os << " endloop\nendfacet\n";
    }
    os << "endsolid test\n";
}

//- The 12 triangles of the cube [0, a]^3, outward
std::vector<stlTriangle> cubeTriangles(const scalar a)
{
    std::vector<stlTriangle> t;
    auto quad = [&t](vector p0, vector p1, vector p2, vector p3)
    {
        t.push_back(stlTriangle({p0, p1, p2}));
        t.push_back(stlTriangle({p0, p2, p3}));
    };
    const vector o(0, 0, 0), x(a, 0, 0), y(0, a, 0), z(0, 0, a);
    quad(o, y, x + y, x);                   // z = 0, normal -z
    quad(z, x + z, x + y + z, y + z);       // z = a, +z
    quad(o, x, x + z, z);                   // y = 0, -y
    quad(y, y + z, x + y + z, x + y);       // y = a, +y
    quad(o, z, y + z, y);                   // x = 0, -x
    quad(x, x + y, x + y + z, x + z);       // x = a, +x
    return t;
}

//- A sphere of radius R about c: the icosahedron subdivided k times,
//  projected onto the sphere, outward
std::vector<stlTriangle> sphereTriangles(const vector& c, const scalar R, int k)
{
    const scalar p = (1 + std::sqrt(5.0))/2;
    std::vector<vector> v
    {
        {-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0},
        {0, -1, p}, {0, 1, p}, {0, -1, -p}, {0, 1, -p},
        {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}
    };
    const int f[20][3] =
    {
        {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11},
        {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
        {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9},
        {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}
    };
    std::vector<stlTriangle> t;
    for (const auto& fi : f)
    {
        t.push_back(stlTriangle({normalised(v[fi[0]]), normalised(v[fi[1]]), normalised(v[fi[2]])}));
    }
    for (int level = 0; level < k; ++level)
    {
        std::vector<stlTriangle> next;
        for (const stlTriangle& s : t)
        {
            const vector a = normalised(s[0] + s[1]);
            const vector b = normalised(s[1] + s[2]);
            const vector d = normalised(s[2] + s[0]);
            next.push_back(stlTriangle({s[0], a, d}));
            next.push_back(stlTriangle({a, s[1], b}));
            next.push_back(stlTriangle({d, b, s[2]}));
            next.push_back(stlTriangle({a, b, d}));
        }
        t.swap(next);
    }
    for (stlTriangle& s : t)
    {
        for (vector& q : s) q = c + R*q;
    }
    return t;
}

//- A 3D text with one shape of the given entries and one block of it
std::string stlCase(const std::string& shapeEntries, const vector& at)
{
    std::ostringstream os;
    os  << "dem { contactModel linearSpringDashpot; youngsModulusScale 1e-3;"
        << " stepFraction 0.02; }"
        << " materials { concrete { density 2300; youngsModulus 3e10;"
        << " poissonRatio 0.2; friction 0.5; restitution 0.5; } }"
        << " shapes { unit { " << shapeEntries << " } }"
        << " blocks ({ shape unit; material concrete; position ("
        << at.x() << ' ' << at.y() << ' ' << at.z() << "); });";
    return os.str();
}

std::string error3D(const std::string& text)
{
    return errorOfBuild(build3D, text);
}

} // End anonymous namespace


// The fill of a cube and of a sphere given as STL: the union lies inside
// the surface, its volume approaches the surface's as the lattice is
// refined, its centre is the solid's and its inertia per volume the
// solid's (to the fill's resolution)
TEST(clumpDEMFoamBuilder, stlFillOfACubeAndASphere)
{
    const fileName dir("clumpDEMFoamBuilderStl");
    rmDir(dir);
    mkDir(dir);
    const scalar a = 0.1;
    writeStl(dir/"cube.stl", cubeTriangles(a));
    const vector c0(0.3, 0.4, 0.5);
    const scalar R = 0.05;
    const std::vector<stlTriangle> sphere = sphereTriangles(c0, R, 4);
    writeStl(dir/"sphere.stl", sphere);
    const fileName root(cwd()/dir);

    // Cube: volume deficit per lattice spacing, falling with refinement
    std::vector<scalar> deficit;
    for (const scalar n : {5, 10, 20})
    {
        const built r = build3D
        (
            stlCase("type stl; file \"" + root/"cube.stl" + "\"; spacing "
                + std::to_string(a/n) + ";", vector(0.5, 0.5, 0.5))
        );
        const clumpDEM::shape& s = r.w->shapeOf(0);
        deficit.push_back(1 - s.volume()/(a*a*a));
        // Its centre: the cube's (the lattice is centred on it)
        EXPECT_LT((s.originalCentre() - clumpDEM::vector(a/2, a/2, a/2)).norm(), 1e-6*a);
        // Every sphere inside the cube
        for (const clumpDEM::element& e : s.elements())
        {
            const clumpDEM::vector p = e.offset + s.originalCentre();
            EXPECT_GE(p.minCoeff() - e.radius, -1e-6*a);
            EXPECT_LE(p.maxCoeff() + e.radius, a*(1 + 1e-6));
        }
        // Inertia per volume against the solid cube's a^2/6
        const scalar I = s.inertiaPerDensity()(0, 0)/s.volume();
        EXPECT_NEAR(I/(a*a/6), 1, 2*deficit.back()) << n;
        Info<< "cube at a/" << n << ": " << s.elements().size()
            << " spheres, union volume deficit " << deficit.back()
            << ", inertia/volume " << I/(a*a/6) << " of the cube's" << endl;
    }
    EXPECT_GT(deficit[0], 0);
    EXPECT_LT(deficit[1], deficit[0]);
    EXPECT_LT(deficit[2], deficit[1]);
    EXPECT_LT(deficit[2], 0.1);

    // Sphere: the union against the polyhedron's own volume
    std::vector<scalar> sphereDeficit;
    for (const scalar n : {6, 12})
    {
        const built r = build3D
        (
            stlCase("type stl; file \"" + root/"sphere.stl" + "\"; spacing "
                + std::to_string(2*R/n) + ";", vector(0.5, 0.5, 0.5))
        );
        const clumpDEM::shape& s = r.w->shapeOf(0);
        triSurface surf(root/"sphere.stl");
        const scalar Vs = surfaceFill::enclosedVolume(surf);
        EXPECT_NEAR(Vs, 4.0/3.0*constant::mathematical::pi*R*R*R, 0.01*Vs);
        sphereDeficit.push_back(1 - s.volume()/Vs);
        EXPECT_LT((s.originalCentre() - clumpDEM::vector(c0.x(), c0.y(), c0.z())).norm(), 0.02*R);
        const scalar I = s.inertiaPerDensity()(2, 2)/s.volume();
        EXPECT_NEAR(I/(0.4*R*R), 1, 2*sphereDeficit.back()) << n;
        Info<< "sphere at d/" << n << ": " << s.elements().size()
            << " spheres, union volume deficit " << sphereDeficit.back()
            << ", inertia/volume " << I/(0.4*R*R) << " of the sphere's" << endl;
    }
    EXPECT_GT(sphereDeficit[0], 0);
    EXPECT_LT(sphereDeficit[1], sphereDeficit[0]);

    // The report: the source, the surface's volume and the element list
    {
        const built r = build3D
        (
            stlCase("type stl; file \"" + root/"cube.stl" + "\"; spacing "
                + std::to_string(a/5) + ";", vector(0.5, 0.5, 0.5))
        );
        blockBuilder::writeReports(r.b->shapeReports(*r.w), dir/"report");
        const std::string text = fileText(dir/"report"/"unit.dat");
        EXPECT_NE(text.find("# shape unit: stl"), std::string::npos) << text;
        const size_t at = text.find("# surfaceVolume ");
        ASSERT_NE(at, std::string::npos) << text;
        EXPECT_NEAR(std::stod(text.substr(at + 16)), a*a*a, 1e-6*a*a*a) << text;
        EXPECT_NE(text.find("# material concrete (density 2300): mass"), std::string::npos) << text;
        std::istringstream is(text);
        std::string line;
        label nRows = 0;
        while (std::getline(is, line))
        {
            nRows += (!line.empty() && line[0] != '#');
        }
        EXPECT_EQ(nRows, label(r.w->shapeOf(0).elements().size()));
    }

    // Bad surfaces: open, inside out, in a 2D case, a missing file
    std::vector<stlTriangle> open(cubeTriangles(a));
    open.pop_back();
    writeStl(dir/"open.stl", open);
    std::vector<stlTriangle> inverted(cubeTriangles(a));
    for (stlTriangle& t : inverted) std::swap(t[1], t[2]);
    writeStl(dir/"inverted.stl", inverted);
    const std::string eOpen = error3D(stlCase("type stl; file \"" + root/"open.stl" + "\"; spacing 0.02;", vector(0.5, 0.5, 0.5)));
    EXPECT_NE(eOpen.find("not closed"), std::string::npos) << eOpen;
    EXPECT_NE(eOpen.find("open.stl"), std::string::npos) << eOpen;
    const std::string eInv = error3D(stlCase("type stl; file \"" + root/"inverted.stl" + "\"; spacing 0.02;", vector(0.5, 0.5, 0.5)));
    EXPECT_NE(eInv.find("normals point inwards"), std::string::npos) << eInv;
    const std::string eMissing = error3D(stlCase("type stl; file \"" + root/"none.stl" + "\"; spacing 0.02;", vector(0.5, 0.5, 0.5)));
    EXPECT_NE(eMissing.find("not found"), std::string::npos) << eMissing;
    const std::string e2D = errorOf("shapes { plate4 { type stl; file \"" + root/"cube.stl" + "\"; spacing 0.02; } }"
        "blocks ({ shape plate4; material concrete; position (0.5 0.5 0); });");
    EXPECT_NE(e2D.find("for 3D cases"), std::string::npos) << e2D;
    rmDir(dir);
}


// The 3D named shapes through blockProperties: a tetrapod and a seeded rock
TEST(clumpDEMFoamBuilder, armourUnitsFromBlockProperties)
{
    const built r = build3D
    (
        "dem { contactModel linearSpringDashpot; youngsModulusScale 1e-3; stepFraction 0.02; }"
        " materials { concrete { density 2300; youngsModulus 3e10; poissonRatio 0.2;"
        " friction 0.5; restitution 0.5; } }"
        " shapes { tp { type tetrapod; radius 0.01; spacing 0.015; nElements 3; }"
        "          rk { type rock; radius 0.01; spacing 0.012; nElements 12; seed 3; } }"
        " blocks ({ shape tp; material concrete; position (0.3 0.3 0.3); }"
        "         { shape rk; material concrete; position (0.7 0.7 0.7); });"
    );
    EXPECT_EQ(r.w->shapeOf(0).elements().size(), 13u);
    EXPECT_EQ(r.w->shapeOf(1).elements().size(), 12u);
    const clumpDEM::shape again = clumpDEM::shape::named("rock", 0.01, 0.012, 12, "rk", 3, 1, 3);
    EXPECT_EQ((again.elements()[5].offset - r.w->shapeOf(1).elements()[5].offset).norm(), 0);
    const std::string e = errorOf("shapes { plate4 { type tetrapod; radius 0.005; nElements 2; } }"
        "blocks ({ shape plate4; material concrete; position (0.5 0.5 0); });");
    EXPECT_NE(e.find("is a 3D shape"), std::string::npos) << e;
}
