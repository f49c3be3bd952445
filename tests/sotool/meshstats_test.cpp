// sotool mesh-stats as a user runs it: real files read through the geometry library (OBJ, PLY,
// OFF written here through Assimp, the Open Inventor assets of shared/ through Coin3D), the
// real binary, its output and exit code.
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
    // Six quads with a normal each: the library reads 24 vertices (one per position and normal)
    // and 12 triangles, which close up once the 8 positions are joined.
    write("box.obj", test::boxObj);
    const auto result = run("box.obj");
    EXPECT_EQ(result.exit, 0) << result.out << result.err;
    EXPECT_EQ(result.err, "");
    EXPECT_NE(result.out.find("box.obj: 1 mesh, 8 vertices (24 as read, joined where they share a position), 12 "
                              "faces (12 triangles), 18 edges, 0 boundary loops\n"
                              "read with Assimp; one mesh per material\n"
                              "note: units: no units in the file: taken as millimetres, y up\n"),
              std::string::npos)
        << result.out;
    EXPECT_NE(result.out.find("mean degree k = 4.50, maximum degree 6\n"), std::string::npos) << result.out;
    // 8 positions (96 bytes), 9 offsets (36) and 36 neighbor indices (144), over 12 triangles.
    EXPECT_NE(result.out.find("compact star-vertex               276           23.00      19.00\n"),
              std::string::npos)
        << result.out;
    // Closed and all triangles: 96 bytes of positions, 8 + 36 + 36 four-byte indices.
    EXPECT_NE(result.out.find("small directed-edge               416           34.67      32.00\n"),
              std::string::npos)
        << result.out;
    EXPECT_NE(result.out.find("minimal star-vertex                 -               -      15.00  (vertex 1 has "
                              "degree 4 but vertex 0 has degree 6; "),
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
    EXPECT_EQ(json["reader"], "assimp");
    EXPECT_EQ(json["vertices"], 6);
    EXPECT_EQ(json["vertices_as_read"], 6);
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
    // Two quads, each two triangles as the library reads them: 9 edges, 7 of them on the boundary.
    EXPECT_NE(result.out.find("patch.off: 1 mesh, 6 vertices, 4 faces (4 triangles), 9 edges, 1 boundary loops\n"),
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
    EXPECT_NE(result.err.find("faces are the file's triangles and are numbered from 0, mesh after mesh"),
              std::string::npos)
        << result.err;
}

// The original somod's part geometry (tests/assets/inventor, from ../shared/assets), read by Coin3D
// as the geometry library reads every part's .iv file.
std::filesystem::path inventorAsset(const char* name)
{
    return test::sourceDir() / "tests" / "assets" / "inventor" / name;
}

TEST_F(MeshStatsCommand, ReadsOpenInventorFilesThroughTheGeometryLibrary)
{
    std::filesystem::copy_file(inventorAsset("luxo.iv"), folder / "luxo.iv");
    const auto result = run("luxo.iv --json");
    ASSERT_EQ(result.exit, 0) << result.out << result.err;
    const auto json = nlohmann::json::parse(result.out);
    EXPECT_EQ(json["reader"], "coin");
    // The library's 348 triangles over 440 vertices (a vertex per position and normal, as
    // tests/geometry/inventor_test.cpp counts them); 221 positions once joined.
    EXPECT_EQ(json["triangles"], 348);
    EXPECT_EQ(json["faces"], 348);
    EXPECT_EQ(json["vertices_as_read"], 440);
    EXPECT_EQ(json["vertices"], 221);
    EXPECT_EQ(json["edges"], 552);
    EXPECT_EQ(json["boundary_loops"], 3);
    EXPECT_EQ(json["max_degree"], 21);
    // The lamp's cone meets itself at its apex, which the library's own build per shape and
    // normal refuses; joined by position it is a manifold, and the library's note says so.
    bool coneNote = false;
    for (const auto& note : json["notes"])
        coneNote = coneNote || note.get<std::string>().starts_with("mesh 9 ('Cone') is drawn from its shared-vertex");
    EXPECT_TRUE(coneNote) << json["notes"];
}

TEST_F(MeshStatsCommand, NamesTheFacesOfAnInventorFileWhoseOrientationsDisagree)
{
    // One of the desk's face sets lists a shared edge in the same direction in two faces; the
    // library draws it (its vertices are apart by normal), mesh-stats joins them and says where.
    std::filesystem::copy_file(inventorAsset("desk.iv"), folder / "desk.iv");
    const auto result = run("desk.iv");
    EXPECT_EQ(result.exit, 1);
    EXPECT_EQ(result.out.find("desk.iv:1:1: error: the mesh is not an oriented manifold: faces 211 and 219 both run "
                              "along edge 133->143 in the same direction, so their orientations disagree"),
              0u)
        << result.out;
    EXPECT_NE(result.err.find("mesh after mesh (one per material)"), std::string::npos) << result.err;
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
    const auto garbage = run("garbage.obj");
    EXPECT_EQ(garbage.exit, 1);
    EXPECT_EQ(garbage.out, "garbage.obj:1:1: error: Assimp found no mesh in it (is it really a '.obj' file?)\n");
    // Where the reader knows the line, the diagnostic names it.
    write("badindex.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\nf 1 2 9\n");
    const auto badIndex = run("badindex.obj");
    EXPECT_EQ(badIndex.exit, 1);
    EXPECT_EQ(badIndex.out, "badindex.obj:5:1: error: the face refers to vertex 9, but 3 vertices are defined before it\n");
    write("notes.txt", "not geometry\n");
    const auto unsupported = run("notes.txt");
    EXPECT_EQ(unsupported.exit, 1);
    EXPECT_EQ(unsupported.out.find("notes.txt:1:1: error: no reader for '.txt' files"), 0u) << unsupported.out;
}

}  // namespace
}  // namespace somod
