#include <gtest/gtest.h>

#include "somod/formats/jsonformat.h"
#include "somod/formats/legacyformat.h"
#include "testpaths.h"

namespace somod {
namespace {

std::string write(const Format& format, const SmartObject& object)
{
    const auto result = format.write(object, "out");
    for (const auto& d : result.diagnostics)
        ADD_FAILURE() << d.toString();
    return result.bytes;
}

SmartObject read(const Format& format, const std::string& bytes)
{
    auto result = format.read(bytes, "in");
    for (const auto& d : result.diagnostics)
        if (d.severity == Severity::Error)
            ADD_FAILURE() << d.toString();
    EXPECT_TRUE(result.ok());
    return result.ok() ? std::move(*result.object) : SmartObject{};
}

class RoundTrip : public testing::TestWithParam<std::string> {
protected:
    SmartObject original = test::readObject(test::templatePath(GetParam()));
    LegacyFormat legacy;
    JsonFormat json;
};

TEST_P(RoundTrip, LegacyReadWriteReadGivesTheSameModel)
{
    const auto written = write(legacy, original);
    EXPECT_TRUE(read(legacy, written) == original) << written;
}

TEST_P(RoundTrip, LegacyWritingTwiceGivesTheSameBytes)
{
    const auto once = write(legacy, original);
    EXPECT_EQ(write(legacy, read(legacy, once)), once);
    EXPECT_EQ(write(legacy, original), once);
}

TEST_P(RoundTrip, JsonReadWriteReadGivesTheSameModel)
{
    const auto written = write(json, original);
    EXPECT_TRUE(read(json, written) == original) << written;
}

TEST_P(RoundTrip, LegacyToJsonToLegacyToJsonGivesTheSameJson)
{
    const auto firstJson = write(json, original);
    const auto legacyAgain = write(legacy, read(json, firstJson));
    const auto secondJson = write(json, read(legacy, legacyAgain));
    EXPECT_EQ(secondJson, firstJson);
}

INSTANTIATE_TEST_SUITE_P(Templates, RoundTrip, testing::ValuesIn(test::appendixObjects),
                         [](const testing::TestParamInfo<std::string>& param) { return param.param; });
INSTANTIATE_TEST_SUITE_P(OurTemplates, RoundTrip, testing::ValuesIn(test::ourTemplates),
                         [](const testing::TestParamInfo<std::string>& param) { return param.param; });

}  // namespace
}  // namespace somod
