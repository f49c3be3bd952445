#include "previewrecord.h"

#include <algorithm>
#include <cstdio>

namespace somod::editor {
namespace {

// Extends the last span of `spans` to frame f + 1 when it holds `same` and ends at f, or starts
// a new one [f, f + 1).
template <typename S, typename Same>
void extend(std::vector<S>& spans, std::int64_t f, S value, Same same)
{
    if (!spans.empty() && spans.back().to == f && same(spans.back(), value)) {
        spans.back().to = f + 1;
        return;
    }
    value.from = f;
    value.to = f + 1;
    spans.push_back(std::move(value));
}

// A variable's range: its lowest and highest step.
void setRange(PreviewRecord::VariableRow& row)
{
    const auto [low, high] = std::minmax_element(row.steps.begin(), row.steps.end(), [](const auto& a, const auto& b) {
        return a.value < b.value;
    });
    row.low = low->value;
    row.high = high->value;
}

// Spans cut at frame `end`: those from it on gone, those across it ending there.
template <typename S>
void cut(std::vector<S>& spans, std::int64_t end)
{
    std::erase_if(spans, [end](const S& span) { return span.from >= end; });
    for (auto& span : spans)
        span.to = std::min(span.to, end);
}

// User `user` at slot `slot` in frame f: its span goes on, or a new one starts.
void hold(PreviewRecord::SlotRow& slot, std::uint32_t user, std::int64_t f)
{
    for (auto it = slot.holders.rbegin(); it != slot.holders.rend(); ++it)
        if (it->user == user && it->to == f) {
            it->to = f + 1;
            return;
        }
    PreviewRecord::HolderSpan span;
    span.from = f;
    span.to = f + 1;
    span.user = user;
    slot.holders.push_back(span);
}

std::string describeReach(const runtime::TraceRecord& record, double tolerance)
{
    char number[32];
    std::snprintf(number, sizeof number, "%.1f", record.errorMm);
    std::string text = "gesture '" + std::string(record.gesture) + "' (" + std::string(record.hand) + ") ";
    text += record.errorMm > tolerance ? "out of reach by " + std::string(number) + " mm"
                                       : "reached within " + std::string(number) + " mm";
    return text;
}

}  // namespace

void PreviewRecord::begin(const runtime::Scene& scene, std::uint32_t instance, std::vector<std::string> actorNames,
                          double reachToleranceMm)
{
    *this = PreviewRecord();
    instance_ = instance;
    actorNames_ = std::move(actorNames);
    tolerance_ = reachToleranceMm;
    if (instance >= scene.instanceCount())
        return;
    const auto& object = scene.instance(instance);
    const auto& model = object.definition().model();
    for (std::size_t s = 0; s < model.positions.size(); ++s)
        slots_.push_back({std::uint32_t(s), model.positions[s].name, {}});
    for (std::size_t v = 0; v < model.variables.size() && v < object.variables.size(); ++v) {
        const double value = object.variables[v];
        variables_.push_back({model.variables[v].name, {{0, value}}, value, value});
    }
}

void PreviewRecord::truncate(const runtime::Scene& scene)
{
    const std::int64_t end = scene.frame();
    if (end >= end_)
        return;
    end_ = end;
    if (requests_.size() > scene.requestCount())
        requests_.resize(scene.requestCount());
    for (auto& row : requests_) {
        cut(row.spans, end);
        row.status = scene.requestState(row.request).status;
        row.reason = scene.requestState(row.request).reason;
    }
    for (auto& slot : slots_)
        cut(slot.holders, end);
    for (auto& row : variables_) {
        std::erase_if(row.steps, [end](const Step& step) { return step.frame >= end && step.frame > 0; });
        setRange(row);
    }
    std::erase_if(commands_, [end](const CommandSpan& command) { return command.from >= end; });
    for (auto& command : commands_)
        if (command.to > end) {
            command.to = end;
            command.running = true;  // it ends after the frame now
        }
    std::erase_if(events_, [end](const Event& event) { return event.frame >= end; });
}

void PreviewRecord::write(const runtime::TraceRecord& record)
{
    if (record.instance != instance_)
        return;
    if (!record.instruction.empty()) {
        executedNow_.push_back({record.request, record.behaviorIndex, record.instructionIndex});
        movedOnNow_.push_back(record.thread);
        if (record.instruction == "DoCmd" && !record.args.empty()) {
            CommandSpan command;
            command.from = record.frame;
            command.to = record.frame + 1;
            command.command = std::string(record.args.front());
            command.request = record.request;
            command.thread = record.thread;
            command.running = true;
            startedNow_.push_back(std::move(command));
        }
        return;
    }
    if (record.event == "command_end") {
        endedNow_.push_back({std::string(record.command), record.thread});
        return;
    }
    if (record.event == "request_end")
        movedOnNow_.push_back(record.thread);
    if (record.event == "reach_end") {
        Event event;
        event.kind = Event::Kind::Reach;
        event.frame = record.frame;
        event.request = record.request;
        event.behavior = record.behaviorIndex;
        event.instruction = record.instructionIndex;
        event.errorMm = record.errorMm;
        event.error = record.errorMm > tolerance_;
        event.message = describeReach(record, tolerance_);
        eventsNow_.push_back(std::move(event));
    } else if (record.event == "request_end" && record.status != "done") {
        Event event;
        event.kind = record.status == "unavailable" ? Event::Kind::Unavailable
                     : record.status == "stopped"   ? Event::Kind::Stopped
                                                    : Event::Kind::Failed;
        event.frame = record.frame;
        event.request = record.request;
        event.error = event.kind != Event::Kind::Stopped;
        event.message = std::string(record.status) + (record.reason.empty() ? std::string() : ": " + std::string(record.reason));
        // The instruction its thread was at, from the request's row (row r is request r).
        if (record.request < requests_.size() && !requests_[record.request].spans.empty()) {
            event.behavior = requests_[record.request].spans.back().behavior;
            event.instruction = requests_[record.request].spans.back().instruction;
        }
        eventsNow_.push_back(std::move(event));
    } else if (record.event == "python_skipped") {
        Event event;
        event.frame = record.frame;
        event.request = record.request;
        event.behavior = record.behaviorIndex;
        event.instruction = record.instructionIndex;
        event.message = "PythonFunc skipped in " + std::string(record.behavior) + " (the file is not trusted)";
        eventsNow_.push_back(std::move(event));
    }
}

void PreviewRecord::sample(const runtime::Scene& scene)
{
    const std::int64_t f = scene.frame() - 1;  // the frame just played
    lastExecuted_ = std::move(executedNow_);
    executedNow_.clear();
    const auto movedOnNow = std::move(movedOnNow_);
    movedOnNow_.clear();
    const auto startedNow = std::move(startedNow_);
    const auto endedNow = std::move(endedNow_);
    auto eventsNow = std::move(eventsNow_);
    startedNow_.clear();
    endedNow_.clear();
    eventsNow_.clear();
    if (f != end_ || instance_ >= scene.instanceCount())
        return;  // held already (or out of order: never recorded twice)
    end_ = f + 1;

    // Commands: those started, then those ended this frame (a command may do both).
    for (auto& command : startedNow)
        commands_.push_back(command);
    for (const auto& ended : endedNow) {
        for (auto it = commands_.rbegin(); it != commands_.rend(); ++it)
            if (it->running && it->thread == ended.thread) {
                it->running = false;
                it->to = f + 1;
                it->command = ended.command;  // the name resolved (under UseIndex)
                break;
            }
    }
    // A thread waits at its DoCmd until the command is over: one that runs on (or ends) is done
    // with it, also when another command took its parts over (which has no command_end).
    for (const auto thread : movedOnNow) {
        for (auto& command : commands_)
            if (command.running && command.thread == thread && command.from < f) {
                command.running = false;
                command.to = f;
            }
    }
    for (auto& command : commands_)
        if (command.running)
            command.to = end_;

    // Requests: a row from the frame the scene knows of one; its thread's instruction.
    const auto& object = scene.instance(instance_);
    const auto& model = object.definition().model();
    while (requests_.size() < scene.requestCount()) {
        const auto r = std::uint32_t(requests_.size());
        const auto& state = scene.requestState(r);
        RequestRow row;
        row.request = r;
        const std::string who = state.user && *state.user < actorNames_.size() ? actorNames_[*state.user]
                                                                              : std::string("object");
        const std::string what = state.behavior < model.behaviors.size() ? model.behaviors[state.behavior].name
                                 : state.walkTo                          ? std::string("walk")
                                                                         : std::string("?");
        row.label = who + ": " + what;
        requests_.push_back(std::move(row));
    }
    for (const auto& thread : scene.threadStates()) {
        if (thread.instance != instance_)
            continue;
        if (thread.slot < slots_.size() && thread.user != none)
            hold(slots_[thread.slot], thread.user, f);
        if (thread.request >= requests_.size())
            continue;
        InstructionSpan span;
        span.behavior = thread.behavior;
        span.instruction = thread.instruction;
        if (thread.behavior < model.behaviors.size() && thread.instruction < model.behaviors[thread.behavior].plan.size())
            span.name = model.behaviors[thread.behavior].plan[thread.instruction].name;
        extend(requests_[thread.request].spans, f, std::move(span), [](const InstructionSpan& a, const InstructionSpan& b) {
            return a.behavior == b.behavior && a.instruction == b.instruction;
        });
    }
    for (auto& row : requests_) {
        const auto& state = scene.requestState(row.request);
        row.status = state.status;
        row.reason = state.reason;
    }

    for (std::size_t v = 0; v < variables_.size(); ++v) {
        auto& row = variables_[v];
        const double value = object.variables[v];
        if (value == row.steps.back().value)
            continue;
        if (row.steps.back().frame == f)
            row.steps.back().value = value;  // changed in frame 0: it holds from there
        else
            row.steps.push_back({f, value});
        setRange(row);
    }

    for (auto& event : eventsNow)
        events_.push_back(std::move(event));
}

std::string PreviewRecord::describe(const Event& event) const
{
    return event.request < requests_.size() ? requests_[event.request].label + ": " + event.message : event.message;
}

}  // namespace somod::editor
