#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "somod/formats/jsondocument.h"
#include "somod/common/matrix.h"

namespace somod::json {

// Typed reads of Document values. Each reports what is wrong at the value's line and column,
// naming it with `what` ("the mass of part 'desk' must be a number, found a string"), and
// returns false then.
class ValueReader {
public:
    ValueReader(const Document& document, DiagnosticSink& sink) : document_(document), sink_(sink) {}

    const Document& document() const { return document_; }
    const Node& node(NodeId id) const { return document_[id]; }
    void error(NodeId id, const std::string& message) const { sink_.error(document_[id].location, message); }
    void errorAt(SourceLocation where, const std::string& message) const { sink_.error(where, message); }
    void warning(SourceLocation where, const std::string& message) const { sink_.warning(where, message); }
    bool full() const { return sink_.full(); }

    bool isA(NodeId id, NodeKind kind, std::string_view what, std::string_view expected) const;
    bool text(NodeId id, std::string& out, std::string_view what) const;
    bool number(NodeId id, double& out, std::string_view what) const;
    bool flag(NodeId id, bool& out, std::string_view what) const;
    bool vec3(NodeId id, Vec3& out, std::string_view what) const;
    bool matrix(NodeId id, Matrix4& out, std::string_view what) const;

private:
    bool numbers(NodeId id, double* out, std::size_t count, std::string_view what, std::string_view shape) const;

    const Document& document_;
    DiagnosticSink& sink_;
};

// One JSON object read as a record with a fixed set of keys.
class Record {
public:
    Record(const ValueReader& values, NodeId object, std::span<const std::string_view> keys);

    // Names the record in diagnostics: "part 'desk'" when it has a string `name`, otherwise
    // "part 3" (1-based `index`), followed by `owner` (" of state machine 'door'").
    void identify(std::string_view kind, std::size_t index, std::string_view owner = {});
    void identifyAs(std::string what) { what_ = std::move(what); }
    const std::string& what() const { return what_; }

    // Reports, in one message, which of `keys` the record lacks.
    bool require(std::span<const std::string_view> keys) const;
    // Reports each key not among `keys` (by default, those given to the constructor).
    bool checkKeys() const { return checkKeys(keys_); }
    bool checkKeys(std::span<const std::string_view> keys) const;

    NodeId get(std::string_view key) const { return values_.document().member(object_, key); }
    bool has(std::string_view key) const { return get(key) != noNode; }
    SourceLocation location() const { return values_.node(object_).location; }
    SourceLocation locationOf(std::string_view key) const;

    // An absent member leaves `out` alone and gives false when `required` (require() has
    // said so) and true otherwise. `where`, when given, receives where the value starts.
    bool text(std::string_view key, std::string& out, SourceLocation* where = nullptr, bool required = true) const;
    bool number(std::string_view key, double& out, SourceLocation* where = nullptr, bool required = true) const;
    bool flag(std::string_view key, bool& out) const;
    bool vec3(std::string_view key, Vec3& out, SourceLocation* where = nullptr, bool required = true) const;
    bool matrix(std::string_view key, Matrix4& out, SourceLocation* where = nullptr, bool required = true) const;

private:
    std::string field(std::string_view key) const { return "the " + std::string(key) + " of " + what_; }

    const ValueReader& values_;
    NodeId object_;
    std::span<const std::string_view> keys_;
    std::string what_;
};

}  // namespace somod::json
