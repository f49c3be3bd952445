// GeometryLibrary: one read per file, shared by every part that names it; placeholders with a
// warning where the designer can fix it.
#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include "geometryfiles.h"
#include "somod/common/smartobject.h"
#include "somod/formats/geometry.h"
#include "testpaths.h"

namespace somod {
namespace {

class GeometryLibraryTest : public test::TestFolder {
protected:
    void write(const std::string& name, const std::string& bytes) const
    {
        std::ofstream(folder / name, std::ios::binary) << bytes;
    }
    GeometryLibrary library;
    std::vector<Diagnostic> diagnostics;
};

TEST_F(GeometryLibraryTest, SameFileGivesTheSamePointer)
{
    write("box.obj", test::boxObj);
    const auto first = library.load(folder / "box.obj", diagnostics);
    const auto second = library.load(folder / "box.obj", diagnostics);
    const auto spelledOtherwise = library.load(folder / "." / ".." / folder.filename() / "box.obj", diagnostics);
    EXPECT_EQ(first.get(), second.get());
    EXPECT_EQ(first.get(), spelledOtherwise.get());
    EXPECT_EQ(library.size(), 1u);
    EXPECT_TRUE(diagnostics.empty()) << testing::PrintToString(test::toStrings(diagnostics));
    EXPECT_FALSE(first->placeholder);
    EXPECT_EQ(first->file, std::filesystem::canonical(folder / "box.obj"));
}

TEST_F(GeometryLibraryTest, PartsNamingOneFileShareIt)
{
    // The lift's two buttons name one file.
    write("button.obj", test::boxObj);
    write("lift.so", "");
    Part button1{.name = "button1", .file = "button.obj"};
    Part button2{.name = "button2", .file = "button.obj"};
    const auto a = library.loadPart(button1, folder / "lift.so", diagnostics);
    const auto b = library.loadPart(button2, folder / "lift.so", diagnostics);
    EXPECT_EQ(a.get(), b.get());
    EXPECT_TRUE(diagnostics.empty());
}

TEST_F(GeometryLibraryTest, AChangedFileIsReadAgain)
{
    write("t.gltf", test::tetrahedronGltf());
    const auto before = library.load(folder / "t.gltf", diagnostics);
    write("t.gltf", test::tetrahedronGltf(R"(, "translation": [1, 0, 0], "scale": [1, 1, 2])"));
    // A later modification time, whatever the file system's resolution.
    std::filesystem::last_write_time(folder / "t.gltf",
                                     std::filesystem::last_write_time(folder / "t.gltf") + std::chrono::seconds(2));
    const auto after = library.load(folder / "t.gltf", diagnostics);
    EXPECT_NE(before.get(), after.get());
    EXPECT_FLOAT_EQ(after->bounds.max().z(), 2000.0f);
    EXPECT_EQ(library.size(), 1u);
}

TEST_F(GeometryLibraryTest, MissingFileGivesThePlaceholderAndAWarningAtThePart)
{
    write("desk.so", "");
    Part part{.name = "drawer1", .file = "desk_drawer1.obj"};
    part.fileLocation = {12, 17};
    const auto geometry = library.loadPart(part, folder / "desk.so", diagnostics);
    EXPECT_TRUE(geometry->placeholder);
    EXPECT_EQ(geometry.get(), placeholderGeometry().get());
    EXPECT_EQ(geometry->triangleCount(), 12u);
    EXPECT_FLOAT_EQ(geometry->bounds.sizes().x(), placeholderBoxSize);
    EXPECT_TRUE(geometry->bounds.center().isZero());
    ASSERT_EQ(diagnostics.size(), 1u);
    EXPECT_EQ(diagnostics[0].toString(), (folder / "desk.so").string() +
                                             ":12:17: warning: the geometry file 'desk_drawer1.obj' of part 'drawer1' "
                                             "does not exist; a placeholder box stands in for it");
}

TEST_F(GeometryLibraryTest, EveryLoadOfAMissingFileWarns)
{
    library.load(folder / "gone.obj", diagnostics);
    library.load(folder / "gone.obj", diagnostics);
    ASSERT_EQ(diagnostics.size(), 2u);
    EXPECT_EQ(diagnostics[0].toString(), (folder / "gone.obj").string() +
                                             ":1:1: warning: the geometry file does not exist; a placeholder box stands "
                                             "in for it");
}

TEST_F(GeometryLibraryTest, AFileThatAppearsLaterIsRead)
{
    EXPECT_TRUE(library.load(folder / "late.obj", diagnostics)->placeholder);
    write("late.obj", test::boxObj);
    EXPECT_FALSE(library.load(folder / "late.obj", diagnostics)->placeholder);
}

TEST_F(GeometryLibraryTest, PartWithoutAFileWarns)
{
    Part part{.name = "ghost"};
    part.location = {3, 1};
    const auto geometry = library.loadPart(part, folder / "x.so", diagnostics);
    EXPECT_TRUE(geometry->placeholder);
    ASSERT_EQ(diagnostics.size(), 1u);
    EXPECT_EQ(diagnostics[0].message, "part 'ghost' has no geometry file; a placeholder box stands in for it");
}

TEST_F(GeometryLibraryTest, UnknownExtensionSaysNoReader)
{
    write("part.xyz123", "whatever");
    const auto geometry = library.load(folder / "part.xyz123", diagnostics);
    EXPECT_TRUE(geometry->placeholder);
    ASSERT_EQ(diagnostics.size(), 1u);
    EXPECT_NE(diagnostics[0].message.find("no reader for '.xyz123' files"), std::string::npos) << diagnostics[0].message;
}

TEST_F(GeometryLibraryTest, ClearForgetsEveryFile)
{
    write("box.obj", test::boxObj);
    const auto first = library.load(folder / "box.obj", diagnostics);
    library.clear();
    EXPECT_EQ(library.size(), 0u);
    const auto again = library.load(folder / "box.obj", diagnostics);
    EXPECT_NE(first.get(), again.get());
}

TEST_F(GeometryLibraryTest, ConcurrentLoadsShareOneRead)
{
    write("box.obj", test::boxObj);
    std::vector<std::shared_ptr<const Geometry>> results(4);
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < results.size(); ++i)
        threads.emplace_back([&, i] {
            std::vector<Diagnostic> own;
            results[i] = library.load(folder / "box.obj", own);
        });
    for (auto& thread : threads)
        thread.join();
    for (const auto& result : results)
        EXPECT_EQ(result.get(), results[0].get());
}

TEST(GeometryExtensions, ListsAssimpsFormatsAndInventor)
{
    const auto extensions = supportedGeometryExtensions();
    for (const char* extension : {".obj", ".gltf", ".glb", ".fbx", ".dae", ".stl", ".ply", ".3ds", ".x3d", ".off", ".iv"})
        EXPECT_NE(std::find(extensions.begin(), extensions.end(), extension), extensions.end()) << extension;
    EXPECT_TRUE(isGeometryFileSupported("a/B.OBJ"));
    EXPECT_TRUE(isGeometryFileSupported("desk_main.iv"));
    EXPECT_FALSE(isGeometryFileSupported("notes.txt"));
    EXPECT_FALSE(isGeometryFileSupported("noextension"));
}

}  // namespace
}  // namespace somod
