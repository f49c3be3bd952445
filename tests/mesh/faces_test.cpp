// Faces found by traversal (the render procedure of thesis 3.4), the alternating marks that let it
// run again without unmarking, boundaries, and the render buffers built from it.
#include <gtest/gtest.h>

#include "meshtesting.h"
#include "somod/common/mesh/renderbuffers.h"

namespace somod::mesh {
namespace {

using test::Cycle;

template <typename Mesh>
bool anyMarked(const Mesh& mesh)
{
    for (std::uint32_t v = 0; v < mesh.vertexCount(); ++v)
        for (std::uint32_t r = 0; r < mesh.degree(v); ++r)
            if (mesh.marked({v, r}))
                return true;
    return false;
}

template <typename Mesh>
class FacesInEveryLayout : public testing::Test {};
using AllLayouts = testing::Types<GeneralStarMesh, UniformStarMesh, CompactStarMesh, MinimalStarMesh>;
TYPED_TEST_SUITE(FacesInEveryLayout, AllLayouts);

TYPED_TEST(FacesInEveryLayout, TheWalkFindsEveryFaceOfEveryTilingOnce)
{
    for (const auto tiling : {Tiling::Hexagons, Tiling::Quads, Tiling::ElongatedTriangles, Tiling::Triangles}) {
        SCOPED_TRACE("k = " + std::to_string(static_cast<int>(tiling)));
        const auto input = shuffledVertices(torus(tiling, 12, 10), 9);
        auto mesh = test::built<TypeParam>(input);
        EXPECT_EQ(test::walkedFaces(mesh), test::inputFaces(input));
    }
}

TYPED_TEST(FacesInEveryLayout, MarksAlternateSoThatAFinishedWalkLeavesNothingMarked)
{
    const auto input = torus(Tiling::Quads, 6, 4);
    auto mesh = test::built<TypeParam>(input);
    const auto phase = mesh.markPhase();
    const auto first = test::walkedFaces(mesh);
    // The finished walk marked every travel and flipped what a mark means instead of clearing.
    EXPECT_NE(mesh.markPhase(), phase);
    EXPECT_FALSE(anyMarked(mesh));
    EXPECT_EQ(test::walkedFaces(mesh), first);
    EXPECT_EQ(mesh.markPhase(), phase);
    EXPECT_EQ(test::walkedFaces(mesh), test::inputFaces(input));
}

TYPED_TEST(FacesInEveryLayout, AWalkLeftHalfWayClearsItsMarks)
{
    const auto input = torus(Tiling::Quads, 6, 4);
    auto mesh = test::built<TypeParam>(input);
    const auto phase = mesh.markPhase();
    {
        FaceWalk walk(mesh);
        ASSERT_TRUE(walk.next());
        ASSERT_TRUE(walk.next());
        EXPECT_TRUE(anyMarked(mesh));
    }
    EXPECT_FALSE(anyMarked(mesh));
    EXPECT_EQ(mesh.markPhase(), phase);
    EXPECT_EQ(test::walkedFaces(mesh), test::inputFaces(input));
}

TEST(Faces, TheWalkReachesEveryPartOfAMeshInPieces)
{
    auto input = torus(Tiling::Triangles, 6, 4);
    const auto other = grid(Tiling::Quads, 3, 3);
    const auto offset = static_cast<std::uint32_t>(input.vertexCount());
    for (const auto& p : other.positions())
        input.addVertex(p);
    input.addVertex(Eigen::Vector3f::Zero());  // a vertex of no face is allowed and skipped
    for (std::size_t f = 0; f < other.faceCount(); ++f) {
        std::vector<std::uint32_t> face(other.face(f).begin(), other.face(f).end());
        for (auto& v : face)
            v += offset;
        input.addFace(face);
    }
    auto mesh = test::built<GeneralStarMesh>(input);
    EXPECT_EQ(mesh.degree(mesh.vertexCount() - 1), 0u);
    EXPECT_EQ(test::walkedFaces(mesh), test::inputFaces(input));
}

TEST(Faces, AGridHasOneBoundaryRunningOppositeToItsFaces)
{
    const auto input = grid(Tiling::Quads, 4, 3);
    auto mesh = test::built<GeneralStarMesh>(input);
    const auto loops = boundaryLoops(mesh);
    ASSERT_EQ(loops.size(), 1u);
    // Vertex j * 4 + i; faces run counterclockwise, so the hole runs clockwise: up the left side.
    EXPECT_EQ(test::canonical(loops[0]), (Cycle{0, 4, 8, 9, 10, 11, 7, 3, 2, 1}));
    EXPECT_EQ(test::walkedFaces(mesh), test::inputFaces(input));
}

TEST(Faces, AGridWithACellLeftOutHasTwoBoundaries)
{
    const auto full = grid(Tiling::Quads, 4, 4);
    IndexedFaceSet input;
    for (const auto& p : full.positions())
        input.addVertex(p);
    for (std::size_t f = 0; f < full.faceCount(); ++f)
        if (f != 4)  // the middle cell, vertices 5, 6, 10, 9
            input.addFace(full.face(f));
    auto mesh = test::built<GeneralStarMesh>(input);
    auto loops = test::sortedCycles(boundaryLoops(mesh));
    ASSERT_EQ(loops.size(), 2u);
    EXPECT_EQ(loops[1], (Cycle{5, 6, 10, 9}));  // the hole runs the way the missing face ran
    EXPECT_EQ(loops[0].size(), 12u);
    EXPECT_EQ(test::eulerCharacteristic(mesh), 2);
}

TEST(Faces, RenderBuffersHoldPolygonsAndTheirFans)
{
    const auto input = torus(Tiling::Hexagons, 8, 4);
    auto mesh = test::built<GeneralStarMesh>(input);
    const auto buffers = renderBuffers(mesh);
    EXPECT_EQ(buffers.positions.size(), 3 * input.vertexCount());
    EXPECT_EQ(buffers.positions[3 * 5 + 1], input.positions()[5].y());
    ASSERT_EQ(buffers.polygonCount(), input.faceCount());
    EXPECT_EQ(buffers.triangles.size(), 3 * 4 * input.faceCount());  // a hexagon is four triangles
    std::vector<Cycle> polygons;
    for (std::size_t f = 0; f < buffers.polygonCount(); ++f) {
        const Cycle polygon(buffers.polygonIndices.begin() + buffers.polygonStarts[f],
                            buffers.polygonIndices.begin() + buffers.polygonStarts[f + 1]);
        EXPECT_EQ(polygon.size(), 6u);
        // Its fan: (p0, p1, p2), (p0, p2, p3), ...
        for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
            const auto at = 3 * (4 * f + i - 1);
            EXPECT_EQ(buffers.triangles[at], polygon[0]);
            EXPECT_EQ(buffers.triangles[at + 1], polygon[i]);
            EXPECT_EQ(buffers.triangles[at + 2], polygon[i + 1]);
        }
        polygons.push_back(polygon);
    }
    EXPECT_EQ(test::sortedCycles(polygons), test::inputFaces(input));
}

TEST(Faces, ConsecutiveFacesOfTheWalkMostlyShareAnEdge)
{
    // The walk goes from face to face across edges: the order suits strips and caches.
    const auto input = torus(Tiling::Triangles, 20, 20);
    auto mesh = test::built<GeneralStarMesh>(input);
    std::vector<Cycle> order;
    for (auto face : faces(mesh))
        order.push_back(faceVertices(face));
    std::size_t neighbors = 0;
    for (std::size_t i = 1; i < order.size(); ++i) {
        std::size_t shared = 0;
        for (const auto v : order[i])
            shared += static_cast<std::size_t>(std::count(order[i - 1].begin(), order[i - 1].end(), v));
        neighbors += shared >= 2 ? 1 : 0;
    }
    EXPECT_GT(neighbors, order.size() / 2);
}

}  // namespace
}  // namespace somod::mesh
