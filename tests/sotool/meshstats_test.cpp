// sotool mesh-stats as a user runs it: real files read with Assimp (OBJ, PLY, OFF written here,
// the Open Inventor assets of shared/), the real binary, its output and exit code.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "../geometry/geometryfiles.h"
#include "runsotool.h"

namespace somod {
namespace {

using test::Outcome;

class MeshStatsCommand : public test::TestFolder {
protected:
    Outcome run(const std::string& arguments) const { return test::runSotool(folder, "mesh-stats " + arguments); }
    void write(const std::string& name, const std::string& text) const { std::ofstream(folder / name) << text; }
};

TEST_F(MeshStatsCommand, PrintsCountsDegreeAndTheCostOfEveryStructureForAnObj)
{
    write("box.obj", test::boxObj);  // six quads with a normal each: 24 vertices at 8 positions
    const auto result = run("box.obj");
    EXPECT_EQ(result.exit, 0) << result.out << result.err;
    EXPECT_EQ(result.err, "");
    EXPECT_NE(result.out.find("box.obj: 1 mesh, 8 vertices (24 in the file, joined where they share a position), 6 "
                              "faces (12 triangles), 12 edges, 0 boundary loops\n"),
              std::string::npos)
        << result.out;
    EXPECT_NE(result.out.find("mean degree k = 3.00, maximum degree 3\n"), std::string::npos) << result.out;
    // 8 positions (96 bytes) and 24 neighbor indices (96 bytes), over 12 triangles.
    EXPECT_NE(result.out.find("minimal star-vertex               192           16.00      12.00\n"),
              std::string::npos)
        << result.out;
    EXPECT_NE(result.out.find("small directed-edge                 -               -      32.00  (face 0 has 4 "
                              "vertices; the directed-edge baseline takes closed triangle meshes only)\n"),
              std::string::npos)
        << result.out;
}

TEST_F(MeshStatsCommand, JsonForAClosedTriangleMeshInPly)
{
    // An octahedron: 6 vertices of degree 4, 8 triangles.
    write("octahedron.ply", R"(ply
format ascii 1.0
element vertex 6
property float x
property float y
property float z
element face 8
property list uchar int vertex_indices
end_header
1 0 0
-1 0 0
0 1 0
0 -1 0
0 0 1
0 0 -1
3 0 2 4
3 2 1 4
3 1 3 4
3 3 0 4
3 2 0 5
3 1 2 5
3 3 1 5
3 0 3 5
)");
    const auto result = run("octahedron.ply --json");
    ASSERT_EQ(result.exit, 0) << result.out << result.err;
    const auto json = nlohmann::json::parse(result.out);
    EXPECT_EQ(json["vertices"], 6);
    EXPECT_EQ(json["faces"], 8);
    EXPECT_EQ(json["edges"], 12);
    EXPECT_EQ(json["mean_degree"], 4.0);
    EXPECT_EQ(json["boundary_loops"], 0);
    std::map<std::string, nlohmann::json> byName;
    for (const auto& item : json["representations"])
        byName[item["name"]] = item;
    // 72 bytes of positions, 6 x 4 neighbor indices: 168 bytes, 21 per triangle; 6 + 2k = 14 in table 3.2.
    EXPECT_EQ(byName["minimal star-vertex"]["bytes"], 168);
    EXPECT_EQ(byName["minimal star-vertex"]["bytes_per_triangle"], 21.0);
    EXPECT_EQ(byName["minimal star-vertex"]["formula"], 14.0);
    // Closed and all triangles: the directed-edge baseline holds it (72 + 24 + 96 + 96 bytes).
    EXPECT_EQ(byName["small directed-edge"]["bytes"], 288);
}

TEST_F(MeshStatsCommand, CountsTheBoundaryOfAnOpenMeshInOff)
{
    write("patch.off", "OFF\n6 2 0\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n1 1 0\n2 1 0\n4 0 1 4 3\n4 1 2 5 4\n");
    const auto result = run("patch.off");
    ASSERT_EQ(result.exit, 0) << result.out << result.err;
    EXPECT_NE(result.out.find("patch.off: 1 mesh, 6 vertices, 2 faces (4 triangles), 7 edges, 1 boundary loops\n"),
              std::string::npos)
        << result.out;
    EXPECT_NE(result.out.find("uniform star-vertex                 -               -"), std::string::npos);
}

TEST_F(MeshStatsCommand, SaysWhyAMeshIsNotAManifold)
{
    write("bowtie.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0\nv -1 -1 0\nf 1 2 3\nf 1 4 5\n");
    const auto result = run("bowtie.obj");
    EXPECT_EQ(result.exit, 1);
    EXPECT_EQ(result.out,
              "bowtie.obj:1:1: error: the mesh is not an oriented manifold: the faces around vertex 0 form 2 "
              "separate fans (face 0; face 1); the faces at a manifold vertex form one fan, closed around it or "
              "open at a boundary\n");
    EXPECT_NE(result.err.find("numbered from 0 in the order Assimp reads them"), std::string::npos);
}

TEST_F(MeshStatsCommand, OpenInventorFilesAreNotReadByAssimp)
{
    // The original somod's part geometry (tests/assets/inventor, from ../shared/assets): Assimp 5.2 has no reader for it.
    std::filesystem::copy_file(test::sourceDir() / "tests" / "assets" / "inventor" / "desk.iv", folder / "desk.iv");
    const auto result = run("desk.iv");
    EXPECT_EQ(result.exit, 1);
    EXPECT_EQ(result.out, "desk.iv:1:1: error: Assimp 5.2 has no reader for '.iv' files (Open Inventor; convert the "
                          "file to OBJ, PLY, OFF, glTF or another format Assimp reads)\n");
}

TEST_F(MeshStatsCommand, RefusesCallsItCannotServe)
{
    EXPECT_EQ(run("").exit, 2);
    EXPECT_EQ(run("a.obj b.obj").exit, 2);
    EXPECT_EQ(run("a.obj --flat").exit, 2);
    const auto missing = run("missing.obj");
    EXPECT_EQ(missing.exit, 1);
    EXPECT_EQ(missing.out, "missing.obj:1:1: error: no such file\n");
    write("garbage.obj", "this is not a mesh\n\x01\x02");
    EXPECT_EQ(run("garbage.obj").exit, 1);
}

}  // namespace
}  // namespace somod
