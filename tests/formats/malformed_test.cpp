// The data-driven suites of bad input: every file of tests/malformed/so must be refused by
// the reader, and every file of tests/invalid must read cleanly and be refused (or warned
// about) by the validator, each with exactly the diagnostics of its .expected sibling.
// The folders are listed at run time: adding a case is adding two files (see their README).

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "somod/common/validator.h"
#include "somod/formats/fileio.h"
#include "somod/formats/registry.h"
#include "testpaths.h"

namespace somod::test {
namespace {

namespace fs = std::filesystem;

// Which check a fixture folder exercises.
enum class Stage { Reader, Validator };

// The fewest cases a folder may hold, so that a lost or emptied folder cannot pass silently.
constexpr std::size_t minimumCases = 30;

struct FixtureCase {
    Stage stage = Stage::Reader;
    fs::path file;  // the .so file; its .expected sibling holds the diagnostics
};

// Shown by GoogleTest (and in the test names ctest discovers) instead of the struct's bytes.
void PrintTo(const FixtureCase& fixture, std::ostream* out)
{
    *out << fixture.file.filename().string();
}

fs::path folderOf(Stage stage)
{
    return stage == Stage::Reader ? sourceDir() / "tests" / "malformed" / "so" : sourceDir() / "tests" / "invalid";
}

// The .so files directly in the folder, sorted so the tests run in a stable order.
std::vector<FixtureCase> casesIn(Stage stage)
{
    std::vector<FixtureCase> cases;
    std::error_code code;
    for (const auto& entry : fs::directory_iterator(folderOf(stage), code))
        if (entry.is_regular_file() && entry.path().extension() == ".so")
            cases.push_back({stage, entry.path()});
    std::sort(cases.begin(), cases.end(),
              [](const FixtureCase& a, const FixtureCase& b) { return a.file.filename() < b.file.filename(); });
    return cases;
}

fs::path expectedFileOf(const fs::path& file)
{
    auto expected = file;
    expected.replace_extension(".expected");
    return expected;
}

// The lines of an .expected file; blank lines (such as a missing or extra final newline) do not count.
std::vector<std::string> expectedLines(const fs::path& file)
{
    std::vector<std::string> lines;
    const std::string text = readText(file);
    std::size_t start = 0;
    while (start < text.size()) {
        const auto end = std::min(text.find('\n', start), text.size());
        std::string line = text.substr(start, end - start);
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (!line.empty())
            lines.push_back(std::move(line));
        start = end + 1;
    }
    return lines;
}

std::string listing(const std::vector<std::string>& lines)
{
    if (lines.empty())
        return "    (no diagnostics)\n";
    std::string text;
    for (const auto& line : lines)
        text += "    " + line + "\n";
    return text;
}

void expectSameDiagnostics(const fs::path& file, const std::vector<std::string>& expected,
                           const std::vector<std::string>& actual)
{
    if (expected == actual)
        return;
    std::size_t first = 0;
    while (first < expected.size() && first < actual.size() && expected[first] == actual[first])
        ++first;
    ADD_FAILURE() << file.filename().string() << ": the diagnostics differ from "
                  << expectedFileOf(file).filename().string() << " from line " << first + 1 << " on\n"
                  << "  expected (" << expected.size() << "):\n"
                  << listing(expected) << "  actual (" << actual.size() << "):\n"
                  << listing(actual);
}

bool isWarningLine(std::string_view line)
{
    return line.find(": warning: ") != std::string_view::npos && line.find(": error: ") == std::string_view::npos;
}

class MalformedFixture : public ::testing::TestWithParam<FixtureCase> {};

TEST_P(MalformedFixture, GivesItsExpectedDiagnostics)
{
    const auto& fixture = GetParam();
    const auto name = fixture.file.filename().string();
    const auto expectedFile = expectedFileOf(fixture.file);
    ASSERT_TRUE(fs::is_regular_file(expectedFile)) << name << " has no " << expectedFile.filename().string();
    const auto expected = expectedLines(expectedFile);

    std::string bytes;
    std::string error;
    ASSERT_TRUE(readFile(fixture.file, bytes, error)) << fixture.file << ": " << error;
    const Format* format = FormatRegistry::builtin().forPath(fixture.file);
    ASSERT_NE(format, nullptr) << name;
    // The file name as designers see it in diagnostics: the base name, as sotool run in the folder prints it.
    const auto result = format->read(bytes, name);
    auto actual = toStrings(result.diagnostics);

    if (fixture.stage == Stage::Reader) {
        ASSERT_FALSE(expected.empty()) << name << ": a malformed fixture expects at least one diagnostic";
        EXPECT_EQ(result.ok(), !hasErrors(result.diagnostics))
            << name << ": the reader must refuse a file exactly when it reports an error";
        if (result.ok()) {
            EXPECT_TRUE(std::all_of(expected.begin(), expected.end(), isWarningLine))
                << name << ": the reader accepted this malformed file, but "
                << expectedFile.filename().string() << " expects an error\n  actual:\n"
                << listing(actual);
        }
        expectSameDiagnostics(fixture.file, expected, actual);
        return;
    }

    // Validator fixtures must read cleanly; reader warnings, if any, come first as sotool prints them.
    ASSERT_TRUE(result.ok() && !hasErrors(result.diagnostics))
        << name << ": a validator fixture must read without error\n  reader diagnostics:\n"
        << listing(actual);
    ValidationOptions options;
    options.objectFolder = fixture.file.parent_path();  // so that missing geometry is checked too
    for (auto& line : toStrings(validate(*result.object, name, options)))
        actual.push_back(std::move(line));
    expectSameDiagnostics(fixture.file, expected, actual);
}

// "01-empty-file.so" -> "01_empty_file": GoogleTest names take letters, digits and '_'.
std::string caseName(const ::testing::TestParamInfo<FixtureCase>& info)
{
    std::string name = info.param.file.stem().string();
    for (auto& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)))
            c = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Reader, MalformedFixture, ::testing::ValuesIn(casesIn(Stage::Reader)), caseName);
INSTANTIATE_TEST_SUITE_P(Validator, MalformedFixture, ::testing::ValuesIn(casesIn(Stage::Validator)), caseName);

void expectCompleteFolder(Stage stage)
{
    const auto folder = folderOf(stage);
    ASSERT_TRUE(fs::is_directory(folder)) << folder << " is missing";
    const auto cases = casesIn(stage);
    EXPECT_GE(cases.size(), minimumCases) << folder << " holds " << cases.size() << " cases";
    // Every .expected belongs to a case: a renamed .so must not leave its expectations unchecked.
    for (const auto& entry : fs::directory_iterator(folder))
        if (entry.path().extension() == ".expected") {
            auto so = entry.path();
            so.replace_extension(".so");
            EXPECT_TRUE(fs::is_regular_file(so)) << entry.path() << " has no .so file beside it";
        }
}

TEST(MalformedFolders, ReaderFolderHoldsEnoughCases)
{
    expectCompleteFolder(Stage::Reader);
}

TEST(MalformedFolders, ValidatorFolderHoldsEnoughCases)
{
    expectCompleteFolder(Stage::Validator);
}

}  // namespace
}  // namespace somod::test
