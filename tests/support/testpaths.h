#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>
#include <string>
#include <vector>

#include "somod/common/smartobject.h"
#include "somod/formats/fileio.h"

namespace somod::test {

inline std::filesystem::path sourceDir() { return SOMOD_SOURCE_DIR; }
inline std::filesystem::path templatePath(const std::string& name)
{
    return sourceDir() / "templates" / name / (name + ".so");
}

// The three objects of thesis appendix 10.2, which are also the first templates.
inline const std::vector<std::string> appendixObjects = {"autodoor", "desk", "lift"};
// Ours, not the thesis': take and put (the diskette of appendix 10.4) and the sit action.
inline const std::vector<std::string> ourTemplates = {"computer", "chair"};

inline std::string readText(const std::filesystem::path& path)
{
    std::string bytes;
    std::string error;
    EXPECT_TRUE(readFile(path, bytes, error)) << path << ": " << error;
    return bytes;
}

// Reads a smart object, failing the test on any error.
inline SmartObject readObject(const std::filesystem::path& path)
{
    auto result = readSmartObject(path);
    for (const auto& diagnostic : result.diagnostics)
        EXPECT_NE(diagnostic.severity, Severity::Error) << diagnostic.toString();
    EXPECT_TRUE(result.ok()) << path;
    return result.ok() ? std::move(*result.object) : SmartObject{};
}

// A fresh folder for one test, named after it, removed when the test ends.
class TestFolder : public testing::Test {
protected:
    void SetUp() override
    {
        folder = std::filesystem::temp_directory_path() /
                 ("somod-" + std::to_string(::getpid()) + "-" +
                  testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() + "-" +
                  testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(folder);
        std::filesystem::create_directories(folder);
    }
    void TearDown() override { std::filesystem::remove_all(folder); }

    std::filesystem::path folder;
};

inline std::vector<std::string> toStrings(const std::vector<Diagnostic>& diagnostics)
{
    std::vector<std::string> lines;
    for (const auto& diagnostic : diagnostics)
        lines.push_back(diagnostic.toString());
    return lines;
}

}  // namespace somod::test
