#pragma once

// How the actor tests get the articulated actor's kit and play a scenario: read the file,
// choose the actors, and (unless asked not to) load it, the test failing on any diagnostic.

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "somod/runtime/actor/articulatedactor.h"
#include "somod/runtime/scenario.h"
#include "testpaths.h"

namespace somod::test {

// The articulated actor's kit from resources/, loaded once, the test failing on any diagnostic.
inline std::shared_ptr<const runtime::ActorKit> actorKit()
{
    static const auto loaded = [] {
        std::vector<Diagnostic> diagnostics;
        auto kit = runtime::ActorKit::load(sourceDir() / "resources", diagnostics);
        for (const auto& d : diagnostics)
            ADD_FAILURE() << d.toString();
        return kit;
    }();
    return loaded;
}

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
