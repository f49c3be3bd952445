// The template scenarios (tests/scenarios) played by the articulated actor: the objects, the
// actors' places, properties and attachments, and the requests end as with the kinematic
// actor; the trace records each gesture's remaining hand error; twice gives the same trace.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "finalstate.h"
#include "somod/runtime/scenario.h"
#include "testpaths.h"

namespace somod::runtime {
namespace {

std::filesystem::path scenarioFolder() { return test::sourceDir() / "tests" / "scenarios"; }

std::vector<std::string> scenarioNames()
{
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(scenarioFolder())) {
        const auto name = entry.path().filename().string();
        if (entry.path().extension() == ".json" && !name.ends_with(".expected.json") &&
            std::filesystem::exists(scenarioFolder() / (entry.path().stem().string() + ".expected.json")))
            names.push_back(entry.path().stem().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

struct Played {
    nlohmann::json state;
    std::string trace;
};

Played play(const std::string& name, ScenarioPlayer::Actors actors)
{
    const auto file = scenarioFolder() / (name + ".json");
    DiagnosticSink sink(file.string());
    auto scenario = readScenario(file, sink);
    EXPECT_TRUE(scenario);
    if (!scenario)
        return {};
    std::ostringstream out;
    JsonLinesTrace trace(out);
    SceneOptions options;
    options.trace = &trace;
    ScenarioPlayer player(std::move(*scenario), options);
    player.useActors(actors, test::sourceDir() / "resources");
    const bool loaded = player.load(sink);
    for (const auto& d : sink.diagnostics())
        ADD_FAILURE() << d.toString();
    EXPECT_TRUE(loaded);
    if (!loaded)
        return {};
    player.play();
    return {nlohmann::json::parse(player.finalState()), out.str()};
}

class ArticulatedScenario : public testing::TestWithParam<std::string> {};

TEST_P(ArticulatedScenario, EndsAsWithTheKinematicActor)
{
    auto kinematic = play(GetParam(), ScenarioPlayer::Actors::Kinematic).state;
    auto articulated = play(GetParam(), ScenarioPlayer::Actors::Articulated).state;
    ASSERT_FALSE(articulated.is_null());
    // Reaching takes the frames the real hand's travel asks for, so the last frame may differ;
    // a gesture out of reach misses by what each body lacks.
    kinematic.erase("frame");
    articulated.erase("frame");
    EXPECT_EQ(test::withoutMisses(articulated).dump(2), test::withoutMisses(kinematic).dump(2));
}

TEST_P(ArticulatedScenario, PlaysTheSameTraceTwiceAndRecordsTheReachErrors)
{
    const auto first = play(GetParam(), ScenarioPlayer::Actors::Articulated);
    const auto second = play(GetParam(), ScenarioPlayer::Actors::Articulated);
    EXPECT_FALSE(first.trace.empty());
    EXPECT_TRUE(first.trace == second.trace);
    EXPECT_EQ(first.state, second.state);
    std::istringstream lines(first.trace);
    for (std::string line; std::getline(lines, line);) {
        const auto record = nlohmann::json::parse(line);
        if (record.value("event", "") != "reach_end")
            continue;
        EXPECT_TRUE(record["error_mm"].is_number()) << line;
        EXPECT_GE(record["error_mm"].get<double>(), 0) << line;
        EXPECT_GE(record["error_deg"].get<double>(), 0) << line;
        RecordProperty(record["gesture"].get<std::string>() + "_error_mm", std::to_string(record["error_mm"].get<double>()));
    }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ArticulatedScenario, testing::ValuesIn(scenarioNames()),
                         [](const testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
}  // namespace somod::runtime
