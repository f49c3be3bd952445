#pragma once

// The world an aglib script acts on (thesis appendix 10.3; docs/aglib.md): ACE's Python
// interface as a C++ class over one Scene, so that the Python module, sotool script, and later
// the natural-language shell and soview's console, share one meaning of every call. It holds
// what ACE kept beside the simulation: the virtual-object ids (actors and smart objects in one
// id space, in creation order), the current y, the smart-object path, the command-line
// arguments, each actor's perception settings, which objects are seeable, and the smart object
// whose PythonFunc ran last. Millimetres; angles in degrees; (ox, oz) is a facing on the floor
// (yaw 0 faces +z, yaw 90 faces +x), (0, 0) meaning none given.

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "somod/runtime/scene.h"

namespace somod::runtime {

struct ActorKit;
class ArticulatedActor;
class KinematicActor;

// A refused aglib call: the Python exception it is raised as, and a message that names the
// function and the argument ("vhwalk: vh 7 is not a virtual human").
class AgError : public std::runtime_error {
public:
    enum class Kind { Type, Value, Runtime };
    AgError(Kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
    Kind kind() const { return kind_; }

private:
    Kind kind_;
};

struct AgWorldOptions {
    std::vector<std::string> args;       // what cmdline() returns, joined by spaces
    std::filesystem::path scriptFolder;  // relative object and clip files are looked for here too
    std::filesystem::path resources;     // the test actor, hands, actions (somod::resourceFolder())
    std::filesystem::path soPath;        // the first sopath (the resources' templates/)
    double framesPerSecond = 25;
    std::int64_t waitLimit = 15000;      // the frames sowait plays at most (10 minutes at 25 Hz)
    bool trustPython = false;            // PythonFunc may run (sotool script --trust)
    // Runs a PythonFunc's call for smart object `so` (sogetcur() is `so` meanwhile): nothing when
    // it ran, or the reason its request fails. Without it, PythonFunc is skipped and reported,
    // trusted or not.
    std::function<std::optional<std::string>(int so, std::string_view call)> python;
    // Called every 25 frames of a long call (update, sowait); it may throw to cut the call short
    // (Python's Ctrl-C).
    std::function<void()> poll;
    // Called after every frame played (update, sowait and the other calls that play frames), the
    // world consistent: a viewer draws the frame there and keeps its window going. It may throw to
    // cut the call short, as poll may.
    std::function<void()> onFrame;
    TraceSink* trace = nullptr;
};

// Where a virtual object is, as vogetpos gives it: x, z, the facing on the floor, y, and the
// facing's height (always 0: objects and actors stand upright).
struct AgPlace {
    double x = 0, z = 0, ox = 0, oz = 1, y = 0, oy = 0;
};

// A joint of an actor's skeleton (or a part of a smart object) by index or by name; neither
// (index -1, no name) is the object itself.
struct AgJoint {
    int index = -1;
    std::string name;
    bool given() const { return index >= 0 || !name.empty(); }
};

// avoidwalkcol's settings (docs/aglib.md says what they do).
struct AgAvoidance {
    bool on = false;
    double range = 1400;  // mm ahead
    double fov = 10;      // degrees, the whole angle
    double gap = 700;     // mm: nearer than this ahead, in any direction in front
    int freq = 3;         // a look every freq frames
    int sleep = 5;        // frames a walker waits
};

// What soview shows (viewfloor, viewaxis, setcamera, setlight); headless it is only kept.
struct AgView {
    bool floor = true;
    bool axis = false;
    struct Camera {
        Vector eye = Vector::Zero(), focus = Vector::Zero();
        double roll = 0, fovx = 45, fovy = -1;
    };
    std::optional<Camera> camera;
    struct Light {
        Vector direction = Vector::Zero(), color = Vector::Ones();
    };
    std::array<std::optional<Light>, 2> lights;
};

class AgWorld {
public:
    explicit AgWorld(AgWorldOptions options = {});
    // A world over a scene another owns (sotool play's, a viewer's), which must outlive it: the
    // scene's instances, then its actors (kinematic or articulated; other users are left out),
    // become ids 0, 1, ... The scene's own python hook is to call runPythonFunc; trustPython and
    // framesPerSecond are the scene's.
    AgWorld(Scene& scene, AgWorldOptions options);
    ~AgWorld();
    AgWorld(const AgWorld&) = delete;
    AgWorld& operator=(const AgWorld&) = delete;

    // The simulation.
    std::string commandLine() const;                // cmdline
    void update(std::int64_t frames = 1);           // update: frames at the fixed step
    std::int64_t lastFrame() const;                 // lastframe: the frames played so far
    void setCurrentY(double y);                     // setcury
    double currentY() const { return currentY_; }   // getcury
    void setAvoidance(const AgAvoidance& avoidance);  // avoidwalkcol
    const AgAvoidance& avoidance() const { return avoidance_; }

    // Virtual objects: actors and smart objects, ids 0, 1, ... in creation order.
    int objectCount() const { return static_cast<int>(entries_.size()); }  // numvos
    int find(std::string_view name) const;          // vofind: -1 when none
    const std::string& name(int vo) const;          // voname
    bool isActor(int vo) const;                     // voisvh
    bool isSmartObject(int vo) const;               // voisso
    // vosetpos: y defaults to the current y; a facing (0, 0) keeps the one it has.
    void setPlace(int vo, double x, double z, double ox = 0, double oz = 0, std::optional<double> y = std::nullopt,
                  double oy = 0);
    AgPlace place(int vo) const;                    // vogetpos
    void setSeeable(int vo, bool seeable);          // voseeable
    // vogetlocalmat, vogetglobalmat: relative to the parent joint (or part), and to the world.
    Affine localMatrix(int vo, const AgJoint& joint = {}) const;
    Affine globalMatrix(int vo, const AgJoint& joint = {}) const;

    // Actors.
    // vhnew: inffile "" is the articulated test actor, "SOLID" the kinematic one.
    int newActor(std::string name = {}, std::string_view inffile = {}, double px = 0, double pz = 0, double ox = 0,
                 double oz = 0);
    void walk(int vh, double px, double pz, double ox = 0, double oz = 0);  // vhwalk
    bool walking(int vh) const;                                              // vhwalking
    void setWalkSpeed(int vh, double linear, double angular = 0);            // vhwalkspeed: 0 keeps
    void look(int vh, double x, double z, double y = 1600);                 // vhlook
    bool stop(int vh, std::string_view action);                              // vhstop
    std::vector<int> perceive(int vh, double range = -1, double fov = -1);  // vhperceive
    void loadKeyframe(int vh, const std::string& name, const std::filesystem::path& file);  // vhloadkf
    void play(int vh, std::string_view name);                                // vhplay
    bool playing(int vh, std::string_view name) const;                       // vhplaying
    void useLook(bool on);                                                   // souselook

    // Smart objects.
    void setSoPath(const std::filesystem::path& folder);  // sopath
    const std::filesystem::path& soPath() const { return soPath_; }
    // sonew: the file relative to the smart-object path, then to the script's folder.
    int newSmartObject(std::string name, const std::string& file, double px = 0, double pz = 0, double ox = 0,
                       double oz = 0);
    // sointeract: by index when index >= 0, else by name, else the first available interaction.
    std::uint32_t interact(int so, int vh, std::string_view name = {}, int index = -1);
    bool interacting(int so, int vh = -1) const;   // sointeracting: vh -1 is anyone, or the object alone
    void wait(int so);                             // sowait
    // soexec, the object alone: index -1 takes the name, no name the first available interaction.
    std::uint32_t exec(int so, int index = -1, std::string_view name = {});
    int current() const { return current_; }       // sogetcur: -1 until a PythonFunc runs
    // Runs a PythonFunc's call of an instance with options().python: what the scene's hook does.
    // While it runs, sogetcur() is the caller, and the calls that change the simulation (update,
    // sowait, vhnew, sonew, sointeract, soexec, vosetpos, vhwalk, vhstop 'walk') are refused:
    // the scene is in the middle of a frame.
    std::optional<std::string> runPythonFunc(std::uint32_t instance, std::string_view call);
    bool inPythonFunc() const { return inPythonFunc_; }
    int interactionCount(int so) const;            // sonumbhs
    const std::string& interactionName(int so, int index) const;  // sobhname
    int variableCount(int so) const;               // sonumvars
    const std::string& variableName(int so, int index) const;     // sovarname
    double variable(int so, int index, std::string_view name = {}) const;  // sogetvar: by name when index < 0

    // What soview shows; nothing headless.
    void showFloor(bool on) { view_.floor = on; }  // viewfloor
    void showAxis(bool on) { view_.axis = on; }    // viewaxis
    void setCamera(const AgView::Camera& camera);  // setcamera
    void setLight(int id, const Vector& direction, const Vector& color);  // setlight: ids 0 and 1
    const AgView& view() const { return view_; }

    // For the programs built on it (the shells, the viewer).
    Scene& scene() { return *scene_; }
    const Scene& scene() const { return *scene_; }
    const AgWorldOptions& options() const { return options_; }
    std::uint32_t instanceOf(int so) const;   // the Scene's instance of a smart object
    std::uint32_t userOf(int vh) const;       // the Scene's user of an actor
    int idOfInstance(std::uint32_t instance) const;
    int idOfUser(std::uint32_t user) const;
    // The interactions of a smart object available now, in file order (what a shell offers).
    std::vector<std::string_view> availableInteractions(int so) const;

private:
    struct Actor;
    struct Entry {
        bool actor = false;
        std::uint32_t index = 0;  // the Scene's user or instance
        bool seeable = true;
        std::unique_ptr<Actor> body;  // actors only
    };

    // The entry of an id, or an AgError naming `function` and `argument` ("vh", "so", "vo").
    const Entry& entry(std::string_view function, std::string_view argument, int vo) const;
    const Entry& actorEntry(std::string_view function, std::string_view argument, int vh) const;
    Actor& actor(std::string_view function, int vh);
    const Actor& actor(std::string_view function, int vh) const;
    const Entry& smartObject(std::string_view function, std::string_view argument, int so) const;
    std::string describe(int vo) const;
    std::string uniqueName(std::string_view function, std::string name, std::string_view fallback) const;
    int add(bool actor, std::uint32_t index, std::string name, std::unique_ptr<Actor> body = nullptr);
    std::filesystem::path findFile(std::string_view function, std::string_view argument, const std::string& file,
                                   const std::vector<std::filesystem::path>& folders) const;
    std::shared_ptr<const Definition> loadDefinition(const std::filesystem::path& file);
    const ActorKit& kit();
    std::uint32_t ask(std::string_view function, int so, std::optional<int> vh, std::string_view name, int index);
    bool hasOpenInteraction(std::uint32_t user) const;
    void step();
    void outsidePythonFunc(std::string_view function) const;
    void avoidCollisions();
    Vector objectPosition(const Entry& entry) const;
    // A part's or a joint's frame in the world, and its parent's (the object's placement for a root).
    std::pair<Affine, Affine> jointFrames(std::string_view function, int vo, const AgJoint& joint) const;
    double objectYaw(const Entry& entry) const;

    AgWorldOptions options_;
    std::unique_ptr<Scene> ownScene_;
    Scene* scene_ = nullptr;  // ownScene_, or the one viewed
    std::vector<Entry> entries_;
    std::map<std::string, int, std::less<>> byName_;
    std::vector<int> idOfInstance_, idOfUser_;
    std::map<std::filesystem::path, std::shared_ptr<const Definition>> definitions_;
    std::shared_ptr<const ActorKit> kit_;
    std::vector<std::uint32_t> open_;  // requests made that have not ended
    // The same by the scene's user (requests made for no user are in open_ only): what vhwalking
    // and sointeracting ask each frame for each actor, without a look at every other's requests.
    std::vector<std::vector<std::uint32_t>> openByUser_;
    void opened(std::uint32_t request);
    const std::vector<std::uint32_t>& openOf(std::uint32_t user) const;
    std::filesystem::path soPath_;
    double currentY_ = 0;
    int current_ = -1;
    bool inPythonFunc_ = false;
    bool useLook_ = true;
    AgAvoidance avoidance_;
    AgView view_;
};

}  // namespace somod::runtime
