#pragma once

#include <cstddef>
#include <string_view>

namespace somod {

// UTF-8 as the readers and writers need it: every file is UTF-8 text, and columns in
// diagnostics count characters.

// The length of the well-formed UTF-8 sequence at `text[i]` (RFC 3629: no overlong forms, no
// surrogates, nothing above U+10FFFF), or 0 when the bytes there are not UTF-8.
std::size_t utf8SequenceLength(std::string_view text, std::size_t i);

// The offset of the first byte of `text` that is not part of well-formed UTF-8, or npos.
std::size_t firstInvalidUtf8(std::string_view text);

// The number of code points of a UTF-8 string.
std::size_t codePointCount(std::string_view text);

}  // namespace somod
