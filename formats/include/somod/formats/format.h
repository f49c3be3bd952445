#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "somod/common/diagnostic.h"
#include "somod/common/smartobject.h"

namespace somod {

// What reading a file gave: the object when there was no error, and every diagnostic.
struct ReadResult {
    std::optional<SmartObject> object;
    std::vector<Diagnostic> diagnostics;
    bool ok() const { return object.has_value(); }
};

// What writing gave: the bytes when there was no error, and every diagnostic (warnings say
// what the format could not hold).
struct WriteResult {
    std::string bytes;
    std::vector<Diagnostic> diagnostics;
    bool ok() const { return !hasErrors(diagnostics); }
};

// One file format for smart objects: a reader/writer pair behind one small interface
// (Tiled's FileFormat). Formats are chosen by file extension through FormatRegistry.
class Format {
public:
    virtual ~Format() = default;

    virtual std::string_view id() const = 0;           // "so", "json"
    virtual std::string_view displayName() const = 0;  // shown in file dialogs
    virtual std::span<const std::string_view> extensions() const = 0;  // lower case, with the dot

    // Reads `bytes`; `fileName` is only used in diagnostics. Never throws on bad input.
    virtual ReadResult read(std::string_view bytes, const std::string& fileName) const = 0;
    // Writes `object`; fails with an error rather than write something that reads back different.
    virtual WriteResult write(const SmartObject& object, const std::string& fileName) const = 0;
    // What writing `object` in this format would drop, as warnings; empty when nothing is lost.
    virtual std::vector<Diagnostic> losses(const SmartObject& object, const std::string& fileName) const;
};

}  // namespace somod
