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
    // One distinct name: its first feature, and when several features share the name
    // (position slots, command lines) the list of all of them in `shared_`.
    struct Entry {
        std::uint32_t offset = 0;  // of the name in `text_`
        std::uint32_t length = 0;
        std::uint32_t first = 0;
        std::uint32_t shared = noShared;
    };
    static constexpr std::uint32_t noShared = UINT32_MAX;
    // An open-addressing table of one kind: slots hold a name's hash and its entry + 1
    // (0 is empty). The names are copied into one block of text, so that a lookup touches
    // the table's few compact arrays and not the features spread over the object's memory.
    struct Slot {
        std::uint32_t hash = 0;
        std::uint32_t entry = 0;
    };
    struct Table {
        std::vector<Slot> buckets;  // not "slots", which Qt defines as a macro
        std::vector<Entry> entries;
        std::vector<std::string_view> names;
    };

    template <typename Feature>
    void addAll(FeatureKind kind, const std::vector<Feature>& features);
    const Entry* entry(FeatureKind kind, std::string_view name) const;
    std::string_view nameOf(const Entry& entry) const { return {text_.data() + entry.offset, entry.length}; }

    std::array<Table, featureKindCount> tables_;
    std::vector<std::vector<std::uint32_t>> shared_;
    std::vector<char> text_;
};

}  // namespace somod
