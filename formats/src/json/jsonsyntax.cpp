#include "jsonsyntax.h"

#include <algorithm>

#include "jsontext.h"

namespace somod::json {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

bool isWordByte(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || isDigit(c) || c == '_' || c == '-' ||
           c == '+' || c == '.';
}

bool startsWith(std::string_view text, std::string_view prefix)
{
    return text.substr(0, prefix.size()) == prefix;
}

// The word at `start` for "found 'word'": letters, digits and non-ASCII text, or else one
// character, so that `{name: 1}` reads "found 'name'" rather than "found 'n'".
std::string_view wordAt(std::string_view input, std::size_t start)
{
    constexpr std::size_t maxCodePoints = 30;
    std::size_t end = start;
    for (std::size_t count = 0; end < input.size() && count < maxCodePoints; ++count) {
        if (isWordByte(input[end])) {
            ++end;
            continue;
        }
        if (static_cast<unsigned char>(input[end]) < 0x80)
            break;
        const auto length = utf8SequenceLength(input, end);
        if (length == 0)
            break;
        end += length;
    }
    if (end == start)
        end = start + std::max<std::size_t>(1, utf8SequenceLength(input, start));
    return input.substr(start, end - start);
}

// What stands at `offset`, as the object of "found ...".
std::string foundAt(std::string_view input, std::size_t offset)
{
    if (offset >= input.size())
        return "the end of the file";
    const char c = input[offset];
    const auto byte = static_cast<unsigned char>(c);
    switch (c) {
    case '\0': return "a NUL byte (0x00)";
    case '"': return "a string";
    case '\'': return "a single quote (JSON strings are in double quotes)";
    case '{': case '}': case '[': case ']': case ':': case ',': return std::string("'") + c + "'";
    default: break;
    }
    if (byte < 0x20 || byte == 0x7F)
        return "the control character " + hexByte(byte);
    if (isDigit(c) || c == '-') {
        if (const auto length = numberLength(input, offset))
            return "the number " + std::string(input.substr(offset, length));
    }
    return quoted(wordAt(input, offset));
}

std::string invalidUtf8(std::string_view input, std::size_t offset, std::string_view where)
{
    return "invalid UTF-8 (byte " + hexByte(static_cast<unsigned char>(input[offset])) + ")" + std::string(where) +
           "; a JSON file must be UTF-8 text";
}

// The lexer's complaint inside "... - COMPLAINT; last read: '...'", when it had one.
std::string_view lexerComplaint(std::string_view what)
{
    constexpr std::string_view intro = "syntax error while parsing ";
    constexpr std::string_view lastRead = "; last read: ";
    const auto introAt = what.find(intro);
    if (introAt == std::string_view::npos)
        return {};
    const auto dash = what.find(" - ", introAt);
    const auto read = what.find(lastRead, introAt);
    if (dash == std::string_view::npos || read == std::string_view::npos || read < dash)
        return {};
    return what.substr(dash + 3, read - dash - 3);
}

// A problem inside a string: point at the offending character, not at the string's start.
SyntaxError stringError(std::string_view input, std::size_t start, std::string_view problem, std::size_t read)
{
    const auto last = std::min(read > 0 ? read - 1 : 0, input.size() > 0 ? input.size() - 1 : 0);
    if (problem == "missing closing quote")
        return {start, "invalid JSON: the string that starts here has no closing quote; the file may be truncated"};
    if (problem == "ill-formed UTF-8 byte") {
        const auto scanned = input.substr(start, std::min(read, input.size()) - start);
        const auto bad = firstInvalidUtf8(scanned);
        const auto offset = bad == std::string_view::npos ? last : start + bad;
        return {offset, invalidUtf8(input, offset, " in a string")};
    }
    constexpr std::string_view control = "control character ";
    constexpr std::string_view escaped = " must be escaped to ";
    if (startsWith(problem, control)) {
        const auto split = problem.find(escaped);
        if (split != std::string_view::npos)
            return {last, "invalid JSON: a string holds the " + std::string(problem.substr(0, split)) +
                              " as it is; write it as " + std::string(problem.substr(split + escaped.size()))};
    }
    if (startsWith(problem, "'\\u' must be followed"))
        return {last, "invalid JSON: '\\u' in a string must be followed by 4 hex digits"};
    if (startsWith(problem, "surrogate U+D800"))
        return {last, "invalid JSON: in a string, an escape \\uD800 to \\uDBFF must be followed by one from "
                      "\\uDC00 to \\uDFFF (a UTF-16 surrogate pair)"};
    if (startsWith(problem, "surrogate U+DC00"))
        return {last, "invalid JSON: in a string, an escape \\uDC00 to \\uDFFF must follow one from "
                      "\\uD800 to \\uDBFF (a UTF-16 surrogate pair)"};
    if (startsWith(problem, "forbidden character after backslash")) {
        const auto backslash = last > start ? last - 1 : start;
        const auto byte = static_cast<unsigned char>(input[last]);
        const std::string shown = byte > 0x20 && byte < 0x7F ? "'\\" + std::string(1, input[last]) + "'"
                                                             : "\\ followed by byte " + hexByte(byte);
        return {backslash, "invalid JSON: unknown escape " + shown +
                               " in a string; JSON knows \\\" \\\\ \\/ \\b \\f \\n \\r \\t and \\uXXXX"};
    }
    return {last, "invalid JSON: " + std::string(problem)};
}

// Where to point when the text ends too early: just after the last thing written, not at an
// empty line after it.
std::size_t endOfText(std::string_view input, std::size_t resume)
{
    const auto last = input.find_last_not_of(" \t\n\r");
    return last == std::string_view::npos ? resume : std::max(resume, last + 1);
}

std::string expectation(Expected expected, std::string_view lastKey, bool afterComma)
{
    switch (expected) {
    case Expected::FileValue: return "expected '{' at the start of the file";
    case Expected::MemberValue: return "expected a value for " + quoted(lastKey);
    case Expected::ValueOrEndArray: return afterComma ? "expected a value after ','" : "expected a value or ']'";
    case Expected::KeyOrEndObject:
        return afterComma ? "expected a key in double quotes after ','" : "expected a key in double quotes or '}'";
    case Expected::CommaOrEndObject: return "expected ',' or '}' after an object member";
    case Expected::CommaOrEndArray: return "expected ',' or ']' after an array element";
    case Expected::EndOfInput: return {};
    }
    return {};
}

}  // namespace

std::size_t skipWhitespace(std::string_view input, std::size_t from)
{
    while (from < input.size() && isSpace(input[from]))
        ++from;
    return from;
}

std::size_t numberLength(std::string_view input, std::size_t start)
{
    std::size_t i = start;
    const auto digits = [&] {
        const auto first = i;
        while (i < input.size() && isDigit(input[i]))
            ++i;
        return i - first;
    };
    if (i < input.size() && input[i] == '-')
        ++i;
    if (i < input.size() && input[i] == '0')
        ++i;
    else if (digits() == 0)
        return 0;
    if (i + 1 < input.size() && input[i] == '.' && isDigit(input[i + 1])) {
        ++i;
        digits();
    }
    if (i < input.size() && (input[i] == 'e' || input[i] == 'E')) {
        auto j = i + 1;
        if (j < input.size() && (input[j] == '+' || input[j] == '-'))
            ++j;
        if (j < input.size() && isDigit(input[j])) {
            i = j;
            digits();
        }
    }
    return i - start;
}

SyntaxError explainSyntaxError(std::string_view input, std::size_t resume, Expected expected,
                               std::string_view lastKey, const ParserStop& stop)
{
    auto at = skipWhitespace(input, resume);
    bool afterComma = false;
    // Separators the grammar allowed are passed over; the first thing it did not allow is
    // what the parser stopped at.
    if (expected == Expected::MemberValue) {
        if (at >= input.size())
            return {endOfText(input, resume), "invalid JSON: expected ':' after the key " + quoted(lastKey) +
                                                  ", found the end of the file; the file may be truncated"};
        if (input[at] != ':')
            return {at, "invalid JSON: expected ':' after the key " + quoted(lastKey) + ", found " + foundAt(input, at)};
        at = skipWhitespace(input, at + 1);
    } else if ((expected == Expected::CommaOrEndObject || expected == Expected::CommaOrEndArray) &&
               at < input.size() && input[at] == ',') {
        expected = expected == Expected::CommaOrEndObject ? Expected::KeyOrEndObject : Expected::ValueOrEndArray;
        afterComma = true;
        at = skipWhitespace(input, at + 1);
    }

    if (at < input.size() && utf8SequenceLength(input, at) == 0)
        return {at, invalidUtf8(input, at, "")};
    const bool ended = at >= input.size();
    const std::string truncated = ended ? "; the file may be truncated" : "";
    const auto found = foundAt(input, at);
    const auto point = ended ? endOfText(input, resume) : at;
    // Where only a separator or the end could come, whatever stands there is the mistake,
    // even when it is itself malformed.
    if (expected == Expected::EndOfInput)
        return {point, "invalid JSON: found " + found + " after the end of the top-level value; nothing may follow it"};
    if (expected == Expected::CommaOrEndObject || expected == Expected::CommaOrEndArray)
        return {point, "invalid JSON: " + expectation(expected, lastKey, false) + ", found " + found + truncated};
    if (stop.exceptionId == 406) {
        const auto length = std::max<std::size_t>(1, numberLength(input, at));
        return {at, "the number " + std::string(input.substr(at, length)) + " is out of range; a number must be finite"};
    }
    const auto complaint = lexerComplaint(stop.what);
    if (at < input.size() && input[at] == '"' && startsWith(complaint, "invalid string: "))
        return stringError(input, at, complaint.substr(16), stop.position);
    if (at < input.size() && startsWith(complaint, "invalid number; ")) {
        const auto end = std::clamp(stop.position > 0 ? stop.position - 1 : 0, at, input.size());
        auto problem = std::string(complaint.substr(16));
        if (startsWith(problem, "expected digit"))
            problem.replace(0, 14, "expected a digit");
        return {at, "invalid JSON: invalid number " + quoted(input.substr(at, end - at)) + ": " + problem};
    }

    if (expected == Expected::FileValue && ended)
        return {resume, "the file is empty; a somod JSON file holds one object: {\"format\": \"somod\", \"version\": 1, ...}"};
    std::string message = "invalid JSON: " + expectation(expected, lastKey, afterComma) + ", found " + found;
    if (ended)
        message += truncated;
    else if (afterComma && (input[at] == '}' || input[at] == ']'))
        message += std::string("; JSON allows no ',' before '") + input[at] + "'";
    return {point, message};
}

}  // namespace somod::json
