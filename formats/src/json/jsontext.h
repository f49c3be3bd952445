#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "somod/common/utf8.h"

namespace somod::json {

// Text helpers shared by the JSON reader and writer: UTF-8 checks, string literals, and
// quoting of file content in diagnostics.

// Appends `text` as a JSON string literal with its quotes: '"' and '\' escaped, control
// characters as \b \f \n \r \t or \u00XX (and DEL as \u007f, which is invisible in diffs),
// everything else as it is. `text` must be valid UTF-8.
void appendQuoted(std::string& out, std::string_view text);

// `text` between single quotes for a diagnostic: control characters and bytes that are not
// UTF-8 are shown as escapes, and long text is cut, so that a message stays one short line.
std::string quoted(std::string_view text);

// "0x7F".
std::string hexByte(unsigned char byte);

// "a, b or c" (with `last` = "or"), for lists of keys in diagnostics.
std::string joinWords(std::span<const std::string_view> words, std::string_view last);

}  // namespace somod::json
