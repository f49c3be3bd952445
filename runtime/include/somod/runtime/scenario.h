#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "somod/common/diagnostic.h"
#include "somod/runtime/scene.h"

namespace somod::runtime {

struct ActorKit;

// A scenario file for `sotool play` (SPEC.md section 7, docs/runtime.md): objects to place,
// actors, and the requests to make, each at a frame and optionally after another ended.
struct Scenario {
    struct Object {
        std::string name;
        std::filesystem::path file;  // relative names are relative to the scenario
        Vector position = Vector::Zero();
        double yaw = 0;  // degrees about +y
        SourceLocation location;
        // When set, this definition as it is, not the file read (a modeler's preview of the
        // object it edits, unsaved); `file` still names it.
        std::shared_ptr<const Definition> definition;
    };
    struct Actor {
        std::string name;
        Vector position = Vector::Zero();
        double yaw = 0;
        double speed = 1200;  // mm per second
        SourceLocation location;
    };
    struct Request {
        std::int64_t frame = 0;
        std::optional<std::size_t> actor;
        std::optional<std::size_t> object;
        std::string interaction;
        std::optional<Vector> walk;
        std::optional<std::size_t> after;
        SourceLocation location;
        SourceLocation interactionLocation;
    };

    std::filesystem::path file;
    std::int64_t frames = 3000;
    double framesPerSecond = 25;
    bool trustPython = false;
    std::vector<Object> objects;
    std::vector<Actor> actors;
    std::vector<Request> requests;
};

// Reads a scenario; reports every mistake with its line and column.
std::optional<Scenario> readScenario(const std::filesystem::path& file, DiagnosticSink& sink);
// The scenario as its file's text (the format readScenario reads), to be saved in `folder`: object
// files relative to it where they can be, requests naming actors and objects by name.
std::string writeScenario(const Scenario& scenario, const std::filesystem::path& folder);

// Plays a scenario in a scene: loads each object file once (an invalid object is refused
// with the validator's diagnostics), places the instances, adds the actors, makes the
// requests when they are due, and steps until every request has ended and only object
// control is left, or the frames run out.
class ScenarioPlayer {
public:
    ScenarioPlayer(Scenario scenario, SceneOptions options);

    // Which actor plays the scenario's actors: the kinematic one (no skeleton, exact hands) or
    // the articulated test actor of issue 4, with its resources folder (hands/, actions/,
    // actors/; by default somod::resourceFolder()). Call before load().
    enum class Actors { Kinematic, Articulated };
    void useActors(Actors kind, std::filesystem::path resources = {});
    // The articulated actors' resources already loaded (by an earlier player of the same
    // actors: a preview plays its scenario again and again); load() then does not read them.
    void shareKit(std::shared_ptr<const ActorKit> kit) { kit_ = std::move(kit); }
    const std::shared_ptr<const ActorKit>& kit() const { return kit_; }

    // False, with diagnostics, when an object cannot be loaded or a request names an
    // interaction its object does not offer.
    bool load(DiagnosticSink& sink);
    // Plays at most `frames` frames (the scenario's own count when not given).
    void play(std::optional<std::int64_t> frames = std::nullopt);
    // Plays one frame (a viewer's pace) unless finished: every request made and ended, and only
    // object control left. play() is advance() until finished or at the frame limit.
    void advance();
    bool finished() const { return finished_; }
    // One frame more, also once finished: the scenario's (advance), then the scene alone, object
    // control running on (what a viewer or a preview plays; a request added by addRequest makes
    // it the scenario's again).
    void playOn();

    // What a viewer adds while it plays (issue 14): an actor standing at its place now, and a
    // request made at the frame now (it starts at the next one, as a scenario's request whose
    // frame has come). Both become part of the scenario, so that written out (writeScenario)
    // it replays to the same end. Null or false with the reason when the actor's name is taken
    // or the request names no actor, object or offered interaction.
    std::optional<std::size_t> addActor(Scenario::Actor actor, std::string& error);
    bool addRequest(Scenario::Request request, std::string& error);

    // The final state as one JSON object (SPEC.md section 7).
    std::string finalState() const;
    const Scene& scene() const { return *scene_; }
    // The scene to go on with once the scenario is finished (a viewer's requests of its own).
    Scene& scene() { return *scene_; }
    const Scenario& scenario() const { return scenario_; }
    std::uint32_t requestId(std::size_t scenarioRequest) const { return issued_[scenarioRequest]; }

private:
    void issueDueRequests();
    std::unique_ptr<SmartObjUser> makeActor(const Scenario::Actor& actor) const;

    Scenario scenario_;
    SceneOptions options_;
    std::unique_ptr<Scene> scene_;
    std::vector<std::uint32_t> instances_;  // by scenario object
    std::vector<std::uint32_t> users_;      // by scenario actor
    std::vector<std::uint32_t> issued_;     // scene request of each scenario request, or none
    Actors actors_ = Actors::Kinematic;
    std::shared_ptr<const ActorKit> kit_;  // the articulated actors'
    bool finished_ = false;
    std::filesystem::path resources_;
};

}  // namespace somod::runtime
