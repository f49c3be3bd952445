#pragma once

#include "somod/formats/format.h"

namespace somod {

// The text format the original somod wrote (thesis appendix 10.2), described in docs/formats.md.
class LegacyFormat final : public Format {
public:
    std::string_view id() const override { return "so"; }
    std::string_view displayName() const override { return "somod smart object (legacy text)"; }
    std::span<const std::string_view> extensions() const override;
    ReadResult read(std::string_view bytes, const std::string& fileName) const override;
    WriteResult write(const SmartObject& object, const std::string& fileName) const override;
    std::vector<Diagnostic> losses(const SmartObject& object, const std::string& fileName) const override;
};

}  // namespace somod
