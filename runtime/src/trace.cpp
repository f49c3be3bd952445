#include "somod/runtime/trace.h"

#include <ostream>

#include "somod/common/numbers.h"

namespace somod::runtime {
namespace {

void appendString(std::string& out, std::string_view text)
{
    out += '"';
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (byte < 0x20) {
            static const char hex[] = "0123456789abcdef";
            out += "\\u00";
            out += hex[byte >> 4];
            out += hex[byte & 15];
        } else {
            out += c;
        }
    }
    out += '"';
}

void appendKey(std::string& out, std::string_view key)
{
    out += ", ";
    appendString(out, key);
    out += ": ";
}

}  // namespace

void JsonLinesTrace::write(const TraceRecord& r)
{
    auto& out = line_;
    out.clear();
    out += "{\"frame\": ";
    out += std::to_string(r.frame);
    appendKey(out, "thread");
    out += std::to_string(r.thread);
    appendKey(out, "object");
    appendString(out, r.object);
    appendKey(out, "actor");
    if (r.actor)
        appendString(out, *r.actor);
    else
        out += "null";
    appendKey(out, "behavior");
    appendString(out, r.behavior);
    if (!r.instruction.empty()) {
        appendKey(out, "instruction");
        appendString(out, r.instruction);
        appendKey(out, "args");
        out += '[';
        for (std::size_t i = 0; i < r.args.size(); ++i) {
            if (i > 0)
                out += ", ";
            appendString(out, r.args[i]);
        }
        out += ']';
    } else {
        appendKey(out, "event");
        appendString(out, r.event);
        if (!r.interaction.empty()) {
            appendKey(out, "interaction");
            appendString(out, r.interaction);
        }
        if (!r.status.empty()) {
            appendKey(out, "status");
            appendString(out, r.status);
            appendKey(out, "reason");
            appendString(out, r.reason);
        }
        if (!r.command.empty()) {
            appendKey(out, "command");
            appendString(out, r.command);
        }
        const bool reachEnd = r.event == "reach_end";
        if (reachEnd || !r.part.empty()) {  // a gesture's events: its reach's end, take and put
            appendKey(out, "gesture");
            appendString(out, r.gesture);
            appendKey(out, "hand");
            appendString(out, r.hand);
        }
        if (reachEnd) {
            appendKey(out, "error_mm");
            out += formatShortestNumber(r.errorMm);
            appendKey(out, "error_deg");
            out += formatShortestNumber(r.errorDeg);
        }
        if (!r.part.empty()) {
            appendKey(out, "part");
            appendString(out, r.part);
        }
        if (!r.reason.empty() && r.status.empty()) {
            appendKey(out, "reason");
            appendString(out, r.reason);
        }
    }
    if (!r.instruction.empty()) {
        appendKey(out, "line");
        out += std::to_string(r.line);
    }
    out += "}\n";
    out_ << out;
}

void MemoryTrace::write(const TraceRecord& r)
{
    std::string text;
    for (const auto arg : r.args) {
        if (!text.empty())
            text += ' ';
        text += arg;
    }
    lines.push_back({r.frame, r.thread, std::string(r.behavior), std::string(r.instruction), std::string(r.event),
                     std::string(r.command), std::string(r.status), r.part.empty() ? text : std::string(r.part)});
}

}  // namespace somod::runtime
