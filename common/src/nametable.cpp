#include "somod/common/nametable.h"

#include "somod/common/numbers.h"

namespace somod {

NameTable::NameTable(const SmartObject& object)
{
    for (std::size_t i = 0; i < object.parts.size(); ++i)
        add(FeatureKind::Part, object.parts[i].name, i);
    for (std::size_t i = 0; i < object.actions.size(); ++i)
        add(FeatureKind::Action, object.actions[i].name, i);
    for (std::size_t i = 0; i < object.commands.size(); ++i)
        add(FeatureKind::Command, object.commands[i].name, i);
    for (std::size_t i = 0; i < object.positions.size(); ++i)
        add(FeatureKind::Position, object.positions[i].name, i);
    for (std::size_t i = 0; i < object.gestures.size(); ++i)
        add(FeatureKind::Gesture, object.gestures[i].name, i);
    for (std::size_t i = 0; i < object.variables.size(); ++i)
        add(FeatureKind::Variable, object.variables[i].name, i);
    for (std::size_t i = 0; i < object.behaviors.size(); ++i)
        add(FeatureKind::Behavior, object.behaviors[i].name, i);
    for (std::size_t i = 0; i < object.stateMachines.size(); ++i)
        add(FeatureKind::StateMachine, object.stateMachines[i].name, i);
}

void NameTable::add(FeatureKind kind, std::string_view name, std::size_t index)
{
    const auto k = static_cast<std::size_t>(kind);
    auto [it, inserted] = maps_[k].try_emplace(name);
    if (inserted)
        names_[k].push_back(name);
    it->second.push_back(static_cast<std::uint32_t>(index));
}

std::span<const std::uint32_t> NameTable::findAll(FeatureKind kind, std::string_view name) const
{
    const auto& map = maps_[static_cast<std::size_t>(kind)];
    const auto it = map.find(name);
    if (it == map.end())
        return {};
    return it->second;
}

std::optional<std::uint32_t> NameTable::find(FeatureKind kind, std::string_view name) const
{
    const auto all = findAll(kind, name);
    if (all.empty())
        return std::nullopt;
    return all.front();
}

const std::vector<std::string_view>& NameTable::names(FeatureKind kind) const
{
    return names_[static_cast<std::size_t>(kind)];
}

std::string_view NameTable::indexed(FeatureKind kind, std::string_view name, double index, std::string& buffer) const
{
    const auto number = integerValue(index);
    if (!number || *number <= 1)
        return name;
    buffer.assign(name);
    buffer += '_';
    buffer += std::to_string(*number);
    return contains(kind, buffer) ? std::string_view(buffer) : name;
}

}  // namespace somod
