// AgWorld's actors: making them, walks, speeds, looks, clips, perception and the simple
// collision avoidance of avoidwalkcol (agworld.h, docs/aglib.md).
#include <algorithm>
#include <cmath>

#include "agactor.h"
#include "agchecks.h"
#include "somod/runtime/agworld.h"

namespace somod::runtime {

using namespace ag;

namespace {

Vector floorOf(const Vector& v)
{
    return {v.x(), 0, v.z()};
}

Vector heading(double yaw)
{
    return {std::sin(yaw), 0, std::cos(yaw)};
}

// The angle in degrees between a heading and the way to a point on the floor.
double degreesOff(const Vector& facing, const Vector& towards)
{
    return std::acos(std::clamp(facing.dot(towards.normalized()), -1.0, 1.0)) * 180 / pi;
}

// A clip by name: one vhloadkf loaded, or one the test actor has (resources/actors).
template <typename Body>
const actor::KeyframeMotion* clipOf(Body& body, const ActorKit* kit, std::string_view name)
{
    const auto clip = body.clips.find(name);
    if (clip != body.clips.end())
        return clip->second.get();
    return kit ? kit->keyframe(name) : nullptr;
}

}  // namespace

const ActorKit& AgWorld::kit()
{
    if (!kit_) {
        std::vector<Diagnostic> diagnostics;
        kit_ = ActorKit::load(options_.resources, diagnostics);
        if (!kit_) {
            const auto first = std::find_if(diagnostics.begin(), diagnostics.end(),
                                            [](const Diagnostic& d) { return d.severity == Severity::Error; });
            refuse("vhnew", "the test actor cannot be loaded from " + options_.resources.string() + ": " +
                                (first == diagnostics.end() ? std::string("no reason given") : first->toString()),
                   AgError::Kind::Runtime);
        }
    }
    return *kit_;
}

int AgWorld::newActor(std::string name, std::string_view inffile, double px, double pz, double ox, double oz)
{
    constexpr std::string_view function = "vhnew";
    outsidePythonFunc(function);
    coordinate(function, "px", px);
    coordinate(function, "pz", pz);
    const double yaw = facing(function, ox, oz).value_or(0) * pi / 180;
    const bool solid = inffile == "SOLID";
    if (!inffile.empty() && !solid)
        refuse(function, "inffile '" + std::string(inffile) +
                             "' is not an actor somod has: '' is the test actor, 'SOLID' a solid (kinematic) one");
    name = uniqueName(function, std::move(name), "vh" + std::to_string(objectCount()));
    auto body = std::make_unique<Actor>();
    const Vector position(px, currentY_, pz);
    std::unique_ptr<SmartObjUser> user;
    if (solid) {
        auto kinematic = std::make_unique<KinematicActor>(name, position, yaw);
        body->kinematic = kinematic.get();
        body->speed = kinematic->speed();
        user = std::move(kinematic);
    } else {
        kit();
        auto articulated = std::make_unique<ArticulatedActor>(name, position, yaw, kit_);
        articulated->useLook(useLook_);
        body->articulated = articulated.get();
        body->speed = articulated->speed();
        user = std::move(articulated);
    }
    const auto index = scene_->addUser(std::move(user));
    return add(true, index, std::move(name), std::move(body));
}

// A new walk takes the place of the one the actor is on (ACE's walk goes to its newest goal);
// an interaction running or asked for goes first, and the walk after it.
void AgWorld::walk(int vh, double px, double pz, double ox, double oz)
{
    constexpr std::string_view function = "vhwalk";
    outsidePythonFunc(function);
    coordinate(function, "px", px);
    coordinate(function, "pz", pz);
    const auto yaw = facing(function, ox, oz);
    const auto user = actorEntry(function, "vh", vh).index;
    if (!hasOpenInteraction(user))
        scene_->stopWalk(user);
    opened(scene_->walk(user, {px, currentY_, pz}, yaw));
}

bool AgWorld::walking(int vh) const
{
    const auto& e = actorEntry("vhwalking", "vh", vh);
    if (e.body->bodyWalking())
        return true;
    const auto& open = openOf(e.index);
    return std::any_of(open.begin(), open.end(), [&](std::uint32_t request) {
        const auto& state = scene_->requestState(request);
        return !state.ended_() && state.walkTo && state.user.value_or(none) == e.index;
    });
}

void AgWorld::setWalkSpeed(int vh, double linear, double angular)
{
    constexpr std::string_view function = "vhwalkspeed";
    finite(function, "lin", linear);
    finite(function, "ang", angular);
    if (linear < 0)
        refuse(function, "lin " + text(linear) + " is negative (mm per second; 0 keeps the speed)");
    if (angular < 0)
        refuse(function, "ang " + text(angular) + " is negative (degrees per second; 0 keeps the speed)");
    auto& body = actor(function, vh);
    if (linear > 0) {
        body.speed = linear;
        if (body.waiting == 0)
            body.setSpeed(linear);
    }
    if (angular > 0) {
        const double rate = angular * pi / 180;
        if (body.kinematic)
            body.kinematic->setTurnRate(rate);
        else
            body.articulated->setTurnRate(rate);
    }
}

void AgWorld::look(int vh, double x, double z, double y)
{
    constexpr std::string_view function = "vhlook";
    coordinate(function, "x", x);
    coordinate(function, "z", z);
    coordinate(function, "y", y);
    auto& body = actor(function, vh);
    body.look = Vector(x, y, z);
    if (body.articulated)
        body.articulated->lookAt(Eigen::Vector3d(x, y, z));
}

bool AgWorld::stop(int vh, std::string_view action)
{
    constexpr std::string_view function = "vhstop";
    auto& body = actor(function, vh);
    if (action == "walk") {
        outsidePythonFunc(function);
        return scene_->stopWalk(userOf(vh));
    }
    if (action == "look") {
        const bool looking = body.look.has_value();
        body.look.reset();
        if (body.articulated)
            body.articulated->lookAt(std::nullopt);
        return looking;
    }
    if (!body.articulated || !body.articulated->playing())
        return false;
    const auto* played = clipOf(body, kit_.get(), action);
    if (played != body.articulated->playing())
        return false;
    body.articulated->stopPlaying();
    return true;
}

void AgWorld::useLook(bool on)
{
    useLook_ = on;
    for (auto& e : entries_)
        if (e.actor && e.body->articulated)
            e.body->articulated->useLook(on);
}

// The others an actor perceives: seeable, within range on the floor, and within half the
// field of view either side of its facing; in id order.
std::vector<int> AgWorld::perceive(int vh, double range, double fov)
{
    constexpr std::string_view function = "vhperceive";
    finite(function, "range", range);
    finite(function, "fov", fov);
    if (fov > 360)
        refuse(function, "fov " + text(fov) + " is more than 360 degrees");
    auto& body = actor(function, vh);
    if (range >= 0)
        body.range = range;
    if (fov >= 0)
        body.fov = fov;
    const auto& self = entries_[static_cast<std::size_t>(vh)];
    const Vector eye = floorOf(objectPosition(self));
    const Vector facing = heading(objectYaw(self));
    std::vector<int> seen;
    for (int vo = 0; vo < objectCount(); ++vo) {
        const auto& other = entries_[static_cast<std::size_t>(vo)];
        if (vo == vh || !other.seeable)
            continue;
        const Vector towards = floorOf(objectPosition(other)) - eye;
        const double distance = towards.norm();
        if (distance > body.range)
            continue;
        if (distance < 1e-9 || degreesOff(facing, towards) <= body.fov / 2)
            seen.push_back(vo);
    }
    return seen;
}

void AgWorld::loadKeyframe(int vh, const std::string& name, const std::filesystem::path& file)
{
    constexpr std::string_view function = "vhloadkf";
    auto& body = actor(function, vh);
    if (!body.articulated)
        refuse(function, "vh " + std::to_string(vh) + " is a solid actor: it has no body to play keyframes");
    if (name.empty())
        refuse(function, "keyframe_name must not be empty");
    const auto path = findFile(function, "trk_file", file.string(), {options_.scriptFolder, options_.resources / "actors"});
    std::vector<Diagnostic> diagnostics;
    auto clip = kit_->readKeyframe(path, diagnostics);
    if (!clip)
        refuse(function, "trk_file '" + file.string() + "' is not a clip the actor plays: " +
                             (diagnostics.empty() ? std::string("no reason given") : diagnostics.front().toString()));
    auto& slot = body.clips[name];
    if (slot && body.articulated->playing() == slot.get())
        body.articulated->stopPlaying();  // it plays by address: not the clip that goes now
    slot = std::make_unique<actor::KeyframeMotion>(std::move(*clip));
}


void AgWorld::play(int vh, std::string_view name)
{
    constexpr std::string_view function = "vhplay";
    auto& body = actor(function, vh);
    if (!body.articulated)
        refuse(function, "vh " + std::to_string(vh) + " is a solid actor: it has no body to play keyframes");
    const auto* clip = clipOf(body, kit_.get(), name);
    if (!clip)
        refuse(function, "keyframe_name '" + std::string(name) + "' is not loaded for vh " + std::to_string(vh) +
                             " (vhloadkf loads one)");
    if (walking(vh) || hasOpenInteraction(userOf(vh)))
        refuse(function, "vh " + std::to_string(vh) + " is walking or in an interaction; it plays a keyframe "
                             "when it is free");
    body.articulated->play(*clip);
}

bool AgWorld::playing(int vh, std::string_view name) const
{
    constexpr std::string_view function = "vhplaying";
    const auto& body = actor(function, vh);
    if (!body.articulated)
        return false;
    const auto* clip = clipOf(body, kit_.get(), name);
    if (!clip)
        refuse(function, "keyframe_name '" + std::string(name) + "' is not loaded for vh " + std::to_string(vh) +
                             " (vhloadkf loads one)");
    return body.articulated->playing() == clip;
}

// avoidwalkcol.

void AgWorld::setAvoidance(const AgAvoidance& avoidance)
{
    constexpr std::string_view function = "avoidwalkcol";
    for (const auto& [argument, value] : {std::pair<const char*, double>{"range", avoidance.range},
                                          {"fov", avoidance.fov},
                                          {"gap", avoidance.gap}}) {
        finite(function, argument, value);
        if (value < 0)
            refuse(function, std::string(argument) + " " + text(value) + " is negative");
    }
    if (avoidance.fov > 360)
        refuse(function, "fov " + text(avoidance.fov) + " is more than 360 degrees");
    if (avoidance.freq < 1)
        refuse(function, "freq " + std::to_string(avoidance.freq) + " is not 1 or more (frames between looks)");
    if (avoidance.sleep < 0)
        refuse(function, "sleep " + std::to_string(avoidance.sleep) + " is negative");
    avoidance_ = avoidance;
    if (avoidance_.on)
        return;
    for (auto& e : entries_)
        if (e.actor && e.body->waiting > 0) {
            e.body->waiting = 0;
            e.body->setSpeed(e.body->speed);
        }
}

// Every `freq` frames each walking actor looks ahead: another walking actor within `range` and
// `fov`, or nearer than `gap` in front, makes it stand for `sleep` frames, unless that one is held
// up by it too and it has the smaller id (it has the right of way). Standing actors are walked
// through: there is no detour.
void AgWorld::avoidCollisions()
{
    for (auto& e : entries_)
        if (e.actor && e.body->waiting > 0 && --e.body->waiting == 0)
            e.body->setSpeed(e.body->speed);
    if (scene_->frame() % avoidance_.freq != 0)
        return;
    const auto inWay = [this](const Entry& walker, const Entry& other) {
        const Vector towards = floorOf(objectPosition(other) - objectPosition(walker));
        const double distance = towards.norm();
        if (distance > avoidance_.range)
            return false;
        if (distance < 1e-9)
            return true;
        const double off = degreesOff(heading(objectYaw(walker)), towards);
        return off <= avoidance_.fov / 2 || (distance < avoidance_.gap && off < 90);
    };
    std::vector<std::size_t> held;
    for (std::size_t a = 0; a < entries_.size(); ++a) {
        const auto& walker = entries_[a];
        if (!walker.actor || walker.body->waiting > 0 || !walker.body->bodyWalking())
            continue;
        for (std::size_t b = 0; b < entries_.size(); ++b) {
            const auto& other = entries_[b];
            if (b == a || !other.actor || !other.body->bodyWalking() || !inWay(walker, other))
                continue;
            if (a < b && other.body->waiting == 0 && inWay(other, walker))
                continue;
            held.push_back(a);
            break;
        }
    }
    for (const auto a : held) {
        auto& body = *entries_[a].body;
        body.waiting = avoidance_.sleep;
        if (body.waiting > 0)
            body.setSpeed(0);
    }
}

}  // namespace somod::runtime
