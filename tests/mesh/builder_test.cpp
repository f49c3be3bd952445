// Building from an indexed face set: what it accepts, and for what it refuses, a diagnostic that
// names the faces, the edge or the vertex at fault.
#include <gtest/gtest.h>

#include "meshtesting.h"
#include "somod/common/mesh/baselines.h"

namespace somod::mesh {
namespace {

IndexedFaceSet withVertices(std::uint32_t count, std::initializer_list<std::initializer_list<std::uint32_t>> faces)
{
    IndexedFaceSet input;
    for (std::uint32_t v = 0; v < count; ++v)
        input.addVertex(Eigen::Vector3f(static_cast<float>(v), 0, 0));
    for (const auto& face : faces)
        input.addFace(face);
    return input;
}

MeshError onlyError(const IndexedFaceSet& input)
{
    const auto result = GeneralStarMesh::build(input);
    EXPECT_FALSE(result.ok());
    EXPECT_EQ(result.errorCount, 1u) << result.errorText();
    return result.errors.empty() ? MeshError{} : result.errors.front();
}

TEST(Builder, AnEdgeOfThreeFacesIsNotManifold)
{
    const auto error = onlyError(withVertices(5, {{0, 1, 2}, {1, 0, 3}, {0, 4, 1}}));
    EXPECT_EQ(error.problem, MeshProblem::NonManifoldEdge);
    EXPECT_EQ(error.message, "edge 0-1 is shared by 3 faces (0, 1 and 2); a manifold edge borders at most two faces");
    EXPECT_EQ(error.vertex, 0u);
    EXPECT_EQ(error.otherVertex, 1u);
    EXPECT_EQ(error.faces, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(Builder, TwoFacesRunningAlongAnEdgeTheSameWayDisagreeInOrientation)
{
    const auto error = onlyError(withVertices(4, {{0, 1, 2}, {3, 0, 1}}));
    EXPECT_EQ(error.problem, MeshProblem::InconsistentOrientation);
    EXPECT_EQ(error.message,
              "faces 0 and 1 both run along edge 0->1 in the same direction, so their orientations disagree: "
              "neighboring faces must list their common edge in opposite directions (reverse the vertex order of "
              "one of them)");
    EXPECT_EQ(error.face, 0u);
    EXPECT_EQ(error.faces, (std::vector<std::uint32_t>{0, 1}));
}

TEST(Builder, AMoebiusStripCannotBeOriented)
{
    // Four quads around a loop whose last one joins the first with a half twist.
    const auto result = GeneralStarMesh::build(
        withVertices(8, {{0, 1, 3, 2}, {2, 3, 5, 4}, {4, 5, 7, 6}, {6, 7, 0, 1}}));
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.errors.front().problem, MeshProblem::InconsistentOrientation);
    EXPECT_EQ(result.errors.front().faces, (std::vector<std::uint32_t>{0, 3}));
    EXPECT_NE(result.errors.front().message.find("edge 0->1"), std::string::npos);
}

TEST(Builder, TwoFansMeetingAtAVertexAreNotManifold)
{
    const auto error = onlyError(withVertices(5, {{0, 1, 2}, {0, 3, 4}}));
    EXPECT_EQ(error.problem, MeshProblem::NonManifoldVertex);
    EXPECT_EQ(error.message,
              "the faces around vertex 0 form 2 separate fans (face 0; face 1); the faces at a manifold vertex form "
              "one fan, closed around it or open at a boundary");
    EXPECT_EQ(error.vertex, 0u);
}

TEST(Builder, TwoClosedSurfacesTouchingAtOneVertexAreNotManifold)
{
    // Two tetrahedra sharing vertex 0: around it, two closed fans of three faces each.
    const auto result = GeneralStarMesh::build(withVertices(
        7, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 5, 4}, {0, 4, 6}, {0, 6, 5}, {4, 5, 6}}));
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.errorCount, 1u);
    EXPECT_EQ(result.errors.front().message,
              "the faces around vertex 0 form 2 separate fans (faces 0, 1 and 2; faces 4, 5 and 6); the faces at a "
              "manifold vertex form one fan, closed around it or open at a boundary");
}

TEST(Builder, AFaceReferringToAMissingVertexIsRefused)
{
    const auto error = onlyError(withVertices(4, {{0, 1, 2}, {2, 1, 7}}));
    EXPECT_EQ(error.problem, MeshProblem::IndexOutOfRange);
    EXPECT_EQ(error.message, "face 1 refers to vertex 7, but there are only 4 vertices (0 to 3)");
    EXPECT_EQ(error.face, 1u);
    EXPECT_EQ(error.vertex, 7u);
}

TEST(Builder, DegenerateFacesAreRefused)
{
    auto error = onlyError(withVertices(4, {{0, 1, 2}, {2, 1, 1}}));
    EXPECT_EQ(error.problem, MeshProblem::RepeatedVertex);
    EXPECT_EQ(error.message, "face 1 passes through vertex 1 more than once; a face must visit each of its vertices once");
    error = onlyError(withVertices(4, {{0, 1}}));
    EXPECT_EQ(error.problem, MeshProblem::TooFewVertices);
    EXPECT_EQ(error.message, "face 0 has only 2 vertices; a face needs at least 3");
}

TEST(Builder, ManyProblemsAreListedUpToALimitAndCounted)
{
    IndexedFaceSet input = withVertices(3, {});
    for (int i = 0; i < 30; ++i)
        input.addFace({0, 1, 9});
    const auto result = GeneralStarMesh::build(input);
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.errors.size(), BuildResult<GeneralStarMesh>::maxErrors);
    EXPECT_EQ(result.errorCount, 30u);
    EXPECT_TRUE(result.errorText().ends_with("face 19 refers to vertex 9, but there are only 3 vertices (0 to 2)\n"
                                             "... and 10 more problems\n"))
        << result.errorText();
}

TEST(Builder, UniformLayoutsNeedOneDegreeEverywhere)
{
    const auto input = grid(Tiling::Quads, 3, 3);  // corners of degree 2, the middle of degree 4
    ASSERT_TRUE(GeneralStarMesh::build(input).ok());
    ASSERT_TRUE(CompactStarMesh::build(input).ok());
    for (const auto& result : {UniformStarMesh::build(input).errors, MinimalStarMesh::build(input).errors}) {
        ASSERT_FALSE(result.empty());
        EXPECT_EQ(result.front().problem, MeshProblem::NotUniform);
        EXPECT_EQ(result.front().message, "vertex 1 has degree 3 but vertex 0 has degree 2; the uniform and minimal "
                                          "layouts need every vertex to have the same degree");
    }
}

TEST(Builder, TheDirectedEdgeBaselineTakesClosedTriangleMeshesOnly)
{
    auto result = DirectedEdgeMesh::build(torus(Tiling::Quads, 4, 4));
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.errors.front().message,
              "face 0 has 4 vertices; the directed-edge baseline takes closed triangle meshes only");
    result = DirectedEdgeMesh::build(grid(Tiling::Triangles, 3, 3));
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.errors.front().problem, MeshProblem::NotClosedTriangles);
    EXPECT_TRUE(result.errors.front().message.ends_with("; the directed-edge baseline takes closed triangle meshes only"));
}

TEST(Builder, AcceptsPolygonsOfManySidesAndVerticesOfHighDegree)
{
    // A fan of 100 triangles around vertex 0 (closed into a cone with a 100-gon base).
    IndexedFaceSet input = withVertices(101, {});
    std::vector<std::uint32_t> base;
    for (std::uint32_t i = 0; i < 100; ++i) {
        input.addFace({0, 1 + i, 1 + (i + 1) % 100});
        base.push_back(100 - i);
    }
    input.addFace(base);
    auto mesh = test::built<GeneralStarMesh>(input);
    EXPECT_EQ(mesh.degree(0), 100u);
    EXPECT_EQ(mesh.degree(1), 3u);
    EXPECT_TRUE(mesh.holes().empty());
    EXPECT_EQ(test::walkedFaces(mesh), test::inputFaces(input));
    auto compact = test::built<CompactStarMesh>(input);
    EXPECT_EQ(test::walkedFaces(compact), test::inputFaces(input));
}

}  // namespace
}  // namespace somod::mesh
