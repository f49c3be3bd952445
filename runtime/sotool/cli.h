#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "somod/common/diagnostic.h"
#include "somod/common/smartobject.h"

namespace somod::cli {

// Exit codes of every command (SPEC.md section 7).
enum Exit : int { success = 0, failure = 1, unusable = 2 };

void print(std::ostream& out, const std::vector<Diagnostic>& diagnostics, bool warnings = true);
// "sotool: MESSAGE" on standard error, for mistakes in the call itself, and where to read how the
// call is made: `sotool COMMAND --help`, or `sotool --help` when `command` is empty. Returns
// `unusable`.
int usageError(std::string_view command, const std::string& message);

// Reads a smart object; prints the reader's diagnostics to `out`.
std::optional<SmartObject> load(const std::filesystem::path& path, std::ostream& out);
// The validator's diagnostics for an object read from `path`.
std::vector<Diagnostic> check(const SmartObject& object, const std::filesystem::path& path);

}  // namespace somod::cli
