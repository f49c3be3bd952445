#pragma once

#include <optional>
#include <string_view>

#include "somod/common/diagnostic.h"
#include "somod/common/smartobject.h"

namespace somod::json {

// Reads a somod JSON file (format version 1, docs/formats-json.md); the object is returned
// only when there was no error.
std::optional<SmartObject> read(std::string_view bytes, DiagnosticSink& sink);

}  // namespace somod::json
