#pragma once

#include "somod/formats/format.h"

namespace somod {

// The versioned JSON format (resources/schema/somod-1.schema.json, docs/formats-json.md), written
// with canonical key order and number formatting so that diffs stay small.
class JsonFormat final : public Format {
public:
    static constexpr int version = 1;

    std::string_view id() const override { return "json"; }
    std::string_view displayName() const override { return "somod smart object (JSON)"; }
    std::span<const std::string_view> extensions() const override;
    ReadResult read(std::string_view bytes, const std::string& fileName) const override;
    WriteResult write(const SmartObject& object, const std::string& fileName) const override;
};

}  // namespace somod
