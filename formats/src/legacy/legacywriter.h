#pragma once

#include <string>

#include "somod/common/diagnostic.h"
#include "somod/common/smartobject.h"

namespace somod::legacy {

// Writes `object` in the .so layout; reports as errors what it cannot write faithfully.
std::string write(const SmartObject& object, DiagnosticSink& sink);

// Warns about what the .so format cannot hold at all (members of other formats).
void reportLosses(const SmartObject& object, DiagnosticSink& sink);

}  // namespace somod::legacy
