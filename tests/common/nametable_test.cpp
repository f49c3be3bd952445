#include <gtest/gtest.h>

#include "somod/common/nametable.h"
#include "testpaths.h"

namespace somod {
namespace {

TEST(NameTable, FindsEveryPositionSlotOfAName)
{
    const auto door = test::readObject(test::templatePath("autodoor"));
    const NameTable names(door);
    const auto slots = names.findAll(FeatureKind::Position, "pos_in");
    ASSERT_EQ(slots.size(), 4u);
    for (const auto index : slots)
        EXPECT_EQ(door.positions[index].name, "pos_in");
    EXPECT_EQ(door.positions[slots[3]].point, (Vec3{-940, 0, 730}));
    EXPECT_EQ(names.names(FeatureKind::Position).size(), 5u);  // pos_in, pos_out, pos_in_2, pos_out_2, pos
}

TEST(NameTable, GroupsTheLinesOfOneCommand)
{
    const auto lift = test::readObject(test::templatePath("lift"));
    const NameTable names(lift);
    const auto lines = names.findAll(FeatureKind::Command, "cmd_open");
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_EQ(lift.commands[lines[0]].part, "door1r");
    EXPECT_EQ(lift.commands[lines[1]].part, "door1l");
}

TEST(NameTable, KeepsKindsApart)
{
    // The desk names a behavior, a command and a variable open_1.
    const auto desk = test::readObject(test::templatePath("desk"));
    const NameTable names(desk);
    EXPECT_TRUE(names.contains(FeatureKind::Behavior, "open_1"));
    EXPECT_TRUE(names.contains(FeatureKind::Command, "open_1"));
    EXPECT_TRUE(names.contains(FeatureKind::Variable, "open_1"));
    EXPECT_FALSE(names.contains(FeatureKind::Part, "open_1"));
    EXPECT_EQ(names.find(FeatureKind::Part, "bookcover"), 6u);
    EXPECT_EQ(names.find(FeatureKind::Gesture, "nothing"), std::nullopt);
}

TEST(NameTable, UseIndexTakesTheIndexedNameOnlyWhereItExists)
{
    const auto door = test::readObject(test::templatePath("autodoor"));
    const NameTable names(door);
    std::string buffer;
    EXPECT_EQ(names.indexed(FeatureKind::Position, "pos_in", 2, buffer), "pos_in_2");
    EXPECT_EQ(names.indexed(FeatureKind::Position, "pos_in", 1, buffer), "pos_in");
    EXPECT_EQ(names.indexed(FeatureKind::Position, "pos_in", 3, buffer), "pos_in");    // no pos_in_3
    EXPECT_EQ(names.indexed(FeatureKind::Position, "pos_in", 2.5, buffer), "pos_in");  // not a whole number
    EXPECT_EQ(names.indexed(FeatureKind::Variable, "pos_in", 2, buffer), "pos_in");    // other kind
}

}  // namespace
}  // namespace somod
