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

}  // namespace

PlanBlocks matchBlocks(std::span<const Instruction> plan)
{
    using Problem = PlanBlocks::Problem;
    const auto& catalog = Catalog::instance();
    PlanBlocks blocks;
    blocks.branches.resize(plan.size());
    blocks.depths.reserve(plan.size());
    std::vector<OpenBlock> open;
    const auto depth = [&] { return static_cast<int>(open.size()); };
    const auto fail = [&](Problem problem, std::uint32_t at) {
        blocks.errors.push_back({problem, at, open.empty() ? PlanBlocks::none : open.back().branches.front()});
    };
    // A new branch (or the EndIf) of the innermost block: the one before it leads here.
    const auto follow = [&](std::uint32_t at) { blocks.branches[open.back().branches.back()].next = at; };
    for (std::uint32_t i = 0; i < plan.size(); ++i) {
        const InstructionSpec* spec = catalog.find(plan[i].name);
        const Op op = spec ? spec->op : Op::Pause;
        switch (op) {
        case Op::If:
            blocks.depths.push_back(depth());
            open.push_back({{i}, false});
            break;
        case Op::ElseIf:
        case Op::Else:
            blocks.depths.push_back(std::max(0, depth() - 1));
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
                for (const auto branch : open.back().branches)
                    blocks.branches[branch].end = i;
                open.pop_back();
            }
            blocks.depths.push_back(depth());
            break;
        default:
            blocks.depths.push_back(depth());
            break;
        }
    }
    for (const auto& block : open)
        blocks.errors.push_back({Problem::IfWithoutEndIf, block.branches.front(), block.branches.front()});
    return blocks;
}

}  // namespace somod
