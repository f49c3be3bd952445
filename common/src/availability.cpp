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

Availability availability(const NameTable& names, const Behavior& behavior, std::span<const double> values)
{
    if (behaviorType(behavior) != BehaviorType::UserSelectable)
        return {false, nullptr};
    const auto& catalog = Catalog::instance();
    const auto& checkVar = catalog.spec(Op::CheckVar);
    for (std::size_t i = 0; i < behavior.plan.size(); ++i) {
        const auto& instruction = behavior.plan[i];
        if (instruction.name != checkVar.name)
            continue;
        if (instruction.args.size() != 2)
            return {false, &instruction};
        // A UseIndex applies to the next indexed instruction, over the others in between.
        double index = 0;
        for (std::size_t j = i; j-- > 0;) {
            const InstructionSpec* spec = catalog.find(behavior.plan[j].name);
            if (!spec)
                continue;
            if (spec->op == Op::UseIndex) {
                if (behavior.plan[j].args.size() == 1)
                    index = valueOf(names, values, behavior.plan[j].args[0].text, 0).value_or(0);
                break;
            }
            if (spec->indexed)
                break;
        }
        const auto a = valueOf(names, values, instruction.args[0].text, index);
        const auto b = valueOf(names, values, instruction.args[1].text, index);
        return {a && b && valuesEqual(*a, *b), &instruction};
    }
    return {true, nullptr};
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
