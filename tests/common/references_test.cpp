#include <gtest/gtest.h>

#include "somod/common/references.h"
#include "somod/common/validator.h"
#include "testpaths.h"

namespace somod {
namespace {

TEST(References, FindsEveryPlaceThatNamesAFeature)
{
    const auto desk = test::readObject(test::templatePath("desk"));
    const auto drawer = usages(desk, FeatureKind::Part, "drawer1");
    ASSERT_EQ(drawer.size(), 3u);  // two commands and a gesture
    EXPECT_EQ(drawer[0].description, "command 'open_1'");
    EXPECT_EQ(drawer[2].description, "gesture 'gest1'");
    const auto gesture = usages(desk, FeatureKind::Gesture, "gest1");
    ASSERT_EQ(gesture.size(), 4u);  // VrClue and UserDoGest in open_1 and close_1
    EXPECT_EQ(gesture[0].description, "behavior 'open_1', instruction 2: VrClue gest1");
    EXPECT_EQ(gesture[0].instruction, 1u);
    EXPECT_EQ(gesture[0].argument, 0u);
    EXPECT_TRUE(usages(desk, FeatureKind::Part, "book").empty());
}

TEST(References, RenamingAVariableUpdatesEveryPlan)
{
    auto door = test::readObject(test::templatePath("autodoor"));
    const auto index = 1u;  // state_passing
    EXPECT_EQ(renameFeature(door, FeatureKind::Variable, index, "passing"), 3u);
    EXPECT_EQ(door.variables[1].name, "passing");
    EXPECT_EQ(door.behaviors[0].plan[1].args[0].text, "passing");  // open: IncVar
    EXPECT_EQ(door.behaviors[1].plan[3].args[0].text, "passing");  // close: CheckVar
    EXPECT_TRUE(validate(door, "door.so").empty());
}

TEST(References, PositionListsAndSharedNames)
{
    auto door = test::readObject(test::templatePath("autodoor"));
    // pos_in has four slots: renaming one leaves the others, and the plans, alone.
    EXPECT_EQ(renameFeature(door, FeatureKind::Position, 0, "spare"), 0u);
    EXPECT_EQ(door.behaviors[4].plan[0].args[2].text, "pos_in,pos_in_2");
    // Renaming the last slot of pos_in_2 ... all four, one by one: the last one moves the references.
    for (std::size_t slot = 8; slot < 12; ++slot)
        renameFeature(door, FeatureKind::Position, slot, "other_side");
    EXPECT_EQ(door.behaviors[4].plan[0].args[2].text, "pos_in,other_side");
    EXPECT_EQ(door.behaviors[3].plan[1].args[0].text, "other_side");  // go_2_1: UserGoTo
}

TEST(References, BehaviorsAreRenamedInCallsAndStateMachines)
{
    auto lift = test::readObject(test::templatePath("lift"));
    lift.stateMachines = {{.name = "floors",
                           .initialState = "one",
                           .states = {{.name = "one", .entryBehavior = "open"}, {.name = "two"}},
                           .transitions = {{.from = "one", .to = "two", .interaction = "enter_12"}}}};
    const auto index = 9u;  // enter_12
    ASSERT_EQ(lift.behaviors[index].name, "enter_12");
    EXPECT_EQ(renameFeature(lift, FeatureKind::Behavior, index, "go_up"), 2u);  // enter, the transition
    EXPECT_EQ(lift.stateMachines[0].transitions[0].interaction, "go_up");
    EXPECT_EQ(usages(lift, FeatureKind::Behavior, "open").size(), 3u);  // two DoBh and the entry behavior
}

}  // namespace
}  // namespace somod
