// bench_runtime: N concurrent interactions (plan threads) of actors with automatic doors and
// desks, stepped by the runtime (plan interpreter, scheduler, command animation, kinematic
// walking) side by side with a hand-written C++ version of the same behavior, the floor of
// what a compiled state machine costs (SPEC.md section 8).
//
// The world: N/4 automatic doors (templates/autodoor) with three actors each entering
// together, and N/4 desks (templates/desk) with one actor each running open_1, open_2,
// close_1, close_2 in turn; every object has its own actors, 6 m from its neighbours. Each
// group starts at a frame of its own in the first 100, so that the phases are spread. When an
// interaction ends its actor asks for the next one (a door actor enters again, from the
// side where it now stands), so that after the first frames every actor has one interaction
// running in every frame: exactly N plan threads, which the benchmark checks. The requests are
// made between frames, outside the timed region; Scene::step() is timed, one frame at a time.
// The runtime's frames and the hand-written ones take turns, repetition by repetition, and a
// third floor is physical: the bytes of state the behavior needs (the hand-written world's),
// read once at the bandwidth measured in the same run.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "benchreport.h"
#include "floors.h"
#include "interleaved.h"
#include "somod/formats/fileio.h"
#include "somod/runtime/definition.h"
#include "somod/runtime/kinematicactor.h"
#include "somod/runtime/scene.h"

namespace somod::bench {
namespace {

using runtime::Affine;
using runtime::Vector;
using runtime::none;

constexpr double pi = 3.14159265358979323846;
constexpr double framesPerSecond = 25;
constexpr std::int64_t stagger = 100;  // groups start in the first `stagger` frames
constexpr double spacing = 6000;        // mm between neighbouring objects

// The desk actor's interactions, in turn.
constexpr std::array<const char*, 4> deskCycle = {"open_1", "open_2", "close_1", "close_2"};

std::shared_ptr<const runtime::Definition> loadTemplate(const std::string& name)
{
    const auto path = std::string(SOMOD_SOURCE_DIR) + "/templates/" + name + "/" + name + ".so";
    auto read = readSmartObject(path);
    if (!read.ok())
        throw std::runtime_error("cannot read " + path);
    std::vector<Diagnostic> diagnostics;
    auto definition = runtime::Definition::compile(std::move(*read.object), path, diagnostics);
    if (!definition)
        throw std::runtime_error(path + " is not valid");
    return definition;
}

struct Templates {
    std::shared_ptr<const runtime::Definition> door = loadTemplate("autodoor");
    std::shared_ptr<const runtime::Definition> desk = loadTemplate("desk");
};

const Templates& templates()
{
    static const Templates loaded;
    return loaded;
}

// Where everything is, shared by both versions.
struct Layout {
    struct Group {
        bool door = false;
        Vector origin = Vector::Zero();
        std::int64_t start = 0;
        std::uint32_t firstActor = 0;
    };
    struct Actor {
        Vector position = Vector::Zero();
        double yaw = 0;
        std::uint32_t group = 0;
    };
    std::vector<Group> groups;
    std::vector<Actor> actors;
    std::vector<std::vector<std::uint32_t>> startingAt;  // groups by start frame

    explicit Layout(std::size_t interactions)
    {
        const std::size_t doors = interactions / 4;
        const std::size_t desks = interactions - 3 * doors;
        const std::size_t count = doors + desks;
        const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(count))));
        startingAt.resize(stagger);
        std::size_t doorsLeft = doors, desksLeft = desks;
        for (std::size_t g = 0; g < count; ++g) {
            Group group;
            // Doors and desks alternate while both are left.
            group.door = doorsLeft > 0 && (desksLeft == 0 || g % 2 == 0);
            (group.door ? doorsLeft : desksLeft)--;
            group.origin = Vector(static_cast<double>(g % side) * spacing, 0, static_cast<double>(g / side) * spacing);
            group.start = static_cast<std::int64_t>((g * 7919) % stagger);
            group.firstActor = static_cast<std::uint32_t>(actors.size());
            const auto index = static_cast<std::uint32_t>(groups.size());
            if (group.door) {
                // As in tests/scenarios/three_actors_through_the_door.json.
                actors.push_back({group.origin + Vector(-2500, 0, 150), pi / 2, index});
                actors.push_back({group.origin + Vector(-2700, 0, 600), pi / 2, index});
                actors.push_back({group.origin + Vector(-2900, 0, 300), pi / 2, index});
            } else {
                actors.push_back({group.origin + Vector(300, 0, 2500), pi, index});
            }
            startingAt[static_cast<std::size_t>(group.start)].push_back(index);
            groups.push_back(group);
        }
    }
    std::uint32_t actorsOf(const Group& group) const { return group.door ? 3 : 1; }
};

// What both versions report at the end, to check that they did the same.
struct Outcome {
    std::vector<Vector> positions;
    std::vector<double> yaws;
    std::vector<double> parts;      // door panels, desk drawers
    std::vector<double> variables;  // state_open, state_passing; open_1, open_2
    std::size_t completed = 0;      // interactions done
    std::size_t other = 0;          // interactions that ended otherwise (none expected)
};

// ---------------------------------------------------------------------------------------
// Ours: the runtime.

class RuntimeWorld {
public:
    explicit RuntimeWorld(const Layout& layout) : layout_(layout)
    {
        const auto& t = templates();
        for (const auto& group : layout.groups)
            instances_.push_back(scene_.place(group.door ? t.door : t.desk, "", group.origin, 0));
        for (const auto& actor : layout.actors)
            users_.push_back(scene_.addUser(std::make_unique<runtime::KinematicActor>("", actor.position, actor.yaw)));
        current_.assign(layout.actors.size(), none);
        cycle_.assign(layout.actors.size(), 0);
    }

    // Between frames: every actor whose interaction ended asks for its next one, then the
    // groups due to start at this frame ask for their first.
    void prepare()
    {
        asked_ = 0;
        for (std::uint32_t a = 0; a < current_.size(); ++a) {
            if (current_[a] == none)
                continue;
            const auto& state = scene_.requestState(current_[a]);
            if (!state.ended_())
                continue;
            ++(state.status == runtime::RequestStatus::Done ? completed_ : other_);
            ask(a);
        }
        const auto frame = scene_.frame();
        if (frame < stagger)
            for (const auto g : layout_.startingAt[static_cast<std::size_t>(frame)])
                for (std::uint32_t i = 0; i < layout_.actorsOf(layout_.groups[g]); ++i)
                    ask(layout_.groups[g].firstActor + i);
    }
    void step() { scene_.step(); }
    // The plan threads the next step runs: those left from the last frame and the requests
    // just made (each starts at once: its actor is free).
    std::size_t threads() const { return scene_.threadCount() + asked_; }
    std::int64_t frame() const { return scene_.frame(); }

    Outcome outcome() const
    {
        Outcome result;
        for (const auto u : users_) {
            result.positions.push_back(scene_.user(u).position());
            result.yaws.push_back(scene_.user(u).yaw());
        }
        for (std::size_t g = 0; g < layout_.groups.size(); ++g) {
            const auto& instance = scene_.instance(instances_[g]);
            const auto& definition = instance.definition();
            const auto& model = definition.model();
            const bool door = layout_.groups[g].door;
            for (const auto part : door ? std::array{"part1", "part2"} : std::array{"drawer1", "drawer2"})
                for (std::uint32_t p = 0; p < definition.pairs().size(); ++p)
                    if (model.parts[definition.pairs()[p].part].name == part)
                        result.parts.push_back(instance.parameter(p));
            for (const auto name : door ? std::array{"state_open", "state_passing"} : std::array{"open_1", "open_2"})
                result.variables.push_back(instance.variables[*definition.names().find(FeatureKind::Variable, name)]);
        }
        result.completed = completed_;
        result.other = other_;
        // Those that ended in the last frame, not asked again yet.
        for (const auto request : current_)
            if (request != none && scene_.requestState(request).ended_())
                ++(scene_.requestState(request).status == runtime::RequestStatus::Done ? result.completed
                                                                                      : result.other);
        return result;
    }

private:
    void ask(std::uint32_t actor)
    {
        const auto& group = layout_.groups[layout_.actors[actor].group];
        const char* behavior = group.door ? "enter" : deskCycle[cycle_[actor]++ % deskCycle.size()];
        std::string error;
        const auto id = scene_.request(instances_[layout_.actors[actor].group], behavior, users_[actor], error);
        if (!id)
            throw std::runtime_error(error);
        current_[actor] = *id;
        ++asked_;
    }

    const Layout& layout_;
    runtime::Scene scene_;
    std::vector<std::uint32_t> instances_;  // by group
    std::vector<std::uint32_t> users_;      // by actor
    std::vector<std::uint32_t> current_;    // each actor's request
    std::vector<std::uint32_t> cycle_;      // desk actors: the next interaction
    std::size_t completed_ = 0, other_ = 0;
    std::size_t asked_ = 0;
};

// ---------------------------------------------------------------------------------------
// The floor: the same behavior written by hand. Plain structs and a switch; the actors walk
// and reach as runtime::KinematicActor does (the same path, speed and turning), the doors and
// drawers move as the objects' commands say, and the threads are visited in the order they
// started, as the scheduler does (SPEC.md section 5), so that both versions give the same
// frames (checked at startup).
namespace handmade {

double wrapAngle(double angle)
{
    while (angle > pi)
        angle -= 2 * pi;
    while (angle < -pi)
        angle += 2 * pi;
    return angle;
}

Vector hermite(const Vector& p0, const Vector& m0, const Vector& p1, const Vector& m1, double u)
{
    const double u2 = u * u, u3 = u2 * u;
    return (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * m1;
}

Vector hermiteTangent(const Vector& p0, const Vector& m0, const Vector& p1, const Vector& m1, double u)
{
    const double u2 = u * u;
    return (6 * u2 - 6 * u) * p0 + (3 * u2 - 4 * u + 1) * m0 + (-6 * u2 + 6 * u) * p1 + (3 * u2 - 2 * u) * m1;
}

// Whether yawOf takes the direction's own yaw (it has a horizontal part).
bool hasYaw(const Vector& direction)
{
    return std::fabs(direction.x()) >= 2e-9 || std::fabs(direction.z()) >= 2e-9 ||
           !(std::hypot(direction.x(), direction.z()) < 1e-9);
}

// runtime::yawOf, by the same rule.
double yawOf(const Vector& direction, double fallback)
{
    return hasYaw(direction) ? std::atan2(direction.x(), direction.z()) : fallback;
}

bool turnTowards(double& yaw, double goal, double step)
{
    const double difference = wrapAngle(goal - yaw);
    if (std::fabs(difference) <= step) {
        yaw = goal;
        return true;
    }
    yaw = wrapAngle(yaw + std::copysign(step, difference));
    return false;
}

// The actor, walking as runtime::KinematicActor does, by the same method: while it walks, its
// point and heading are worked out when read (from the path parameter of the last frame, and
// the tangent of the last frame whose tangent has a heading), and the look-up in the arc
// lengths goes on from where it ended.
struct Walker {
    enum class Activity : std::uint8_t { Idle, TurnToPath, Walking, TurnToTarget, Reaching };
    static constexpr std::size_t samples = 24;
    static constexpr std::size_t unchecked = 5;

    Activity activity = Activity::Idle;
    bool busy = false;
    bool turn = false;
    bool positionPending = false, yawPending = false, arcSorted = false;
    std::uint8_t uncheckedCount = 0;
    int reachFrames = 0;
    int reachFrame = 0;
    double yaw = 0;
    double targetYaw = 0;
    double pathYaw = 0;
    double walked = 0;
    double total = 0;
    double pathU = 0;
    std::size_t upper = 0;
    std::array<double, unchecked> uncheckedU{};
    std::array<double, samples + 1> arc{};
    Vector start = Vector::Zero(), startTangent = Vector::Zero(), end = Vector::Zero(), endTangent = Vector::Zero();
    Vector position = Vector::Zero();
    Vector yawTangent = Vector::Zero();
    Vector target = Vector::Zero();

    void checkHeadings()
    {
        for (auto k = uncheckedCount; k-- > 0;) {
            const Vector tangent = hermiteTangent(start, startTangent, end, endTangent, uncheckedU[k]);
            if (hasYaw(tangent)) {
                yawTangent = tangent;
                yawPending = true;
                break;
            }
        }
        uncheckedCount = 0;
    }
    void resolve()
    {
        if (positionPending) {
            position = hermite(start, startTangent, end, endTangent, pathU);
            positionPending = false;
        }
        if (uncheckedCount > 0)
            checkHeadings();
        if (yawPending) {
            yaw = std::atan2(yawTangent.x(), yawTangent.z());
            yawPending = false;
        }
    }
    void goTo(const Vector& to, double toYaw, bool toTurn)
    {
        resolve();
        target = to;
        targetYaw = toYaw;
        turn = toTurn;
        busy = true;
        const Vector travel = to - position;
        if (travel.norm() < 1e-6) {
            arrive();
            return;
        }
        pathYaw = yawOf(travel, yaw);
        activity = std::fabs(wrapAngle(pathYaw - yaw)) > pi / 3 ? Activity::TurnToPath : Activity::Walking;
        if (activity == Activity::Walking)
            startWalking();
    }
    void startWalking()
    {
        resolve();
        start = position;
        end = target;
        const double length = (end - start).norm();
        startTangent = Vector(std::sin(yaw), 0, std::cos(yaw)) * length;
        endTangent = (end - start).normalized() * length;
        arc[0] = 0;
        Vector previous = start;
        for (std::size_t i = 1; i <= samples; ++i) {
            const Vector point = hermite(start, startTangent, end, endTangent, static_cast<double>(i) / samples);
            arc[i] = arc[i - 1] + (point - previous).norm();
            previous = point;
        }
        walked = 0;
        total = arc[samples];
        upper = 0;
        arcSorted = !std::isnan(total);
    }
    void arrive()
    {
        if (turn && wrapAngle(targetYaw - yaw) != 0) {
            activity = Activity::TurnToTarget;
            return;
        }
        activity = Activity::Idle;
        busy = false;
    }
    void walk(double distance)
    {
        walked += distance;
        if (walked >= total) {
            resolve();
            position = end;
            yaw = yawOf(end - start, yaw);
            yaw = yawOf(hermiteTangent(start, startTangent, end, endTangent, 1), yaw);
            arrive();
            return;
        }
        std::size_t k = upper;
        if (arcSorted && (k == 0 || !(walked < arc[k - 1]))) {
            while (k <= samples && !(walked < arc[k]))
                ++k;
        } else {
            k = static_cast<std::size_t>(std::upper_bound(arc.begin(), arc.end(), walked) - arc.begin());
        }
        upper = k;
        const auto i = std::max<std::size_t>(1, k);
        const double span = arc[i] - arc[i - 1];
        const double fraction = span > 0 ? (walked - arc[i - 1]) / span : 0;
        pathU = (static_cast<double>(i - 1) + fraction) / samples;
        positionPending = true;
        if (uncheckedCount == unchecked)
            checkHeadings();
        uncheckedU[uncheckedCount++] = pathU;
    }
    void reach(double travel)
    {
        busy = true;
        activity = Activity::Reaching;
        reachFrames = std::max(5, static_cast<int>(std::ceil(travel * 35.0 / 1000.0)));
        reachFrame = 0;
    }
    void update(double speed, double turnRate)
    {
        switch (activity) {
        case Activity::Idle: break;
        case Activity::TurnToPath:
            if (turnTowards(yaw, pathYaw, turnRate)) {
                activity = Activity::Walking;
                startWalking();
            }
            break;
        case Activity::Walking: walk(speed); break;
        case Activity::TurnToTarget:
            if (!turn || turnTowards(yaw, targetYaw, turnRate)) {
                activity = Activity::Idle;
                busy = false;
            }
            break;
        case Activity::Reaching:
            if (++reachFrame >= reachFrames) {
                activity = Activity::Idle;
                busy = false;
            }
            break;
        }
    }
};

// A part moved by a command from ini to end by inc per frame.
struct Slide {
    double value = 0;
    double end = 0;
    double step = 0;
    bool moving = false;

    void start(double ini, double to, double inc)
    {
        value = ini;
        if (ini == to) {
            moving = false;
            return;
        }
        end = to;
        step = std::copysign(inc, to - ini);
        moving = true;
    }
    // Returns true when it got to its end.
    bool advance()
    {
        value += step;
        if ((step > 0 && value >= end) || (step < 0 && value <= end)) {
            value = end;
            moving = false;
            return true;
        }
        return false;
    }
};

// What the floor knows of the objects, read once from the templates: the position slots
// and the desk's drawers and gestures.
struct Shapes {
    struct Slot {
        Vector point;
        Vector direction;
    };
    // The door: pos_in, pos_out, pos_in_2, pos_out_2, four slots each.
    std::array<std::array<Slot, 4>, 4> doorSlots;
    Vector nearSide, farSide;  // the first slot of pos_in and of pos_in_2
    double doorInc = 0.05;
    // The desk: pos1 and pos2, drawer1 and drawer2 (translation actions), gest1 and gest2.
    std::array<Slot, 2> deskSlots;
    std::array<Vector, 2> drawerTranslation;
    std::array<Affine, 2> hand;
    double drawerInc = 0.05;
    Vector restingLeftHand;  // in the actor's frame

    Shapes()
    {
        const auto& door = templates().door->model();
        const char* groups[] = {"pos_in", "pos_out", "pos_in_2", "pos_out_2"};
        for (std::size_t g = 0; g < 4; ++g) {
            std::size_t k = 0;
            for (const auto& p : door.positions)
                if (p.name == groups[g])
                    doorSlots[g].at(k++) = {runtime::toVector(p.point), runtime::toVector(p.direction)};
        }
        nearSide = doorSlots[0][0].point;
        farSide = doorSlots[2][0].point;
        doorInc = door.commands.front().inc;
        const auto& desk = templates().desk->model();
        const char* deskPositions[] = {"pos1", "pos2"};
        const char* gestures[] = {"gest1", "gest2"};
        for (std::size_t d = 0; d < 2; ++d) {
            for (const auto& p : desk.positions)
                if (p.name == deskPositions[d])
                    deskSlots[d] = {runtime::toVector(p.point), runtime::toVector(p.direction)};
            for (const auto& g : desk.gestures)
                if (g.name == gestures[d])
                    hand[d] = runtime::toAffine(g.handMatrix);
        }
        for (const auto& a : desk.actions)
            if (a.name == "translate")
                drawerTranslation[0] = drawerTranslation[1] = runtime::toAffine(a.matrix).translation();
        drawerInc = desk.commands.front().inc;
        const runtime::KinematicActorOptions options;
        restingLeftHand = Vector(options.arm.shoulderSide, options.arm.hangingHand, 150);
    }
};

const Shapes& shapes()
{
    static const Shapes s;
    return s;
}

struct Door {
    Affine frame;
    std::array<Slide, 2> panels;
    std::uint32_t command = 0;  // the command moving the panels, 0 when none
    std::uint32_t lastCommand = 0;
    double open = 0, passing = 0;
    std::array<std::array<std::uint32_t, 4>, 4> slotUsers{};
};

struct Desk {
    Affine frame;
    std::array<Slide, 2> drawers;
    std::array<double, 2> open{};
};

// One interaction of one actor.
struct Thread {
    enum class Step : std::uint8_t { Start, WalkIn, Opening, WalkOut, Closing, DeskWalk, DeskReach, DeskCommand };
    Step step = Step::Start;
    bool door = false;
    bool finished = false;
    std::uint8_t side = 0;       // door: 0 goes pos_in -> pos_out, 1 goes pos_in_2 -> pos_out_2
    std::int8_t group = -1;      // door: the slot the actor was last sent to (group, slot)
    std::uint8_t slot = 0;
    std::uint8_t behavior = 0;   // desk: the index in deskCycle
    std::uint32_t object = 0;    // door or desk
    std::uint32_t command = 0;   // door: the command it waits for
};

class World {
public:
    explicit World(const Layout& layout) : layout_(layout)
    {
        for (const auto& group : layout.groups) {
            if (group.door) {
                objectOf_.push_back(static_cast<std::uint32_t>(doors_.size()));
                doors_.push_back({runtime::placement(group.origin, 0), {}, 0, 0, 0, 0, {}});
            } else {
                objectOf_.push_back(static_cast<std::uint32_t>(desks_.size()));
                desks_.push_back({runtime::placement(group.origin, 0), {}, {}});
            }
        }
        for (const auto& actor : layout.actors) {
            Walker walker;
            walker.position = actor.position;
            walker.yaw = actor.yaw;
            walkers_.push_back(walker);
            Thread thread;
            thread.door = layout.groups[actor.group].door;
            thread.object = objectOf_[actor.group];
            thread.finished = true;
            threads_.push_back(thread);
        }
        cycle_.assign(layout.actors.size(), 0);
        const runtime::KinematicActorOptions options;
        const double seconds = 1.0 / framesPerSecond;
        speed_ = options.speed * seconds;
        turnRate_ = options.turnRate * seconds;
    }

    void prepare()
    {
        if (frame_ < stagger)
            for (const auto g : layout_.startingAt[static_cast<std::size_t>(frame_)])
                for (std::uint32_t i = 0; i < layout_.actorsOf(layout_.groups[g]); ++i)
                    begin(layout_.groups[g].firstActor + i);
    }

    void step()
    {
        for (const auto a : order_)
            run(a);
        for (auto& door : doors_) {
            if (!door.command)
                continue;
            bool done = false;
            for (auto& panel : door.panels)
                done = panel.advance() || done;
            if (done)
                door.command = 0;
        }
        for (auto& desk : desks_)
            for (auto& drawer : desk.drawers)
                if (drawer.moving)
                    drawer.advance();
        for (auto& walker : walkers_)
            walker.update(speed_, turnRate_);
        // Ended interactions leave; their actors ask for the next one, in actor order.
        ended_.clear();
        std::erase_if(order_, [this](std::uint32_t a) {
            if (!threads_[a].finished)
                return false;
            ended_.push_back(a);
            return true;
        });
        std::sort(ended_.begin(), ended_.end());
        for (const auto a : ended_) {
            ++completed_;
            end(a);
            begin(a);
        }
        ++frame_;
    }
    // The threads the next step runs.
    std::size_t threads() const { return order_.size(); }
    std::int64_t frame() const { return frame_; }

    Outcome outcome()
    {
        Outcome result;
        for (auto& walker : walkers_) {
            walker.resolve();
            result.positions.push_back(walker.position);
            result.yaws.push_back(walker.yaw);
        }
        for (std::size_t g = 0; g < layout_.groups.size(); ++g) {
            if (layout_.groups[g].door) {
                const auto& door = doors_[objectOf_[g]];
                result.parts.insert(result.parts.end(), {door.panels[0].value, door.panels[1].value});
                result.variables.insert(result.variables.end(), {door.open, door.passing});
            } else {
                const auto& desk = desks_[objectOf_[g]];
                result.parts.insert(result.parts.end(), {desk.drawers[0].value, desk.drawers[1].value});
                result.variables.insert(result.variables.end(), {desk.open[0], desk.open[1]});
            }
        }
        result.completed = completed_;
        return result;
    }

private:
    void begin(std::uint32_t a)
    {
        auto& thread = threads_[a];
        thread.step = Thread::Step::Start;
        thread.finished = false;
        thread.group = -1;
        if (!thread.door)
            thread.behavior = static_cast<std::uint8_t>(cycle_[a]++ % deskCycle.size());
        order_.push_back(a);
    }
    void end(std::uint32_t a)
    {
        auto& thread = threads_[a];
        if (thread.door && thread.group >= 0)
            --doors_[thread.object].slotUsers[static_cast<std::size_t>(thread.group)][thread.slot];
    }

    // UserGoTo on a door: the slot of the group with the fewest users (the first on a tie).
    void goToDoor(Thread& thread, Walker& walker, std::size_t group)
    {
        auto& door = doors_[thread.object];
        auto& users = door.slotUsers[group];
        std::size_t slot = 0;
        for (std::size_t s = 1; s < users.size(); ++s)
            if (users[s] < users[slot])
                slot = s;
        if (thread.group >= 0)
            --door.slotUsers[static_cast<std::size_t>(thread.group)][thread.slot];
        ++users[slot];
        thread.group = static_cast<std::int8_t>(group);
        thread.slot = static_cast<std::uint8_t>(slot);
        const auto& s = shapes().doorSlots[group][slot];
        const Vector direction = door.frame.linear() * s.direction;
        walker.resolve();
        walker.goTo(door.frame * s.point, yawOf(direction, walker.yaw), direction.norm() > 1e-9);
    }
    void startDoorCommand(Thread& thread, bool open)
    {
        auto& door = doors_[thread.object];
        const double inc = shapes().doorInc;
        for (auto& panel : door.panels)
            panel.start(open ? 0 : 1, open ? 1 : 0, inc);
        door.command = thread.command = ++door.lastCommand;
        thread.step = open ? Thread::Step::Opening : Thread::Step::Closing;
    }
    // After the walk in: the open behavior, then on to the far side.
    void arrivedIn(Thread& thread, Walker& walker)
    {
        auto& door = doors_[thread.object];
        door.passing += 1;
        if (door.open == 0) {
            door.open = 1;
            startDoorCommand(thread, true);
            return;
        }
        walkOut(thread, walker);
    }
    void walkOut(Thread& thread, Walker& walker)
    {
        thread.step = Thread::Step::WalkOut;
        goToDoor(thread, walker, thread.side == 0 ? 1 : 3);
        if (!walker.busy)
            arrivedOut(thread);
    }
    // After the walk out: the close behavior, by the last one through.
    void arrivedOut(Thread& thread)
    {
        auto& door = doors_[thread.object];
        door.passing -= 1;
        if (door.open != 1 || door.passing != 0) {
            thread.finished = true;
            return;
        }
        door.open = 0;
        startDoorCommand(thread, false);
    }

    void deskGoTo(Thread& thread, Walker& walker)
    {
        const auto& desk = desks_[thread.object];
        const auto& s = shapes().deskSlots[thread.behavior % 2];
        const Vector direction = desk.frame.linear() * s.direction;
        walker.resolve();
        walker.goTo(desk.frame * s.point, yawOf(direction, walker.yaw), direction.norm() > 1e-9);
        thread.step = Thread::Step::DeskWalk;
        if (!walker.busy)
            deskReach(thread, walker);
    }
    void deskReach(Thread& thread, Walker& walker)
    {
        const auto& desk = desks_[thread.object];
        const std::size_t d = thread.behavior % 2;
        Affine displacement = Affine::Identity();
        displacement.translation() = shapes().drawerTranslation[d] * desk.drawers[d].value;
        const Vector target = (desk.frame * displacement * shapes().hand[d]).translation();
        walker.resolve();
        const Vector rest = runtime::placement(walker.position, walker.yaw) * shapes().restingLeftHand;
        walker.reach((target - rest).norm());
        thread.step = Thread::Step::DeskReach;
    }

    void run(std::uint32_t a)
    {
        auto& thread = threads_[a];
        auto& walker = walkers_[a];
        switch (thread.step) {
        case Thread::Step::Start:
            if (thread.door) {
                // UserGetClosest pos tmp pos_in,pos_in_2, then go_1_2 or go_2_1.
                const auto& door = doors_[thread.object];
                walker.resolve();
                const double near = (door.frame * shapes().nearSide - walker.position).norm();
                const double far = (door.frame * shapes().farSide - walker.position).norm();
                thread.side = far < near ? 1 : 0;
                thread.step = Thread::Step::WalkIn;
                goToDoor(thread, walker, thread.side == 0 ? 0 : 2);
                if (!walker.busy)
                    arrivedIn(thread, walker);
            } else {
                auto& desk = desks_[thread.object];
                const std::size_t d = thread.behavior % 2;
                const bool opening = thread.behavior < 2;
                if (desk.open[d] != (opening ? 0 : 1)) {  // CheckVar open_k false / true
                    thread.finished = true;
                    return;
                }
                deskGoTo(thread, walker);
            }
            return;
        case Thread::Step::WalkIn:
            if (!walker.busy)
                arrivedIn(thread, walker);
            return;
        case Thread::Step::Opening:
            if (doors_[thread.object].command != thread.command)
                walkOut(thread, walker);
            return;
        case Thread::Step::WalkOut:
            if (!walker.busy)
                arrivedOut(thread);
            return;
        case Thread::Step::Closing:
            if (doors_[thread.object].command != thread.command)
                thread.finished = true;
            return;
        case Thread::Step::DeskWalk:
            if (!walker.busy)
                deskReach(thread, walker);
            return;
        case Thread::Step::DeskReach:
            if (!walker.busy) {
                auto& desk = desks_[thread.object];
                const std::size_t d = thread.behavior % 2;
                const bool opening = thread.behavior < 2;
                if (opening)
                    desk.open[d] = 1;
                desk.drawers[d].start(opening ? 0 : 1, opening ? 1 : 0, shapes().drawerInc);
                thread.step = Thread::Step::DeskCommand;
            }
            return;
        case Thread::Step::DeskCommand: {
            auto& desk = desks_[thread.object];
            const std::size_t d = thread.behavior % 2;
            if (desk.drawers[d].moving)
                return;
            if (thread.behavior >= 2)
                desk.open[d] = 0;
            thread.finished = true;
            return;
        }
        }
    }

    const Layout& layout_;
    std::vector<std::uint32_t> objectOf_;  // by group
    std::vector<Door> doors_;
    std::vector<Desk> desks_;
    std::vector<Walker> walkers_;          // by actor
    std::vector<Thread> threads_;          // by actor
    std::vector<std::uint32_t> order_;     // running threads, in the order they started
    std::vector<std::uint32_t> ended_;
    std::vector<std::uint32_t> cycle_;
    double speed_ = 0, turnRate_ = 0;      // per frame
    std::int64_t frame_ = 0;
    std::size_t completed_ = 0;
};

}  // namespace handmade

// ---------------------------------------------------------------------------------------

// Both versions, from the same start, must give the same frames: the same positions and
// headings of every actor, the same door panels and drawers, the same variables and the same
// number of interactions done. Returns how many values differ.
template <typename A, typename B>
std::size_t compare(const A& a, const B& b, double& largest)
{
    std::size_t differences = 0;
    largest = 0;
    const auto check = [&](double x, double y) {
        if (x != y) {
            ++differences;
            largest = std::max(largest, std::fabs(x - y));
        }
    };
    for (std::size_t i = 0; i < a.positions.size(); ++i)
        for (int k = 0; k < 3; ++k)
            check(a.positions[i][k], b.positions[i][k]);
    for (std::size_t i = 0; i < a.yaws.size(); ++i)
        check(a.yaws[i], b.yaws[i]);
    for (std::size_t i = 0; i < a.parts.size(); ++i)
        check(a.parts[i], b.parts[i]);
    for (std::size_t i = 0; i < a.variables.size(); ++i)
        check(a.variables[i], b.variables[i]);
    check(static_cast<double>(a.completed), static_cast<double>(b.completed));
    return differences;
}

// The two worlds of one size, both alive so that their frames can take turns (the largest
// takes a few hundred MB each): made and warmed up by the first repetition, stepped on by the
// next ones. The heap bytes each holds are measured around its making.
struct Measured {
    std::size_t interactions = 0;
    std::unique_ptr<Layout> layout;
    std::unique_ptr<RuntimeWorld> runtime;
    std::unique_ptr<handmade::World> handwritten;
    std::size_t runtimeBytes = 0, handwrittenBytes = 0;
};

Measured& measured(std::size_t interactions, std::int64_t warmup)
{
    static Measured current;
    if (current.interactions == interactions)
        return current;
    current = {};
    templates();  // shared by every size, not part of a world
    current.interactions = interactions;
    current.layout = std::make_unique<Layout>(interactions);
    auto before = heapBytesInUse();
    current.runtime = std::make_unique<RuntimeWorld>(*current.layout);
    for (std::int64_t f = 0; f < warmup; ++f) {
        current.runtime->prepare();
        current.runtime->step();
    }
    current.runtimeBytes = heapBytesInUse() - before;
    before = heapBytesInUse();
    current.handwritten = std::make_unique<handmade::World>(*current.layout);
    for (std::int64_t f = 0; f < warmup; ++f) {
        current.handwritten->prepare();
        current.handwritten->step();
    }
    current.handwrittenBytes = heapBytesInUse() - before;
    return current;
}

// The fewest and the most threads a measured frame ran, by benchmark.
std::map<std::string, std::pair<std::size_t, std::size_t>>& threadRange()
{
    static std::map<std::string, std::pair<std::size_t, std::size_t>> range;
    return range;
}

struct Sizes {
    std::size_t interactions;
    std::int64_t frames;  // measured frames per repetition
};

std::string name(bool ours, std::size_t interactions)
{
    return std::string(ours ? "runtime/" : "floor/") + std::to_string(interactions);
}

// The time this thread has spent on its core (what a frame costs on one core, whatever else
// runs on the machine; on an idle machine it is the wall-clock time).
double cpuSeconds()
{
    timespec now{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

// Each iteration one frame of one world (the requests between frames untimed).
template <typename World>
void stepFrames(benchmark::State& state, World& world, const std::string& benchmarkName)
{
    std::size_t fewest = SIZE_MAX, most = 0;
    for (auto _ : state) {
        world.prepare();
        const std::size_t threads = world.threads();
        const double start = cpuSeconds();
        world.step();
        state.SetIterationTime(cpuSeconds() - start);
        fewest = std::min(fewest, threads);
        most = std::max(most, threads);
    }
    auto& range = threadRange().try_emplace(benchmarkName, SIZE_MAX, 0).first->second;
    range = {std::min(range.first, fewest), std::max(range.second, most)};
}

// The runtime's frames, the hand-written floor's and the bandwidth floor's for one size, in turn:
// runtime, floor, bandwidth, runtime, ... The bandwidth floor reads once the bytes of state the
// behavior needs: the hand-written world's heap, whose arrays its frames walk. (The
// runtime's own heap is no floor: it holds more than a frame touches.)
Medians measureSize(const Sizes& size, int repetitions, std::int64_t warmup, std::size_t& runtimeBytes,
                    std::size_t& handwrittenBytes)
{
    auto& world = measured(size.interactions, warmup);
    runtimeBytes = world.runtimeBytes;
    handwrittenBytes = world.handwrittenBytes;
    StreamFloor stream(world.handwrittenBytes, 0);
    const auto frames = [&size](benchmark::internal::Benchmark& b) { b.UseManualTime()->Iterations(size.frames); };
    Interleaved runs(benchmark::kMillisecond);
    const auto ours = name(true, size.interactions), floor = name(false, size.interactions);
    runs.add(ours, [&world, ours](benchmark::State& state) { stepFrames(state, *world.runtime, ours); }, frames);
    runs.add(floor, [&world, floor](benchmark::State& state) { stepFrames(state, *world.handwritten, floor); },
             frames);
    runs.add(
        "bandwidth/" + std::to_string(size.interactions),
        [&stream](benchmark::State& state) {
            for (auto _ : state) {
                const double start = cpuSeconds();
                benchmark::DoNotOptimize(stream.run());
                state.SetIterationTime(cpuSeconds() - start);
            }
        },
        frames);
    return runs.run(repetitions);
}

// Runs both versions of a small world side by side and compares what they did.
bool checkFloor(std::size_t interactions, std::int64_t frames)
{
    const Layout layout(interactions);
    RuntimeWorld ours(layout);
    handmade::World handwritten(layout);
    std::size_t fewest = SIZE_MAX;
    for (std::int64_t f = 0; f < frames; ++f) {
        ours.prepare();
        handwritten.prepare();
        if (f >= stagger)
            fewest = std::min({fewest, ours.threads(), handwritten.threads()});
        ours.step();
        handwritten.step();
    }
    double largest = 0;
    const auto a = ours.outcome();
    const auto b = handwritten.outcome();
    const auto differences = compare(a, b, largest);
    std::printf("floor check: %zu interactions, %lld frames: %zu interactions done, %zu ended otherwise, "
                "at least %zu threads after frame %lld; runtime and floor %s (%zu values differ, largest by %g)\n",
                interactions, static_cast<long long>(frames), a.completed, a.other, fewest,
                static_cast<long long>(stagger), differences == 0 ? "agree exactly" : "DIFFER", differences, largest);
    return differences == 0 && a.other == 0 && fewest == interactions;
}

}  // namespace
}  // namespace somod::bench

int main(int argc, char** argv)
{
    using namespace somod::bench;
    const bool quick = takeQuickFlag(argc, argv);
    benchmark::Initialize(&argc, argv);

    const bool agree = checkFloor(1000, quick ? 400 : 1500);
    // Warm-up: every group has started by frame 100; by 250 the interactions are mixed.
    const std::int64_t warmup = 250;
    const int repetitions = quick ? 3 : 7;
    const std::vector<Sizes> sizes = quick ? std::vector<Sizes>{{1'000, 100}, {10'000, 20}, {100'000, 5}}
                                           : std::vector<Sizes>{{1'000, 500}, {10'000, 200}, {100'000, 50}};
    std::vector<Comparison> results, bandwidth;
    std::optional<double> largestFrameMs, largestFloorMs;
    for (const auto& size : sizes) {
        std::size_t runtimeBytes = 0, handwrittenBytes = 0;
        const Medians t = measureSize(size, repetitions, warmup, runtimeBytes, handwrittenBytes);
        const auto n = static_cast<double>(size.interactions);
        const std::string count = size.interactions == 1'000    ? "1,000"
                                  : size.interactions == 10'000 ? "10,000"
                                                                : "100,000";
        // Medians are milliseconds per frame; ns per thread per frame is 1e6 / n of that.
        const auto perThread = [&](const std::string& benchmarkName) { return t.per(benchmarkName, n / 1e6); };
        results.push_back({"cost per plan thread per frame, " + count + " concurrent interactions",
                           perThread(name(true, size.interactions)), perThread(name(false, size.interactions)),
                           "hand-written C++ state machine (same behavior, same frames)", "ns/thread/frame", 3.0});
        const auto streamMs = t.at("bandwidth/" + std::to_string(size.interactions));
        char floorName[160];
        std::snprintf(floorName, sizeof floorName,
                      "floor: the behavior's %.1f MB of state read once at %.1f GB/s (the runtime holds %.1f MB)",
                      static_cast<double>(handwrittenBytes) / 1e6,
                      streamMs ? static_cast<double>(handwrittenBytes) / (*streamMs * 1e6) : 0.0,
                      static_cast<double>(runtimeBytes) / 1e6);
        bandwidth.push_back({"frame vs its state's bytes at measured bandwidth, " + count + " concurrent interactions",
                             perThread(name(true, size.interactions)),
                             perThread("bandwidth/" + std::to_string(size.interactions)), floorName,
                             "ns/thread/frame", std::nullopt});
        if (size.interactions == 100'000) {
            largestFrameMs = t.at(name(true, size.interactions));
            largestFloorMs = t.at(name(false, size.interactions));
        }
    }
    benchmark::Shutdown();
    results.insert(results.end(), bandwidth.begin(), bandwidth.end());
    results.push_back({"100,000 concurrent interactions, one frame", largestFrameMs, 5.0, "target 5 ms per frame",
                       "ms", 1.0});
    bool constant = true;
    for (const auto& [benchmarkName, range] : threadRange()) {
        const auto n = std::stoul(benchmarkName.substr(benchmarkName.find('/') + 1));
        std::printf("%s: %zu to %zu plan threads in each measured frame\n", benchmarkName.c_str(), range.first,
                    range.second);
        constant = constant && range.first == n && range.second == n;
    }
    if (largestFloorMs)
        std::printf("floor, 100,000 concurrent interactions, one frame: %.3f ms\n", *largestFloorMs);
    if (!agree || !constant)
        std::printf("WARNING: %s\n", !agree ? "the floor and the runtime did not do the same"
                                             : "the number of concurrent interactions was not constant");
    return printReport("bench_runtime", results);
}
