#include "somod/common/validator.h"

#include <unordered_map>

#include "context.h"
#include "somod/common/names.h"

namespace somod {
namespace validation {
namespace {

template <typename Feature>
void checkFeatureNames(Context& context, const std::vector<Feature>& features, FeatureKind kind, bool unique)
{
    std::unordered_map<std::string_view, std::uint32_t> firstLine;
    for (const auto& feature : features) {
        if (const auto problem = nameProblem(feature.name); !problem.empty()) {
            context.error(feature.location,
                          std::string(toString(kind)) + " name " + inQuotes(feature.name) + " " + std::string(problem));
            continue;
        }
        const auto [it, inserted] = firstLine.try_emplace(feature.name, feature.location.line);
        if (!inserted && unique)
            context.error(feature.location, "duplicate " + std::string(toString(kind)) + " name " +
                                                inQuotes(feature.name) +
                                                (it->second ? "; the first is on line " + std::to_string(it->second)
                                                            : std::string()));
    }
}

}  // namespace

// Names are tokens, and where a name must say which feature it is, it must be unique.
// Positions (slots for several users) and command lines (one command) may share names.
void checkNames(Context& context)
{
    const auto& o = context.object;
    checkFeatureNames(context, o.parts, FeatureKind::Part, true);
    checkFeatureNames(context, o.actions, FeatureKind::Action, true);
    checkFeatureNames(context, o.commands, FeatureKind::Command, false);
    checkFeatureNames(context, o.positions, FeatureKind::Position, false);
    checkFeatureNames(context, o.gestures, FeatureKind::Gesture, true);
    checkFeatureNames(context, o.variables, FeatureKind::Variable, true);
    checkFeatureNames(context, o.behaviors, FeatureKind::Behavior, true);
    checkFeatureNames(context, o.stateMachines, FeatureKind::StateMachine, true);
}

}  // namespace validation

void validate(const SmartObject& object, DiagnosticSink& sink, const ValidationOptions& options)
{
    validation::Context context(object, sink, options);
    using Check = void (*)(validation::Context&);
    static constexpr Check checks[] = {
        validation::checkNames,    validation::checkParts,         validation::checkActions,
        validation::checkCommands, validation::checkGestures,      validation::checkStateMachines,
        validation::checkPlans,    validation::checkCalls,         validation::checkUnused,
    };
    for (const auto check : checks) {
        if (context.stopped())
            break;
        check(context);
    }
}

std::vector<Diagnostic> validate(const SmartObject& object, const std::string& fileName,
                                 const ValidationOptions& options)
{
    DiagnosticSink sink(fileName);
    validate(object, sink, options);
    auto diagnostics = sink.take();
    sortByLocation(diagnostics);
    return diagnostics;
}

}  // namespace somod
