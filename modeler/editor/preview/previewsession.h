#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "somod/common/diagnostic.h"
#include "somod/common/smartobject.h"
#include "previewrecord.h"
#include "somod/runtime/scenario.h"

namespace somod::editor {

// A preview of the object being edited (issue 15, docs/modeler.md "Preview"): the object at the
// origin with 0 to 5 test actors around it, the requests asked for so far with their frames, and
// a frame. It is a scenario played by the runtime's ScenarioPlayer, and deterministic, so a frame
// is reached by playing the scenario again from frame 0: a seek back, and a hot reload after an
// edit (the object compiled anew, the same requests, the same frame), are that. What it played is
// recorded for the timeline (record()); a hot reload records it again to the furthest frame.
class PreviewSession {
public:
    static constexpr int maxActors = 5;

    // The object as it is now; false, with the validator's errors, when it is not valid (the
    // preview then keeps the last valid one).
    bool setObject(const SmartObject& object, const std::string& fileName, std::vector<Diagnostic>& errors);
    bool hasObject() const { return definition_ != nullptr; }
    // 0 to 5 test actors, standing 2 m from the object around its front, facing it. Restarts.
    void setActorCount(int count);
    int actorCount() const { return int(actors_.size()); }
    // Asks for an interaction of the object by an actor (or none) at the frame now; false with
    // the reason when it is not one the object offers.
    bool ask(std::optional<std::size_t> actor, const std::string& interaction, std::string& error);
    const std::vector<runtime::Scenario::Request>& requests() const { return requests_; }

    // One frame on; to frame `frame` (played again from 0 when it is behind); frame 0 with no requests.
    void step();
    // Frames on until a thread executes an instruction or every request has ended, at most
    // `maxFrames`; the frames played.
    // (What the last frame executed, for breakpoints: record().lastExecuted().)
    int stepToInstruction(int maxFrames = 25 * 60);
    void seek(std::int64_t frame);
    void restart();
    std::int64_t frame() const;
    // The furthest frame played since the requests last changed (what a timeline spans), and
    // what the preview did up to it.
    std::int64_t furthest() const { return record_->end(); }
    const PreviewRecord& record() const { return *record_; }


    // The simulation now (null without a valid object), and a number that changes whenever it is
    // a new one (played again from frame 0).
    const runtime::ScenarioPlayer* player() const { return player_.get(); }
    std::uint64_t generation() const { return generation_; }
    // The scenario the preview is, for `sotool play`: the object's file, the actors, the requests,
    // ending at the frame now. Saved (writeScenario), it replays the object as its file holds it.
    runtime::Scenario scenario() const;
    // A saved preview back: its actors (at most 5) and its requests of the object, played to its
    // last frame; false with the reason when it is not a preview of one object.
    bool load(const runtime::Scenario& scenario, std::string& error);

    // Test actor `actor` to stand at `position` (on the floor), turned to face the object's origin.
    // The actors changed: played again with the same requests to the same frame, recorded again
    // as far as it went. False when there is no such actor.
    bool moveActor(std::size_t actor, const runtime::Vector& position);

private:
    // A new simulation: recorded anew from frame 0 to `recordTo`, shown at `shown` (<= recordTo).
    void replay(std::int64_t shown, std::int64_t recordTo);
    // A player of the scenario at frame 0 (null when it cannot load), recording into record_.
    std::unique_ptr<runtime::ScenarioPlayer> makePlayer();
    void stepTo(std::int64_t frame);

    std::shared_ptr<const runtime::Definition> definition_;
    std::string fileName_;
    std::vector<runtime::Scenario::Actor> actors_;
    std::vector<runtime::Scenario::Request> requests_;
    std::unique_ptr<runtime::ScenarioPlayer> player_;
    // On the heap: the players' scenes write to it, and the session may move.
    std::unique_ptr<PreviewRecord> record_ = std::make_unique<PreviewRecord>();
    std::shared_ptr<const runtime::ActorKit> kit_;  // loaded once, shared by every player
    std::uint64_t generation_ = 0;
};

}  // namespace somod::editor
