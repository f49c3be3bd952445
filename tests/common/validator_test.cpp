#include <gtest/gtest.h>

#include "somod/common/validator.h"
#include "somod/formats/legacyformat.h"
#include "testpaths.h"

namespace somod {
namespace {

std::vector<std::string> validateTemplate(const std::string& name, bool withFolder)
{
    const auto path = test::templatePath(name);
    const auto object = test::readObject(path);
    ValidationOptions options;
    if (withFolder)
        options.objectFolder = path.parent_path();
    return test::toStrings(validate(object, name + ".so", options));
}

// The appendix objects are valid; the only warnings are positions no plan uses.
TEST(Validator, TheAppendixObjectsAreValid)
{
    EXPECT_EQ(validateTemplate("autodoor", false), std::vector<std::string>{});
    EXPECT_EQ(validateTemplate("desk", false),
              std::vector<std::string>{"desk.so:103:1: warning: position 'pos_desk' is not used by any behavior"});
    EXPECT_EQ(validateTemplate("lift", false),
              (std::vector<std::string>{"lift.so:82:1: warning: position 'pos_enter' is not used by any behavior",
                                        "lift.so:88:1: warning: position 'pos_enter_2' is not used by any behavior"}));
}

// The templates' part files exist since issue 6 (templates/tools/make_geometry.py).
TEST(Validator, TheTemplatesGeometryFilesExist)
{
    for (const auto& name : test::appendixObjects)
        EXPECT_EQ(validateTemplate(name, true), validateTemplate(name, false)) << name;
}

// Our templates have nothing to warn about, with their geometry.
TEST(Validator, OurTemplatesAreClean)
{
    for (const auto& name : test::ourTemplates)
        EXPECT_TRUE(validateTemplate(name, true).empty()) << name << ": " << testing::PrintToString(validateTemplate(name, true));
}

// In a folder without the part files, each part gets its warning.
TEST(Validator, MissingGeometryIsAWarningPerPart)
{
    const auto object = test::readObject(test::templatePath("autodoor"));
    ValidationOptions options;
    options.objectFolder = std::filesystem::temp_directory_path() / "somod-validator-no-geometry";
    std::filesystem::create_directories(options.objectFolder);
    const auto diagnostics = test::toStrings(validate(object, "autodoor.so", options));
    std::filesystem::remove_all(options.objectFolder);
    EXPECT_EQ(diagnostics, (std::vector<std::string>{
                               "autodoor.so:5:17: warning: the geometry file 'autodoor_main.iv' of part 'all' does not "
                               "exist; a placeholder box stands in for it",
                               "autodoor.so:6:16: warning: the geometry file 'autodoor_p1.iv' of part 'part1' does not "
                               "exist; a placeholder box stands in for it",
                               "autodoor.so:7:16: warning: the geometry file 'autodoor_p2.iv' of part 'part2' does not "
                               "exist; a placeholder box stands in for it"}));
}

// The example of the foundation issue: a DoCmd that names no command.
TEST(Validator, AnUnknownCommandIsNamedWithItsPlace)
{
    auto text = test::readText(test::templatePath("desk"));
    const auto at = text.find("DoCmd         open_1");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 20, "DoCmd         open_4");
    const auto result = LegacyFormat().read(text, "desk.so");
    ASSERT_TRUE(result.ok());
    const auto diagnostics = validate(*result.object, "desk.so");
    const auto lines = test::toStrings(diagnostics);
    EXPECT_NE(std::find(lines.begin(), lines.end(), "desk.so:191:19: error: DoCmd names no command 'open_4'"),
              lines.end())
        << testing::PrintToString(lines);
    // open_1 is now never run.
    EXPECT_NE(std::find(lines.begin(), lines.end(),
                        "desk.so:113:1: warning: command 'open_1' is never run: no DoCmd names it"),
              lines.end());
}

SmartObject readText(const std::string& text)
{
    auto result = LegacyFormat().read(text, "t.so");
    EXPECT_TRUE(result.ok()) << testing::PrintToString(test::toStrings(result.diagnostics));
    return result.ok() ? std::move(*result.object) : SmartObject{};
}

// A cycle is only a loop within one frame when no long instruction can run on it; a long
// instruction in a called behavior counts.
TEST(Validator, CyclesThroughALongInstructionAreFine)
{
    const auto object = readText("BEHAVIORS :\n"
                                 "BEHAVIOR tick\n  DoBh wait\n  DoBh tick\nEND\n"
                                 "BEHAVIOR wait\n  Private\n  Pause\nEND\n"
                                 "BEHAVIOR spin\n  DoBh spin\n  Pause\nEND\n"
                                 "END\n");
    EXPECT_EQ(test::toStrings(validate(object, "t.so")),
              std::vector<std::string>{"t.so:11:3: error: behavior 'spin' calls itself with no long instruction "
                                       "before the call: it would loop forever within one frame"});
}

TEST(Validator, UseIndexVariantsCountAsUsed)
{
    const auto object = readText("POSITIONS\nspot 0 0 0 1 0 0\nspot_2 1 0 0 1 0 0\nspot_x 2 0 0 1 0 0\nEND\n"
                                 "VARIABLES\nside 2\nEND\n"
                                 "BEHAVIORS :\nBEHAVIOR go\n  UseIndex side\n  UserGoTo spot\nEND\nEND\n");
    EXPECT_EQ(test::toStrings(validate(object, "t.so")),
              std::vector<std::string>{"t.so:4:1: warning: position 'spot_x' is not used by any behavior"});
}

TEST(Validator, ObjectControlMayNotReachAUserThroughCalls)
{
    const auto object = readText("POSITIONS\nspot 0 0 0 1 0 0\nEND\n"
                                 "BEHAVIORS :\n"
                                 "BEHAVIOR run\n  ObjectControl\n  Pause\n  DoBh step\nEND\n"
                                 "BEHAVIOR step\n  Private\n  DoBh walk\nEND\n"
                                 "BEHAVIOR walk\n  Private\n  UserGoTo spot\nEND\n"
                                 "END\n");
    EXPECT_EQ(test::toStrings(validate(object, "t.so")),
              std::vector<std::string>{"t.so:8:3: error: object control behavior 'run' calls 'step', which leads to "
                                       "'walk', which uses UserGoTo (line 16): object control behaviors run without "
                                       "a user"});
}

TEST(Validator, ModelsMadeInMemoryAreCheckedToo)
{
    SmartObject object;
    object.commands = {{.name = "open", .action = "slide", .part = "door", .ini = 0, .end = 1, .inc = 0}};
    EXPECT_EQ(test::toStrings(validate(object, "memory")),
              (std::vector<std::string>{
                  "memory:1:1: error: command 'open' names no action 'slide'",
                  "memory:1:1: error: command 'open' names no part 'door'",
                  "memory:1:1: error: command 'open' can never reach its end: inc must be greater than 0 (it is the "
                  "step per frame; ini and end give the direction), found 0",
                  "memory:1:1: warning: command 'open' is never run: no DoCmd names it"}));
}

}  // namespace
}  // namespace somod
