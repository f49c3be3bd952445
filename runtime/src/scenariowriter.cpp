#include <nlohmann/json.hpp>
#include <system_error>

#include "somod/runtime/scenario.h"

namespace somod::runtime {
namespace {

using Json = nlohmann::ordered_json;

Json point(const Vector& v)
{
    return Json::array({v.x(), v.y(), v.z()});
}

// An object's file as the written scenario names it: relative to the folder it is saved in,
// unless the two have no relative path (another drive or root).
std::string fileName(const Scenario& scenario, const Scenario::Object& object, const std::filesystem::path& folder)
{
    const auto absolute = (object.file.is_absolute() ? object.file : scenario.file.parent_path() / object.file)
                              .lexically_normal();
    std::error_code error;
    const auto relative = std::filesystem::relative(absolute, folder, error);
    return (error || relative.empty() ? absolute : relative).generic_string();
}

}  // namespace

std::string writeScenario(const Scenario& scenario, const std::filesystem::path& folder)
{
    Json root;
    root["frames"] = scenario.frames;
    root["fps"] = scenario.framesPerSecond;
    if (scenario.trustPython)
        root["trust_python"] = true;
    Json objects = Json::array();
    for (const auto& object : scenario.objects)
        objects.push_back({{"name", object.name},
                           {"file", fileName(scenario, object, folder)},
                           {"position", point(object.position)},
                           {"yaw", object.yaw}});
    root["objects"] = objects;
    Json actors = Json::array();
    for (const auto& actor : scenario.actors)
        actors.push_back(
            {{"name", actor.name}, {"position", point(actor.position)}, {"yaw", actor.yaw}, {"speed", actor.speed}});
    root["actors"] = actors;
    Json requests = Json::array();
    for (const auto& request : scenario.requests) {
        Json r;
        r["frame"] = request.frame;
        if (request.actor)
            r["actor"] = scenario.actors[*request.actor].name;
        if (request.walk) {
            r["walk"] = point(*request.walk);
        } else {
            r["object"] = scenario.objects[*request.object].name;
            r["interaction"] = request.interaction;
        }
        if (request.after)
            r["after"] = *request.after;
        requests.push_back(r);
    }
    root["requests"] = requests;
    return root.dump(2) + '\n';
}

}  // namespace somod::runtime
