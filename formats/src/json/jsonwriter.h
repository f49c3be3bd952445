#pragma once

#include <string>

#include "somod/common/diagnostic.h"
#include "somod/common/smartobject.h"

namespace somod::json {

// Writes `object` in the canonical layout of format version 1 (docs/formats-json.md): keys
// in a fixed order, one record a line, shortest numbers. Reports as errors what JSON cannot
// hold faithfully (text that is not UTF-8, numbers that are not finite), and as warnings the
// unknown sections of other formats it leaves out.
std::string write(const SmartObject& object, DiagnosticSink& sink);

}  // namespace somod::json
