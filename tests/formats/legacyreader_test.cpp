#include <gtest/gtest.h>

#include "somod/formats/legacyformat.h"
#include "testpaths.h"

namespace somod {
namespace {

ReadResult readText(const std::string& text)
{
    return LegacyFormat().read(text, "test.so");
}

TEST(LegacyReader, ReadsTheAutomaticDoor)
{
    const auto door = test::readObject(test::templatePath("autodoor"));
    ASSERT_EQ(door.parts.size(), 3u);
    EXPECT_EQ(door.parts[1].name, "part1");
    EXPECT_EQ(door.parts[1].file, "autodoor_p1.iv");
    EXPECT_EQ(door.parts[1].parent, "");  // ROOT
    EXPECT_EQ(door.parts[1].location.line, 6u);

    ASSERT_EQ(door.actions.size(), 2u);
    EXPECT_EQ(door.actions[0].type, ActionType::Matrix);
    EXPECT_EQ(door.actions[0].matrix.translation(), (Vec3{0, 0, -826.997253}));
    EXPECT_EQ(door.actions[1].matrix.at(3, 2), -1651.752319);

    ASSERT_EQ(door.positions.size(), 17u);
    EXPECT_EQ(door.positions[16].name, "pos");
    EXPECT_EQ(door.positions[12].direction, (Vec3{-1, 0, 0}));

    ASSERT_EQ(door.commands.size(), 4u);
    EXPECT_EQ(door.commands[2].name, "closedoor");
    EXPECT_EQ(door.commands[2].ini, 1.0);
    EXPECT_EQ(door.commands[2].end, 0.0);
    EXPECT_EQ(door.commands[2].inc, 0.05);

    ASSERT_EQ(door.variables.size(), 6u);
    EXPECT_EQ(door.variables[3].name, "true");
    EXPECT_EQ(door.variables[3].value, 1.0);

    ASSERT_EQ(door.behaviors.size(), 5u);
    const auto& enter = door.behaviors[4];
    EXPECT_EQ(enter.name, "enter");
    ASSERT_EQ(enter.plan.size(), 6u);
    EXPECT_EQ(enter.plan[0].name, "UserGetClosest");
    ASSERT_EQ(enter.plan[0].args.size(), 3u);
    EXPECT_EQ(enter.plan[0].args[2].text, "pos_in,pos_in_2");
    EXPECT_EQ(enter.plan[0].location.line, 105u);
    EXPECT_EQ(enter.plan[0].location.column, 3u);
    EXPECT_EQ(enter.plan[0].args[1].location.column, 22u);
    EXPECT_EQ(behaviorType(door.behaviors[0]), BehaviorType::Private);
    EXPECT_EQ(behaviorType(enter), BehaviorType::UserSelectable);
    // Value parameters are kept in one canonical text.
    EXPECT_EQ(door.behaviors[1].plan[1].args[1].text, "-1.00");
}

TEST(LegacyReader, ReadsTheDesk)
{
    const auto desk = test::readObject(test::templatePath("desk"));
    EXPECT_EQ(desk.description.name, "desk_with_drawers");
    EXPECT_EQ(desk.description.intent.substr(0, 43), "Desk with many interaction capabilities: tw");
    ASSERT_EQ(desk.parts.size(), 7u);

    ASSERT_EQ(desk.actions.size(), 4u);
    const auto& book = desk.actions[1];
    EXPECT_EQ(book.type, ActionType::Rotation);
    EXPECT_EQ(book.center, (Vec3{-91.257004, 983.854980, -0.001039}));
    EXPECT_EQ(book.axis, (Vec3{0, 0.06, 1}));
    EXPECT_EQ(book.angle, 1.8);

    ASSERT_EQ(desk.gestures.size(), 6u);
    const auto& pull = desk.gestures[0];
    EXPECT_EQ(pull.name, "gest1");
    EXPECT_EQ(pull.handShape, "DrawerPull");
    EXPECT_EQ(pull.algorithm, "ActionDefault");
    EXPECT_EQ(pull.part, "drawer1");
    EXPECT_TRUE(pull.follow);
    EXPECT_FALSE(pull.take);
    EXPECT_FALSE(pull.put);
    EXPECT_EQ(pull.parameter, 0.08);
    EXPECT_EQ(pull.handMatrix.at(0, 2), -0.93);
    EXPECT_EQ(pull.handMatrix.translation(), (Vec3{-500, 893.711975, 565.882996}));
    EXPECT_EQ(pull.modeledFor, Hand::Left);
    EXPECT_EQ(desk.gestures[1].algorithm, "PartialSpine");
    EXPECT_EQ(desk.gestures[2].modeledFor, Hand::Right);

    ASSERT_EQ(desk.positions.size(), 4u);
    EXPECT_EQ(desk.positions[3].direction, (Vec3{-0.050367, -0.002317, -0.998728}));
    ASSERT_EQ(desk.commands.size(), 10u);
    EXPECT_EQ(desk.commands[9].inc, 0.06);
    ASSERT_EQ(desk.behaviors.size(), 10u);
    EXPECT_EQ(desk.behaviors[0].plan[1].name, "VrClue");
    EXPECT_EQ(desk.behaviors[0].plan[3].args[1].text, "LeftHand");
}

TEST(LegacyReader, ReadsTheLift)
{
    const auto lift = test::readObject(test::templatePath("lift"));
    ASSERT_EQ(lift.parts.size(), 8u);
    const auto& button = lift.parts[6];
    EXPECT_EQ(button.name, "button1");
    EXPECT_EQ(button.matrix.at(0, 0), 0.163373);
    EXPECT_EQ(button.matrix.at(2, 2), 0.183531);
    EXPECT_EQ(button.matrix.translation(), (Vec3{2260.166992, 1192.737793, 1525.454346}));
    EXPECT_TRUE(lift.parts[0].matrix.isIdentity());
    EXPECT_EQ(lift.parts[7].file, "lift_button.iv");

    ASSERT_EQ(lift.actions.size(), 5u);
    EXPECT_EQ(lift.actions[0].matrix.translation(), (Vec3{0, 5400, 0}));
    EXPECT_EQ(lift.actions[4].name, "ac_press2");
    ASSERT_EQ(lift.gestures.size(), 2u);
    EXPECT_EQ(lift.gestures[1].handMatrix.at(3, 1), 6623.169434);
    ASSERT_EQ(lift.positions.size(), 19u);
    ASSERT_EQ(lift.commands.size(), 14u);
    EXPECT_EQ(lift.commands[0].inc, 0.025);
    ASSERT_EQ(lift.behaviors.size(), 16u);
    // The line split across a PDF page stays one behavior.
    const auto& press = lift.behaviors[4];
    EXPECT_EQ(press.name, "press");
    ASSERT_EQ(press.plan.size(), 4u);
    EXPECT_EQ(press.plan[3].args[0].text, "cmd_unpress");
}

TEST(LegacyReader, AcceptsWhatTheFormatAllows)
{
    // Sections in any order, tabs, comments, END with any comment, BEHAVIORS without ':',
    // blank lines, a missing header, mass with centre of mass, a hierarchy given before
    // its parts, a rotation on the action's own line.
    const auto result = readText("# a comment before anything\n"
                                 "HIERARCHY\nbase\tlid # lid hangs on base\nEND\n"
                                 "PARTS\n\n\tbase\tbase.iv\t12.5 0 1 2\nlid lid.iv 3\nEND of parts?\n");
    ASSERT_FALSE(result.ok());  // "END of parts?" is not END followed by a comment
    EXPECT_EQ(test::toStrings(result.diagnostics)[0],
              "test.so:9:5: error: unexpected 'of' after END; only a comment (# ...) may follow END");

    const auto good = readText("HIERARCHY\nbase\tlid # lid hangs on base\nEND\n"
                               "PARTS\n\n\tbase\tbase.iv\t12.5 0 1 2\nlid lid.iv 3\nEND # parts\n"
                               "ACTIONS\nturn rotation 0 0 0 0 1 0 1.5\nEND\n"
                               "BEHAVIORS\nBEHAVIOR b\n\tUserAddProp  Has A Fruit  \nEND\nEND\n");
    for (const auto& d : good.diagnostics)
        ADD_FAILURE() << d.toString();
    ASSERT_TRUE(good.ok());
    const auto& object = *good.object;
    ASSERT_EQ(object.parts.size(), 2u);
    EXPECT_EQ(object.parts[0].mass, 12.5);
    EXPECT_EQ(object.parts[0].centerOfMass, (Vec3{0, 1, 2}));
    EXPECT_EQ(object.parts[1].mass, 3.0);
    EXPECT_EQ(object.parts[1].centerOfMass, std::nullopt);
    EXPECT_EQ(object.parts[1].parent, "base");
    EXPECT_EQ(object.actions[0].angle, 1.5);
    // A text parameter is the rest of the line, inner spaces kept.
    EXPECT_EQ(object.behaviors[0].plan[0].args.size(), 1u);
    EXPECT_EQ(object.behaviors[0].plan[0].args[0].text, "Has A Fruit");
}

TEST(LegacyReader, JoinsPositionListsWrittenWithSpaces)
{
    const auto result = readText("BEHAVIORS :\nBEHAVIOR b\n  UserGetClosest p v a, b ,c\nEND\nEND\n");
    ASSERT_TRUE(result.ok());
    EXPECT_EQ(result.object->behaviors[0].plan[0].args[2].text, "a,b,c");
}

TEST(LegacyReader, AnEndThatMoreSectionsFollowClosesTheBehaviors)
{
    const auto result = readText("BEHAVIORS :\nBEHAVIOR b\n  Pause\nEND\nEND\nINTENT\nA door.\nEND\nEND\n");
    for (const auto& d : result.diagnostics)
        ADD_FAILURE() << d.toString();
    ASSERT_TRUE(result.ok());
    EXPECT_EQ(result.object->description.intent, "A door.");
}

TEST(LegacyReader, KeepsUnknownSectionsVerbatimWithAWarning)
{
    const auto result = readText("LIGHTS\n  lamp1  1.0 # warm\n\nEND # lights\nEND\n");
    ASSERT_TRUE(result.ok());
    ASSERT_EQ(result.object->unknownSections.size(), 1u);
    EXPECT_EQ(result.object->unknownSections[0].name, "LIGHTS");
    EXPECT_EQ(result.object->unknownSections[0].text, "  lamp1  1.0 # warm\n");
    EXPECT_EQ(test::toStrings(result.diagnostics),
              std::vector<std::string>{
                  "test.so:1:1: warning: unknown section 'LIGHTS' is kept as it is, but somod does not use it"});
}

TEST(LegacyReader, ReportsSeveralErrorsInOneRead)
{
    const auto result = readText("VARIABLES\na x\nb 1 2\nc 3\nEND\nEND\n");
    EXPECT_FALSE(result.ok());
    EXPECT_EQ(test::toStrings(result.diagnostics),
              (std::vector<std::string>{
                  "test.so:2:3: error: expected a number for the value of variable 'a', found 'x'",
                  "test.so:3:5: error: unexpected '2'; a line here is: name initial-value"}));
}

TEST(LegacyReader, ColumnsCountCharactersNotBytes)
{
    const auto result = readText("VARIABLES\nporte_ouverte_\u00e9t\u00e9 oui\nEND\nEND\n");
    ASSERT_EQ(result.diagnostics.size(), 1u);
    EXPECT_EQ(result.diagnostics[0].location.column, 19u);  // 17 characters, 19 bytes, then a space
}

TEST(LegacyReader, AcceptsWindowsLineEnds)
{
    const auto result = readText("VARIABLES\r\nopen 0.00\r\nEND # of variables\r\nEND\r\n");
    ASSERT_TRUE(result.ok());
    EXPECT_EQ(result.object->variables[0].name, "open");
}

}  // namespace
}  // namespace somod

namespace somod {
namespace {

TEST(LegacyReader, IgnoresAByteOrderMark)
{
    const auto result = LegacyFormat().read("\xEF\xBB\xBFSMART OBJECT DESCRIPTION\nVARIABLES\nopen 0\nEND\nEND\n", "bom.so");
    EXPECT_TRUE(result.diagnostics.empty());
    ASSERT_TRUE(result.ok());
    EXPECT_EQ(result.object->variables[0].location.line, 3u);
}

}  // namespace
}  // namespace somod
