#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace somod::runtime {

// One line of the trace (SPEC.md section 7): an executed instruction, or an event.
struct TraceRecord {
    std::int64_t frame = 0;
    std::uint32_t thread = 0;
    std::string_view object;
    const std::string* actor = nullptr;  // null for object-alone and object-control threads
    std::string_view behavior;
    std::string_view instruction;  // set for an instruction
    std::vector<std::string_view> args;
    std::uint32_t line = 0;
    std::string_view event;  // set for an event, with what it carries below
    std::string_view status;
    std::string_view reason;
    std::string_view command;
    std::string_view gesture;
    std::string_view hand;
    std::string_view part;  // the part a take or put event moves
    double errorMm = 0;
    double errorDeg = 0;
    std::string_view interaction;
    // Not written to the trace file: where the record comes from, by index, for a program that
    // links the runtime (the preview's timeline and breakpoints). `none` (~0u) when it does not apply.
    std::uint32_t request = ~0u;      // the scene request the thread serves
    std::uint32_t instance = ~0u;
    std::uint32_t behaviorIndex = ~0u;  // the behavior and instruction (plan index) it runs
    std::uint32_t instructionIndex = ~0u;
};

class TraceSink {
public:
    virtual ~TraceSink() = default;
    virtual void write(const TraceRecord& record) = 0;
};

// Writes each record as one JSON object a line (JSON Lines).
class JsonLinesTrace final : public TraceSink {
public:
    explicit JsonLinesTrace(std::ostream& out) : out_(out) {}
    void write(const TraceRecord& record) override;

private:
    std::ostream& out_;
    std::string line_;
};

// Keeps the records in memory, for tests.
class MemoryTrace final : public TraceSink {
public:
    struct Line {
        std::int64_t frame;
        std::uint32_t thread;
        std::string behavior, instruction, event, command, status, text;  // text: the args, or an event's part
    };
    void write(const TraceRecord& record) override;
    std::vector<Line> lines;
};

}  // namespace somod::runtime
