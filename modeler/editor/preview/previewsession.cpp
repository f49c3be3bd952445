#include "previewsession.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace somod::editor {
namespace {

constexpr double actorDistance = 2000;  // mm from the object's origin
constexpr double pi = 3.14159265358979323846;

}  // namespace

bool PreviewSession::setObject(const SmartObject& object, const std::string& fileName, std::vector<Diagnostic>& errors)
{
    std::vector<Diagnostic> diagnostics;
    auto compiled = runtime::Definition::compile(object, fileName, diagnostics);
    for (auto& d : diagnostics)
        if (d.severity == Severity::Error)
            errors.push_back(std::move(d));
    if (!compiled)
        return false;
    definition_ = std::move(compiled);
    fileName_ = fileName;
    // The same requests, to the same frame, with the object as it is now (a hot reload); the
    // timeline recorded again as far as it went.
    replay(frame(), furthest());
    return true;
}

void PreviewSession::setActorCount(int count)
{
    count = std::clamp(count, 0, maxActors);
    actors_.clear();
    for (int a = 0; a < count; ++a) {
        // Spread over the front half-circle (+z), facing the object.
        const double angle = count == 1 ? 0 : (-0.5 + double(a) / double(count - 1)) * pi * 0.75;
        runtime::Scenario::Actor actor;
        actor.name = "test" + std::to_string(a + 1);
        actor.position = runtime::Vector(actorDistance * std::sin(angle), 0, actorDistance * std::cos(angle));
        actor.yaw = angle * 180 / pi + 180;
        actors_.push_back(actor);
    }
    requests_.clear();
    replay(0, 0);
}

bool PreviewSession::ask(std::optional<std::size_t> actor, const std::string& interaction, std::string& error)
{
    if (!player_) {
        error = "the object is not valid";
        return false;
    }
    runtime::Scenario::Request request;
    request.actor = actor;
    request.object = 0;
    request.interaction = interaction;
    if (!player_->addRequest(request, error))
        return false;
    // The player goes on with the request (as one of the scenario's at this frame would be made);
    // what was recorded after this frame did not have it.
    request.frame = frame();
    requests_.push_back(request);
    record_->truncate(player_->scene());
    return true;
}

runtime::Scenario PreviewSession::scenario() const
{
    runtime::Scenario s;
    s.file = std::filesystem::path(fileName_).parent_path() / "preview.json";
    s.frames = std::max<std::int64_t>(frame(), 1);
    runtime::Scenario::Object object;
    object.name = fileName_.empty() ? std::string("object") : std::filesystem::path(fileName_).stem().string();
    object.file = fileName_;
    object.definition = definition_;
    s.objects.push_back(object);
    s.actors = actors_;
    s.requests = requests_;
    return s;
}

bool PreviewSession::load(const runtime::Scenario& scenario, std::string& error)
{
    if (scenario.objects.size() != 1) {
        error = "a preview has one object; this scenario has " + std::to_string(scenario.objects.size());
        return false;
    }
    if (scenario.actors.size() > std::size_t(maxActors)) {
        error = "a preview has at most " + std::to_string(maxActors) + " actors; this scenario has " +
                std::to_string(scenario.actors.size());
        return false;
    }
    actors_ = scenario.actors;
    requests_ = scenario.requests;
    replay(scenario.frames, scenario.frames);
    return true;
}

std::unique_ptr<runtime::ScenarioPlayer> PreviewSession::makePlayer()
{
    if (!definition_)
        return nullptr;
    auto scenario = this->scenario();
    scenario.frames = std::numeric_limits<std::int64_t>::max();
    runtime::SceneOptions options;
    options.trace = record_.get();
    auto player = std::make_unique<runtime::ScenarioPlayer>(std::move(scenario), options);
    player->useActors(runtime::ScenarioPlayer::Actors::Articulated);
    player->shareKit(kit_);
    DiagnosticSink sink(fileName_);
    if (!player->load(sink))
        return nullptr;
    kit_ = player->kit();
    return player;
}

void PreviewSession::replay(std::int64_t shown, std::int64_t recordTo)
{
    player_.reset();
    ++generation_;
    *record_ = PreviewRecord();
    player_ = makePlayer();
    if (!player_)
        return;
    std::vector<std::string> names;
    for (const auto& actor : actors_)
        names.push_back(actor.name);
    record_->begin(player_->scene(), 0, std::move(names), runtime::SceneOptions{}.reachToleranceMm);
    stepTo(recordTo);
    if (shown < recordTo) {  // recorded further than shown: shown by a player of its own
        player_ = makePlayer();
        stepTo(shown);
    }
}

void PreviewSession::stepTo(std::int64_t frame)
{
    while (player_ && player_->scene().frame() < frame)
        step();
}

void PreviewSession::step()
{
    if (!player_)
        return;
    player_->playOn();
    record_->sample(player_->scene());
}

int PreviewSession::stepToInstruction(int maxFrames)
{
    int frames = 0;
    while (player_ && frames < maxFrames) {
        step();
        ++frames;
        // On to an instruction, or to the end of the requests (nothing more to step to).
        if (!record_->lastExecuted().empty() || player_->finished())
            break;
    }
    return frames;
}

void PreviewSession::seek(std::int64_t frame)
{
    if (!player_ || frame < player_->scene().frame()) {
        // Played again from frame 0 (the record holds these frames already).
        ++generation_;
        player_ = makePlayer();
    }
    stepTo(frame);
}

void PreviewSession::restart()
{
    requests_.clear();
    replay(0, 0);
}

std::int64_t PreviewSession::frame() const
{
    return player_ ? player_->scene().frame() : 0;
}

bool PreviewSession::moveActor(std::size_t actor, const runtime::Vector& position)
{
    if (actor >= actors_.size())
        return false;
    auto& moved = actors_[actor];
    moved.position = position;
    // Facing the origin, as setActorCount places them (yaw 0 faces +z); on it, as it faced.
    if (position.x() != 0 || position.z() != 0)
        moved.yaw = std::atan2(-position.x(), -position.z()) * 180 / pi;
    replay(frame(), furthest());
    return true;
}

}  // namespace somod::editor
