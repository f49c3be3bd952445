// Open Inventor files made by others (the Inventor Mentor's desk and lamp, tests/assets/inventor), read
// through Coin: counts and bounds.
#include <gtest/gtest.h>

#include "somod/formats/geometryreader.h"
#include "testpaths.h"

namespace somod {
namespace {

std::filesystem::path asset(const std::string& name) { return test::sourceDir() / "tests" / "assets" / "inventor" / name; }

// Numbers as Coin tessellates the files (cubes as 6 quads with a normal each, cylinders and
// cones at the files' Complexity), with corners of one position and normal joined.
TEST(InventorAssets, DeskHasItsShapesCountsAndBounds)
{
    const auto result = readGeometryFile(asset("desk.iv"));
    ASSERT_TRUE(result.ok()) << result.problem;
    const Geometry& desk = *result.geometry;
    EXPECT_EQ(desk.reader, "coin");
    EXPECT_FALSE(desk.placeholder);
    EXPECT_EQ(desk.triangleCount(), 744u);
    EXPECT_EQ(desk.vertexCount(), 1312u);
    EXPECT_NEAR(desk.bounds.min().x(), -52.6867f, 1e-3f);
    EXPECT_NEAR(desk.bounds.max().x(), 52.6867f, 1e-3f);
    EXPECT_NEAR(desk.bounds.min().y(), -20.6443f, 1e-3f);
    EXPECT_NEAR(desk.bounds.max().y(), 24.0785f, 1e-3f);
    EXPECT_NEAR(desk.bounds.min().z(), -50.0295f, 1e-3f);
    EXPECT_NEAR(desk.bounds.max().z(), 55.036f, 1e-3f);
    for (const auto& mesh : desk.meshes)
        EXPECT_EQ(mesh.normals.size(), mesh.buffers.positions.size());
}

TEST(InventorAssets, LuxoHasItsShapesCountsAndBounds)
{
    const auto result = readGeometryFile(asset("luxo.iv"));
    ASSERT_TRUE(result.ok()) << result.problem;
    const Geometry& luxo = *result.geometry;
    EXPECT_EQ(luxo.triangleCount(), 348u);
    EXPECT_EQ(luxo.vertexCount(), 440u);
    EXPECT_NEAR(luxo.bounds.min().x(), -0.6f, 1e-3f);
    EXPECT_NEAR(luxo.bounds.max().x(), 4.02705f, 1e-3f);
    EXPECT_NEAR(luxo.bounds.min().y(), -0.24f, 1e-3f);
    EXPECT_NEAR(luxo.bounds.max().y(), 4.22171f, 1e-3f);
    EXPECT_NEAR(luxo.bounds.max().z(), 0.719162f, 1e-3f);
}

// The lamp's cone meets itself at its apex in separate fans: that mesh is drawn from its
// triangles, and a note says so; the others go through the star-vertex mesh.
TEST(InventorAssets, ShapesTheBuilderRefusesAreNotedAndStillDrawn)
{
    const auto result = readGeometryFile(asset("luxo.iv"));
    ASSERT_TRUE(result.ok());
    std::size_t fallbacks = 0;
    for (const auto& note : result.geometry->notes)
        fallbacks += note.find("drawn from its shared-vertex triangles") != std::string::npos;
    EXPECT_GE(fallbacks, 1u) << testing::PrintToString(result.geometry->notes);
    EXPECT_GT(result.geometry->triangleCount(), 0u);
}

TEST(InventorFiles, CubeWithMaterialAndTransform)
{
    const auto result = readGeometryBytes(R"(#Inventor V2.1 ascii
Separator {
  Material { diffuseColor 0.2 0.4 0.6 transparency 0.25 }
  Translation { translation 10 20 30 }
  Cube { width 2 height 4 depth 6 }
})",
                                          ".iv");
    ASSERT_TRUE(result.ok()) << result.problem;
    const Geometry& cube = *result.geometry;
    ASSERT_EQ(cube.meshes.size(), 1u);
    EXPECT_TRUE(cube.meshes[0].starVertex);
    EXPECT_EQ(cube.vertexCount(), 24u);
    EXPECT_EQ(cube.triangleCount(), 12u);
    EXPECT_TRUE(cube.bounds.min().isApprox(Eigen::Vector3f(9, 18, 27)));
    EXPECT_TRUE(cube.bounds.max().isApprox(Eigen::Vector3f(11, 22, 33)));
    EXPECT_TRUE(cube.meshes[0].material.diffuse.isApprox(Eigen::Vector3f(0.2f, 0.4f, 0.6f)));
    EXPECT_FLOAT_EQ(cube.meshes[0].material.opacity, 0.75f);
}

TEST(InventorFiles, ClockwiseFaceSetIsTurnedToFaceItsNormals)
{
    const auto result = readGeometryBytes(R"(#Inventor V2.1 ascii
Separator {
  ShapeHints { vertexOrdering CLOCKWISE }
  Coordinate3 { point [ 0 0 0, 0 1 0, 1 1 0, 1 0 0 ] }
  FaceSet { numVertices [ 4 ] }
})",
                                          ".iv");
    ASSERT_TRUE(result.ok()) << result.problem;
    const auto& mesh = result.geometry->meshes.at(0);
    ASSERT_EQ(mesh.triangleCount(), 2u);
    const auto& p = mesh.buffers.positions;
    const auto at = [&](std::uint32_t v) { return Eigen::Vector3f(p[3 * v], p[3 * v + 1], p[3 * v + 2]); };
    const auto& t = mesh.buffers.triangles;
    const Eigen::Vector3f face = (at(t[1]) - at(t[0])).cross(at(t[2]) - at(t[0]));
    const Eigen::Vector3f normal(mesh.normals[3 * t[0]], mesh.normals[3 * t[0] + 1], mesh.normals[3 * t[0] + 2]);
    EXPECT_GT(face.dot(normal), 0.0f);
}

// Without Units nodes an Inventor file is in millimetres; with them, in what they say.
TEST(InventorFiles, UnitsNodesAreHonoured)
{
    const auto plain = readGeometryBytes("#Inventor V2.1 ascii\nSeparator { Cube { } }\n", ".iv");
    const auto millimetres = readGeometryBytes("#Inventor V2.1 ascii\nSeparator { Units { units MILLIMETERS } Cube { } }\n", ".iv");
    const auto metres = readGeometryBytes("#Inventor V2.1 ascii\nSeparator { Units { units METERS } Cube { } }\n", ".iv");
    ASSERT_TRUE(plain.ok() && millimetres.ok() && metres.ok());
    EXPECT_FLOAT_EQ(plain.geometry->bounds.sizes().x(), 2.0f);  // a default Cube is 2 wide
    EXPECT_NEAR(millimetres.geometry->bounds.sizes().x(), 2.0f, 1e-4f);
    EXPECT_NEAR(metres.geometry->bounds.sizes().x(), 2000.0f, 1e-2f);
    EXPECT_EQ(metres.geometry->notes.at(0), "units: Open Inventor with Units nodes, relative to metres");
}

}  // namespace
}  // namespace somod
