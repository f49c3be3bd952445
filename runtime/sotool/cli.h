#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "somod/common/diagnostic.h"
#include "somod/common/smartobject.h"

namespace somod::cli {

// Exit codes of every command (SPEC.md section 7).
enum Exit : int { success = 0, failure = 1, unusable = 2 };

// The arguments of one command, after the command's name.
using Arguments = std::vector<std::string>;

int validate(const Arguments& args);
int convert(const Arguments& args);
int info(const Arguments& args);
int interactions(const Arguments& args);
int play(const Arguments& args);
int meshStats(const Arguments& args);

void print(std::ostream& out, const std::vector<Diagnostic>& diagnostics, bool warnings = true);
// "sotool: MESSAGE" on standard error, for mistakes in the call itself; returns `unusable`.
int usageError(const std::string& message);

// Reads a smart object; prints the reader's diagnostics to `out`.
std::optional<SmartObject> load(const std::filesystem::path& path, std::ostream& out);
// The validator's diagnostics for an object read from `path`.
std::vector<Diagnostic> check(const SmartObject& object, const std::filesystem::path& path);

}  // namespace somod::cli
