#include "somod/common/nametable.h"

#include "somod/common/numbers.h"

namespace somod {

NameTable::NameTable(const SmartObject& object)
{
    // The text block is sized first: the names' views point into it.
    std::size_t size = 0;
    const auto count = [&size](const auto& features) {
        for (const auto& feature : features)
            size += feature.name.size();
    };
    count(object.parts);
    count(object.actions);
    count(object.commands);
    count(object.positions);
    count(object.gestures);
    count(object.variables);
    count(object.behaviors);
    count(object.stateMachines);
    text_.reserve(size);
    addAll(FeatureKind::Part, object.parts);
    addAll(FeatureKind::Action, object.actions);
    addAll(FeatureKind::Command, object.commands);
    addAll(FeatureKind::Position, object.positions);
    addAll(FeatureKind::Gesture, object.gestures);
    addAll(FeatureKind::Variable, object.variables);
    addAll(FeatureKind::Behavior, object.behaviors);
    addAll(FeatureKind::StateMachine, object.stateMachines);
}

namespace {

// FNV-1a: names are short, and this is cheaper than a general-purpose hash.
std::uint32_t hashName(std::string_view name)
{
    std::uint32_t hash = 2166136261u;
    for (const char c : name)
        hash = (hash ^ static_cast<unsigned char>(c)) * 16777619u;
    return hash;
}

}  // namespace

template <typename Feature>
void NameTable::addAll(FeatureKind kind, const std::vector<Feature>& features)
{
    auto& table = tables_[static_cast<std::size_t>(kind)];
    std::size_t capacity = 16;
    while (capacity < features.size() * 2)
        capacity *= 2;
    table.buckets.assign(capacity, {});
    const auto mask = capacity - 1;
    for (std::size_t i = 0; i < features.size(); ++i) {
        const std::string_view name = features[i].name;
        const auto index = static_cast<std::uint32_t>(i);
        const auto hash = hashName(name);
        for (auto slot = hash & mask;; slot = (slot + 1) & mask) {
            auto& s = table.buckets[slot];
            if (s.entry == 0) {
                s = {hash, static_cast<std::uint32_t>(table.entries.size() + 1)};
                const Entry added{static_cast<std::uint32_t>(text_.size()), static_cast<std::uint32_t>(name.size()),
                                  index, noShared};
                text_.insert(text_.end(), name.begin(), name.end());
                table.entries.push_back(added);
                table.names.push_back(nameOf(added));
                break;
            }
            auto& existing = table.entries[s.entry - 1];
            if (s.hash != hash || nameOf(existing) != name)
                continue;
            if (existing.shared == noShared) {
                existing.shared = static_cast<std::uint32_t>(shared_.size());
                shared_.push_back({existing.first});
            }
            shared_[existing.shared].push_back(index);
            break;
        }
    }
}

const NameTable::Entry* NameTable::entry(FeatureKind kind, std::string_view name) const
{
    const auto& table = tables_[static_cast<std::size_t>(kind)];
    const auto mask = table.buckets.size() - 1;
    const auto hash = hashName(name);
    for (auto slot = hash & mask;; slot = (slot + 1) & mask) {
        const auto& s = table.buckets[slot];
        if (s.entry == 0)
            return nullptr;
        if (s.hash == hash && nameOf(table.entries[s.entry - 1]) == name)
            return &table.entries[s.entry - 1];
    }
}

std::span<const std::uint32_t> NameTable::findAll(FeatureKind kind, std::string_view name) const
{
    const Entry* found = entry(kind, name);
    if (!found)
        return {};
    if (found->shared == noShared)
        return {&found->first, 1};
    return shared_[found->shared];
}

std::optional<std::uint32_t> NameTable::find(FeatureKind kind, std::string_view name) const
{
    const Entry* found = entry(kind, name);
    if (!found)
        return std::nullopt;
    return found->first;
}

const std::vector<std::string_view>& NameTable::names(FeatureKind kind) const
{
    return tables_[static_cast<std::size_t>(kind)].names;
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
