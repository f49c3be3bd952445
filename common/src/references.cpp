#include "somod/common/references.h"

#include <stdexcept>
#include <type_traits>

#include "somod/common/catalog.h"

namespace somod {
namespace {

std::string inQuotes(std::string_view text)
{
    return "'" + std::string(text) + "'";
}

// Calls `visit` with every string of `object` that names a feature of `kind`; the names of a
// position list are visited one by one (and, when `object` may change, put back together).
template <typename Object, typename Visit>
void forEachReference(Object& object, FeatureKind kind, Visit&& visit)
{
    const auto field = [&](auto& name, FeatureKind in, std::size_t index, std::string what) {
        visit(name, {in, index, Usage::npos, Usage::npos, std::move(what)});
    };
    if (kind == FeatureKind::Part) {
        for (std::size_t i = 0; i < object.parts.size(); ++i)
            field(object.parts[i].parent, FeatureKind::Part, i, "the parent of part " + inQuotes(object.parts[i].name));
        for (std::size_t i = 0; i < object.commands.size(); ++i)
            field(object.commands[i].part, FeatureKind::Command, i, "command " + inQuotes(object.commands[i].name));
        for (std::size_t i = 0; i < object.gestures.size(); ++i)
            field(object.gestures[i].part, FeatureKind::Gesture, i, "gesture " + inQuotes(object.gestures[i].name));
    }
    if (kind == FeatureKind::Action)
        for (std::size_t i = 0; i < object.commands.size(); ++i)
            field(object.commands[i].action, FeatureKind::Command, i, "command " + inQuotes(object.commands[i].name));
    if (kind == FeatureKind::Behavior)
        for (std::size_t m = 0; m < object.stateMachines.size(); ++m) {
            auto& machine = object.stateMachines[m];
            const auto where = "state machine " + inQuotes(machine.name);
            for (auto& state : machine.states)
                field(state.entryBehavior, FeatureKind::StateMachine, m, where + ", state " + inQuotes(state.name));
            for (auto& transition : machine.transitions)
                field(transition.interaction, FeatureKind::StateMachine, m,
                      where + ", " + transition.from + " -> " + transition.to);
        }
    const auto& catalog = Catalog::instance();
    for (std::size_t b = 0; b < object.behaviors.size(); ++b) {
        auto& behavior = object.behaviors[b];
        for (std::size_t i = 0; i < behavior.plan.size(); ++i) {
            auto& instruction = behavior.plan[i];
            const InstructionSpec* spec = catalog.find(instruction.name);
            if (!spec)
                continue;
            for (std::size_t a = 0; a < instruction.args.size() && a < spec->params.size(); ++a) {
                if (namedFeature(spec->params[a].kind) != kind)
                    continue;
                std::string text = "behavior " + inQuotes(behavior.name) + ", instruction " + std::to_string(i + 1) +
                                   ": " + instruction.name;
                for (const auto& arg : instruction.args)
                    text += " " + arg.text;
                Usage usage{FeatureKind::Behavior, b, i, a, text};
                if (spec->params[a].kind != ParamKind::PositionList) {
                    visit(instruction.args[a].text, usage);
                    continue;
                }
                // Each name of the list, put back together after the visit.
                std::string rebuilt;
                std::string_view list = instruction.args[a].text;
                for (std::size_t start = 0; start <= list.size();) {
                    const auto comma = std::min(list.find(',', start), list.size());
                    std::string name(list.substr(start, comma - start));
                    visit(name, usage);
                        rebuilt += (start == 0 ? "" : ",") + name;
                    start = comma + 1;
                }
                if constexpr (!std::is_const_v<Object>)
                    instruction.args[a].text = rebuilt;
            }
        }
    }
}

}  // namespace

std::vector<Usage> usages(const SmartObject& object, FeatureKind kind, std::string_view name)
{
    std::vector<Usage> found;
    forEachReference(object, kind, [&](const std::string& reference, Usage usage) {
        if (reference == name)
            found.push_back(std::move(usage));
    });
    return found;
}

std::size_t renameFeature(SmartObject& object, FeatureKind kind, std::size_t index, const std::string& to)
{
    auto& name = featureName(object, kind, index);
    const std::string from = name;
    name = to;
    for (std::size_t i = 0; i < featureCount(object, kind); ++i)
        if (featureName(object, kind, i) == from)
            return 0;  // another slot or line keeps the name: its references stay
    std::size_t changed = 0;
    forEachReference(object, kind, [&](std::string& reference, const Usage&) {
        if (reference == from) {
            reference = to;
            ++changed;
        }
    });
    return changed;
}

namespace {

template <typename Object>
auto& nameOf(Object& o, FeatureKind kind, std::size_t i)
{
    switch (kind) {
    case FeatureKind::Part: return o.parts.at(i).name;
    case FeatureKind::Action: return o.actions.at(i).name;
    case FeatureKind::Command: return o.commands.at(i).name;
    case FeatureKind::Position: return o.positions.at(i).name;
    case FeatureKind::Gesture: return o.gestures.at(i).name;
    case FeatureKind::Variable: return o.variables.at(i).name;
    case FeatureKind::Behavior: return o.behaviors.at(i).name;
    case FeatureKind::StateMachine: return o.stateMachines.at(i).name;
    }
    throw std::out_of_range("feature kind");
}

}  // namespace

const std::string& featureName(const SmartObject& object, FeatureKind kind, std::size_t index)
{
    return nameOf(object, kind, index);
}

std::string& featureName(SmartObject& object, FeatureKind kind, std::size_t index)
{
    return nameOf(object, kind, index);
}

std::size_t featureCount(const SmartObject& o, FeatureKind kind)
{
    switch (kind) {
    case FeatureKind::Part: return o.parts.size();
    case FeatureKind::Action: return o.actions.size();
    case FeatureKind::Command: return o.commands.size();
    case FeatureKind::Position: return o.positions.size();
    case FeatureKind::Gesture: return o.gestures.size();
    case FeatureKind::Variable: return o.variables.size();
    case FeatureKind::Behavior: return o.behaviors.size();
    case FeatureKind::StateMachine: return o.stateMachines.size();
    }
    return 0;
}

}  // namespace somod
