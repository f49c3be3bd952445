#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "somod/common/names.h"
#include "somod/common/numbers.h"

namespace somod {
namespace {

TEST(Numbers, ParsesTheFormsFilesHold)
{
    EXPECT_EQ(parseNumber("1.00").value, 1.0);
    EXPECT_EQ(parseNumber("-826.997253").value, -826.997253);
    EXPECT_EQ(parseNumber("+2").value, 2.0);
    EXPECT_EQ(parseNumber(".5").value, 0.5);
    EXPECT_EQ(parseNumber("5.").value, 5.0);
    EXPECT_EQ(parseNumber("1e3").value, 1000.0);
    EXPECT_EQ(parseNumber("-2.5E-1").value, -0.25);
    EXPECT_TRUE(parseNumber("0").ok());
}

TEST(Numbers, RefusesWhatIsNotAFiniteDecimalNumber)
{
    for (const auto* text : {"", "-", ".", "abc", "1,5", "0x10", "nan", "inf", "-inf", "infinity", "1e", "1e+",
                             "1.2.3", " 1", "1 ", "++1", "--1", "1f"})
        EXPECT_EQ(parseNumber(text).problem, NumberProblem::NotANumber) << text;
    EXPECT_EQ(parseNumber("1e999").problem, NumberProblem::OutOfRange);
    EXPECT_EQ(parseNumber("-1e400").problem, NumberProblem::OutOfRange);
}

TEST(Numbers, LegacyLayoutUsesTwoThenSixDecimals)
{
    EXPECT_EQ(formatLegacyNumber(1.0), "1.00");
    EXPECT_EQ(formatLegacyNumber(0.0), "0.00");
    EXPECT_EQ(formatLegacyNumber(-50.0), "-50.00");
    EXPECT_EQ(formatLegacyNumber(0.05), "0.05");
    EXPECT_EQ(formatLegacyNumber(-826.997253), "-826.997253");
    EXPECT_EQ(formatLegacyNumber(0.025), "0.025000");
    EXPECT_EQ(formatLegacyNumber(1.0 / 3.0), "0.3333333333333333");
    EXPECT_EQ(formatLegacyNumber(1e20), "1e+20");
}

TEST(Numbers, EveryFormatReadsBackExactly)
{
    for (const double value : {0.1, -0.0, 1e-300, 123456789.123456789, 2.0 / 3.0, 5e-7, -1e15, 1e16,
                               std::numeric_limits<double>::max(), std::numeric_limits<double>::denorm_min()}) {
        for (const auto& text : {formatLegacyNumber(value), formatShortestNumber(value)}) {
            const auto parsed = parseNumber(text);
            ASSERT_TRUE(parsed.ok()) << text;
            EXPECT_EQ(parsed.value, value) << text;
            EXPECT_EQ(std::signbit(parsed.value), std::signbit(value)) << text;
        }
    }
}

TEST(Numbers, ShortestFormHasNoTrailingZeros)
{
    EXPECT_EQ(formatShortestNumber(1.0), "1");
    EXPECT_EQ(formatShortestNumber(0.05), "0.05");
    EXPECT_EQ(formatShortestNumber(-1651.752319), "-1651.752319");
}

TEST(Numbers, VariablesCompareWithARelativeTolerance)
{
    EXPECT_TRUE(valuesEqual(0.1 + 0.2, 0.3));
    EXPECT_TRUE(valuesEqual(1e12 + 1e-4, 1e12));
    EXPECT_FALSE(valuesEqual(1.0, 1.001));
    EXPECT_FALSE(valuesEqual(0.0, 1e-6));
}

TEST(Numbers, IndexValuesMustBeWhole)
{
    EXPECT_EQ(integerValue(2.0), 2);
    EXPECT_EQ(integerValue(2.5), std::nullopt);
    EXPECT_EQ(integerValue(1e300), std::nullopt);
}

TEST(Names, AreTokensOfTheLegacyFormat)
{
    EXPECT_TRUE(isValidName("pos_in_2"));
    EXPECT_TRUE(isValidName("türgriff"));
    EXPECT_EQ(nameProblem(""), "is empty");
    EXPECT_EQ(nameProblem("a b"), "contains a space");
    EXPECT_EQ(nameProblem("a,b"), "contains a comma, which separates position lists");
    EXPECT_EQ(nameProblem("#a"), "starts with '#', which begins a comment");
    EXPECT_EQ(nameProblem("END"), "is a reserved word of the .so format");
    EXPECT_EQ(nameProblem("a\x01"), "contains a control character");
}

TEST(Names, SuggestsTheClosestName)
{
    const std::vector<std::string_view> names = {"open_1", "close_1", "move_lamp"};
    EXPECT_EQ(closestName("open_4", names), "open_1");
    EXPECT_EQ(closestName("move_lmap", names), "move_lamp");
    EXPECT_EQ(closestName("banana", names), "");
}

}  // namespace
}  // namespace somod
