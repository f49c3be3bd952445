#pragma once

#include <filesystem>
#include <memory>
#include <string_view>
#include <vector>

#include "somod/formats/format.h"

namespace somod {

// The formats somod reads and writes, found by file extension.
class FormatRegistry {
public:
    // The built-in formats: the legacy .so text format and JSON.
    static const FormatRegistry& builtin();

    void add(std::unique_ptr<Format> format);
    const Format* forPath(const std::filesystem::path& path) const;  // by extension, any case
    const Format* byId(std::string_view id) const;
    const std::vector<std::unique_ptr<Format>>& formats() const { return formats_; }
    // "*.so *.json" style list of every extension, for messages and dialogs.
    std::string extensionList() const;

private:
    std::vector<std::unique_ptr<Format>> formats_;
};

}  // namespace somod
