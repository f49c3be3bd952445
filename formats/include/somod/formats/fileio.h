#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "somod/formats/format.h"
#include "somod/formats/registry.h"

namespace somod {

// Files larger than this are refused before they are read.
inline constexpr std::size_t maxFileSize = std::size_t{512} << 20;

// Reads a whole file. On failure returns false and says why in plain words in `error`.
bool readFile(const std::filesystem::path& path, std::string& bytes, std::string& error);

// Writes atomically: to a temporary file in the same folder, flushed to disk, then renamed
// over `path`, so that a crash leaves the old file or the new one, never a mix.
bool writeFileAtomically(const std::filesystem::path& path, std::string_view bytes, std::string& error);

// Reads a smart object from disk with the format its extension names.
ReadResult readSmartObject(const std::filesystem::path& path,
                           const FormatRegistry& registry = FormatRegistry::builtin());

// Writes a smart object atomically with the format its extension names. Returns every
// diagnostic; nothing is written when one is an error.
std::vector<Diagnostic> writeSmartObject(const SmartObject& object, const std::filesystem::path& path,
                                         const FormatRegistry& registry = FormatRegistry::builtin());

}  // namespace somod
