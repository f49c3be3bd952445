#include "somod/common/validator.h"


#include "context.h"
#include "somod/common/names.h"

namespace somod {
namespace validation {
namespace {

template <typename Feature>
void checkFeatureNames(Context& context, const std::vector<Feature>& features, FeatureKind kind, bool unique)
{
    for (std::size_t i = 0; i < features.size(); ++i) {
        const auto& feature = features[i];
        if (const auto problem = nameProblem(feature.name); !problem.empty()) {
            context.error(feature.location, subject(kind, i),
                          std::string(toString(kind)) + " name " + inQuotes(feature.name) + " " + std::string(problem));
            continue;
        }
        if (!unique)
            continue;
        const auto first = context.names.findAll(kind, feature.name).front();
        if (first != i) {
            Message message("duplicate " + std::string(toString(kind)) + " name " + inQuotes(feature.name));
            const auto where = features[first].location;
            if (where.known())
                message += "; the first is ";
            message.cite(subject(kind, first), where.known() ? "on " + lineText(where) : std::string());
            context.error(feature.location, subject(kind, i), std::move(message));
        }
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

namespace validation {

Context::Context(const SmartObject& o, DiagnosticSink& s, const ValidationOptions& opts)
    : object(o), names(o), sink(s), options(opts)
{
    const std::size_t counts[] = {o.parts.size(),     o.actions.size(),   o.commands.size(),  o.positions.size(),
                                  o.gestures.size(),  o.variables.size(), o.behaviors.size(), o.stateMachines.size()};
    for (std::size_t k = 0; k < used.size(); ++k)
        used[k].assign(counts[k], 0);
}

}  // namespace validation

void validate(const SmartObject& object, DiagnosticSink& sink, const ValidationOptions& options)
{
    validation::Context context(object, sink, options);
    using Check = void (*)(validation::Context&);
    static constexpr Check checks[] = {
        validation::checkNames,    validation::checkParts,         validation::checkActions,
        validation::checkCommands, validation::checkGestures,      validation::checkPlans,
        validation::checkStateMachines, validation::checkCalls,    validation::checkUnused,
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
