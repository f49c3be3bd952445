// What each layout costs (thesis table 3.2), measured from the arrays as allocated, against the
// thesis' formulas; and the statistics sotool mesh-stats prints.
#include <gtest/gtest.h>

#include "meshtesting.h"
#include "somod/common/mesh/baselines.h"
#include "somod/common/mesh/meshstats.h"

namespace somod::mesh {
namespace {

double perTriangle(std::size_t bytes, std::size_t vertices)
{
    return static_cast<double>(bytes) / (2.0 * static_cast<double>(vertices));  // a torus has 2n triangles
}

TEST(Layouts, EachStoresExactlyItsArraysOnEveryTorus)
{
    for (const auto tiling : {Tiling::Hexagons, Tiling::Quads, Tiling::ElongatedTriangles, Tiling::Triangles}) {
        const std::size_t k = static_cast<std::size_t>(tiling);
        SCOPED_TRACE("k = " + std::to_string(k));
        const auto input = torus(tiling, 20, 10);
        const std::size_t n = input.vertexCount();
        // 12 bytes of position per vertex, 4 per neighbor index, 4 per nxt index, 4 per offset.
        EXPECT_EQ(test::built<GeneralStarMesh>(input).memoryBytes(), 12 * n + 4 * (n + 1) + 8 * k * n);
        EXPECT_EQ(test::built<UniformStarMesh>(input).memoryBytes(), 12 * n + 8 * k * n);
        EXPECT_EQ(test::built<CompactStarMesh>(input).memoryBytes(), 12 * n + 4 * (n + 1) + 4 * k * n);
        EXPECT_EQ(test::built<MinimalStarMesh>(input).memoryBytes(), 12 * n + 4 * k * n);
    }
}

TEST(Layouts, MeasuredBytesPerTriangleAreAtOrBelowTheThesisFormulas)
{
    for (const auto tiling : {Tiling::Hexagons, Tiling::Quads, Tiling::ElongatedTriangles, Tiling::Triangles}) {
        const double k = static_cast<double>(tiling);
        SCOPED_TRACE("k = " + std::to_string(k));
        const auto input = torus(tiling, 40, 20);
        const auto n = input.vertexCount();
        // The thesis counts a 4-byte degree and a 4-byte pointer per vertex; an offset does both.
        EXPECT_LE(perTriangle(test::built<GeneralStarMesh>(input).memoryBytes(), n), 10 + 4 * k);
        EXPECT_LE(perTriangle(test::built<UniformStarMesh>(input).memoryBytes(), n), 6 + 4 * k);
        EXPECT_LE(perTriangle(test::built<CompactStarMesh>(input).memoryBytes(), n), 10 + 2 * k);
        EXPECT_LE(perTriangle(test::built<MinimalStarMesh>(input).memoryBytes(), n), 6 + 2 * k);
    }
}

TEST(Layouts, TheBaselinesCostWhatTable32Says)
{
    const auto input = torus(Tiling::Triangles, 30, 20);
    const auto n = input.vertexCount();
    EXPECT_EQ(perTriangle(SharedVertexMesh(input, SharedVertexMesh::Form::General).memoryBytes(), n), 22.0);
    EXPECT_EQ(perTriangle(SharedVertexMesh(input, SharedVertexMesh::Form::Triangles).memoryBytes(), n), 18.0);
    const auto directed = DirectedEdgeMesh::build(input);
    ASSERT_TRUE(directed.ok());
    EXPECT_EQ(perTriangle(directed.mesh->memoryBytes(), n), 32.0);
}

TEST(Layouts, HolesCostOneTravelEach)
{
    const auto input = grid(Tiling::Quads, 5, 5);
    auto mesh = test::built<GeneralStarMesh>(input);
    std::size_t slots = 0;
    for (std::uint32_t v = 0; v < mesh.vertexCount(); ++v)
        slots += mesh.degree(v);
    EXPECT_EQ(mesh.memoryBytes(), 12 * 25 + 4 * 26 + 8 * slots + sizeof(StarDart));
}

TEST(MeshStats, CountsACubeAndPricesEveryRepresentation)
{
    IndexedFaceSet cube;
    for (int v = 0; v < 8; ++v)
        cube.addVertex(Eigen::Vector3f(static_cast<float>(v & 1), static_cast<float>((v >> 1) & 1),
                                       static_cast<float>((v >> 2) & 1)));
    for (const auto& face : {test::Cycle{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2},
                             {1, 3, 7, 5}})
        cube.addFace(face);
    const auto result = measureMesh(cube);
    ASSERT_TRUE(result.ok()) << result.errorText();
    const auto& stats = *result.mesh;
    EXPECT_EQ(stats.vertices, 8u);
    EXPECT_EQ(stats.faces, 6u);
    EXPECT_EQ(stats.triangles, 12u);
    EXPECT_EQ(stats.edges, 12u);
    EXPECT_EQ(stats.boundaryLoops, 0u);
    EXPECT_EQ(stats.meanDegree, 3.0);
    EXPECT_EQ(stats.maxDegree, 3u);
    ASSERT_EQ(stats.layouts.size(), 7u);
    const auto find = [&](const std::string& name) {
        for (const auto& layout : stats.layouts)
            if (layout.name == name)
                return layout;
        ADD_FAILURE() << name;
        return LayoutCost{};
    };
    // 8 positions (96 bytes) and 8 x 3 neighbor indices (96 bytes): 16 bytes per triangle.
    EXPECT_EQ(find("minimal star-vertex").bytes, 192u);
    EXPECT_EQ(*stats.bytesPerTriangle(find("minimal star-vertex")), 16.0);
    EXPECT_EQ(find("minimal star-vertex").formula, 12.0);
    EXPECT_EQ(find("star-vertex").bytes, 96u + 36u + 192u);
    EXPECT_EQ(find("star-vertex").formula, 22.0);
    EXPECT_FALSE(find("small directed-edge").bytes);
    EXPECT_EQ(find("small directed-edge").whyNot,
              "face 0 has 4 vertices; the directed-edge baseline takes closed triangle meshes only");
    EXPECT_EQ(find("general shared-vertex").bytes, 96u + 4u * 30u);
}

TEST(MeshStats, AMeshThatIsNotAManifoldHasNoStatistics)
{
    IndexedFaceSet input;
    for (int v = 0; v < 5; ++v)
        input.addVertex(Eigen::Vector3f::Zero());
    input.addFace({0, 1, 2});
    input.addFace({0, 3, 4});
    const auto result = measureMesh(input);
    EXPECT_FALSE(result.ok());
    EXPECT_EQ(result.errors.front().problem, MeshProblem::NonManifoldVertex);
}

}  // namespace
}  // namespace somod::mesh
