#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "somod/runtime/scene.h"
#include "somod/runtime/trace.h"

namespace somod::editor {

// What a preview did, frame by frame, for its timeline (issue 15, docs/modeler.md "Timeline"):
// a row per request with the instruction its thread was at, a row per position slot with the
// user holding it, each variable's steps, the commands with the frames they ran, and the
// runtime's events. It is filled as the preview plays, from the scene's trace (a TraceSink) and
// from the scene after each frame (sample); frames it holds already (a preview played again to
// go back) are not recorded twice. Frames are the scene's: frame f is the one Scene::step plays
// when scene.frame() is f (its trace says frame f); what is sampled after it holds for f, and a
// span [from, to) covers the frames from <= f < to.
class PreviewRecord final : public runtime::TraceSink {
public:
    static constexpr std::uint32_t none = ~0u;

    // Frames [from, to) with the same value.
    struct Span {
        std::int64_t from = 0;
        std::int64_t to = 0;
    };
    // A request's thread at one instruction: (behavior, instruction) of the object's plans, and
    // the instruction's name ("" while the request waits to start or once it has ended).
    struct InstructionSpan : Span {
        std::uint32_t behavior = none;
        std::uint32_t instruction = none;
        std::string name;
    };
    struct RequestRow {
        std::uint32_t request = 0;  // the scene's request (the preview's request k is k)
        std::string label;          // "test1: open_1", "object: open"
        std::vector<InstructionSpan> spans;
        runtime::RequestStatus status = runtime::RequestStatus::Waiting;  // at the record's end
        std::string reason;
    };
    // A position slot and who was sent there (a user, by scene index): a span per user, so spans
    // of different users overlap when several were sent to the one slot.
    struct HolderSpan : Span {
        std::uint32_t user = none;
    };
    struct SlotRow {
        std::uint32_t slot = 0;  // into the model's positions
        std::string label;       // the position's name
        std::vector<HolderSpan> holders;
    };
    // A variable's value from a frame on.
    struct Step {
        std::int64_t frame = 0;
        double value = 0;
    };
    struct VariableRow {
        std::string name;
        std::vector<Step> steps;  // the first at frame 0
        double low = 0, high = 0;
    };
    // A command (DoCmd) from the frame it started to the frame it ended (`to` is the record's
    // end while it runs), started by request `request` (none for object control).
    struct CommandSpan : Span {
        std::string command;
        std::uint32_t request = none;
        std::uint32_t thread = 0;  // the scene's thread id
        bool running = false;
    };
    // What the runtime reported: a gesture's reach ending (its error), a request ending other
    // than done (unavailable, stopped, failed: its reason), a note (a skipped PythonFunc).
    struct Event {
        enum class Kind { Reach, Unavailable, Stopped, Failed, Note };
        Kind kind = Kind::Note;
        std::int64_t frame = 0;
        std::uint32_t request = none;
        std::uint32_t behavior = none;  // the instruction it is about, when known
        std::uint32_t instruction = none;
        double errorMm = 0;   // Reach
        bool error = false;   // a reach beyond the tolerance, a failure, unavailable
        std::string message;  // "gesture 'gest1' reached with 0.3 mm left", the reason...
    };

    // Starts an empty record of `scene`'s instance 0 (its variables and slots), with the
    // actors' names for the labels.
    void begin(const runtime::Scene& scene, std::uint32_t instance, std::vector<std::string> actorNames,
               double reachToleranceMm);
    // After each step of the scene: records the frame just played unless it is held already.
    void sample(const runtime::Scene& scene);
    // Forgets the frames from `scene`'s frame on (a request asked there: what came after did not
    // have it); the requests' rows as the scene has them now.
    void truncate(const runtime::Scene& scene);
    // TraceSink: the instructions and events of the frame being played.
    void write(const runtime::TraceRecord& record) override;

    // The frames held: 0 to end() (exclusive).
    std::int64_t end() const { return end_; }
    const std::vector<RequestRow>& requests() const { return requests_; }
    const std::vector<SlotRow>& positionSlots() const { return slots_; }  // (not slots(): a Qt macro)
    const std::vector<VariableRow>& variables() const { return variables_; }
    const std::vector<CommandSpan>& commands() const { return commands_; }
    const std::vector<Event>& events() const { return events_; }
    // An event in words, with the request it comes from: "test1: open_1: unavailable".
    std::string describe(const Event& event) const;

    // The instructions executed in the last frame played (held already or not): what a
    // breakpoint and "step to the next instruction" look at.
    struct Executed {
        std::uint32_t request = none;
        std::uint32_t behavior = none;
        std::uint32_t instruction = none;
    };
    const std::vector<Executed>& lastExecuted() const { return lastExecuted_; }

private:
    std::uint32_t instance_ = 0;
    std::vector<std::string> actorNames_;
    double tolerance_ = 50;
    std::int64_t end_ = 0;
    std::vector<RequestRow> requests_;
    std::vector<SlotRow> slots_;
    std::vector<VariableRow> variables_;
    std::vector<CommandSpan> commands_;
    std::vector<Event> events_;
    // The frame being played: its trace, kept until sample() knows whether it is new.
    std::vector<CommandSpan> startedNow_;
    struct Ended {
        std::string command;
        std::uint32_t thread;
    };
    std::vector<Ended> endedNow_;
    std::vector<std::uint32_t> movedOnNow_;  // threads that ran an instruction or ended
    std::vector<Event> eventsNow_;
    std::vector<Executed> executedNow_;
    std::vector<Executed> lastExecuted_;
};

}  // namespace somod::editor
