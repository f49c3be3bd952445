#include "somod/runtime/scene.h"

#include <algorithm>
#include <cmath>

#include "somod/runtime/reach.h"

namespace somod::runtime {
namespace {

// A hint to bring the cache line at `address` in; it changes nothing else.
inline void prefetch(const void* address)
{
    __builtin_prefetch(address);
}

constexpr double pi = 3.14159265358979323846;

}  // namespace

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

// Whether the thread is to run now, as far as its watch tells.
inline bool Scene::due(const Active& active) const
{
    switch (active.watch) {
    case Watch::Run: return true;
    case Watch::User: return !userBusy_[active.key];
    case Watch::Command: return commandEnded_[active.place] != 0;
    case Watch::Pause: return frame_ > static_cast<std::int64_t>(active.key);
    case Watch::Finished: return false;
    }
    return true;
}

std::uint32_t Scene::place(std::shared_ptr<const Definition> definition, std::string name, const Vector& position,
                           double yawDegrees)
{
    const auto index = static_cast<std::uint32_t>(instances_.size());
    const double yaw = yawDegrees * pi / 180.0;
    const auto& control = definition->objectControl();
    instances_.emplace_back(std::move(name), std::move(definition), position, yaw);
    isAnimating_.push_back(0);
    for (const auto behavior : control)
        restarts_.push_back({index, behavior, frame_});
    return index;
}

std::uint32_t Scene::addUser(std::unique_ptr<SmartObjUser> user)
{
    users_.push_back(std::move(user));
    userRequest_.push_back(none);
    userWalks_.push_back(0);
    const auto index = static_cast<std::uint32_t>(users_.size() - 1);
    auto& busy = users_.back()->busy_;
    userBusy_.push_back(busy ? 1 : 0);
    busy.copy_ = &userBusy_;
    busy.index_ = index;
    userIndex_[users_.back().get()] = index;
    return index;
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

std::uint32_t Scene::walk(std::uint32_t user, const Vector& target, std::optional<double> yawDegrees)
{
    RequestState state;
    state.user = user;
    state.walkTo = target;
    if (yawDegrees)
        state.walkYaw = *yawDegrees * pi / 180.0;
    requests_.push_back(state);
    waiting_.push_back(static_cast<std::uint32_t>(requests_.size() - 1));
    return static_cast<std::uint32_t>(requests_.size() - 1);
}

bool Scene::stopWalk(std::uint32_t user)
{
    bool found = false;
    const auto stop = [this, &found](std::uint32_t id) {
        auto& state = requests_[id];
        state.status = RequestStatus::Stopped;
        state.reason = "the walk was stopped";
        state.ended = frame_;
        found = true;
    };
    std::erase_if(waiting_, [&](std::uint32_t id) {
        const auto& state = requests_[id];
        if (!state.walkTo || state.user != user)
            return false;
        stop(id);
        return true;
    });
    if (userRequest_[user] != none && userWalks_[user]) {
        // Sent where it stands, the user stops there (and is no longer busy).
        auto& walker = *users_[user];
        walker.goTo({walker.position(), walker.yaw(), false}, *this);
        stop(userRequest_[user]);
        userRequest_[user] = none;
        userWalks_[user] = 0;
    }
    return found;
}

void Scene::moveInstance(std::uint32_t instance, const Vector& position, double yawDegrees)
{
    instances_.at(instance).moveTo(position, yawDegrees * pi / 180.0);
}

void Scene::placeUser(std::uint32_t user, const Vector& position, double yawDegrees)
{
    users_.at(user)->setPose(position, yawDegrees * pi / 180.0);
}

bool Scene::idle() const
{
    if (!waiting_.empty())
        return false;
    for (const auto& active : active_)
        if (threads_[active.place].request != none)
            return false;
    return std::all_of(userRequest_.begin(), userRequest_.end(), [](std::uint32_t r) { return r == none; });
}

std::vector<Scene::ThreadState> Scene::threadStates() const
{
    std::vector<ThreadState> states;
    for (const auto& active : active_) {
        const Thread& thread = threads_[active.place];
        if (thread.finished || thread.stack.empty())
            continue;
        ThreadState state;
        state.request = thread.request;
        state.instance = thread.instance;
        state.user = thread.user;
        state.slot = thread.slot;
        state.root = thread.root;
        state.behavior = thread.stack.back().behavior;
        state.instruction = thread.stack.back().pc;
        switch (thread.wait) {
        case Wait::None: break;
        case Wait::User: state.waitingFor = "its user"; break;
        case Wait::Command: state.waitingFor = "a command"; break;
        case Wait::Variables: state.waitingFor = "variables"; break;
        case Wait::UserProperty: state.waitingFor = "a user property"; break;
        case Wait::Pause: state.waitingFor = "a pause"; break;
        }
        states.push_back(state);
    }
    return states;
}

std::vector<std::string_view> Scene::interactions(std::uint32_t index) const
{
    const auto& instance = instances_.at(index);
    const auto& definition = instance.definition();
    std::vector<std::string_view> available;
    for (std::size_t b = 0; b < definition.behaviors().size(); ++b)
        if (definition.available(static_cast<std::uint32_t>(b), instance.variables))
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
        if (user != none) {
            userRequest_[user] = id;
            userWalks_[user] = state.walkTo ? 1 : 0;
        }
        if (state.walkTo) {
            users_[user]->goTo({*state.walkTo, state.walkYaw.value_or(0), state.walkYaw.has_value()}, *this);
            continue;
        }
        const auto& instance = instances_[state.instance];
        const auto& definition = instance.definition();
        if (!definition.available(state.behavior, instance.variables)) {
            // It never runs, but it is traced like the others, with the thread it would have had.
            auto& thread = startThread(state.instance, state.behavior, user, id);
            thread.finished = true;
            thread.outcome = RequestStatus::Unavailable;
            thread.stack.clear();
            continue;
        }
        startThread(state.instance, state.behavior, user, id);
    }
    waiting_.resize(kept);
}

Scene::Thread& Scene::startThread(std::uint32_t instance, std::uint32_t behavior, std::uint32_t user,
                                  std::uint32_t request)
{
    std::uint32_t place = 0;
    if (!freeThreads_.empty()) {
        place = freeThreads_.back();
        freeThreads_.pop_back();
    } else {
        place = static_cast<std::uint32_t>(threads_.size());
        threads_.emplace_back();
        commandEnded_.push_back(0);
    }
    Thread& thread = threads_[place];
    // A fresh thread, keeping the memory of the stack of the one that was here before.
    auto stack = std::move(thread.stack);
    stack.clear();
    thread = Thread{};
    thread.stack = std::move(stack);
    thread.id = nextThreadId_++;
    thread.instance = instance;
    thread.user = user;
    thread.request = request;
    thread.root = behavior;
    thread.place = place;
    thread.stack.push_back({behavior, 0, false});
    active_.push_back({place, Watch::Run, 0, instance});
    if (request != none)
        event(thread, "request_start");
    return thread;
}

// One frame, in phases: the threads start and run, then the objects move, then the users
// (who may ride a part that moved), then the finished threads leave.
void Scene::step()
{
    restartObjectControl();
    startRequests();
    runThreads();
    animateObjects();
    moveUsers();
    endFinishedThreads();
    ++frame_;
}

// Object control behaviors start when the object is placed, and again the frame after they end.
void Scene::restartObjectControl()
{
    std::size_t kept = 0;
    for (const auto& restart : restarts_) {
        if (restart.frame <= frame_)
            startThread(restart.instance, restart.behavior, none, none);
        else
            restarts_[kept++] = restart;
    }
    restarts_.resize(kept);
}

// The scheduler (thesis 5.3): each thread that is due, in creation order, runs its local
// instructions up to its next long one.
// (A thread that runs reads its instance and its user, far apart in memory: those of the
// threads a few places ahead that look due are asked for while this one runs.)
// (Small scenes stay in the caches and need none of it.)
void Scene::runThreads()
{
    const bool fetchAhead = active_.size() > 4096;
    for (std::size_t k = 0; k < active_.size(); ++k) {
        if (fetchAhead && k + 12 < active_.size() && due(active_[k + 12])) {
            const auto& ahead = active_[k + 12];
            const auto* thread = reinterpret_cast<const char*>(&threads_[ahead.place]);
            prefetch(thread);
            prefetch(thread + 64);
            const auto& instance = instances_[ahead.instance];
            prefetch(&instance);
            prefetch(reinterpret_cast<const char*>(&instance) + 64);
            instance.prefetchState();
            if (ahead.watch == Watch::User)
                prefetch(users_[ahead.key].get());
        }
        auto& active = active_[k];
        if (!due(active))
            continue;
        Thread& thread = threads_[active.place];
        current_ = &thread;
        run(thread);
        watch(active, thread);
    }
    current_ = nullptr;
}

// Objects move, in index order. Only the instances a command moves are visited; those that
// started moving in this frame join. A command that ends marks its thread's place and is traced.
// (The instances are far apart in memory: the loop asks for the ones a few steps ahead to be
// fetched while it works on this one.)
void Scene::animateObjects()
{
    if (!startedAnimating_.empty()) {
        std::sort(startedAnimating_.begin(), startedAnimating_.end());
        const auto middle = static_cast<std::ptrdiff_t>(animating_.size());
        animating_.insert(animating_.end(), startedAnimating_.begin(), startedAnimating_.end());
        std::inplace_merge(animating_.begin(), animating_.begin() + middle, animating_.end());
        startedAnimating_.clear();
    }
    std::size_t stillAnimating = 0;
    const bool fetchInstances = instances_.size() > 2048;
    for (std::size_t k = 0; k < animating_.size(); ++k) {
        if (fetchInstances && k + 16 < animating_.size())
            prefetch(&instances_[animating_[k + 16]]);
        if (fetchInstances && k + 8 < animating_.size())
            instances_[animating_[k + 8]].prefetchMotion();
        const auto index = animating_[k];
        auto& instance = instances_[index];
        if (instance.animating()) {
            ended_.clear();
            instance.advance(ended_);
            for (const auto handle : ended_) {
                if (const auto place = instance.commandTag(handle); place != none)
                    commandEnded_[place] = 1;
                if (!options_.trace)
                    continue;
                const auto owner = instance.commandOwner(handle);
                const auto it = std::lower_bound(
                    active_.begin(), active_.end(), owner,
                    [this](const Active& active, std::uint32_t id) { return threads_[active.place].id < id; });
                if (it != active_.end() && threads_[it->place].id == owner)
                    event(threads_[it->place], "command_end",
                          instance.definition().commandName(instance.commandGroup(handle)));
            }
        }
        if (instance.animating())
            animating_[stillAnimating++] = index;
        else
            isAnimating_[index] = 0;
    }
    animating_.resize(stillAnimating);
}

// Each user advances a frame, in index order; a walk request ends when its user arrives.
// (The users are far apart in memory: those a few steps ahead are asked for meanwhile.)
void Scene::moveUsers()
{
    const double seconds = secondsPerFrame();
    const bool fetchUsers = users_.size() > 4096;
    for (std::size_t u = 0; u < users_.size(); ++u) {
        if (fetchUsers && u + 16 < users_.size()) {
            // A user that is not busy usually has little to do (a kinematic actor, one line).
            const auto* ahead = reinterpret_cast<const char*>(users_[u + 16].get());
            prefetch(ahead);
            if (userBusy_[u + 16])
                prefetch(ahead + 64);
        }
        // Then, that line there, what it says the user reads next (a walk's arc lengths).
        if (fetchUsers && u + 8 < users_.size() && userBusy_[u + 8])
            users_[u + 8]->prefetchUpdate();
        users_[u]->update(*this, seconds);
        if (userWalks_[u] && !users_[u]->busy()) {
            const auto request = userRequest_[u];
            requests_[request].status = RequestStatus::Done;
            requests_[request].ended = frame_;
            userRequest_[u] = none;
            userWalks_[u] = 0;
        }
    }
}

// Ended threads leave; object control ones start again at the next frame.
// (A thread finishes only while it runs, so its watch says whether it did.)
void Scene::endFinishedThreads()
{
    std::size_t kept = 0;
    for (const auto& active : active_) {
        if (active.watch != Watch::Finished) {
            active_[kept++] = active;
            continue;
        }
        endThread(threads_[active.place]);
        freeThreads_.push_back(active.place);
    }
    active_.resize(kept);
}

// What the thread waits for now that it stopped, for the scheduler's next look.
void Scene::watch(Active& active, const Thread& thread)
{
    active.watch = Watch::Run;
    if (thread.finished) {
        active.watch = Watch::Finished;
        return;
    }
    switch (thread.wait) {
    case Wait::User:
        active.watch = Watch::User;
        active.key = thread.user;
        break;
    case Wait::Command: active.watch = Watch::Command; break;
    case Wait::Pause:
        active.watch = Watch::Pause;
        active.key = thread.waitA;
        break;
    case Wait::None:
    case Wait::Variables:
    case Wait::UserProperty: break;
    }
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
    if (thread.user != none) {
        userRequest_[thread.user] = none;
        userWalks_[thread.user] = 0;
    }
    if (options_.trace) {
        TraceRecord record;
        record.frame = frame_;
        record.thread = thread.id;
        record.object = instance.name();
        record.actor = thread.user != none ? &users_[thread.user]->name() : nullptr;
        record.behavior = instance.definition().behaviors()[thread.root].name;
        record.event = "request_end";
        record.request = thread.request;
        record.instance = thread.instance;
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

// The part a gesture works on, if it names one.
std::optional<std::uint32_t> Scene::gesturePart(const GestureTask& task) const
{
    const auto& g = gesture(task.instance, task.gesture);
    if (g.part.empty())
        return std::nullopt;
    return instances_[task.instance].definition().names().find(FeatureKind::Part, g.part);
}

Affine Scene::gestureTarget(const GestureTask& task) const
{
    const auto& instance = instances_[task.instance];
    const auto& g = gesture(task.instance, task.gesture);
    const auto part = gesturePart(task);
    if (!part)
        return instance.frame() * toAffine(g.handMatrix);
    // A put aims where the hierarchy puts the part, not at the part riding in the hand.
    return (g.put ? instance.homeFrame(*part) : instance.partFrame(*part)) * toAffine(g.handMatrix);
}

void Scene::reachEnded(SmartObjUser& user, const GestureTask& task, const Affine& hand, double errorMm,
                       double errorDeg)
{
    const auto& g = gesture(task.instance, task.gesture);
    traceGesture(user, task, "reach_end", errorMm, errorDeg);
    if (reachesWithHand(g.algorithm) && errorMm > options_.reachToleranceMm) {
        refuseGesture(user, "gesture '" + g.name + "' out of reach by " + std::to_string(std::lround(errorMm)) + " mm");
        return;
    }
    auto& instance = instances_[task.instance];
    const auto part = gesturePart(task);
    if (!part || (!g.take && !g.put))
        return;
    const auto index = userIndex_.at(&user);
    const auto held = std::find_if(holdings_.begin(), holdings_.end(), [&](const Holding& h) {
        return h.instance == task.instance && h.part == *part;
    });
    if (g.take) {
        if (held != holdings_.end() || user.holding()) {
            refuseGesture(user, "take '" + g.name + "': " +
                                    (held != holdings_.end() ? "part '" + g.part + "' is held already"
                                                             : std::string("the hand holds a part already")));
            return;
        }
        holdings_.push_back({index, task.instance, *part, hand.inverse() * instance.partFrame(*part)});
        instance.carry(*part, instance.partFrame(*part));
        user.setHolding(Held{task.instance, *part, task.hand});
        traceGesture(user, task, "take");
        return;
    }
    if (held == holdings_.end() || held->user != index) {
        refuseGesture(user, "put '" + g.name + "': " + user.name() + " does not hold part '" + g.part + "'");
        return;
    }
    instance.setDown(*part, hand * held->offset);
    holdings_.erase(held);
    user.setHolding(std::nullopt);
    traceGesture(user, task, "put");
}

void Scene::handMoved(const SmartObjUser& user, const Affine& hand)
{
    const auto index = userIndex_.at(&user);
    for (const auto& h : holdings_)
        if (h.user == index)
            instances_[h.instance].carry(h.part, hand * h.offset);
}

void Scene::traceGesture(const SmartObjUser& user, const GestureTask& task, std::string_view event, double errorMm,
                         double errorDeg)
{
    if (!options_.trace)
        return;
    const Thread* thread = requestThread(user);
    const auto& g = gesture(task.instance, task.gesture);
    TraceRecord record;
    record.frame = frame_;
    record.thread = thread ? thread->id : 0;
    record.object = instances_[task.instance].name();
    record.actor = &user.name();
    if (thread)
        record.behavior = instances_[task.instance].definition().behaviors()[thread->stack.back().behavior].name;
    record.event = event;
    record.instance = task.instance;
    if (thread) {
        record.request = thread->request;
        record.behaviorIndex = thread->stack.back().behavior;
        record.instructionIndex = thread->stack.back().pc;
    }
    record.gesture = g.name;
    record.hand = task.hand == Hand::Left ? leftHandName : rightHandName;
    if (event != "reach_end")
        record.part = g.part;
    record.errorMm = errorMm;
    record.errorDeg = errorDeg;
    options_.trace->write(record);
}

// The thread of the request a user is performing, if any.
Scene::Thread* Scene::requestThread(const SmartObjUser& user)
{
    const auto request = userRequest_[userIndex_.at(&user)];
    if (request == none)
        return nullptr;
    for (const auto& active : active_)
        if (threads_[active.place].request == request)
            return &threads_[active.place];
    return nullptr;
}

// A take or put that cannot be done fails the request that asked for it (it ends at the
// thread's next turn); without a request it becomes a note.
void Scene::refuseGesture(const SmartObjUser& user, std::string reason)
{
    if (Thread* thread = requestThread(user))
        fail(*thread, std::move(reason));
    else
        notes_.push_back(user.name() + ": " + reason);
}

}  // namespace somod::runtime
