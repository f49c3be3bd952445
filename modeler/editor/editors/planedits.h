#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "somod/common/catalog.h"
#include "somod/common/smartobject.h"

namespace somod::editor {

// What the behavior editor does to a plan, as plain functions on the model's types: the
// editor builds the new behavior with these and makes it one undo step (edits.h).
// Rows are instruction indices; row lists are sorted and hold no duplicates.

// A new instruction of `spec`. Required parameters get the object's first name of their
// kind (a behavior other than `behavior` for DoBh), 1 for a number, so that a new
// instruction is valid wherever the object allows it.
Instruction newInstruction(const InstructionSpec& spec, const SmartObject& object, std::string_view behavior);

// What adding `spec` inserts: the instruction, and for an If its EndIf too.
std::vector<Instruction> instructionsToAdd(const InstructionSpec& spec, const SmartObject& object,
                                           std::string_view behavior);

// `instruction` changed into `spec`: each parameter keeps its value when the new one has a
// parameter of the same kind at that place, otherwise it gets newInstruction's default.
Instruction changedInstruction(const Instruction& instruction, const InstructionSpec& spec, const SmartObject& object,
                               std::string_view behavior);

// Sets argument `argument` to `text`; empty arguments at the end are dropped, so that a
// cleared optional parameter is left out.
void setArgument(Instruction& instruction, int argument, const std::string& text);

// Makes `type` the behavior's type: no Private or ObjectControl marker is left but the one
// `type` needs, first in the plan. Returns where each old row went (-1: removed).
std::vector<int> setBehaviorType(std::vector<Instruction>& plan, BehaviorType type);

// Removes `rows`.
void removeRows(std::vector<Instruction>& plan, const std::vector<int>& rows);
// Inserts `instructions` before row `at` (clamped); returns their rows.
std::vector<int> insertRows(std::vector<Instruction>& plan, int at, std::vector<Instruction> instructions);
// Moves `rows` together, in their order, before the instruction now at row `to` (the size
// of the plan: to the end), as a drop does. Returns their new rows.
std::vector<int> moveRows(std::vector<Instruction>& plan, const std::vector<int>& rows, int to);
// Moves `rows` one place up (delta -1) or down (+1), when none is at that end already.
// Returns their new rows (the same when nothing moved).
std::vector<int> shiftRows(std::vector<Instruction>& plan, const std::vector<int>& rows, int delta);

// The instructions at `rows`.
std::vector<Instruction> instructionsAt(const std::vector<Instruction>& plan, const std::vector<int>& rows);

// The plan as lines in the .so syntax ("DoCmd opendoor"), and back: parses lines of plan
// instructions, or whole BEHAVIOR blocks (their plans, in order). Nothing when the text is
// not plan syntax (`error` gets the first reason).
std::string planText(const std::vector<Instruction>& instructions);
std::optional<std::vector<Instruction>> parsePlanText(std::string_view text, std::string* error = nullptr);

}  // namespace somod::editor
