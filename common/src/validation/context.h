#pragma once

#include <array>
#include <string>
#include <string_view>
#include <unordered_set>

#include "somod/common/catalog.h"
#include "somod/common/diagnostic.h"
#include "somod/common/nametable.h"
#include "somod/common/smartobject.h"
#include "somod/common/validator.h"

namespace somod::validation {

inline std::string inQuotes(std::string_view text)
{
    return "'" + std::string(text) + "'";
}

// What the checks share: the object, its names, where diagnostics go, and which names the
// plans use (for the warnings about unused features).
struct Context {
    Context(const SmartObject& o, DiagnosticSink& s, const ValidationOptions& opts);

    const SmartObject& object;
    const NameTable names;
    DiagnosticSink& sink;
    const ValidationOptions& options;

    // The catalog entry of each instruction (null when it has none), looked up once by
    // checkPlans: specs[planStart[b] + i] is for instruction i of behavior b.
    std::vector<const InstructionSpec*> specs;
    std::vector<std::size_t> planStart;
    // Each behavior's type, found in the same pass (behaviorType() would read every plan again).
    std::vector<BehaviorType> types;
    const InstructionSpec* spec(std::size_t behavior, std::size_t instruction) const
    {
        return specs[planStart[behavior] + instruction];
    }

    // Which features something refers to, by kind and index; and the names used under
    // UseIndex, whose name_<n> variants count as used too.
    std::array<std::vector<char>, featureKindCount> used;
    std::array<std::unordered_set<std::string_view>, featureKindCount> usedIndexed;

    void error(SourceLocation where, std::string message) { sink.error(where, std::move(message)); }
    void warning(SourceLocation where, std::string message) { sink.warning(where, std::move(message)); }
    // Marks the features of `kind` named `name` as used; returns whether there is one.
    bool use(FeatureKind kind, std::string_view name, bool indexed)
    {
        const auto k = static_cast<std::size_t>(kind);
        if (indexed)
            usedIndexed[k].insert(name);
        const auto found = names.findAll(kind, name);
        for (const auto index : found)
            used[k][index] = 1;
        return !found.empty();
    }
    bool stopped() const { return sink.full(); }
};

void checkNames(Context& context);
void checkParts(Context& context);
void checkActions(Context& context);
void checkCommands(Context& context);
void checkGestures(Context& context);
void checkPlans(Context& context);  // before the checks that use specs and types
void checkStateMachines(Context& context);
void checkCalls(Context& context);
void checkUnused(Context& context);

}  // namespace somod::validation
