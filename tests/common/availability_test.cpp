#include <gtest/gtest.h>

#include "somod/common/availability.h"
#include "somod/formats/legacyformat.h"
#include "testpaths.h"

namespace somod {
namespace {

std::vector<std::string> availableNames(const SmartObject& object, const std::vector<double>& values)
{
    const NameTable names(object);
    std::vector<std::string> result;
    for (const auto* behavior : availableInteractions(object, names, values))
        result.push_back(behavior->name);
    return result;
}

void set(const SmartObject& object, std::vector<double>& values, const std::string& name, double value)
{
    const NameTable names(object);
    values.at(names.find(FeatureKind::Variable, name).value()) = value;
}

TEST(Availability, DeskOffersOpeningWhatIsClosed)
{
    const auto desk = test::readObject(test::templatePath("desk"));
    auto values = initialValues(desk);
    EXPECT_EQ(availableNames(desk, values),
              (std::vector<std::string>{"move_lamp", "open_book", "open_1", "open_2", "open_3"}));
    set(desk, values, "open_1", 1);
    set(desk, values, "lampmoved", 1);
    EXPECT_EQ(availableNames(desk, values),
              (std::vector<std::string>{"move_lamp_back", "open_book", "close_1", "open_2", "open_3"}));
}

TEST(Availability, PrivateBehaviorsAreNeverOffered)
{
    const auto door = test::readObject(test::templatePath("autodoor"));
    EXPECT_EQ(availableNames(door, initialValues(door)), (std::vector<std::string>{"enter"}));
}

TEST(Availability, LiftCallsTheCabinOnlyFromTheOtherFloor)
{
    const auto lift = test::readObject(test::templatePath("lift"));
    auto values = initialValues(lift);
    auto names = availableNames(lift, values);
    EXPECT_NE(std::find(names.begin(), names.end(), "moveto_2"), names.end());
    EXPECT_EQ(std::find(names.begin(), names.end(), "moveto"), names.end());
    EXPECT_NE(std::find(names.begin(), names.end(), "enter"), names.end());  // no CheckVar: always
    set(lift, values, "floor", 2);
    names = availableNames(lift, values);
    EXPECT_EQ(std::find(names.begin(), names.end(), "moveto_2"), names.end());
    EXPECT_NE(std::find(names.begin(), names.end(), "moveto"), names.end());
}

// The object of the next tests: two conditions and where they stand.
const std::string twoConditions = R"(SMART OBJECT DESCRIPTION
VARIABLES
a 1
b 2
b_2 1
i 2
one 1
END
BEHAVIORS :
BEHAVIOR both
  CheckVar a one
  CheckVar b one
  Pause
END
BEHAVIOR after_pause
  CheckVar a one
  Pause
  CheckVar b one
END
BEHAVIOR second_indexed
  CheckVar a one
  UseIndex i
  CheckVar b one
END
BEHAVIOR first_indexed
  UseIndex i
  CheckVar b one
  CheckVar b one
END
BEHAVIOR pause_first
  Pause
  CheckVar b one
END
END
)";

SmartObject readText(const std::string& text)
{
    const auto result = LegacyFormat().read(text, "x.so");
    EXPECT_TRUE(result.ok());
    return *result.object;
}

// The plan indices of the CheckVars availability() finds failing; a user-selectable behavior is
// available exactly when there are none.
std::vector<std::size_t> failing(const NameTable& names, const Behavior& behavior, std::span<const double> values)
{
    const auto state = availability(names, behavior, values);
    EXPECT_EQ(state.available, state.failing.empty()) << behavior.name;
    std::vector<std::size_t> at;
    for (const auto* check : state.failing)
        at.push_back(static_cast<std::size_t>(check - behavior.plan.data()));
    return at;
}

using Indices = std::vector<std::size_t>;

TEST(Availability, EveryOpeningCheckVarMustHold)
{
    const auto object = readText(twoConditions);
    const NameTable names(object);
    auto values = initialValues(object);
    const auto& both = object.behaviors[0];
    // a = 1 holds, b = 2 does not: unavailable, and b's CheckVar is the one that fails.
    EXPECT_EQ(failing(names, both, values), Indices{1});
    EXPECT_FALSE(availability(names, both, values).available);
    // Both hold: available.
    values[1] = 1;
    EXPECT_EQ(failing(names, both, values), Indices{});
    EXPECT_TRUE(availability(names, both, values).available);
    // Neither holds: both named, in plan order.
    values[0] = 0;
    values[1] = 0;
    EXPECT_EQ(failing(names, both, values), (Indices{0, 1}));
}

TEST(Availability, ACheckVarAfterAnotherInstructionDoesNotDecide)
{
    const auto object = readText(twoConditions);
    const NameTable names(object);
    auto values = initialValues(object);
    const auto& afterPause = object.behaviors[1];
    // b = 2 != 1, but its CheckVar comes after a Pause.
    EXPECT_TRUE(availability(names, afterPause, values).available);
    values[0] = 0;  // the opening one still decides
    EXPECT_EQ(failing(names, afterPause, values), Indices{0});
    // A plan that opens with a Pause has no deciding CheckVar: b = 2 != 1, and yet available.
    EXPECT_TRUE(openingChecks(object.behaviors[4]).empty());
    EXPECT_TRUE(availability(names, object.behaviors[4], values).available);
}

TEST(Availability, AUseIndexAmongThemAppliesToTheCheckVarAfterIt)
{
    const auto object = readText(twoConditions);
    const NameTable names(object);
    auto values = initialValues(object);
    // UseIndex i (= 2) makes the second "CheckVar b one" check b_2, which holds 1.
    const auto& second = object.behaviors[2];
    const auto checks = openingChecks(second);
    ASSERT_EQ(checks.size(), 2u);
    EXPECT_EQ(checks[0].useIndex, nullptr);
    EXPECT_EQ(checks[1].check, &second.plan[2]);
    EXPECT_EQ(checks[1].useIndex, &second.plan[1]);
    EXPECT_TRUE(availability(names, second, values).available);
    // Only to that one: in first_indexed the second "CheckVar b one" checks b itself (2).
    EXPECT_EQ(failing(names, object.behaviors[3], values), Indices{2});
    // i = 1: the plain names, b = 2 != 1.
    values[3] = 1;
    EXPECT_EQ(failing(names, second, values), Indices{2});
}

TEST(Availability, ABehaviorNotUserSelectableFailsNoCheck)
{
    const auto door = test::readObject(test::templatePath("autodoor"));
    const NameTable names(door);
    for (const auto& behavior : door.behaviors) {
        if (behaviorType(behavior) == BehaviorType::UserSelectable)
            continue;
        const auto state = availability(names, behavior, initialValues(door));
        EXPECT_FALSE(state.available) << behavior.name;
        EXPECT_TRUE(state.failing.empty()) << behavior.name;
    }
}

}  // namespace
}  // namespace somod
