// The identities of the travel operators (thesis 3.4) on every travel of random meshes, in every
// layout: nxt goes around faces, rot around vertices, sym = nxt.rot is an involution, and the
// inverses undo them.
#include <gtest/gtest.h>

#include "meshtesting.h"
#include "somod/common/mesh/baselines.h"
#include "somod/common/mesh/travel.h"

namespace somod::mesh {
namespace {

// Checks every identity at every travel; returns how many travels it checked.
template <typename Mesh>
std::size_t checkIdentities(Mesh& mesh, const IndexedFaceSet& input)
{
    std::size_t checked = 0;
    std::vector<std::size_t> faceSizes;
    for (std::size_t f = 0; f < input.faceCount(); ++f)
        faceSizes.push_back(input.face(f).size());
    for (std::uint32_t v = 0; v < mesh.vertexCount(); ++v) {
        if (mesh.degree(v) == 0)
            continue;
        const auto first = travelAt(mesh, v);
        auto t = first;
        for (std::uint32_t r = 0; r < mesh.degree(v); ++r, t = t.rot()) {
            SCOPED_TRACE("vertex " + std::to_string(v) + ", travel " + std::to_string(r));
            EXPECT_EQ(t.vertex(), v);
            EXPECT_TRUE(r == 0 || !(t == first)) << "rot came back before degree(v) steps";
            if constexpr (requires { mesh.star(v); }) {
                EXPECT_EQ(mesh.star(v).size(), mesh.degree(v));
                EXPECT_EQ(mesh.star(v)[r], t.target());
            }
            // sym, the same edge from the other end.
            EXPECT_EQ(t.sym().sym(), t);
            EXPECT_EQ(t.sym(), t.nxt().rot());
            EXPECT_EQ(t.sym().vertex(), t.target());
            EXPECT_EQ(t.sym().target(), t.vertex());
            EXPECT_EQ(t.symInv(), t.sym());
            EXPECT_EQ(t.nxt().vertex(), t.target());
            // The inverses, as the mesh computes them and as the thesis defines them.
            EXPECT_EQ(t.rot().rotInv(), t);
            EXPECT_EQ(t.rotInv().rot(), t);
            EXPECT_EQ(t.rotInv(), t.sym().nxt());
            EXPECT_EQ(t.nxt().nxtInv(), t);
            EXPECT_EQ(t.nxtInv().nxt(), t);
            EXPECT_EQ(t.nxtInv(), t.rot().sym());
            // nxt comes back around a face of the input (or a boundary loop) and stays on it.
            std::size_t steps = 0;
            auto around = t;
            do {
                EXPECT_EQ(around.onBoundary(), t.onBoundary());
                around = around.nxt();
                ++steps;
            } while (!(around == t) && steps <= mesh.travelCount());
            EXPECT_EQ(around, t);
            if (!t.onBoundary()) {
                EXPECT_NE(std::find(faceSizes.begin(), faceSizes.end(), steps), faceSizes.end());
            }
            ++checked;
        }
        EXPECT_EQ(t, first) << "rot did not come back after degree(v) steps at vertex " << v;
        if constexpr (requires { mesh.star(v); }) {
            std::vector<std::uint32_t> walked;
            for (auto around = first; walked.size() < mesh.degree(v); around = around.rot())
                walked.push_back(around.target());
            std::vector<std::uint32_t> ranged;
            for (const auto w : mesh.star(v))
                ranged.push_back(w);
            EXPECT_EQ(ranged, walked);
        }
    }
    EXPECT_EQ(checked, mesh.travelCount());
    return checked;
}

template <typename Mesh>
class TravelIdentities : public testing::Test {};
using AnyDegreeLayouts = testing::Types<GeneralStarMesh, CompactStarMesh>;
TYPED_TEST_SUITE(TravelIdentities, AnyDegreeLayouts);

TYPED_TEST(TravelIdentities, HoldOnRandomClosedMeshesOfTrianglesQuadsAndHexagons)
{
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const auto input = shuffledVertices(test::randomCells(6 + 2 * static_cast<std::uint32_t>(seed), 8, true, seed), seed);
        auto mesh = test::built<TypeParam>(input);
        EXPECT_GT(checkIdentities(mesh, input), 0u);
        EXPECT_TRUE(mesh.holes().empty());
        EXPECT_EQ(test::eulerCharacteristic(mesh), 0);  // a torus
    }
}

TYPED_TEST(TravelIdentities, HoldOnRandomOpenMeshesWithHoles)
{
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const auto input = shuffledVertices(test::randomCells(12, 9, false, seed, 0.3), seed * 7);
        auto mesh = test::built<TypeParam>(input);
        checkIdentities(mesh, input);
        EXPECT_GE(mesh.holes().size(), 2u) << "the outer boundary and at least one hole";
        EXPECT_EQ(test::eulerCharacteristic(mesh), 2);  // a disk with holes, the holes counted as faces
    }
}

TYPED_TEST(TravelIdentities, HoldOnAGenusTwoSurface)
{
    const auto input = test::doubleTorus();
    auto mesh = test::built<TypeParam>(input);
    checkIdentities(mesh, input);
    EXPECT_EQ(test::eulerCharacteristic(mesh), -2);
}

template <typename Mesh>
class UniformTravelIdentities : public testing::Test {};
using AllLayouts = testing::Types<GeneralStarMesh, UniformStarMesh, CompactStarMesh, MinimalStarMesh>;
TYPED_TEST_SUITE(UniformTravelIdentities, AllLayouts);

TYPED_TEST(UniformTravelIdentities, HoldOnEveryRegularTorusInShuffledOrder)
{
    for (const auto tiling : {Tiling::Hexagons, Tiling::Quads, Tiling::ElongatedTriangles, Tiling::Triangles}) {
        SCOPED_TRACE("k = " + std::to_string(static_cast<int>(tiling)));
        const auto input = shuffledVertices(torus(tiling, 10, 8), 42);
        auto mesh = test::built<TypeParam>(input);
        checkIdentities(mesh, input);
        for (std::uint32_t v = 0; v < mesh.vertexCount(); ++v)
            ASSERT_EQ(mesh.degree(v), static_cast<std::uint32_t>(tiling));
    }
}

TEST(TravelIdentities, HoldOnTheDirectedEdgeBaseline)
{
    const auto input = shuffledVertices(torus(Tiling::Triangles, 12, 10), 3);
    auto built = DirectedEdgeMesh::build(input);
    ASSERT_TRUE(built.ok()) << built.errorText();
    checkIdentities(*built.mesh, input);
    EXPECT_EQ(built.mesh->degree(0), 6u);
}

// The compact layouts search for what the others store: every operator must agree.
TEST(TravelIdentities, EveryLayoutAnswersTheSame)
{
    const auto input = shuffledVertices(torus(Tiling::ElongatedTriangles, 8, 6), 5);
    auto general = test::built<GeneralStarMesh>(input);
    auto uniform = test::built<UniformStarMesh>(input);
    auto compact = test::built<CompactStarMesh>(input);
    auto minimal = test::built<MinimalStarMesh>(input);
    for (std::uint32_t v = 0; v < general.vertexCount(); ++v)
        for (std::uint32_t r = 0; r < general.degree(v); ++r) {
            const StarDart d{v, r};
            for (const auto& other : {uniform.nxt(d), compact.nxt(d), minimal.nxt(d)})
                EXPECT_EQ(other, general.nxt(d));
            for (const auto& other : {uniform.sym(d), compact.sym(d), minimal.sym(d)})
                EXPECT_EQ(other, general.sym(d));
        }
}

}  // namespace
}  // namespace somod::mesh
