// Geometry files of several formats, written here and read through Assimp: counts, bounds,
// units and axes, materials, and the star-vertex path with its fallback.
#include <gtest/gtest.h>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <fstream>

#include "geometryfiles.h"
#include "somod/formats/geometryreader.h"
#include "somod/formats/geometryunits.h"
#include "testpaths.h"

namespace somod {
namespace {

class GeometryImport : public test::TestFolder {
protected:
    GeometryReadResult read(const std::string& name, const std::string& bytes) const
    {
        std::ofstream(folder / name, std::ios::binary) << bytes;
        return readGeometryFile(folder / name);
    }
};

void expectBounds(const Geometry& geometry, const Eigen::Vector3f& min, const Eigen::Vector3f& max, float tolerance = 1e-3f)
{
    EXPECT_TRUE(geometry.bounds.min().isApprox(min, tolerance) || (geometry.bounds.min() - min).norm() < tolerance)
        << "min " << geometry.bounds.min().transpose() << " expected " << min.transpose();
    EXPECT_TRUE(geometry.bounds.max().isApprox(max, tolerance) || (geometry.bounds.max() - max).norm() < tolerance)
        << "max " << geometry.bounds.max().transpose() << " expected " << max.transpose();
}

TEST_F(GeometryImport, ObjBoxHasItsCountsAndBoundsInMillimetres)
{
    const auto result = read("box.obj", test::boxObj);
    ASSERT_TRUE(result.ok()) << result.problem;
    const Geometry& geometry = *result.geometry;
    EXPECT_FALSE(geometry.placeholder);
    EXPECT_EQ(geometry.reader, "assimp");
    ASSERT_EQ(geometry.meshes.size(), 1u);
    const auto& mesh = geometry.meshes[0];
    EXPECT_TRUE(mesh.starVertex);
    EXPECT_EQ(mesh.vertexCount(), 24u);   // 8 corners, each in three faces with their own normal
    EXPECT_EQ(mesh.triangleCount(), 12u);
    EXPECT_EQ(mesh.buffers.polygonCount(), 12u);
    EXPECT_EQ(mesh.normals.size(), mesh.buffers.positions.size());
    expectBounds(geometry, {0, 0, 0}, {100, 200, 300});
    EXPECT_TRUE(mesh.transform.isIdentity());
    ASSERT_FALSE(geometry.notes.empty());
    EXPECT_EQ(geometry.notes[0], "units: no units in the file: taken as millimetres, y up");
}

// Every triangle of a closed box faces out: its normal agrees with the vertex normals.
TEST_F(GeometryImport, TrianglesAreCounterclockwiseSeenFromOutside)
{
    const auto result = read("box.obj", test::boxObj);
    ASSERT_TRUE(result.ok());
    const auto& mesh = result.geometry->meshes.at(0);
    const auto& p = mesh.buffers.positions;
    const auto at = [&](std::uint32_t v) { return Eigen::Vector3f(p[3 * v], p[3 * v + 1], p[3 * v + 2]); };
    for (std::size_t t = 0; t < mesh.buffers.triangles.size(); t += 3) {
        const auto a = mesh.buffers.triangles[t], b = mesh.buffers.triangles[t + 1], c = mesh.buffers.triangles[t + 2];
        const Eigen::Vector3f face = (at(b) - at(a)).cross(at(c) - at(a));
        const Eigen::Vector3f normal(mesh.normals[3 * a], mesh.normals[3 * a + 1], mesh.normals[3 * a + 2]);
        EXPECT_GT(face.dot(normal), 0.0f) << "triangle " << t / 3;
    }
}

TEST_F(GeometryImport, GltfIsMetresAndBecomesMillimetres)
{
    const auto result = read("tet.gltf", test::tetrahedronGltf());
    ASSERT_TRUE(result.ok()) << result.problem;
    const Geometry& geometry = *result.geometry;
    EXPECT_EQ(geometry.vertexCount(), 4u);
    EXPECT_EQ(geometry.triangleCount(), 4u);
    expectBounds(geometry, {0, 0, 0}, {1000, 1000, 1000});
    EXPECT_TRUE(geometry.meshes.at(0).starVertex);  // closed and oriented
    EXPECT_EQ(geometry.notes.at(0), "units: metres, y up");
}

TEST_F(GeometryImport, GltfNodeTransformsAreAppliedInMillimetres)
{
    const auto result = read("tet.gltf", test::tetrahedronGltf(R"(, "translation": [2, 0, -1], "scale": [0.5, 0.5, 0.5])"));
    ASSERT_TRUE(result.ok()) << result.problem;
    expectBounds(*result.geometry, {2000, 0, -1000}, {2500, 500, -500});
}

TEST_F(GeometryImport, GltfMaterialGivesColourAndOpacity)
{
    const auto result = read("tet.gltf", test::tetrahedronGltf());
    ASSERT_TRUE(result.ok());
    const auto& material = result.geometry->meshes.at(0).material;
    EXPECT_NEAR(material.diffuse.x(), 0.9f, 1e-4f);
    EXPECT_NEAR(material.diffuse.y(), 0.1f, 1e-4f);
    EXPECT_NEAR(material.opacity, 0.5f, 1e-4f);
    EXPECT_EQ(material.name, "red");
}

TEST_F(GeometryImport, GlbReadsLikeGltf)
{
    const auto result = read("tet.glb", test::tetrahedronGlb(R"(, "translation": [0, 1, 0])"));
    ASSERT_TRUE(result.ok()) << result.problem;
    EXPECT_EQ(result.geometry->triangleCount(), 4u);
    expectBounds(*result.geometry, {0, 1000, 0}, {1000, 2000, 1000});
}

TEST_F(GeometryImport, ColladaUnitAndZUpBecomeMillimetresYUp)
{
    // Centimetres, z up: the file's (0, 0, 1) is 10 mm up, its (0, 1, 0) 10 mm towards -z.
    const auto result = read("tet.dae", test::tetrahedronCollada(0.01, "Z_UP"));
    ASSERT_TRUE(result.ok()) << result.problem;
    EXPECT_EQ(result.geometry->triangleCount(), 4u);
    expectBounds(*result.geometry, {0, 0, -10}, {10, 10, 0});
}

TEST_F(GeometryImport, ColladaInMetresWithYUp)
{
    const auto result = read("tet.dae", test::tetrahedronCollada(1.0, "Y_UP"));
    ASSERT_TRUE(result.ok()) << result.problem;
    expectBounds(*result.geometry, {0, 0, 0}, {1000, 1000, 1000});
}

TEST_F(GeometryImport, StlPlyAndOffAreReadAsMillimetres)
{
    const std::string stl = "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 10 0 0\n"
                            "   vertex 0 20 0\n  endloop\n endfacet\nendsolid t\n";
    const std::string ply = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                            "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
                            "0 0 0\n30 0 0\n30 0 40\n0 0 40\n3 0 1 2\n3 0 2 3\n";
    const std::string off = "OFF\n4 1 0\n0 0 0\n5 0 0\n5 5 0\n0 5 0\n4 0 1 2 3\n";
    const auto s = read("t.stl", stl), p = read("t.ply", ply), o = read("t.off", off);
    ASSERT_TRUE(s.ok()) << s.problem;
    ASSERT_TRUE(p.ok()) << p.problem;
    ASSERT_TRUE(o.ok()) << o.problem;
    EXPECT_EQ(s.geometry->triangleCount(), 1u);
    expectBounds(*s.geometry, {0, 0, 0}, {10, 20, 0});
    EXPECT_EQ(p.geometry->triangleCount(), 2u);
    EXPECT_EQ(p.geometry->vertexCount(), 4u);
    expectBounds(*p.geometry, {0, 0, 0}, {30, 0, 40});
    EXPECT_EQ(o.geometry->triangleCount(), 2u);  // the quad, triangulated
    expectBounds(*o.geometry, {0, 0, 0}, {5, 5, 0});
}

// Three triangles on one edge (one normal for all, so that their corners are joined): no
// manifold, so the triangles are drawn as the file has them.
TEST_F(GeometryImport, NonManifoldMeshFallsBackToSharedVertexTrianglesWithANote)
{
    const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nvn 0 0 1\n"
                            "f 1//1 2//1 3//1\nf 2//1 1//1 4//1\nf 1//1 2//1 5//1\n";
    const auto result = read("fin.obj", obj);
    ASSERT_TRUE(result.ok()) << result.problem;
    const auto& mesh = result.geometry->meshes.at(0);
    EXPECT_FALSE(mesh.starVertex);
    EXPECT_EQ(mesh.triangleCount(), 3u);
    EXPECT_EQ(mesh.buffers.polygonCount(), 3u);
    bool noted = false;
    for (const auto& note : result.geometry->notes)
        noted = noted || note.find("is drawn from its shared-vertex triangles: it is not an oriented manifold (edge") !=
                             std::string::npos;
    EXPECT_TRUE(noted) << testing::PrintToString(result.geometry->notes);
}

TEST_F(GeometryImport, PointsAndLinesAloneAreNoSurface)
{
    const auto result = read("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\n");
    EXPECT_FALSE(result.ok());
    EXPECT_TRUE(result.geometry->placeholder);
    EXPECT_EQ(result.problem, "it holds no surface: only points and lines, which bound none");
}

TEST_F(GeometryImport, BytesInMemoryReadLikeAFile)
{
    const auto result = readGeometryBytes(test::boxObj, ".OBJ");
    ASSERT_TRUE(result.ok()) << result.problem;
    EXPECT_EQ(result.geometry->triangleCount(), 12u);
    EXPECT_TRUE(readGeometryBytes(test::boxObj, "obj").ok());  // the dot may be left out
}

// A real FBX file: Assimp's own exporter writes the tetrahedron as ASCII FBX (centimetres, y up),
// then the test changes its GlobalSettings to inches with z up, as 3ds Max writes them.
TEST_F(GeometryImport, FbxUnitScaleFactorAndAxesAreApplied)
{
    std::ofstream(folder / "tet.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile((folder / "tet.obj").string(), 0);
    ASSERT_NE(scene, nullptr);
    Assimp::Exporter exporter;
    ASSERT_EQ(exporter.Export(scene, "fbxa", (folder / "tet.fbx").string()), AI_SUCCESS) << exporter.GetErrorString();
    auto fbx = test::readText(folder / "tet.fbx");

    const auto asWritten = readGeometryFile(folder / "tet.fbx");
    ASSERT_TRUE(asWritten.ok()) << asWritten.problem;
    expectBounds(*asWritten.geometry, {0, 0, 0}, {10, 10, 10});  // 1 cm
    EXPECT_EQ(asWritten.geometry->notes.at(0), "units: FBX: 1.000000 cm per unit, up +y, front +z, right +x");

    const auto set = [&](const std::string& name, const std::string& type, const std::string& value) {
        const std::string key = "P: \"" + name + "\", \"" + type + "\"";
        const auto at = fbx.find(key);
        ASSERT_NE(at, std::string::npos) << name;
        const auto end = fbx.find('\n', at);
        fbx.replace(at, end - at, key + (type == "int" ? ", \"Integer\", \"\", " : ", \"Number\", \"\", ") + value);
    };
    set("UnitScaleFactor", "double", "2.54");
    set("UpAxis", "int", "2");
    set("FrontAxis", "int", "1");
    set("FrontAxisSign", "int", "-1");
    std::ofstream(folder / "max.fbx") << fbx;
    const auto zUp = readGeometryFile(folder / "max.fbx");
    ASSERT_TRUE(zUp.ok()) << zUp.problem;
    // The file's (0, 0, 1) is 25.4 mm up; its (0, 1, 0) lies 25.4 mm behind (front is -y).
    expectBounds(*zUp.geometry, {0, 0, -25.4f}, {25.4f, 25.4f, 0});
    EXPECT_TRUE(zUp.geometry->meshes.at(0).starVertex);  // a rotation: the winding stays outward
}

// X3D and 3DS files as Assimp's exporters write the tetrahedron: X3D is metres, 3DS has no units.
TEST_F(GeometryImport, X3dIsMetresAnd3dsIsRead)
{
    std::ofstream(folder / "tet.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile((folder / "tet.obj").string(), 0);
    ASSERT_NE(scene, nullptr);
    Assimp::Exporter exporter;
    ASSERT_EQ(exporter.Export(scene, "x3d", (folder / "tet.x3d").string()), AI_SUCCESS) << exporter.GetErrorString();
    ASSERT_EQ(exporter.Export(scene, "3ds", (folder / "tet.3ds").string()), AI_SUCCESS) << exporter.GetErrorString();
    const auto x3d = readGeometryFile(folder / "tet.x3d");
    ASSERT_TRUE(x3d.ok()) << x3d.problem;
    EXPECT_EQ(x3d.geometry->triangleCount(), 4u);
    expectBounds(*x3d.geometry, {0, 0, 0}, {1000, 1000, 1000});
    const auto max = readGeometryFile(folder / "tet.3ds");
    ASSERT_TRUE(max.ok()) << max.problem;
    EXPECT_EQ(max.geometry->triangleCount(), 4u);
    EXPECT_EQ(max.geometry->vertexCount(), 4u);
    EXPECT_FLOAT_EQ(max.geometry->bounds.sizes().maxCoeff(), 1.0f);  // millimetres as they are
}

TEST(GeometryFrame, FbxCountsCentimetresTimesUnitScaleFactor)
{
    EXPECT_FLOAT_EQ(geometryFrame(".fbx").millimetresPerUnit, 10.0f);
    EXPECT_FLOAT_EQ(geometryFrame(".fbx", 2.54).millimetresPerUnit, 25.4f);  // inches
    EXPECT_FLOAT_EQ(geometryFrame(".fbx", 100.0).millimetresPerUnit, 1000.0f);  // metres
    EXPECT_FLOAT_EQ(geometryFrame(".fbx", -1.0).millimetresPerUnit, 10.0f);     // unusable: centimetres
}

TEST(GeometryFrame, FbxZUpBecomesYUp)
{
    // 3ds Max: z up, front -y, right x.
    const auto frame = geometryFrame(".fbx", 1.0, FbxAxes{2, 1, 1, -1, 0, 1});
    const Eigen::Vector3f up = frame.axes * Eigen::Vector3f(0, 0, 1);
    const Eigen::Vector3f front = frame.axes * Eigen::Vector3f(0, -1, 0);
    EXPECT_TRUE(up.isApprox(Eigen::Vector3f::UnitY()));
    EXPECT_TRUE(front.isApprox(Eigen::Vector3f::UnitZ()));
    EXPECT_FALSE(frame.mirrors());
    EXPECT_EQ(frame.rule, "FBX: 1.000000 cm per unit, up +z, front -y, right +x");
    // Millimetres and axes together: a point 1 unit up is 10 mm up.
    const Eigen::Vector4f point = frame.matrix() * Eigen::Vector4f(0, 0, 1, 1);
    EXPECT_TRUE(point.head<3>().isApprox(Eigen::Vector3f(0, 10, 0)));
}

TEST(GeometryFrame, FbxMirroredAxesAreAReflection)
{
    const auto frame = geometryFrame(".fbx", 1.0, FbxAxes{1, 1, 2, -1, 0, 1});
    EXPECT_TRUE(frame.mirrors());
}

TEST(GeometryFrame, FbxUnusableAxesAreIgnored)
{
    const auto frame = geometryFrame(".fbx", 1.0, FbxAxes{1, 1, 1, 1, 0, 1});
    EXPECT_TRUE(frame.axes.isIdentity());
    EXPECT_NE(frame.rule.find("unusable"), std::string::npos);
}

TEST(GeometryFrame, GltfAndX3dAreMetresOthersMillimetres)
{
    EXPECT_FLOAT_EQ(geometryFrame(".gltf").millimetresPerUnit, 1000.0f);
    EXPECT_FLOAT_EQ(geometryFrame(".glb").millimetresPerUnit, 1000.0f);
    EXPECT_FLOAT_EQ(geometryFrame(".x3d").millimetresPerUnit, 1000.0f);
    EXPECT_FLOAT_EQ(geometryFrame(".obj").millimetresPerUnit, 1.0f);
    EXPECT_FLOAT_EQ(geometryFrame(".stl").millimetresPerUnit, 1.0f);
}

}  // namespace
}  // namespace somod
