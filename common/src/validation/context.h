#pragma once

#include <array>
#include <string>
#include <string_view>
#include <unordered_set>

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
    Context(const SmartObject& o, DiagnosticSink& s, const ValidationOptions& opts)
        : object(o), names(o), sink(s), options(opts) {}

    const SmartObject& object;
    const NameTable names;
    DiagnosticSink& sink;
    const ValidationOptions& options;

    // Names used by plans, by kind; and names used by instructions under UseIndex, whose
    // name_<n> variants count as used too.
    std::array<std::unordered_set<std::string_view>, featureKindCount> used;
    std::array<std::unordered_set<std::string_view>, featureKindCount> usedIndexed;

    void error(SourceLocation where, std::string message) { sink.error(where, std::move(message)); }
    void warning(SourceLocation where, std::string message) { sink.warning(where, std::move(message)); }
    void use(FeatureKind kind, std::string_view name, bool indexed)
    {
        const auto k = static_cast<std::size_t>(kind);
        used[k].insert(name);
        if (indexed)
            usedIndexed[k].insert(name);
    }
    bool stopped() const { return sink.full(); }
};

void checkNames(Context& context);
void checkParts(Context& context);
void checkActions(Context& context);
void checkCommands(Context& context);
void checkGestures(Context& context);
void checkStateMachines(Context& context);
void checkPlans(Context& context);
void checkCalls(Context& context);
void checkUnused(Context& context);

}  // namespace somod::validation
