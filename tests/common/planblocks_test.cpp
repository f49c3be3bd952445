// matchBlocks(): the If, ElseIf, Else and EndIf structure the validator, the runtime and the
// behavior editor all read.
#include <gtest/gtest.h>

#include <sstream>

#include "somod/common/planblocks.h"
#include "testpaths.h"

namespace somod {
namespace {

using Problem = PlanBlocks::Problem;
constexpr auto none = PlanBlocks::none;

// A plan from lines of instructions ("If a b").
std::vector<Instruction> plan(std::initializer_list<std::string_view> lines)
{
    std::vector<Instruction> instructions;
    for (const auto line : lines) {
        std::istringstream words{std::string(line)};
        Instruction instruction;
        words >> instruction.name;
        for (std::string arg; words >> arg;)
            instruction.args.push_back({arg, {}});
        instructions.push_back(instruction);
    }
    return instructions;
}

const Behavior& behaviorNamed(const SmartObject& object, std::string_view name)
{
    const auto it = std::find_if(object.behaviors.begin(), object.behaviors.end(),
                                 [&](const Behavior& b) { return b.name == name; });
    EXPECT_NE(it, object.behaviors.end()) << name;
    return *it;
}

TEST(PlanBlocks, TheLiftsCabinGoesOneWayOrTheOther)
{
    const auto lift = test::readObject(test::templatePath("lift"));
    // If floor one / SetVar / DoCmd / Else / SetVar / DoCmd / EndIf
    const auto blocks = matchBlocks(behaviorNamed(lift, "move_cabine").plan);
    EXPECT_TRUE(blocks.errors.empty());
    EXPECT_EQ(blocks.depths, (std::vector<int>{0, 1, 1, 0, 1, 1, 0}));
    EXPECT_EQ(blocks.branches[0].next, 3u);  // the If fails: to the Else
    EXPECT_EQ(blocks.branches[0].end, 6u);
    EXPECT_EQ(blocks.branches[3].next, 6u);
    EXPECT_EQ(blocks.branches[3].end, 6u);
    EXPECT_EQ(blocks.branches[1].next, none);  // not a branch
    EXPECT_EQ(blocks.branches[6].end, none);
}

TEST(PlanBlocks, NestedBlocksAndElseIfChains)
{
    const auto blocks = matchBlocks(plan({
        "If a b",      // 0
        "  If c d",    // 1
        "    Pause",   // 2
        "  EndIf",     // 3
        "ElseIf e f",  // 4
        "  Pause",     // 5
        "ElseIf g h",  // 6
        "Else",        // 7
        "  Pause",     // 8
        "EndIf",       // 9
        "Pause",       // 10
    }));
    EXPECT_TRUE(blocks.errors.empty());
    EXPECT_EQ(blocks.depths, (std::vector<int>{0, 1, 2, 1, 0, 1, 0, 0, 1, 0, 0}));
    EXPECT_EQ(blocks.branches[0].next, 4u);
    EXPECT_EQ(blocks.branches[4].next, 6u);
    EXPECT_EQ(blocks.branches[6].next, 7u);
    EXPECT_EQ(blocks.branches[7].next, 9u);
    for (const auto branch : {0u, 4u, 6u, 7u})
        EXPECT_EQ(blocks.branches[branch].end, 9u) << branch;
    EXPECT_EQ(blocks.branches[1].next, 3u);  // the inner If has no Else
    EXPECT_EQ(blocks.branches[1].end, 3u);
}

TEST(PlanBlocks, EachWayOfNotNestingIsAnError)
{
    const auto blocks = matchBlocks(plan({
        "Else",        // 0: no If
        "ElseIf a b",  // 1: no If
        "EndIf",       // 2: no If
        "If a b",      // 3
        "Else",        // 4
        "ElseIf a b",  // 5: after the Else
        "Else",        // 6: a second Else
        "EndIf",       // 7
        "If a b",      // 8: never closed
        "  If c d",    // 9: never closed
    }));
    ASSERT_EQ(blocks.errors.size(), 7u);
    const auto is = [&](std::size_t i, Problem problem, std::uint32_t at, std::uint32_t opener) {
        EXPECT_EQ(blocks.errors[i].problem, problem) << i;
        EXPECT_EQ(blocks.errors[i].instruction, at) << i;
        EXPECT_EQ(blocks.errors[i].opener, opener) << i;
    };
    is(0, Problem::ElseWithoutIf, 0, none);
    is(1, Problem::ElseIfWithoutIf, 1, none);
    is(2, Problem::EndIfWithoutIf, 2, none);
    is(3, Problem::ElseIfAfterElse, 5, 3);
    is(4, Problem::SecondElse, 6, 3);
    is(5, Problem::IfWithoutEndIf, 8, 8);  // outermost first
    is(6, Problem::IfWithoutEndIf, 9, 9);
    // However unbalanced, no depth goes below 0.
    EXPECT_EQ(blocks.depths, (std::vector<int>{0, 0, 0, 0, 0, 0, 0, 0, 0, 1}));
}

TEST(PlanBlocks, NamesTheCatalogDoesNotKnowArePlainInstructions)
{
    const auto blocks = matchBlocks(plan({"if a b", "EndIf"}));
    ASSERT_EQ(blocks.errors.size(), 1u);
    EXPECT_EQ(blocks.errors[0].problem, Problem::EndIfWithoutIf);
}

}  // namespace
}  // namespace somod
