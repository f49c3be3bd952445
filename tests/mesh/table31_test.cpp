// The mesh of thesis figure 3.2, encoded exactly as table 3.1 lists it, and the travel results the
// text gives for it (3.3 and 3.4).
#include <gtest/gtest.h>

#include "meshtesting.h"
#include "somod/common/mesh/faces.h"
#include "somod/common/mesh/starvertex.h"
#include "somod/common/mesh/travel.h"

namespace somod::mesh {
namespace {

using test::Cycle;

// Table 3.1: for each vertex its pairs (neighbor, nxt), neighbors counterclockwise.
const NeighborLists table31 = {
    {{1, 3}, {2, 2}, {5, 1}, {4, 2}},  // v0
    {{0, 3}, {4, 1}, {3, 1}, {2, 0}},  // v1
    {{0, 0}, {1, 2}, {3, 0}},          // v2
    {{1, 1}, {2, 1}},                  // v3
    {{0, 2}, {5, 0}, {1, 0}},          // v4
    {{0, 1}, {4, 0}},                  // v5
};

// "the boundary {v0, v2, v3, v1, v4, v5} is considered to be a face": the face of Travel(v0, 1).
const StarDart boundaryTravel{0, 1};

template <typename Mesh>
Mesh tableMesh()
{
    auto topology = starTopologyFromLists(table31, std::span(&boundaryTravel, 1));
    EXPECT_TRUE(topology.ok()) << topology.errorText();
    auto mesh = Mesh::fromTopology(*topology.mesh, std::vector<Eigen::Vector3f>(6, Eigen::Vector3f::Zero()));
    EXPECT_TRUE(mesh.ok()) << mesh.errorText();
    return std::move(*mesh.mesh);
}

template <typename Mesh>
class Table31 : public testing::Test {};
using NonUniformLayouts = testing::Types<GeneralStarMesh, CompactStarMesh>;
TYPED_TEST_SUITE(Table31, NonUniformLayouts);

TYPED_TEST(Table31, TravelResultsAreThoseOfTheText)
{
    auto mesh = tableMesh<TypeParam>();
    using T = Travel<TypeParam>;
    // 3.4: "Travel(v0,0).nxt() == Travel(v1,3), and Travel(v0,0).rot == Travel(v0,1)".
    EXPECT_EQ(T(mesh, {0, 0}).nxt(), T(mesh, {1, 3}));
    EXPECT_EQ(T(mesh, {0, 0}).rot(), T(mesh, {0, 1}));
    // 3.3: the face {v0, v1, v2} is traversed by the pairs (1,3), (2,0), (0,0), back to the start.
    const T start(mesh, {0, 0});
    EXPECT_EQ(start.nxt().dart(), (StarDart{1, 3}));
    EXPECT_EQ(start.nxt().nxt().dart(), (StarDart{2, 0}));
    EXPECT_EQ(start.nxt().nxt().nxt(), start);
    EXPECT_EQ(faceVertices(start), (Cycle{0, 1, 2}));
    // 3.3: "vertex v0 has ... the ordered list of neighbors of v0, that is: {v1, v2, v5, v4}".
    Cycle star;
    for (auto t = start; star.size() < mesh.degree(0); t = t.rot())
        star.push_back(t.target());
    EXPECT_EQ(star, (Cycle{1, 2, 5, 4}));
    EXPECT_EQ(start.rot().rot().rot().rot(), start);
    // The boundary is a face, traversed clockwise.
    EXPECT_EQ(faceVertices(T(mesh, boundaryTravel)), (Cycle{0, 2, 3, 1, 4, 5}));
    EXPECT_TRUE(T(mesh, boundaryTravel).onBoundary());
    EXPECT_FALSE(start.onBoundary());
}

TYPED_TEST(Table31, TheRenderProcedureFindsTheFourFacesAndNotTheBoundary)
{
    auto mesh = tableMesh<TypeParam>();
    EXPECT_EQ(test::walkedFaces(mesh), test::sortedCycles({{0, 1, 2}, {0, 5, 4}, {0, 4, 1}, {1, 3, 2}}));
    ASSERT_EQ(boundaryLoops(mesh).size(), 1u);
    EXPECT_EQ(boundaryLoops(mesh)[0], (Cycle{0, 2, 3, 1, 4, 5}));
    // V - E + F = 2 with the boundary counted as a face (3.3, Euler's formula).
    EXPECT_EQ(test::eulerCharacteristic(mesh), 2);
}

TEST(Table31, BuildingFromTheFourFacesGivesTheTableUpToWhereEachListStarts)
{
    IndexedFaceSet input;
    for (int i = 0; i < 6; ++i)
        input.addVertex(Eigen::Vector3f::Zero());
    for (const auto& face : {Cycle{0, 1, 2}, Cycle{0, 5, 4}, Cycle{0, 4, 1}, Cycle{1, 3, 2}})
        input.addFace(face);
    auto built = test::built<GeneralStarMesh>(input);
    auto table = tableMesh<GeneralStarMesh>();
    for (std::uint32_t v = 0; v < 6; ++v) {
        ASSERT_EQ(built.degree(v), table31[v].size()) << "vertex " << v;
        // The built list is the table's, rotated: find where the table's first neighbor went.
        std::uint32_t shift = 0;
        while (Travel<GeneralStarMesh>(built, {v, shift}).target() != table31[v][0].first)
            ++shift;
        for (std::uint32_t r = 0; r < built.degree(v); ++r) {
            const Travel<GeneralStarMesh> ours(built, {v, (r + shift) % built.degree(v)});
            const Travel<GeneralStarMesh> theirs(table, {v, r});
            EXPECT_EQ(ours.target(), theirs.target()) << "vertex " << v << " pair " << r;
            EXPECT_EQ(ours.nxt().target(), theirs.nxt().target()) << "vertex " << v << " pair " << r;
            EXPECT_EQ(ours.onBoundary(), theirs.onBoundary()) << "vertex " << v << " pair " << r;
        }
    }
}

TEST(Table31, ANxtIndexThatDoesNotLeadBackIsRejected)
{
    auto broken = table31;
    broken[0][0].second = 2;  // (1,2): at v1 the pair after index 2 is (2,0), which points to v2, not v0
    const auto result = starTopologyFromLists(broken, {});
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.errors.front().problem, MeshProblem::InconsistentNeighbors);
    EXPECT_EQ(result.errors.front().message,
              "vertex 0, pair 0 (1,2) does not lead back along its edge: at vertex 1 the pair after index 2 (index "
              "3) points to vertex 2, not to vertex 0 with the nxt index that returns to pair 0");
    broken = table31;
    broken[3][1] = {7, 0};
    EXPECT_EQ(starTopologyFromLists(broken, {}).errors.front().message, "vertex 3, pair 1 (7,0): there is no vertex 7");
}

}  // namespace
}  // namespace somod::mesh
