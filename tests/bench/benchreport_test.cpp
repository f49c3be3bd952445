// The benchmarks' one-line JSON summary (SPEC.md section 8): a case that did not run, or whose
// peer is 0 or less, is not met with a null ratio, and the program's exit code says so.
#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "benchreport.h"

namespace somod::bench {
namespace {

struct Printed {
    int exit = 0;
    nlohmann::json summary;
};

Printed print(const std::vector<Comparison>& results)
{
    std::ostringstream out;
    Printed printed;
    printed.exit = printReport(out, "bench_test", results);
    const std::string text = out.str();
    const auto lastLine = text.rfind('\n', text.size() - 2);
    printed.summary = nlohmann::json::parse(text.substr(lastLine + 1));
    return printed;
}

TEST(BenchReport, CasesThatRanHaveTheirRatioAndAMissedTargetIsAResult)
{
    const auto printed = print({{"met", 1.0, 4.0, "peer", "ms", 0.5},
                                {"missed", 3.0, 2.0, "peer", "ms", 1.0},
                                {"no target", 2.0, 8.0, "peer", "ms", std::nullopt}});
    EXPECT_EQ(printed.exit, 0);
    const auto& results = printed.summary["results"];
    ASSERT_EQ(results.size(), 3u);
    EXPECT_EQ(printed.summary["benchmark"], "bench_test");
    EXPECT_EQ(results[0]["ratio"], 0.25);
    EXPECT_EQ(results[0]["met"], true);
    EXPECT_EQ(results[1]["ratio"], 1.5);
    EXPECT_EQ(results[1]["met"], false);
    EXPECT_EQ(results[2]["ratio"], 0.25);
    EXPECT_TRUE(results[2]["met"].is_null());
    EXPECT_TRUE(results[2]["target"].is_null());
}

TEST(BenchReport, APeerAtOrBelowZeroIsNotMetWithANullRatio)
{
    for (const double peer : {0.0, -1.0}) {
        const auto printed = print({{"ran", 1.0, 2.0, "peer", "ms", 1.0}, {"bad peer", 1.0, peer, "peer", "ms", 1.0}});
        EXPECT_EQ(printed.exit, 1) << peer;
        const auto& bad = printed.summary["results"][1];
        EXPECT_TRUE(bad["ratio"].is_null()) << peer;
        EXPECT_EQ(bad["met"], false) << peer;
        EXPECT_EQ(bad["peer"], peer);
        EXPECT_EQ(printed.summary["results"][0]["met"], true);
    }
}

TEST(BenchReport, ACaseThatDidNotRunIsNotMetEvenWithoutATarget)
{
    const auto nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<Comparison> cases{
        {"ours missing", std::nullopt, 2.0, "peer", "ms", 1.0},
        {"peer missing", 1.0, std::nullopt, "peer", "ms", std::nullopt},
        {"no frame drawn", -1.0, 20.0, "budget", "ms", 1.0},  // what bench_view used to report
        {"not a number", nan, 20.0, "budget", "ms", std::nullopt},
    };
    for (const auto& comparison : cases) {
        const auto printed = print({comparison});
        EXPECT_EQ(printed.exit, 1) << comparison.name;
        const auto& result = printed.summary["results"][0];
        EXPECT_TRUE(result["ratio"].is_null()) << comparison.name;
        EXPECT_EQ(result["met"], false) << comparison.name;
    }
    const auto printed = print({cases[0]});
    EXPECT_TRUE(printed.summary["results"][0]["ours"].is_null());
    EXPECT_EQ(printed.summary["results"][0]["peer"], 2.0);
}

TEST(BenchReport, JudgeSaysWhetherACaseRan)
{
    EXPECT_TRUE(judge({"ran", 1.0, 2.0, "peer", "ms", std::nullopt}).ran);
    EXPECT_FALSE(judge({"zero", 0.0, 2.0, "peer", "ms", std::nullopt}).ran);
    EXPECT_FALSE(judge({"zero peer", 1.0, 0.0, "peer", "ms", std::nullopt}).ran);
    EXPECT_EQ(judge({"ran", 1.0, 2.0, "peer", "ms", 0.4}).met, false);
}

}  // namespace
}  // namespace somod::bench
