// AgWorld: the ids, places, matrices and the simulation's clock (agworld.h). Smart objects are
// in agsmartobjects.cpp, actors in agactors.cpp.
#include "somod/runtime/agworld.h"

#include <algorithm>
#include <cmath>

#include "agactor.h"
#include "agchecks.h"
#include "somod/common/resourcefolder.h"

namespace somod::runtime {

using namespace ag;

AgWorld::AgWorld(AgWorldOptions options) : options_(std::move(options))
{
    if (!(options_.framesPerSecond > 0) || !std::isfinite(options_.framesPerSecond))
        refuse("AgWorld", "framesPerSecond must be a positive number, not " + text(options_.framesPerSecond));
    if (options_.resources.empty())
        options_.resources = resourceFolder();
    soPath_ = options_.soPath.empty() ? options_.resources / "templates" : options_.soPath;
    SceneOptions scene;
    scene.framesPerSecond = options_.framesPerSecond;
    scene.trustPython = options_.trustPython;
    scene.trace = options_.trace;
    if (options_.python)
        scene.python = [this](std::uint32_t instance, std::string_view call) { return runPythonFunc(instance, call); };
    ownScene_ = std::make_unique<Scene>(std::move(scene));
    scene_ = ownScene_.get();
}

AgWorld::AgWorld(Scene& scene, AgWorldOptions options) : options_(std::move(options)), scene_(&scene)
{
    options_.framesPerSecond = 1 / scene.secondsPerFrame();
    if (options_.resources.empty())
        options_.resources = resourceFolder();
    soPath_ = options_.soPath.empty() ? options_.resources / "templates" : options_.soPath;
    for (std::uint32_t i = 0; i < scene.instanceCount(); ++i)
        add(false, i, scene.instance(i).name());
    for (std::uint32_t i = 0; i < scene.userCount(); ++i) {
        auto body = std::make_unique<Actor>();
        body->kinematic = dynamic_cast<KinematicActor*>(&scene.user(i));
        body->articulated = dynamic_cast<ArticulatedActor*>(&scene.user(i));
        if (!body->kinematic && !body->articulated)
            continue;
        body->speed = body->kinematic ? body->kinematic->speed() : body->articulated->speed();
        add(true, i, scene.user(i).name(), std::move(body));
    }
}

std::optional<std::string> AgWorld::runPythonFunc(std::uint32_t instance, std::string_view call)
{
    if (!options_.python)
        return "no Python interpreter is available";
    current_ = idOfInstance(instance);
    inPythonFunc_ = true;
    struct Leave {
        bool& flag;
        ~Leave() { flag = false; }
    } leave{inPythonFunc_};
    return options_.python(current_, call);
}

void AgWorld::outsidePythonFunc(std::string_view function) const
{
    if (inPythonFunc_)
        refuse(function,
               "cannot be called from a PythonFunc: it would change the simulation in the middle of a frame",
               AgError::Kind::Runtime);
}

AgWorld::~AgWorld() = default;

std::string AgWorld::commandLine() const
{
    std::string line;
    for (const auto& arg : options_.args)
        line += (line.empty() ? "" : " ") + arg;
    return line;
}

void AgWorld::update(std::int64_t frames)
{
    outsidePythonFunc("update");
    if (frames < 0)
        refuse("update", "n must be 0 or more, not " + std::to_string(frames));
    for (std::int64_t i = 0; i < frames; ++i) {
        if (options_.poll && i % 25 == 24)
            options_.poll();
        step();
    }
}

// One frame: avoidance first (it holds walkers before they move), then the scene, then whoever
// shows it.
void AgWorld::step()
{
    if (avoidance_.on)
        avoidCollisions();
    scene_->step();
    const auto ended = [this](std::uint32_t request) { return scene_->requestState(request).ended_(); };
    std::erase_if(open_, ended);
    for (auto& open : openByUser_)
        std::erase_if(open, ended);
    if (options_.onFrame)
        options_.onFrame();
}

void AgWorld::opened(std::uint32_t request)
{
    open_.push_back(request);
    if (const auto user = scene_->requestState(request).user) {
        if (*user >= openByUser_.size())
            openByUser_.resize(*user + 1);
        openByUser_[*user].push_back(request);
    }
}

const std::vector<std::uint32_t>& AgWorld::openOf(std::uint32_t user) const
{
    static const std::vector<std::uint32_t> nothing;
    return user < openByUser_.size() ? openByUser_[user] : nothing;
}

std::int64_t AgWorld::lastFrame() const
{
    return scene_->frame();
}

void AgWorld::setCurrentY(double y)
{
    coordinate("setcury", "y", y);
    currentY_ = y;
}

// Ids.

const AgWorld::Entry& AgWorld::entry(std::string_view function, std::string_view argument, int vo) const
{
    if (vo < 0 || vo >= objectCount())
        refuse(function, std::string(argument) + " " + std::to_string(vo) + " does not exist (" +
                             (entries_.empty() ? std::string("there is no virtual object yet")
                                               : "the ids are 0 to " + std::to_string(objectCount() - 1)) +
                             ")");
    return entries_[static_cast<std::size_t>(vo)];
}

const AgWorld::Entry& AgWorld::actorEntry(std::string_view function, std::string_view argument, int vh) const
{
    const auto& e = entry(function, argument, vh);
    if (!e.actor)
        refuse(function, std::string(argument) + " " + std::to_string(vh) + " is not a virtual human (it is " +
                             describe(vh) + ")");
    return e;
}

const AgWorld::Entry& AgWorld::smartObject(std::string_view function, std::string_view argument, int so) const
{
    const auto& e = entry(function, argument, so);
    if (e.actor)
        refuse(function, std::string(argument) + " " + std::to_string(so) + " is not a smart object (it is " +
                             describe(so) + ")");
    return e;
}

AgWorld::Actor& AgWorld::actor(std::string_view function, int vh)
{
    actorEntry(function, "vh", vh);
    return *entries_[static_cast<std::size_t>(vh)].body;
}

const AgWorld::Actor& AgWorld::actor(std::string_view function, int vh) const
{
    return *actorEntry(function, "vh", vh).body;
}

std::string AgWorld::describe(int vo) const
{
    const auto& e = entries_[static_cast<std::size_t>(vo)];
    return (e.actor ? "the virtual human '" : "the smart object '") + name(vo) + "'";
}

std::string AgWorld::uniqueName(std::string_view function, std::string name, std::string_view fallback) const
{
    if (!name.empty()) {
        if (const auto taken = find(name); taken >= 0)
            refuse(function, "name '" + name + "' is taken by vo " + std::to_string(taken));
        return name;
    }
    name = fallback;
    for (int k = objectCount(); find(name) >= 0; ++k)
        name = std::string(fallback) + "_" + std::to_string(k);
    return name;
}

int AgWorld::add(bool actor, std::uint32_t index, std::string name, std::unique_ptr<Actor> body)
{
    const int id = objectCount();
    auto& ids = actor ? idOfUser_ : idOfInstance_;
    if (ids.size() <= index)
        ids.resize(index + 1, -1);
    ids[index] = id;
    byName_.emplace(std::move(name), id);
    entries_.push_back({actor, index, true, std::move(body)});
    return id;
}

int AgWorld::find(std::string_view name) const
{
    const auto found = byName_.find(name);
    return found == byName_.end() ? -1 : found->second;
}

const std::string& AgWorld::name(int vo) const
{
    const auto& e = entry("voname", "vo", vo);
    return e.actor ? scene_->user(e.index).name() : scene_->instance(e.index).name();
}

bool AgWorld::isActor(int vo) const
{
    return entry("voisvh", "vo", vo).actor;
}

bool AgWorld::isSmartObject(int vo) const
{
    return !entry("voisso", "vo", vo).actor;
}

std::uint32_t AgWorld::instanceOf(int so) const
{
    return smartObject("instanceOf", "so", so).index;
}

std::uint32_t AgWorld::userOf(int vh) const
{
    return actorEntry("userOf", "vh", vh).index;
}

int AgWorld::idOfInstance(std::uint32_t instance) const
{
    return instance < idOfInstance_.size() ? idOfInstance_[instance] : -1;
}

int AgWorld::idOfUser(std::uint32_t user) const
{
    return user < idOfUser_.size() ? idOfUser_[user] : -1;
}

// Places.

Vector AgWorld::objectPosition(const Entry& e) const
{
    return e.actor ? scene_->user(e.index).position() : scene_->instance(e.index).position();
}

double AgWorld::objectYaw(const Entry& e) const
{
    return e.actor ? scene_->user(e.index).yaw() : scene_->instance(e.index).yaw();
}

void AgWorld::setPlace(int vo, double x, double z, double ox, double oz, std::optional<double> y, double oy)
{
    constexpr std::string_view function = "vosetpos";
    coordinate(function, "x", x);
    coordinate(function, "z", z);
    if (y)
        coordinate(function, "y", *y);
    finite(function, "oy", oy);
    const auto yaw = facing(function, ox, oz);
    outsidePythonFunc(function);
    const auto& e = entry(function, "vo", vo);
    const Vector position(x, y.value_or(currentY_), z);
    const double degrees = yaw.value_or(objectYaw(e) * 180 / pi);
    if (!e.actor) {
        scene_->moveInstance(e.index, position, degrees);
        return;
    }
    if (hasOpenInteraction(e.index))
        refuse(function, "vo " + std::to_string(vo) + " is in an interaction; it can be moved once that has ended");
    scene_->stopWalk(e.index);
    scene_->placeUser(e.index, position, degrees);
}

AgPlace AgWorld::place(int vo) const
{
    const auto& e = entry("vogetpos", "vo", vo);
    const Vector p = objectPosition(e);
    const double yaw = objectYaw(e);
    // sin(pi/2) is 1 but cos(pi/2) is not quite 0: a facing's noise is dropped.
    const auto clean = [](double v) { return std::abs(v) < 1e-12 ? 0.0 : v; };
    return {p.x(), p.z(), clean(std::sin(yaw)), clean(std::cos(yaw)), p.y(), 0};
}

void AgWorld::setSeeable(int vo, bool seeable)
{
    entry("voseeable", "vo", vo);
    entries_[static_cast<std::size_t>(vo)].seeable = seeable;
}

// Matrices: an object's placement; a part of a smart object, or a joint of an articulated
// actor, relative to its parent (the object itself for a root) or to the world.

Affine AgWorld::localMatrix(int vo, const AgJoint& joint) const
{
    constexpr std::string_view function = "vogetlocalmat";
    const auto& e = entry(function, "vo", vo);
    if (!joint.given())
        return placement(objectPosition(e), objectYaw(e));
    const auto [world, parent] = jointFrames(function, vo, joint);
    return parent.inverse() * world;
}

Affine AgWorld::globalMatrix(int vo, const AgJoint& joint) const
{
    constexpr std::string_view function = "vogetglobalmat";
    const auto& e = entry(function, "vo", vo);
    if (!joint.given())
        return placement(objectPosition(e), objectYaw(e));
    return jointFrames(function, vo, joint).first;
}

std::pair<Affine, Affine> AgWorld::jointFrames(std::string_view function, int vo, const AgJoint& joint) const
{
    const auto& e = entries_[static_cast<std::size_t>(vo)];
    const Affine placed = placement(objectPosition(e), objectYaw(e));
    const auto pick = [&](std::vector<std::string> names) {
        if (!joint.name.empty()) {
            const auto found = std::find(names.begin(), names.end(), joint.name);
            if (found != names.end())
                return static_cast<int>(found - names.begin());
            std::string known;
            for (const auto& n : names)
                known += (known.empty() ? "" : ", ") + n;
            refuse(function, "jointid '" + joint.name + "' is not " + (e.actor ? "a joint" : "a part") + " of " +
                                 describe(vo) + "; it has " + (known.empty() ? std::string("none") : known));
        }
        if (joint.index >= static_cast<int>(names.size()))
            refuse(function, "jointid " + std::to_string(joint.index) + " is out of range: " + describe(vo) +
                                 " has " + std::to_string(names.size()) + (e.actor ? " joints" : " parts"));
        return joint.index;
    };
    if (!e.actor) {
        const auto& instance = scene_->instance(e.index);
        const auto& model = instance.definition().model();
        std::vector<std::string> names;
        for (const auto& part : model.parts)
            names.push_back(part.name);
        const auto part = static_cast<std::uint32_t>(pick(std::move(names)));
        const auto parent = instance.definition().parents()[part];
        return {scene_->partFrame(e.index, part),
                parent < 0 ? placed : scene_->partFrame(e.index, static_cast<std::uint32_t>(parent))};
    }
    const auto* body = e.body->articulated;
    if (!body)
        refuse(function, "vo " + std::to_string(vo) + " is a solid actor: it has no joints");
    const auto& skeleton = body->skeleton();
    std::vector<std::string> names;
    for (const auto& j : skeleton.joints())
        names.push_back(j.name);
    const int j = pick(std::move(names));
    std::vector<Eigen::Isometry3d> world;
    skeleton.forward(body->pose().root, body->pose().angles, world);
    const int parent = skeleton.joint(j).parent;
    return {Affine(world[static_cast<std::size_t>(j)].matrix()),
            parent < 0 ? placed : Affine(world[static_cast<std::size_t>(parent)].matrix())};
}

// What soview shows.

void AgWorld::setCamera(const AgView::Camera& camera)
{
    constexpr std::string_view function = "setcamera";
    const char* names[] = {"vx", "vy", "vz", "fx", "fy", "fz"};
    for (int i = 0; i < 3; ++i) {
        coordinate(function, names[i], camera.eye[i]);
        coordinate(function, names[i + 3], camera.focus[i]);
    }
    finite(function, "roll", camera.roll);
    finite(function, "fovx", camera.fovx);
    finite(function, "fovy", camera.fovy);
    view_.camera = camera;
}

void AgWorld::setLight(int id, const Vector& direction, const Vector& color)
{
    constexpr std::string_view function = "setlight";
    if (id != 0 && id != 1)
        refuse(function, "id " + std::to_string(id) + " is not a light (the ids are 0 and 1)");
    const char* axes[] = {"x", "y", "z"};
    const char* channels[] = {"r", "g", "b"};
    for (int i = 0; i < 3; ++i) {
        finite(function, axes[i], direction[i]);
        finite(function, channels[i], color[i]);
        if (color[i] < 0 || color[i] > 1)
            refuse(function, std::string(channels[i]) + " " + text(color[i]) + " is not between 0 and 1");
    }
    if (direction.norm() == 0)
        refuse(function, "x, y, z give no direction (all three are 0)");
    view_.lights[static_cast<std::size_t>(id)] = AgView::Light{direction, color};
}

}  // namespace somod::runtime
