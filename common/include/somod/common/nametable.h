#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "somod/common/smartobject.h"

namespace somod {

// Finds features by kind and name in constant time, so that the validator and the runtime
// resolve each reference once. It refers to the object's strings: rebuild it after an edit.
class NameTable {
public:
    explicit NameTable(const SmartObject& object);

    // Every feature of `kind` named `name`, in file order (several for position slots and
    // the lines of one command; one for the other kinds unless names are duplicated).
    std::span<const std::uint32_t> findAll(FeatureKind kind, std::string_view name) const;
    std::optional<std::uint32_t> find(FeatureKind kind, std::string_view name) const;
    bool contains(FeatureKind kind, std::string_view name) const { return !findAll(kind, name).empty(); }

    // The distinct names of one kind in order of first appearance.
    const std::vector<std::string_view>& names(FeatureKind kind) const;

    // What UseIndex makes of `name` when its variable holds `index`: name_<index> where such
    // a feature exists and index > 1, otherwise `name` itself.
    std::string_view indexed(FeatureKind kind, std::string_view name, double index, std::string& buffer) const;

private:
    struct Hash {
        using is_transparent = void;
        std::size_t operator()(std::string_view text) const noexcept { return std::hash<std::string_view>{}(text); }
    };
    using Map = std::unordered_map<std::string_view, std::vector<std::uint32_t>, Hash, std::equal_to<>>;

    void add(FeatureKind kind, std::string_view name, std::size_t index);

    std::array<Map, featureKindCount> maps_;
    std::array<std::vector<std::string_view>, featureKindCount> names_;
};

}  // namespace somod
