#pragma once

// How the actor tests play a scenario: read the file, choose the actors, and (unless asked
// not to) load it, the test failing on any diagnostic.

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "somod/runtime/scenario.h"
#include "testpaths.h"

namespace somod::test {

inline std::unique_ptr<runtime::ScenarioPlayer> scenarioPlayer(
    const std::filesystem::path& file, DiagnosticSink& sink, runtime::TraceSink* trace = nullptr,
    runtime::ScenarioPlayer::Actors actors = runtime::ScenarioPlayer::Actors::Articulated, bool load = true)
{
    auto scenario = runtime::readScenario(file, sink);
    EXPECT_TRUE(scenario) << file;
    if (!scenario)
        return nullptr;
    runtime::SceneOptions options;
    options.trace = trace;
    auto player = std::make_unique<runtime::ScenarioPlayer>(std::move(*scenario), options);
    player->useActors(actors, sourceDir() / "resources");
    if (!load)
        return player;
    const bool loaded = player->load(sink);
    EXPECT_TRUE(loaded) << file;
    for (const auto& d : sink.diagnostics())
        ADD_FAILURE() << d.toString();
    return loaded ? std::move(player) : nullptr;
}

}  // namespace somod::test
