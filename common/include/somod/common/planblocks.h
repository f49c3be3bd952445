#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "somod/common/smartobject.h"

namespace somod {

struct InstructionSpec;

// The If, ElseIf, Else and EndIf blocks of a plan, matched in one place for the validator,
// the interpreter and the behavior editor.
struct PlanBlocks {
    static constexpr std::uint32_t none = UINT32_MAX;

    // For If, ElseIf and Else: the branch to try when this one is not taken (the next ElseIf
    // or Else of the block, or its EndIf), and the EndIf that closes the block; none where
    // the plan has no such instruction, and for every other instruction.
    struct Branch {
        std::uint32_t next = none;
        std::uint32_t end = none;
    };

    enum class Problem { ElseIfWithoutIf, ElseIfAfterElse, ElseWithoutIf, SecondElse, EndIfWithoutIf, IfWithoutEndIf };
    // A place where the plan does not nest like the blocks of a program.
    struct Error {
        Problem problem;
        std::uint32_t instruction;    // the instruction at fault (IfWithoutEndIf: the If)
        std::uint32_t opener = none;  // the If of the block it stands in, if any
    };

    std::vector<Branch> branches;  // by instruction
    // By instruction: If, ElseIf, Else and EndIf at the depth of their block, the instructions
    // they guard one deeper; never below 0, however unbalanced the plan.
    std::vector<int> depths;
    // In plan order, then the Ifs left open, outermost first.
    std::vector<Error> errors;
};

// Matches the blocks of `plan`; names the catalog does not know are plain instructions.
PlanBlocks matchBlocks(std::span<const Instruction> plan);
// The errors of matchBlocks() for a plan whose instructions' catalog entries (null for a name
// the catalog does not know) are already looked up, without the branches and depths.
std::vector<PlanBlocks::Error> blockErrors(std::span<const InstructionSpec* const> specs);

}  // namespace somod
