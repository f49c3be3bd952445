#pragma once

#include <string>

#include "jsonrecord.h"
#include "somod/common/smartobject.h"

namespace somod::json {

// Reads one plan instruction, ["Name", arguments...], checking each argument against the
// instruction catalog. Diagnostics name it "instruction INDEX+1 of BEHAVIOR".
bool readInstruction(const ValueReader& values, NodeId id, std::size_t index, const std::string& behavior,
                     Instruction& instruction);

}  // namespace somod::json
