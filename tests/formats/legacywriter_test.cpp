#include <gtest/gtest.h>

#include "somod/formats/legacyformat.h"
#include "testpaths.h"

namespace somod {
namespace {

std::string writeOrFail(const SmartObject& object)
{
    const auto result = LegacyFormat().write(object, "out.so");
    for (const auto& d : result.diagnostics)
        ADD_FAILURE() << d.toString();
    return result.bytes;
}

// The canonical layout of each template, reviewed by eye: a change here changes every file
// somod writes.
TEST(LegacyWriter, WritesTheCanonicalLayout)
{
    for (const auto& name : test::appendixObjects) {
        const auto object = test::readObject(test::templatePath(name));
        const auto golden = test::sourceDir() / "tests" / "golden" / (name + ".so");
        EXPECT_EQ(writeOrFail(object), test::readText(golden)) << "compare with " << golden;
    }
}

// Every feature the format holds, including the ones the appendix files do not use.
SmartObject everyFeature()
{
    SmartObject o;
    o.description.name = "test bench";
    o.description.intent = "First line.\n\n  Indented third line.";
    o.description.texts.push_back({"purpose", "Testing every section.", {}});
    Part base{.name = "base", .file = "geometry/base.iv", .mass = 12.5, .centerOfMass = Vec3{1, 2, 3}};
    Part lid{.name = "lid", .file = "lid.iv", .mass = 0.25};
    lid.parent = "base";
    lid.matrix.at(3, 1) = 100;
    lid.matrix.at(0, 0) = 0.5;
    o.parts = {base, lid};
    Action turn{.name = "turn", .type = ActionType::Rotation, .center = {1, 2, 3}, .axis = {0, 0, 1}, .angle = 1.0 / 3};
    Action slide{.name = "slide"};
    slide.matrix.at(3, 0) = -826.997253;
    o.actions = {turn, slide};
    o.commands = {{.name = "open", .action = "turn", .part = "lid", .ini = 0, .end = 1, .inc = 0.025},
                  {.name = "open", .action = "slide", .part = "base", .ini = 1, .end = 0, .inc = 1e-7}};
    o.positions = {{.name = "front", .point = {0, 0, 750}, .direction = {0, 0, -1}},
                   {.name = "front", .point = {10, 0, 750}, .direction = {0, 0, -1}}};
    Gesture sit{.name = "sit", .handShape = "Flat", .algorithm = "Sit", .parameter = -2};
    Gesture grab{.name = "grab", .handShape = "Grasp", .algorithm = "Reach", .part = "lid", .follow = true,
                 .take = true, .put = false, .parameter = 0.08, .modeledFor = Hand::Right};
    grab.handMatrix.at(3, 2) = 400;
    o.gestures = {sit, grab};
    o.variables = {{.name = "open", .value = 0}, {.name = "one", .value = 1}, {.name = "big", .value = 1e300}};
    o.behaviors = {{.name = "lift_lid",
                    .plan = {{.name = "CheckVar", .args = {{"open", {}}, {"one", {}}}},
                             {.name = "UserAddProp", .args = {{"has  a lid", {}}}},
                             {.name = "UserGetClosest", .args = {{"front", {}}, {"open", {}}, {"front,front", {}}}},
                             {.name = "IncVar", .args = {{"open", {}}, {"-1.00", {}}}},
                             {.name = "PythonFunc", .args = {{"print('lid', 2)", {}}}},
                             {.name = "UnknownThing", .args = {{"x", {}}}},
                             {.name = "Pause"}}},
                   {.name = "empty"}};
    o.stateMachines = {{.name = "lid_states",
                        .initialState = "closed",
                        .states = {{.name = "closed", .entryBehavior = "empty", .x = 10, .y = 20},
                                   {.name = "lifted", .x = 110.5, .y = 20}},
                        .transitions = {{.from = "closed", .to = "lifted", .interaction = "lift_lid"}}}};
    o.unknownSections = {{.format = "so", .name = "LIGHTS", .text = "lamp 1.0 # warm\n\n  second"}};
    return o;
}

TEST(LegacyWriter, WritesEveryFeatureSoThatItReadsBack)
{
    const auto object = everyFeature();
    const auto bytes = writeOrFail(object);
    const auto back = LegacyFormat().read(bytes, "out.so");
    ASSERT_TRUE(back.ok()) << bytes;
    EXPECT_EQ(test::toStrings(back.diagnostics),
              std::vector<std::string>{
                  "out.so:" + std::to_string(std::count(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(bytes.find("LIGHTS")), '\n') + 1) +
                  ":1: warning: unknown section 'LIGHTS' is kept as it is, but somod does not use it"});
    EXPECT_TRUE(*back.object == object) << bytes;
    EXPECT_EQ(writeOrFail(*back.object), bytes);
}

TEST(LegacyWriter, RefusesWhatWouldReadBackDifferently)
{
    const auto failsWith = [](const SmartObject& object, const std::string& message) {
        const auto result = LegacyFormat().write(object, "out.so");
        EXPECT_FALSE(result.ok());
        EXPECT_TRUE(result.bytes.empty());
        ASSERT_FALSE(result.diagnostics.empty());
        EXPECT_EQ(result.diagnostics[0].toString(), message);
    };
    SmartObject spaced;
    spaced.variables = {{.name = "door open", .value = 1, .location = {7, 3}}};
    failsWith(spaced, "out.so:7:3: error: cannot write variable name 'door open' to a .so file: it contains a space");

    SmartObject comment;
    comment.description.intent = "Fine.\n# not a comment";
    comment.description.intentLocation = {2, 1};
    failsWith(comment, "out.so:2:1: error: cannot write the intent to a .so file: its line 2 starts with '#', "
                       "which would make it a comment");

    SmartObject python;
    python.behaviors = {{.name = "b", .plan = {{.name = "PythonFunc", .args = {{"f() # call", {4, 14}}}}}}};
    failsWith(python, "out.so:4:14: error: cannot write the text 'f() # call' of PythonFunc to a .so file: it must "
                      "be one non-empty line without surrounding spaces and without ' #', which would start a "
                      "comment");

    SmartObject section;
    section.behaviors = {{.name = "b", .plan = {{.name = "PARTS", .location = {3, 3}}}}};
    failsWith(section, "out.so:3:3: error: cannot write an instruction named PARTS to a .so file: it would start "
                       "a section");

    // Found by fuzzing: the second 'lid' would take the first one's parent when read back.
    SmartObject twins;
    twins.parts = {{.name = "base", .file = "b.iv", .location = {4, 1}},
                   {.name = "lid", .file = "l.iv", .location = {5, 1}},
                   {.name = "lid", .file = "l.iv", .location = {6, 1}}};
    twins.parts[2].parent = "base";
    failsWith(twins, "out.so:6:1: error: cannot write part 'lid' to a .so file: part 'lid' (line 5) has the same "
                     "name, and HIERARCHY and MATRICES name parts");
    twins.parts[2].parent.clear();
    EXPECT_TRUE(LegacyFormat().write(twins, "out.so").ok()) << "nothing names the parts: the twins read back";
}

TEST(LegacyWriter, SaysWhatItLeavesOut)
{
    SmartObject object;
    object.unknownSections = {{.format = "json", .name = "lighting", .text = "{}", .location = {40, 3}}};
    const auto result = LegacyFormat().write(object, "out.so");
    EXPECT_TRUE(result.ok());
    EXPECT_EQ(test::toStrings(result.diagnostics),
              std::vector<std::string>{"out.so:40:3: warning: the .so format cannot hold the unknown json member "
                                       "'lighting'; it is left out"});
    EXPECT_EQ(test::toStrings(LegacyFormat().losses(object, "out.so")), test::toStrings(result.diagnostics));
    EXPECT_EQ(result.bytes, "SMART OBJECT DESCRIPTION\n\nEND # of file\n");
}

}  // namespace
}  // namespace somod
