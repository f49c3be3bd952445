#include <unordered_set>

#include "context.h"

namespace somod::validation {
namespace {

// name_<digits> counts as used where `name` is used under UseIndex.
bool usedThroughIndex(const Context& context, FeatureKind kind, std::string_view name)
{
    const auto& bases = context.usedIndexed[static_cast<std::size_t>(kind)];
    if (bases.empty())
        return false;
    const auto underscore = name.rfind('_');
    if (underscore == std::string_view::npos || underscore + 1 == name.size())
        return false;
    for (const char c : name.substr(underscore + 1))
        if (c < '0' || c > '9')
            return false;
    return bases.contains(name.substr(0, underscore));
}

bool isUsed(const Context& context, FeatureKind kind, std::size_t index, std::string_view name)
{
    return context.used[static_cast<std::size_t>(kind)][index] || usedThroughIndex(context, kind, name);
}

// Once per name: several position slots or command lines share one.
template <typename Feature>
void warnUnused(Context& context, const std::vector<Feature>& features, FeatureKind kind, const std::string& why)
{
    for (std::size_t i = 0; i < features.size(); ++i) {
        const auto& feature = features[i];
        if (!isUsed(context, kind, i, feature.name) && context.names.findAll(kind, feature.name).front() == i)
            context.warning(feature.location, subject(kind, i),
                            std::string(toString(kind)) + " " + inQuotes(feature.name) + " " + why);
    }
}

}  // namespace

// Features nothing refers to are probably unfinished work. Parts are exempt: a part with no
// command is still geometry.
void checkUnused(Context& context)
{
    const auto& o = context.object;
    for (const auto& command : o.commands)
        context.use(FeatureKind::Action, command.action, false);
    warnUnused(context, o.actions, FeatureKind::Action, "is not used by any command");
    warnUnused(context, o.commands, FeatureKind::Command, "is never run: no DoCmd names it");
    warnUnused(context, o.positions, FeatureKind::Position, "is not used by any behavior");
    warnUnused(context, o.gestures, FeatureKind::Gesture, "is not used by any behavior");
    warnUnused(context, o.variables, FeatureKind::Variable, "is not used by any behavior");
    for (std::size_t i = 0; i < o.behaviors.size(); ++i) {
        const auto& behavior = o.behaviors[i];
        if (context.types[i] == BehaviorType::Private && !isUsed(context, FeatureKind::Behavior, i, behavior.name) &&
            context.names.findAll(FeatureKind::Behavior, behavior.name).front() == i)
            context.warning(behavior.location, subject(FeatureKind::Behavior, i),
                            "private behavior " + inQuotes(behavior.name) + " is never called: no DoBh names it");
    }
}

}  // namespace somod::validation
