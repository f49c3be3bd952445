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

TEST(Availability, OnlyTheFirstCheckVarDecidesAndUseIndexAppliesToIt)
{
    const auto text = std::string(R"(SMART OBJECT DESCRIPTION
VARIABLES
a 1
b 2
b_2 1
i 2
one 1
END
BEHAVIORS :
BEHAVIOR first_decides
  CheckVar a one
  CheckVar b one
END
BEHAVIOR indexed
  UseIndex i
  Pause
  CheckVar b one
END
END
)");
    const auto result = LegacyFormat().read(text, "x.so");
    ASSERT_TRUE(result.ok());
    const auto& object = *result.object;
    const NameTable names(object);
    const auto values = initialValues(object);
    const auto first = availability(names, object.behaviors[0], values);
    EXPECT_TRUE(first.available);
    EXPECT_EQ(first.deciding, &object.behaviors[0].plan[0]);
    // UseIndex i (= 2) makes "CheckVar b one" check b_2, which holds 1; Pause is not indexed.
    EXPECT_TRUE(availability(names, object.behaviors[1], values).available);
    auto other = values;
    other[3] = 1;  // i = 1: the plain names, b = 2 != 1
    EXPECT_FALSE(availability(names, object.behaviors[1], other).available);
}

}  // namespace
}  // namespace somod
