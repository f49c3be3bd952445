#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "somod/common/resourcefolder.h"
#include "somod/runtime/actor/articulatedactor.h"
#include "somod/runtime/kinematicactor.h"
#include "somod/runtime/scenario.h"

namespace somod::runtime {
namespace {

constexpr double degreesPerRadian = 180.0 / 3.14159265358979323846;

// Rounded for a stable, readable final state (to `decimals` places: micrometres, millionths
// of a degree); dividing by a power of ten gives the double nearest the decimal.
double rounded(double value, int decimals)
{
    const double scale = std::pow(10.0, decimals);
    const double r = std::round(value * scale) / scale;
    return r == 0 ? 0.0 : r;
}

double degrees(double yaw)
{
    double d = std::fmod(yaw * degreesPerRadian, 360.0);
    if (d <= -180)
        d += 360;
    if (d > 180)
        d -= 360;
    return rounded(d, 6);
}

}  // namespace

ScenarioPlayer::ScenarioPlayer(Scenario scenario, SceneOptions options)
    : scenario_(std::move(scenario)), options_(std::move(options))
{
    options_.framesPerSecond = scenario_.framesPerSecond;
    options_.trustPython = options_.trustPython || scenario_.trustPython;
}

void ScenarioPlayer::useActors(Actors kind, std::filesystem::path resources)
{
    actors_ = kind;
    resources_ = resources.empty() ? resourceFolder() : std::move(resources);
}

bool ScenarioPlayer::load(DiagnosticSink& sink)
{
    scene_ = std::make_unique<Scene>(options_);
    // Each file is loaded once and shared by the instances placed from it.
    std::map<std::filesystem::path, std::shared_ptr<const Definition>> loaded;
    const auto folder = scenario_.file.parent_path();
    bool ok = true;
    for (const auto& object : scenario_.objects) {
        if (object.definition) {
            instances_.push_back(scene_->place(object.definition, object.name, object.position, object.yaw));
            continue;
        }
        const auto path = (object.file.is_absolute() ? object.file : folder / object.file).lexically_normal();
        auto& definition = loaded[path];
        if (!definition) {
            std::vector<Diagnostic> diagnostics;
            bool readable = false;
            definition = Definition::load(path, diagnostics, &readable);
            for (auto& diagnostic : diagnostics)
                sink.add(std::move(diagnostic));
            if (!readable) {
                sink.error(object.location, "cannot load object '" + object.name + "' from " + path.string());
                ok = false;
                continue;
            }
            if (!definition) {
                sink.error(object.location, "object '" + object.name + "' (" + path.string() +
                                                ") is not valid; it is refused");
                ok = false;
                continue;
            }
        }
        instances_.push_back(scene_->place(definition, object.name, object.position, object.yaw));
    }
    if (!ok)
        return false;
    if (actors_ == Actors::Articulated && !scenario_.actors.empty()) {
        // The body must load; a hand shape or an action file that does not is left out, with a warning.
        if (!kit_) {
            std::vector<Diagnostic> diagnostics;
            kit_ = ActorKit::load(resources_, diagnostics);
            for (auto& diagnostic : diagnostics) {
                if (kit_)
                    diagnostic.severity = Severity::Warning;
                sink.add(std::move(diagnostic));
            }
        }
        if (!kit_) {
            sink.error({}, "the articulated actor cannot be loaded from " + resources_.string());
            return false;
        }
        // A Keyframe gesture names a clip the actor has.
        for (const auto& [path, definition] : loaded) {
            if (!definition)
                continue;
            for (const auto& g : definition->model().gestures) {
                if (g.algorithm != "Keyframe" || kit_->keyframe(g.handShape))
                    continue;
                std::string known;
                for (const auto& [name, motion] : kit_->keyframes)
                    known += (known.empty() ? "" : ", ") + name;
                sink.add({Severity::Error, path.string(), g.handShapeLocation,
                          "gesture '" + g.name + "' plays the keyframe clip '" + g.handShape + "', which " +
                              (resources_ / "actors").string() + " does not hold (it holds " +
                              (known.empty() ? std::string("none") : known) + ")"});
                ok = false;
            }
        }
        if (!ok)
            return false;
    }
    for (const auto& actor : scenario_.actors)
        users_.push_back(scene_->addUser(makeActor(actor)));
    // Every interaction must be one its object offers, before anything runs.
    for (const auto& request : scenario_.requests) {
        if (!request.object)
            continue;
        const auto& definition = scene_->instance(instances_[*request.object]).definition();
        const auto behavior = definition.behavior(request.interaction);
        if (behavior && definition.behaviors()[*behavior].type == BehaviorType::UserSelectable)
            continue;
        std::string offered;
        for (const auto& b : definition.behaviors())
            if (b.type == BehaviorType::UserSelectable)
                offered += (offered.empty() ? "" : ", ") + std::string(b.name);
        sink.error(request.interactionLocation,
                   "object '" + scenario_.objects[*request.object].name + "' offers no interaction '" +
                       request.interaction + "'" + (behavior ? " (it is a private or object control behavior)" : "") +
                       "; it offers: " + (offered.empty() ? "nothing" : offered));
        ok = false;
    }
    issued_.assign(scenario_.requests.size(), none);
    return ok;
}

std::unique_ptr<SmartObjUser> ScenarioPlayer::makeActor(const Scenario::Actor& actor) const
{
    if (kit_) {
        ArticulatedActorOptions articulated;
        articulated.speed = actor.speed;
        return std::make_unique<ArticulatedActor>(actor.name, actor.position, actor.yaw / degreesPerRadian, kit_,
                                                  articulated);
    }
    KinematicActorOptions kinematic;
    kinematic.speed = actor.speed;
    return std::make_unique<KinematicActor>(actor.name, actor.position, actor.yaw / degreesPerRadian, kinematic);
}

std::optional<std::size_t> ScenarioPlayer::addActor(Scenario::Actor actor, std::string& error)
{
    for (const auto& other : scenario_.actors)
        if (other.name == actor.name) {
            error = "there is an actor '" + actor.name + "' already";
            return std::nullopt;
        }
    if (actors_ == Actors::Articulated && !kit_) {
        std::vector<Diagnostic> diagnostics;
        kit_ = ActorKit::load(resources_, diagnostics);
        if (!kit_) {
            error = "the articulated actor cannot be loaded from " + resources_.string();
            return std::nullopt;
        }
    }
    users_.push_back(scene_->addUser(makeActor(actor)));
    scenario_.actors.push_back(std::move(actor));
    return scenario_.actors.size() - 1;
}

bool ScenarioPlayer::addRequest(Scenario::Request request, std::string& error)
{
    if (request.actor && *request.actor >= scenario_.actors.size()) {
        error = "no such actor";
        return false;
    }
    if (request.walk && !request.actor) {
        error = "a walk needs an actor";
        return false;
    }
    if (!request.walk) {
        if (!request.object || *request.object >= scenario_.objects.size()) {
            error = "no such object";
            return false;
        }
        const auto& definition = scene_->instance(instances_[*request.object]).definition();
        const auto behavior = definition.behavior(request.interaction);
        if (!behavior || definition.behaviors()[*behavior].type != BehaviorType::UserSelectable) {
            error = "object '" + scenario_.objects[*request.object].name + "' offers no interaction '" +
                    request.interaction + "'";
            return false;
        }
    }
    // Made at the next frame, as the scenario's own requests are: advance() issues it.
    request.frame = scene_->frame();
    scenario_.requests.push_back(std::move(request));
    issued_.push_back(none);
    finished_ = false;
    return true;
}

// A request is made at its frame, once the request it waits for has ended.
void ScenarioPlayer::issueDueRequests()
{
    for (std::size_t i = 0; i < scenario_.requests.size(); ++i) {
        if (issued_[i] != none)
            continue;
        const auto& request = scenario_.requests[i];
        if (request.frame > scene_->frame())
            continue;
        if (request.after) {
            const auto other = issued_[*request.after];
            if (other == none || !scene_->requestState(other).ended_())
                continue;
        }
        const std::optional<std::uint32_t> user =
            request.actor ? std::optional(users_[*request.actor]) : std::nullopt;
        if (request.walk) {
            issued_[i] = scene_->walk(*user, *request.walk);
        } else {
            std::string error;
            issued_[i] = *scene_->request(instances_[*request.object], request.interaction, user, error);
        }
    }
}

void ScenarioPlayer::play(std::optional<std::int64_t> frames)
{
    const auto limit = frames.value_or(scenario_.frames);
    while (scene_->frame() < limit && !finished_)
        advance();
}

void ScenarioPlayer::playOn()
{
    if (finished_)
        scene_->step();
    else
        advance();
}

void ScenarioPlayer::advance()
{
    if (finished_)
        return;
    issueDueRequests();
    scene_->step();
    const bool allIssued = std::none_of(issued_.begin(), issued_.end(), [](std::uint32_t r) { return r == none; });
    finished_ = allIssued && scene_->idle();
}


std::string ScenarioPlayer::finalState() const
{
    using Json = nlohmann::ordered_json;
    Json state;
    state["frame"] = scene_->frame();
    Json objects = Json::object();
    for (std::size_t o = 0; o < scenario_.objects.size(); ++o) {
        const auto& instance = scene_->instance(instances_[o]);
        const auto& model = instance.definition().model();
        Json variables = Json::object();
        for (std::size_t v = 0; v < model.variables.size(); ++v)
            variables[model.variables[v].name] = instance.variables[v];
        Json parts = Json::object();
        const auto pairs = instance.definition().pairs();
        for (std::uint32_t p = 0; p < pairs.size(); ++p)
            if (instance.moved(p))
                parts[model.parts[pairs[p].part].name][model.actions[pairs[p].action].name] =
                    rounded(instance.parameter(p), 9);
        objects[instance.name()] = {{"variables", variables}, {"parts", parts}};
    }
    state["objects"] = objects;
    Json actors = Json::object();
    for (std::size_t a = 0; a < scenario_.actors.size(); ++a) {
        const auto& user = scene_->user(users_[a]);
        const auto p = user.position();
        Json attached = nullptr;
        if (const auto& attachment = user.attachment()) {
            const auto& instance = scene_->instance(attachment->instance);
            attached = {{"object", instance.name()},
                        {"part", instance.definition().model().parts[attachment->part].name}};
        }
        actors[user.name()] = {{"position", {rounded(p.x(), 3), rounded(p.y(), 3), rounded(p.z(), 3)}},
                               {"yaw", degrees(user.yaw())},
                               {"properties", user.properties()},
                               {"attached_to", attached}};
    }
    state["actors"] = actors;
    Json requests = Json::array();
    for (std::size_t i = 0; i < scenario_.requests.size(); ++i) {
        const auto& request = scenario_.requests[i];
        Json item = {{"index", i},
                     {"actor", request.actor ? Json(scenario_.actors[*request.actor].name) : Json(nullptr)},
                     {"object", request.object ? Json(scenario_.objects[*request.object].name) : Json(nullptr)},
                     {"interaction", request.walk ? Json(nullptr) : Json(request.interaction)}};
        if (request.walk)
            item["walk"] = {request.walk->x(), request.walk->y(), request.walk->z()};
        if (issued_[i] == none) {
            item["status"] = "running";
            item["reason"] = "not started: the frames ran out first";
        } else {
            const auto& status = scene_->requestState(issued_[i]);
            item["status"] = toString(status.status);
            item["reason"] = status.reason;
        }
        requests.push_back(item);
    }
    state["requests"] = requests;
    return state.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace somod::runtime
