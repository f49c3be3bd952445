#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace somod::json {

// Explains where and why the JSON parser stopped, in words a designer understands. The
// parser's own messages name tokens ("unexpected ']'; expected string literal") and count
// bytes; this looks at the text after the last good token instead, knowing what the grammar
// allowed there, and points at the offending character.

// What the grammar allowed after the last good token.
enum class Expected {
    FileValue,         // the start of the file
    MemberValue,       // after a key (first its ':', then its value)
    ValueOrEndArray,   // after '['
    KeyOrEndObject,    // after '{'
    CommaOrEndObject,  // after a member's value
    CommaOrEndArray,   // after an array element
    EndOfInput,        // after the top-level value
};

// What the parser reported when it stopped.
struct ParserStop {
    int exceptionId = 0;     // nlohmann's exception id (101 syntax, 406 number overflow)
    std::string what;        // its message, from which the lexer's own complaint is taken
    std::size_t position = 0;  // bytes read when it stopped
};

// The diagnostic to give: where and what.
struct SyntaxError {
    std::size_t offset = 0;  // where to point: a byte offset into the input
    std::string message;
};

// `resume` is where the last good token ended; `lastKey` the key read last (for MemberValue).
SyntaxError explainSyntaxError(std::string_view input, std::size_t resume, Expected expected,
                               std::string_view lastKey, const ParserStop& stop);

// The length of the JSON number that starts at `input[start]`, or 0 when none does.
std::size_t numberLength(std::string_view input, std::size_t start);

// The offset of the first byte at or after `from` that is not JSON whitespace.
std::size_t skipWhitespace(std::string_view input, std::size_t from);

}  // namespace somod::json
