#include "somod/common/nametable.h"

#include <algorithm>

#include "somod/common/numbers.h"

namespace somod {

NameTable::NameTable(const SmartObject& object)
{
    // The records are sized first (for every feature, at most): the names' views point into them.
    std::size_t size = 0;
    const auto count = [&size](const auto& features) {
        for (const auto& feature : features)
            size += headerWords + (feature.name.size() + 3) / 4;
    };
    count(object.parts);
    count(object.actions);
    count(object.commands);
    count(object.positions);
    count(object.gestures);
    count(object.variables);
    count(object.behaviors);
    count(object.stateMachines);
    records_.reserve(size);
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
    table.slots.assign(capacity, {});
    const auto mask = capacity - 1;
    for (std::size_t i = 0; i < features.size(); ++i) {
        const std::string_view name = features[i].name;
        const auto index = static_cast<std::uint32_t>(i);
        const auto hash = hashName(name);
        for (auto slot = hash & mask;; slot = (slot + 1) & mask) {
            auto& s = table.slots[slot];
            if (s.record == 0) {
                const auto at = records_.size();
                s = {hash, static_cast<std::uint32_t>(at + 1)};
                records_.insert(records_.end(), {index, noShared, static_cast<std::uint32_t>(name.size())});
                records_.resize(records_.size() + (name.size() + 3) / 4);
                std::copy(name.begin(), name.end(), reinterpret_cast<char*>(records_.data() + at + headerWords));
                table.names.push_back(nameOf(records_.data() + at));
                break;
            }
            std::uint32_t* existing = records_.data() + s.record - 1;
            if (s.hash != hash || nameOf(existing) != name)
                continue;
            if (existing[sharedWord] == noShared) {
                existing[sharedWord] = static_cast<std::uint32_t>(shared_.size());
                shared_.push_back({existing[firstWord]});
            }
            shared_[existing[sharedWord]].push_back(index);
            break;
        }
    }
}

const std::uint32_t* NameTable::record(FeatureKind kind, std::string_view name) const
{
    const auto& table = tables_[static_cast<std::size_t>(kind)];
    const auto mask = table.slots.size() - 1;
    const auto hash = hashName(name);
    for (auto slot = hash & mask;; slot = (slot + 1) & mask) {
        const auto& s = table.slots[slot];
        if (s.record == 0)
            return nullptr;
        if (s.hash == hash && nameOf(records_.data() + s.record - 1) == name)
            return records_.data() + s.record - 1;
    }
}

std::span<const std::uint32_t> NameTable::findAll(FeatureKind kind, std::string_view name) const
{
    const std::uint32_t* found = record(kind, name);
    if (!found)
        return {};
    if (found[sharedWord] == noShared)
        return {found + firstWord, 1};
    return shared_[found[sharedWord]];
}

std::optional<std::uint32_t> NameTable::find(FeatureKind kind, std::string_view name) const
{
    const std::uint32_t* found = record(kind, name);
    if (!found)
        return std::nullopt;
    return found[firstWord];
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
