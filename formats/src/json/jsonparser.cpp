// Builds a jsondom.h Document from nlohmann's SAX events. nlohmann's parser is iterative and
// validates the syntax and UTF-8; it does not say where a value starts, so the bytes it reads
// are counted through ByteIterator and each token's start is found in the text after the
// previous token's end.

#include <algorithm>
#include <iterator>
#include <nlohmann/json.hpp>
#include <utility>

#include "somod/formats/jsondocument.h"
#include "jsonsyntax.h"
#include "jsontext.h"

namespace somod::json {
namespace {

// Line and column of byte offsets, counted forward from the last offset asked for: tokens
// come in order, so the whole file is walked once even when it is one long line.
class Locator {
public:
    Locator(std::string_view text, std::size_t begin) : text_(text), begin_(begin), offset_(begin) {}

    SourceLocation at(std::size_t offset)
    {
        offset = std::min(offset, text_.size());
        if (offset < offset_) {  // rare (diagnostics only): start again
            offset_ = begin_;
            line_ = 1;
            column_ = 1;
        }
        for (; offset_ < offset; ++offset_) {
            const auto byte = static_cast<unsigned char>(text_[offset_]);
            if (byte == '\n') {
                ++line_;
                column_ = 1;
            } else if ((byte & 0xC0) != 0x80) {  // a code point starts here
                ++column_;
            }
        }
        return {line_, column_};
    }

private:
    std::string_view text_;
    std::size_t begin_;  // after a byte order mark, which takes no column
    std::size_t offset_;
    std::uint32_t line_ = 1;
    std::uint32_t column_ = 1;
};

// Reads the input byte by byte for nlohmann's iterator adapter and records how many bytes
// the parser has taken.
class ByteIterator {
public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = char;
    using difference_type = std::ptrdiff_t;
    using pointer = const char*;
    using reference = const char&;

    ByteIterator() = default;
    ByteIterator(const char* data, std::size_t index, std::size_t* consumed)
        : data_(data), index_(index), consumed_(consumed)
    {
    }

    reference operator*() const { return data_[index_]; }
    ByteIterator& operator++()
    {
        *consumed_ = ++index_;
        return *this;
    }
    ByteIterator operator++(int)
    {
        ByteIterator before = *this;
        ++*this;
        return before;
    }
    friend bool operator==(const ByteIterator& a, const ByteIterator& b) { return a.index_ == b.index_; }

private:
    const char* data_ = nullptr;
    std::size_t index_ = 0;
    std::size_t* consumed_ = nullptr;
};

// The SAX handler: appends one node per value and links it to its container.
class Builder {
public:
    using Json = nlohmann::json;

    Builder(std::string_view input, std::size_t begin, Document& document, DiagnosticSink& sink, std::size_t maxDepth)
        : consumed(begin), input_(input), document_(document), sink_(sink), locator_(input, begin),
          maxDepth_(maxDepth), resume_(begin)
    {
    }

    bool null() { return scalar(NodeKind::Null, consumed) != noNode; }
    bool boolean(bool value)
    {
        const auto id = scalar(NodeKind::Boolean, consumed);
        if (id != noNode)
            document_.nodes[id].boolean = value;
        return id != noNode;
    }
    bool number_integer(Json::number_integer_t) { return number(); }
    bool number_unsigned(Json::number_unsigned_t) { return number(); }
    bool number_float(Json::number_float_t, const Json::string_t&) { return number(); }
    bool string(Json::string_t& text)
    {
        const auto id = scalar(NodeKind::String, consumed);
        if (id != noNode)
            document_.nodes[id].text = store(std::move(text));
        return id != noNode;
    }
    bool binary(Json::binary_t&) { return false; }  // the JSON parser never sends binary data
    bool start_object(std::size_t) { return open(NodeKind::Object); }
    bool start_array(std::size_t) { return open(NodeKind::Array); }
    bool key(Json::string_t& text)
    {
        const auto start = tokenStart();
        lastKey_ = text;
        pendingKey_ = store(std::move(text));
        pendingKeyLocation_ = locator_.at(start);
        resume_ = consumed;
        last_ = Last::Key;
        return true;
    }
    bool end_object()
    {
        const auto id = close();
        checkDuplicateKeys(id);
        return true;
    }
    bool end_array()
    {
        close();
        return true;
    }
    bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& exception)
    {
        stop_ = {exception.id, exception.what(), position};
        return false;
    }

    // After the parser stopped early: says why, unless this handler stopped it and has.
    void reportStop()
    {
        if (failed_)
            return;
        report(explainSyntaxError(input_, resume_, expected(), lastKey_, stop_));
    }

    // nlohmann takes a NUL byte for the end of the input; nothing may follow the value.
    void checkEnd()
    {
        if (skipWhitespace(input_, resume_) < input_.size())
            report(explainSyntaxError(input_, resume_, Expected::EndOfInput, lastKey_, {}));
    }

    bool failed() const { return failed_; }

    std::size_t consumed;  // bytes the parser has read, kept by ByteIterator

private:
    enum class Last { Nothing, Open, Key, Value };

    void report(const SyntaxError& error)
    {
        failed_ = true;
        sink_.error(locator_.at(error.offset), error.message);
    }

    // Between two tokens stand only whitespace and the separators the parser has checked.
    std::size_t tokenStart() const
    {
        auto i = resume_;
        while (i < input_.size() && (input_[i] == ' ' || input_[i] == '\t' || input_[i] == '\n' || input_[i] == '\r' ||
                                     input_[i] == ',' || input_[i] == ':'))
            ++i;
        return i;
    }

    std::uint32_t store(std::string text)
    {
        document_.texts.push_back(std::move(text));
        return static_cast<std::uint32_t>(document_.texts.size() - 1);
    }

    // Appends a value that starts at the next token and ends at `end`.
    NodeId scalar(NodeKind kind, std::size_t end) { return add(kind, tokenStart(), end); }

    NodeId add(NodeKind kind, std::size_t start, std::size_t end)
    {
        auto& nodes = document_.nodes;
        if (nodes.size() >= noNode - 1) {
            report({start, "the file holds too many JSON values for somod to read"});
            return noNode;
        }
        const auto id = static_cast<NodeId>(nodes.size());
        Node node;
        node.kind = kind;
        node.location = locator_.at(start);
        if (!open_.empty()) {
            auto& [parentId, lastChild] = open_.back();
            auto& parent = nodes[parentId];
            if (parent.kind == NodeKind::Object) {
                node.key = pendingKey_;
                node.keyLocation = pendingKeyLocation_;
            }
            if (lastChild == noNode)
                parent.first = id;
            else
                nodes[lastChild].next = id;
            lastChild = id;
            ++parent.count;
        } else if (document_.root == noNode) {
            document_.root = id;
        }
        nodes.push_back(node);
        resume_ = end;
        last_ = Last::Value;
        return id;
    }

    bool number()
    {
        // The parser has read one byte past the number; its end is found from its text.
        const auto start = tokenStart();
        const auto length = numberLength(input_, start);
        const auto id = add(NodeKind::Number, start, start + length);
        if (id != noNode)
            document_.nodes[id].text = static_cast<std::uint32_t>(start);
        return id != noNode;
    }

    bool open(NodeKind kind)
    {
        const auto start = tokenStart();
        if (open_.size() >= maxDepth_) {
            report({start, "the JSON is nested more than " + std::to_string(maxDepth_) +
                               " levels deep; a somod file needs about 6"});
            return false;
        }
        const auto id = add(kind, start, start + 1);
        if (id == noNode)
            return false;
        open_.push_back({id, noNode});
        last_ = Last::Open;
        return true;
    }

    NodeId close()
    {
        const auto id = open_.back().first;
        open_.pop_back();
        resume_ = consumed;
        last_ = Last::Value;
        return id;
    }

    Expected expected() const
    {
        if (open_.empty())
            return last_ == Last::Nothing ? Expected::FileValue : Expected::EndOfInput;
        const bool object = document_.nodes[open_.back().first].kind == NodeKind::Object;
        switch (last_) {
        case Last::Key: return Expected::MemberValue;
        case Last::Open: return object ? Expected::KeyOrEndObject : Expected::ValueOrEndArray;
        case Last::Nothing:
        case Last::Value: break;
        }
        return object ? Expected::CommaOrEndObject : Expected::CommaOrEndArray;
    }

    void checkDuplicateKeys(NodeId object)
    {
        const auto& nodes = document_.nodes;
        if (nodes[object].count < 2)
            return;
        std::vector<NodeId> members;
        members.reserve(nodes[object].count);
        for (auto child = nodes[object].first; child != noNode; child = nodes[child].next)
            members.push_back(child);
        std::stable_sort(members.begin(), members.end(), [&](NodeId a, NodeId b) {
            return document_.key(nodes[a]) < document_.key(nodes[b]);
        });
        for (std::size_t i = 1; i < members.size(); ++i) {
            const auto& first = nodes[members[i - 1]];
            const auto& again = nodes[members[i]];
            if (document_.key(first) != document_.key(again))
                continue;
            failed_ = true;
            sink_.error(again.keyLocation, "duplicate key " + quoted(document_.key(again)) +
                                               "; this object already has it at line " +
                                               std::to_string(first.keyLocation.line) + ", column " +
                                               std::to_string(first.keyLocation.column));
        }
    }

    std::string_view input_;
    Document& document_;
    DiagnosticSink& sink_;
    Locator locator_;
    std::size_t maxDepth_;
    std::size_t resume_;  // where the last token ended
    Last last_ = Last::Nothing;
    std::vector<std::pair<NodeId, NodeId>> open_;  // the containers being read and their last children
    std::uint32_t pendingKey_ = noText;
    SourceLocation pendingKeyLocation_;
    std::string lastKey_;
    ParserStop stop_;
    bool failed_ = false;
};

}  // namespace

bool parse(std::string_view bytes, Document& document, DiagnosticSink& sink, std::size_t maxDepth)
{
    document = Document{};
    document.source = bytes;
    if (bytes.size() >= std::size_t{noNode} - 1) {
        sink.error({1, 1}, "the file is too large for the JSON reader (4 GiB or more)");
        return false;
    }
    const std::size_t begin = bytes.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
    Builder builder(bytes, begin, document, sink, maxDepth);
    ByteIterator first(bytes.data(), begin, &builder.consumed);
    ByteIterator last(bytes.data(), bytes.size(), &builder.consumed);
    if (!nlohmann::json::sax_parse(first, last, &builder)) {
        builder.reportStop();
        return false;
    }
    builder.checkEnd();
    return !builder.failed();
}

std::string_view Document::text(const Node& node) const
{
    if (node.kind == NodeKind::Number)
        return source.substr(node.text, numberLength(source, node.text));
    return texts[node.text];
}

NodeId Document::member(NodeId object, std::string_view name) const
{
    for (auto child = nodes[object].first; child != noNode; child = nodes[child].next)
        if (key(nodes[child]) == name)
            return child;
    return noNode;
}

NodeId Document::element(NodeId array, std::size_t index) const
{
    auto child = nodes[array].first;
    for (; child != noNode && index > 0; --index)
        child = nodes[child].next;
    return child;
}

std::string describe(const Document& document, NodeId id)
{
    const auto& node = document[id];
    switch (node.kind) {
    case NodeKind::Null: return "null";
    case NodeKind::Boolean: return node.boolean ? "true" : "false";
    case NodeKind::Number: return "the number " + std::string(document.text(node));
    case NodeKind::String: return "a string";
    case NodeKind::Array: return "an array";
    case NodeKind::Object: return "an object";
    }
    return "?";
}

void appendCompact(const Document& document, NodeId id, std::string& out)
{
    const auto& node = document[id];
    switch (node.kind) {
    case NodeKind::Null: out += "null"; return;
    case NodeKind::Boolean: out += node.boolean ? "true" : "false"; return;
    case NodeKind::Number: out += document.text(node); return;
    case NodeKind::String: appendQuoted(out, document.text(node)); return;
    case NodeKind::Array:
    case NodeKind::Object: break;
    }
    const bool object = node.kind == NodeKind::Object;
    out += object ? '{' : '[';
    for (auto child = node.first; child != noNode; child = document[child].next) {
        if (child != node.first)
            out += ',';
        if (object) {
            appendQuoted(out, document.key(document[child]));
            out += ':';
        }
        appendCompact(document, child, out);
    }
    out += object ? '}' : ']';
}

}  // namespace somod::json
