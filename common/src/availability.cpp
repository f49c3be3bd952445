#include "somod/common/availability.h"

#include "somod/common/catalog.h"
#include "somod/common/numbers.h"

namespace somod {
namespace {

// The value of a variable argument, through UseIndex when `index` > 1.
std::optional<double> valueOf(const NameTable& names, std::span<const double> values, std::string_view name,
                              double index)
{
    std::string buffer;
    const auto resolved = names.indexed(FeatureKind::Variable, name, index, buffer);
    const auto found = names.find(FeatureKind::Variable, resolved);
    if (!found || *found >= values.size())
        return std::nullopt;
    return values[*found];
}

}  // namespace

std::vector<OpeningCheck> openingChecks(const Behavior& behavior)
{
    const auto& catalog = Catalog::instance();
    const auto checkVar = catalog.spec(Op::CheckVar).name;
    const auto useIndex = catalog.spec(Op::UseIndex).name;
    std::vector<OpeningCheck> checks;
    // A UseIndex applies to the next indexed instruction; in the opening that is a CheckVar,
    // and a second UseIndex before it replaces the first.
    const Instruction* pendingIndex = nullptr;
    for (const auto& instruction : behavior.plan) {
        if (instruction.name == useIndex) {
            pendingIndex = &instruction;
        } else if (instruction.name == checkVar) {
            checks.push_back({&instruction, pendingIndex});
            pendingIndex = nullptr;
        } else {
            break;
        }
    }
    return checks;
}

Availability availability(const NameTable& names, const Behavior& behavior, std::span<const double> values)
{
    if (behaviorType(behavior) != BehaviorType::UserSelectable)
        return {};
    Availability result;
    for (const auto& [check, useIndex] : openingChecks(behavior)) {
        bool holds = false;
        if (check->args.size() == 2) {
            double index = 0;
            if (useIndex && useIndex->args.size() == 1)
                index = valueOf(names, values, useIndex->args[0].text, 0).value_or(0);
            const auto a = valueOf(names, values, check->args[0].text, index);
            const auto b = valueOf(names, values, check->args[1].text, index);
            holds = a && b && valuesEqual(*a, *b);
        }
        if (!holds)
            result.failing.push_back(check);
    }
    result.available = result.failing.empty();
    return result;
}

std::vector<double> initialValues(const SmartObject& object)
{
    std::vector<double> values;
    values.reserve(object.variables.size());
    for (const auto& variable : object.variables)
        values.push_back(variable.value);
    return values;
}

std::vector<const Behavior*> availableInteractions(const SmartObject& object, const NameTable& names,
                                                   std::span<const double> values)
{
    std::vector<const Behavior*> available;
    for (const auto& behavior : object.behaviors)
        if (availability(names, behavior, values).available)
            available.push_back(&behavior);
    return available;
}

}  // namespace somod
