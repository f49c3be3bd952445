#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "somod/common/diagnostic.h"
#include "somod/common/sourcelocation.h"

namespace somod::json {

// JSON with positions, for the JSON format and for other JSON inputs of somod (scenarios).
// A parsed JSON text as a flat arena of nodes that remember where they were written, so that
// every model value and every diagnostic can point at its line and column. Children are
// linked (first child, next sibling), which keeps a node small and needs no recursion.

using NodeId = std::uint32_t;
inline constexpr NodeId noNode = 0xFFFFFFFFu;
inline constexpr std::uint32_t noText = 0xFFFFFFFFu;

// The deepest nesting the reader accepts; somod files need about 6 levels.
inline constexpr std::size_t maxNestingDepth = 64;

enum class NodeKind : std::uint8_t { Null, Boolean, Number, String, Array, Object };

// One JSON value; members of an object also carry their key.
struct Node {
    NodeKind kind = NodeKind::Null;
    bool boolean = false;
    std::uint32_t text = noText;  // String: its decoded text; Number: its offset in the source
    std::uint32_t key = noText;   // the key, for a member of an object
    NodeId first = noNode;        // Array and Object: the first child
    NodeId next = noNode;         // the next sibling
    std::uint32_t count = 0;  // Array and Object: the number of children
    SourceLocation location;     // where the value starts
    SourceLocation keyLocation;  // where its key starts
};

// The nodes of one parsed text; node 0 is the top-level value.
struct Document {
    std::string_view source;  // the parsed bytes, which must outlive the document
    std::vector<Node> nodes;
    std::vector<std::string> texts;  // strings and keys, decoded
    NodeId root = noNode;

    const Node& operator[](NodeId id) const { return nodes[id]; }
    // A string's decoded text, or a number's text as written.
    std::string_view text(const Node& node) const;
    std::string_view key(const Node& node) const { return texts[node.key]; }
    // The member of `object` named `key`, or noNode.
    NodeId member(NodeId object, std::string_view key) const;
    // The `index`th child (0-based) of an array, or noNode.
    NodeId element(NodeId array, std::size_t index) const;
};

// Parses `bytes` (UTF-8, with or without a byte order mark) into `document`, which refers to
// them. Syntax errors,
// invalid UTF-8, duplicate keys and nesting deeper than `maxDepth` are reported to `sink` at
// their line and column in plain words. Returns false when there was an error.
bool parse(std::string_view bytes, Document& document, DiagnosticSink& sink,
           std::size_t maxDepth = maxNestingDepth);

// "a string", "a number", "true", "an object", ...: what a value is, for diagnostics.
std::string describe(const Document& document, NodeId node);

// Appends the value `node` as compact JSON (no spaces; numbers as written, strings escaped
// as appendQuoted does). Recursion is bounded by the nesting limit of parse().
void appendCompact(const Document& document, NodeId node, std::string& out);

}  // namespace somod::json
