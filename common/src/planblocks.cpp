#include "somod/common/planblocks.h"

#include <algorithm>

#include "somod/common/catalog.h"

namespace somod {
namespace {

// An If block being read: the If, its branches so far (the If first), whether its Else came.
struct OpenBlock {
    std::vector<std::uint32_t> branches;
    bool seenElse = false;
};

// The one matching of blocks: `opOf(i)` is instruction i's op, `structure` (when given)
// receives the branches and depths, `errors` the problems.
template <typename OpOf>
void match(std::uint32_t count, OpOf opOf, PlanBlocks* structure, std::vector<PlanBlocks::Error>& errors)
{
    using Problem = PlanBlocks::Problem;
    if (structure) {
        structure->branches.resize(count);
        structure->depths.reserve(count);
    }
    std::vector<OpenBlock> open;
    const auto depth = [&] { return static_cast<int>(open.size()); };
    const auto atDepth = [&](int value) {
        if (structure)
            structure->depths.push_back(value);
    };
    const auto fail = [&](Problem problem, std::uint32_t at) {
        errors.push_back({problem, at, open.empty() ? PlanBlocks::none : open.back().branches.front()});
    };
    // A new branch (or the EndIf) of the innermost block: the one before it leads here.
    const auto follow = [&](std::uint32_t at) {
        if (structure)
            structure->branches[open.back().branches.back()].next = at;
    };
    for (std::uint32_t i = 0; i < count; ++i) {
        const Op op = opOf(i);
        switch (op) {
        case Op::If:
            atDepth(depth());
            open.push_back({{i}, false});
            break;
        case Op::ElseIf:
        case Op::Else:
            atDepth(std::max(0, depth() - 1));
            if (open.empty()) {
                fail(op == Op::Else ? Problem::ElseWithoutIf : Problem::ElseIfWithoutIf, i);
                break;
            }
            if (open.back().seenElse)
                fail(op == Op::Else ? Problem::SecondElse : Problem::ElseIfAfterElse, i);
            follow(i);
            open.back().branches.push_back(i);
            open.back().seenElse = open.back().seenElse || op == Op::Else;
            break;
        case Op::EndIf:
            if (open.empty()) {
                fail(Problem::EndIfWithoutIf, i);
            } else {
                follow(i);
                if (structure)
                    for (const auto branch : open.back().branches)
                        structure->branches[branch].end = i;
                open.pop_back();
            }
            atDepth(depth());
            break;
        default:
            atDepth(depth());
            break;
        }
    }
    for (const auto& block : open)
        errors.push_back({Problem::IfWithoutEndIf, block.branches.front(), block.branches.front()});
}

Op opOf(const InstructionSpec* spec)
{
    return spec ? spec->op : Op::Pause;
}

}  // namespace

PlanBlocks matchBlocks(std::span<const Instruction> plan)
{
    const auto& catalog = Catalog::instance();
    PlanBlocks blocks;
    match(
        static_cast<std::uint32_t>(plan.size()), [&](std::uint32_t i) { return opOf(catalog.find(plan[i].name)); },
        &blocks, blocks.errors);
    return blocks;
}

std::vector<PlanBlocks::Error> blockErrors(std::span<const InstructionSpec* const> specs)
{
    std::vector<PlanBlocks::Error> errors;
    match(static_cast<std::uint32_t>(specs.size()), [&](std::uint32_t i) { return opOf(specs[i]); }, nullptr, errors);
    return errors;
}

}  // namespace somod
