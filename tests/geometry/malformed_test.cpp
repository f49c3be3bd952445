// Malformed geometry files: each gives the placeholder and one warning that says what is wrong
// and, where the reader knows, on which line.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "geometryfiles.h"
#include "somod/common/smartobject.h"
#include "somod/formats/geometry.h"
#include "testpaths.h"

namespace somod {
namespace {

class MalformedGeometry : public test::TestFolder {
protected:
    // The one warning that loading `name` holding `bytes` gives, as sotool would print it
    // (relative to the folder).
    std::string warning(const std::string& name, const std::string& bytes)
    {
        std::ofstream(folder / name, std::ios::binary) << bytes;
        std::vector<Diagnostic> diagnostics;
        const auto geometry = library.load(folder / name, diagnostics);
        EXPECT_TRUE(geometry->placeholder) << name;
        EXPECT_EQ(diagnostics.size(), 1u) << name;
        if (diagnostics.empty())
            return "";
        EXPECT_EQ(diagnostics[0].severity, Severity::Warning);
        auto text = diagnostics[0].toString();
        const auto prefix = folder.string() + "/";
        if (text.starts_with(prefix))
            text.erase(0, prefix.size());
        return text;
    }
    std::string garbage(std::size_t size, unsigned seed) const
    {
        std::mt19937 random(seed);
        std::string bytes(size, '\0');
        for (auto& byte : bytes)
            byte = static_cast<char>(random() & 0xff);
        return bytes;
    }
    GeometryLibrary library;
};

TEST_F(MalformedGeometry, TruncatedObjNamesTheLineOfTheCutFace)
{
    EXPECT_EQ(warning("cut.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4"),
              "cut.obj:6:1: warning: cannot read the geometry: a face needs at least three vertices, this one has 2 (the "
              "file ends there: is it cut short?); a placeholder box stands in for it");
}

TEST_F(MalformedGeometry, ObjFaceBeyondItsVertices)
{
    EXPECT_EQ(warning("far.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"),
              "far.obj:4:1: warning: cannot read the geometry: the face refers to vertex 9, but 3 vertices are defined "
              "before it; a placeholder box stands in for it");
}

TEST_F(MalformedGeometry, BinaryGarbageAsObj)
{
    EXPECT_EQ(warning("noise.obj", garbage(3000, 1)),
              "noise.obj:1:1: warning: cannot read the geometry: Assimp found no mesh in it (is it really a '.obj' "
              "file?); a placeholder box stands in for it");
}

TEST_F(MalformedGeometry, BinaryGarbageAsGltfAndStl)
{
    EXPECT_EQ(warning("noise.gltf", garbage(3000, 2)),
              "noise.gltf:1:1: warning: cannot read the geometry: its contents are not a '.gltf' file that Assimp "
              "recognises; a placeholder box stands in for it");
    EXPECT_EQ(warning("noise.stl", garbage(3000, 3)),
              "noise.stl:1:1: warning: cannot read the geometry: Assimp: Failed to determine STL storage representation "
              "for noise.stl.; a placeholder box stands in for it");
}

TEST_F(MalformedGeometry, EmptyGltf)
{
    EXPECT_EQ(warning("empty.gltf", ""),
              "empty.gltf:1:1: warning: cannot read the geometry: the file is empty; a placeholder box stands in for it");
    EXPECT_EQ(warning("braces.gltf", "{}"),
              "braces.gltf:1:1: warning: cannot read the geometry: its contents are not a '.gltf' file that Assimp "
              "recognises; a placeholder box stands in for it");
}

TEST_F(MalformedGeometry, GltfWithAMeshButNoTriangles)
{
    // A valid file whose only primitive is points.
    std::string gltf = test::tetrahedronGltf();
    gltf.replace(gltf.find(R"("indices": 1,)"), 13, R"("mode": 0,)");
    EXPECT_EQ(warning("points.gltf", gltf),
              "points.gltf:1:1: warning: cannot read the geometry: it holds no surface: only points and lines, which bound "
              "none; a placeholder box stands in for it");
}

// Assimp 5.2 would never return on this one (fuzz_geometry found it).
TEST_F(MalformedGeometry, PlyHeaderWithoutEnd)
{
    EXPECT_EQ(warning("open.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_head0 0\n1 0 2\n"),
              "open.ply:1:1: warning: cannot read the geometry: the PLY header has no 'end_header' line (in its first 64 "
              "KiB); a placeholder box stands in for it");
}

// The magic in another case is Assimp's PLY too, and hung the same way (fuzz_geometry found
// "pLy" in CI).
TEST_F(MalformedGeometry, PlyHeaderWithoutEndInCapitals)
{
    EXPECT_EQ(warning("open.ply", "PLY\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"),
              "open.ply:1:1: warning: cannot read the geometry: the PLY header has no 'end_header' line (in its first 64 "
              "KiB); a placeholder box stands in for it");
    EXPECT_EQ(warning("open.ply", "pLy\nformat ascii 1.0\nelement vertex 3\nproperty fltax3 0 1 2\n"),
              "open.ply:1:1: warning: cannot read the geometry: the PLY header has no 'end_header' line (in its first 64 "
              "KiB); a placeholder box stands in for it");
}

// Assimp's PLY reader makes an empty face of this, on which Debian's Assimp would abort the
// program in its triangulation (fuzz_geometry found it).
TEST_F(MalformedGeometry, PlyFaceListBeyondItsHeader)
{
    EXPECT_EQ(warning("faces.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                   "propert fyloat z\nelement face 2\nproperty list uchar int vertex_indices\n"
                                   "end_header\n0 0 0\n1 0 2\n0 1 0\n3 0 1 2\n"),
              "faces.ply:1:1: warning: cannot read the geometry: face 1 of mesh 0 has no vertices (the reader met "
              "something it could not make sense of); a placeholder box stands in for it");
}

TEST_F(MalformedGeometry, BadInventorNodeNamesItsLine)
{
    EXPECT_EQ(warning("bad.iv", "#Inventor V2.1 ascii\nSeparator {\n  Cube { width 2 }\n  Foo { }\n}\n"),
              "bad.iv:4:1: warning: cannot read the geometry: Coin: Node type 'Foo' not recognized.; a placeholder box "
              "stands in for it");
}

TEST_F(MalformedGeometry, TruncatedInventor)
{
    EXPECT_EQ(warning("cut.iv", "#Inventor V2.1 ascii\nSeparator {\n  Cube { width 2\n"),
              "cut.iv:4:1: warning: cannot read the geometry: Coin: Expected '}'; got EOF for Cube; a placeholder box "
              "stands in for it");
}

TEST_F(MalformedGeometry, InventorWithoutHeaderOrAsGarbage)
{
    const std::string expected = ":1:1: warning: cannot read the geometry: not an Open Inventor file: the first line must "
                                 "be a header such as '#Inventor V2.1 ascii'; a placeholder box stands in for it";
    EXPECT_EQ(warning("plain.iv", "Separator { Cube { } }\n"), "plain.iv" + expected);
    EXPECT_EQ(warning("noise.iv", garbage(2000, 4)), "noise.iv" + expected);
}

TEST_F(MalformedGeometry, InventorWithNoShape)
{
    EXPECT_EQ(warning("lines.iv", "#Inventor V2.1 ascii\nSeparator { Coordinate3 { point [0 0 0, 1 0 0] } LineSet { } }\n"),
              "lines.iv:1:1: warning: cannot read the geometry: it holds no surface (no shape with faces); a placeholder "
              "box stands in for it");
}

// Reported at the part that names the file, with the geometry file's line inside the message.
TEST_F(MalformedGeometry, AtThePartTheGeometryLineIsInTheMessage)
{
    std::ofstream(folder / "bad.iv") << "#Inventor V2.1 ascii\nSeparator {\n  Foo { }\n}\n";
    Part part{.name = "door", .file = "bad.iv"};
    part.fileLocation = {7, 9};
    std::vector<Diagnostic> diagnostics;
    library.loadPart(part, folder / "desk.so", diagnostics);
    ASSERT_EQ(diagnostics.size(), 1u);
    EXPECT_EQ(diagnostics[0].toString(), (folder / "desk.so").string() +
                                             ":7:9: warning: the geometry file 'bad.iv' of part 'door' cannot be read "
                                             "(bad.iv:3: Coin: Node type 'Foo' not recognized.); a placeholder box stands "
                                             "in for it");
}

TEST_F(MalformedGeometry, AFolderInsteadOfAFile)
{
    std::filesystem::create_directories(folder / "dir.obj");
    std::vector<Diagnostic> diagnostics;
    EXPECT_TRUE(library.load(folder / "dir.obj", diagnostics)->placeholder);
    ASSERT_EQ(diagnostics.size(), 1u);
    EXPECT_EQ(diagnostics[0].message, "the geometry file is a folder, not a file; a placeholder box stands in for it");
}

}  // namespace
}  // namespace somod
