#pragma once

#include <optional>
#include <string_view>

#include "somod/common/diagnostic.h"
#include "somod/common/smartobject.h"

namespace somod::legacy {

// Reads a .so file; the object is returned only when there was no error.
std::optional<SmartObject> read(std::string_view input, DiagnosticSink& sink);

}  // namespace somod::legacy
