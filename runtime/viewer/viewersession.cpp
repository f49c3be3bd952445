#include "viewersession.h"

#include <algorithm>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

namespace somod::viewer {
namespace {

constexpr double objectSpacing = 2000;   // mm between the objects of a row
constexpr double actorDistance = 2500;   // mm from the row to the actor

// A scenario of objects in a row and one actor facing them, with no requests.
runtime::Scenario rowOfObjects(const std::vector<std::filesystem::path>& files)
{
    runtime::Scenario scenario;
    scenario.file = std::filesystem::current_path() / "soview";
    scenario.frames = std::numeric_limits<std::int64_t>::max();
    std::set<std::string> names;
    const double first = -objectSpacing * double(files.size() - 1) / 2;
    for (std::size_t i = 0; i < files.size(); ++i) {
        runtime::Scenario::Object object;
        object.file = std::filesystem::absolute(files[i]);
        // Named after the file, made unique with a number.
        object.name = files[i].stem().string();
        for (int n = 2; names.count(object.name); ++n)
            object.name = files[i].stem().string() + "_" + std::to_string(n);
        names.insert(object.name);
        object.position = runtime::Vector(first + objectSpacing * double(i), 0, 0);
        scenario.objects.push_back(object);
    }
    runtime::Scenario::Actor actor;
    actor.name = "actor";
    actor.position = runtime::Vector(0, 0, actorDistance);
    actor.yaw = 180;  // facing -z, the row
    scenario.actors.push_back(actor);
    return scenario;
}

}  // namespace

bool isScenarioFile(const std::filesystem::path& file)
{
    if (file.extension() != ".json")
        return false;
    std::ifstream in(file);
    const auto json = nlohmann::json::parse(in, nullptr, false);
    return json.is_object() && json.contains("objects");
}

std::unique_ptr<runtime::ScenarioPlayer> openForViewing(const std::vector<std::filesystem::path>& files,
                                                        std::vector<Diagnostic>& diagnostics)
{
    std::optional<runtime::Scenario> scenario;
    DiagnosticSink sink(files.size() == 1 ? files.front().string() : std::string());
    const auto scenarios = std::count_if(files.begin(), files.end(), isScenarioFile);
    if (scenarios > 0 && files.size() > 1)
        sink.error({}, "a scenario file opens alone, not with other files");
    else if (scenarios == 1)
        scenario = runtime::readScenario(files.front(), sink);
    else
        scenario = rowOfObjects(files);
    if (!scenario) {
        for (auto& diagnostic : sink.take())
            diagnostics.push_back(std::move(diagnostic));
        return nullptr;
    }
    auto player = std::make_unique<runtime::ScenarioPlayer>(std::move(*scenario), runtime::SceneOptions{});
    player->useActors(runtime::ScenarioPlayer::Actors::Articulated);
    const bool loaded = player->load(sink);
    for (auto& diagnostic : sink.take())
        diagnostics.push_back(std::move(diagnostic));
    return loaded ? std::move(player) : nullptr;
}

}  // namespace somod::viewer
