#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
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
    // One distinct name is one record in `records_`: its first feature, the index of the list
    // of all its features in `shared_` when several share the name (position slots, command
    // lines), its length, then the name itself (padded to whole words). The slot of a name
    // leads to its record, and the record holds everything a lookup reads after the slot:
    // one dependent cache miss after the slot's, where separate entries and a separate block
    // of names were two.
    static constexpr std::uint32_t noShared = UINT32_MAX;
    static constexpr std::uint32_t firstWord = 0;
    static constexpr std::uint32_t sharedWord = 1;
    static constexpr std::uint32_t lengthWord = 2;
    static constexpr std::uint32_t headerWords = 3;
    // An open-addressing table of one kind: slots hold a name's hash and the offset of its
    // record + 1 (0 is empty).
    struct Slot {
        std::uint32_t hash = 0;
        std::uint32_t record = 0;
    };
    struct Table {
        std::vector<Slot> slots;
        std::vector<std::string_view> names;
    };

    template <typename Feature>
    void addAll(FeatureKind kind, const std::vector<Feature>& features);
    const std::uint32_t* record(FeatureKind kind, std::string_view name) const;
    static std::string_view nameOf(const std::uint32_t* record)
    {
        return {reinterpret_cast<const char*>(record + headerWords), record[lengthWord]};
    }

    std::array<Table, featureKindCount> tables_;
    std::vector<std::vector<std::uint32_t>> shared_;
    std::vector<std::uint32_t> records_;
};

}  // namespace somod
