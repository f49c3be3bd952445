#include "somod/runtime/scene.h"

#include <algorithm>

#include "somod/common/availability.h"

namespace somod::runtime {

std::string_view toString(RequestStatus status)
{
    switch (status) {
    case RequestStatus::Waiting:
    case RequestStatus::Running: return "running";
    case RequestStatus::Done: return "done";
    case RequestStatus::Unavailable: return "unavailable";
    case RequestStatus::Stopped: return "stopped";
    case RequestStatus::Failed: return "failed";
    }
    return "?";
}

Scene::Scene(SceneOptions options) : options_(std::move(options)) {}

Scene::~Scene() = default;

std::uint32_t Scene::place(std::shared_ptr<const Definition> definition, std::string name, const Vector& position,
                           double yawDegrees)
{
    const auto index = static_cast<std::uint32_t>(instances_.size());
    const double yaw = yawDegrees * 3.14159265358979323846 / 180.0;
    const auto& control = definition->objectControl();
    instances_.emplace_back(std::move(name), std::move(definition), position, yaw);
    for (const auto behavior : control)
        restarts_.push_back({index, behavior, frame_});
    return index;
}

std::uint32_t Scene::addUser(std::unique_ptr<SmartObjUser> user)
{
    users_.push_back(std::move(user));
    userRequest_.push_back(none);
    userIndex_[users_.back().get()] = static_cast<std::uint32_t>(users_.size() - 1);
    return static_cast<std::uint32_t>(users_.size() - 1);
}

std::optional<std::uint32_t> Scene::request(std::uint32_t instance, std::string_view behavior,
                                            std::optional<std::uint32_t> user, std::string& error)
{
    const auto& definition = instances_.at(instance).definition();
    const auto found = definition.behavior(behavior);
    if (!found || definition.behaviors()[*found].type != BehaviorType::UserSelectable) {
        std::string offered;
        for (const auto& b : definition.behaviors())
            if (b.type == BehaviorType::UserSelectable)
                offered += (offered.empty() ? "" : ", ") + std::string(b.name);
        error = std::string(found ? "'" + std::string(behavior) + "' is not user selectable"
                                  : "the object offers no interaction '" + std::string(behavior) + "'") +
                "; it offers: " + (offered.empty() ? "nothing" : offered);
        return std::nullopt;
    }
    RequestState state;
    state.user = user;
    state.instance = instance;
    state.behavior = *found;
    requests_.push_back(state);
    waiting_.push_back(static_cast<std::uint32_t>(requests_.size() - 1));
    return static_cast<std::uint32_t>(requests_.size() - 1);
}

std::uint32_t Scene::walk(std::uint32_t user, const Vector& target)
{
    RequestState state;
    state.user = user;
    state.walkTo = target;
    requests_.push_back(state);
    waiting_.push_back(static_cast<std::uint32_t>(requests_.size() - 1));
    return static_cast<std::uint32_t>(requests_.size() - 1);
}

bool Scene::idle() const
{
    if (!waiting_.empty())
        return false;
    for (const auto& thread : threads_)
        if (thread.request != none)
            return false;
    return std::all_of(userRequest_.begin(), userRequest_.end(), [](std::uint32_t r) { return r == none; });
}

std::vector<std::string_view> Scene::interactions(std::uint32_t index) const
{
    const auto& instance = instances_.at(index);
    const auto& definition = instance.definition();
    std::vector<std::string_view> available;
    for (std::size_t b = 0; b < definition.behaviors().size(); ++b)
        if (availability(definition.names(), definition.model().behaviors[b], instance.variables).available)
            available.push_back(definition.behaviors()[b].name);
    return available;
}

// Requests start in the order they were asked for, each once its user is free; a walk ends
// when the user arrives.
void Scene::startRequests()
{
    std::size_t kept = 0;
    for (const auto id : waiting_) {
        auto& state = requests_[id];
        const auto user = state.user.value_or(none);
        if (user != none && userRequest_[user] != none) {
            waiting_[kept++] = id;
            continue;
        }
        state.started = frame_;
        state.status = RequestStatus::Running;
        if (user != none)
            userRequest_[user] = id;
        if (state.walkTo) {
            users_[user]->goTo({*state.walkTo, 0, false}, *this);
            continue;
        }
        const auto& instance = instances_[state.instance];
        const auto& definition = instance.definition();
        const auto& behavior = definition.model().behaviors[state.behavior];
        if (!availability(definition.names(), behavior, instance.variables).available) {
            // It never runs, but it is traced like the others, with the thread it would have had.
            startThread(state.instance, state.behavior, user, id);
            auto& thread = threads_.back();
            thread.finished = true;
            thread.outcome = RequestStatus::Unavailable;
            thread.stack.clear();
            continue;
        }
        startThread(state.instance, state.behavior, user, id);
    }
    waiting_.resize(kept);
}

void Scene::startThread(std::uint32_t instance, std::uint32_t behavior, std::uint32_t user, std::uint32_t request)
{
    Thread thread;
    thread.id = nextThreadId_++;
    thread.instance = instance;
    thread.user = user;
    thread.request = request;
    thread.root = behavior;
    thread.stack.push_back({behavior, 0, false});
    threads_.push_back(std::move(thread));
    if (request != none)
        event(threads_.back(), "request_start");
}

void Scene::step()
{
    // Object control behaviors start when the object is placed, and again the frame after they end.
    std::size_t kept = 0;
    for (const auto& restart : restarts_) {
        if (restart.frame <= frame_)
            startThread(restart.instance, restart.behavior, none, none);
        else
            restarts_[kept++] = restart;
    }
    restarts_.resize(kept);
    startRequests();

    // Each thread in creation order runs its local instructions up to its next long one.
    for (auto& thread : threads_) {
        current_ = &thread;
        run(thread);
    }
    current_ = nullptr;

    // Objects move, then users (who may ride a part that moved).
    for (auto& instance : instances_) {
        if (!instance.animating())
            continue;
        ended_.clear();
        instance.advance(ended_);
        for (const auto handle : ended_) {
            if (!options_.trace)
                continue;
            const auto owner = instance.commandOwner(handle);
            const auto it = std::lower_bound(threads_.begin(), threads_.end(), owner,
                                             [](const Thread& t, std::uint32_t id) { return t.id < id; });
            if (it != threads_.end() && it->id == owner)
                event(*it, "command_end", instance.definition().commandName(instance.commandGroup(handle)));
        }
    }
    const double seconds = secondsPerFrame();
    for (std::size_t u = 0; u < users_.size(); ++u) {
        users_[u]->update(*this, seconds);
        const auto request = userRequest_[u];
        if (request != none && requests_[request].walkTo && !users_[u]->busy()) {
            requests_[request].status = RequestStatus::Done;
            requests_[request].ended = frame_;
            userRequest_[u] = none;
        }
    }

    // Ended threads leave; object control ones start again at the next frame.
    std::erase_if(threads_, [this](Thread& thread) {
        if (!thread.finished)
            return false;
        endThread(thread);
        return true;
    });
    ++frame_;
}

void Scene::endThread(Thread& thread)
{
    auto& instance = instances_[thread.instance];
    if (thread.slot != none)
        --instance.slotUsers[thread.slot];
    if (thread.request == none) {
        restarts_.push_back({thread.instance, thread.root, frame_ + 1});
        return;
    }
    auto& state = requests_[thread.request];
    state.status = thread.outcome;
    state.reason = thread.reason;
    state.ended = frame_;
    if (thread.user != none)
        userRequest_[thread.user] = none;
    if (options_.trace) {
        TraceRecord record;
        record.frame = frame_;
        record.thread = thread.id;
        record.object = instance.name();
        record.actor = thread.user != none ? &users_[thread.user]->name() : nullptr;
        record.behavior = instance.definition().behaviors()[thread.root].name;
        record.event = "request_end";
        record.status = toString(thread.outcome);
        record.reason = thread.reason;
        options_.trace->write(record);
    }
}

Affine Scene::instanceFrame(std::uint32_t instance) const
{
    return instances_[instance].frame();
}

Affine Scene::partFrame(std::uint32_t instance, std::uint32_t part) const
{
    return instances_[instance].partFrame(part);
}

const Gesture& Scene::gesture(std::uint32_t instance, std::uint32_t gesture) const
{
    return instances_[instance].definition().model().gestures[gesture];
}

bool Scene::partMoving(std::uint32_t instance, std::uint32_t part) const
{
    return instances_[instance].partMoving(part);
}

Affine Scene::gestureTarget(const GestureTask& task) const
{
    const auto& instance = instances_[task.instance];
    const auto& g = gesture(task.instance, task.gesture);
    const auto part = g.part.empty() ? std::nullopt : instance.definition().names().find(FeatureKind::Part, g.part);
    return (part ? instance.partFrame(*part) : instance.frame()) * toAffine(g.handMatrix);
}

void Scene::reachEnded(const SmartObjUser& user, const GestureTask& task, double errorMm, double errorDeg)
{
    if (!options_.trace)
        return;
    const auto index = userIndex_.at(&user);
    const auto request = userRequest_[index];
    const auto it = std::find_if(threads_.begin(), threads_.end(),
                                 [request](const Thread& t) { return t.request == request && request != none; });
    TraceRecord record;
    record.frame = frame_;
    record.thread = it != threads_.end() ? it->id : 0;
    record.object = instances_[task.instance].name();
    record.actor = &user.name();
    if (it != threads_.end())
        record.behavior = instances_[task.instance].definition().behaviors()[it->stack.back().behavior].name;
    record.event = "reach_end";
    record.gesture = gesture(task.instance, task.gesture).name;
    record.hand = task.hand == Hand::Left ? leftHandName : rightHandName;
    record.errorMm = errorMm;
    record.errorDeg = errorDeg;
    options_.trace->write(record);
}

}  // namespace somod::runtime
