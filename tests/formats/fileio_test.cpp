#include <gtest/gtest.h>

#include <fstream>

#include "somod/formats/fileio.h"
#include "testpaths.h"

namespace somod {
namespace {

class FileIo : public test::TestFolder {
protected:
    std::size_t entries() const
    {
        return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(folder), {}));
    }
};

TEST_F(FileIo, AtomicWriteReplacesTheFileAndLeavesNothingBehind)
{
    const auto path = folder / "door.so";
    std::string error;
    ASSERT_TRUE(writeFileAtomically(path, "first", error)) << error;
    ASSERT_TRUE(writeFileAtomically(path, "second", error)) << error;
    EXPECT_EQ(test::readText(path), "second");
    EXPECT_EQ(entries(), 1u);
}

TEST_F(FileIo, AtomicWriteIntoAMissingFolderFailsAndSaysWhy)
{
    std::string error;
    EXPECT_FALSE(writeFileAtomically(folder / "no" / "door.so", "x", error));
    EXPECT_NE(error.find("No such file or directory"), std::string::npos) << error;
}

TEST_F(FileIo, ReadingSaysWhatWentWrong)
{
    std::string bytes;
    std::string error;
    EXPECT_FALSE(readFile(folder / "missing.so", bytes, error));
    EXPECT_EQ(error, "cannot open: No such file or directory");
    EXPECT_FALSE(readFile(folder, bytes, error));
    EXPECT_EQ(error, "cannot read: it is a folder");
}

TEST_F(FileIo, SmartObjectsGoThroughTheFormatOfTheirExtension)
{
    const auto desk = test::readObject(test::templatePath("desk"));
    EXPECT_TRUE(writeSmartObject(desk, folder / "desk.SO").empty());
    const auto back = readSmartObject(folder / "desk.SO");
    ASSERT_TRUE(back.ok());
    EXPECT_TRUE(*back.object == desk);

    const auto unknown = readSmartObject(folder / "desk.txt");
    ASSERT_EQ(unknown.diagnostics.size(), 1u);
    EXPECT_EQ(unknown.diagnostics[0].toString(),
              (folder / "desk.txt").string() + ":1:1: error: unknown file type; somod reads .so, .json");
    const auto written = writeSmartObject(desk, folder / "desk.txt");
    ASSERT_EQ(written.size(), 1u);
    EXPECT_EQ(written[0].message, "unknown file type; somod writes .so, .json");
    EXPECT_FALSE(std::filesystem::exists(folder / "desk.txt"));
}

TEST_F(FileIo, AFailedWriteLeavesTheOldFile)
{
    const auto path = folder / "bad.so";
    std::ofstream(path) << "old";
    SmartObject bad;
    bad.variables = {{.name = "has space"}};
    const auto diagnostics = writeSmartObject(bad, path);
    ASSERT_FALSE(diagnostics.empty());
    EXPECT_EQ(test::readText(path), "old");
    EXPECT_EQ(entries(), 1u);
}

}  // namespace
}  // namespace somod
