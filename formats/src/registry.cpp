#include "somod/formats/registry.h"

#include <algorithm>
#include <cctype>

#include "somod/formats/jsonformat.h"
#include "somod/formats/legacyformat.h"

namespace somod {

const FormatRegistry& FormatRegistry::builtin()
{
    static const FormatRegistry registry = [] {
        FormatRegistry r;
        r.add(std::make_unique<LegacyFormat>());
        r.add(std::make_unique<JsonFormat>());
        return r;
    }();
    return registry;
}

void FormatRegistry::add(std::unique_ptr<Format> format)
{
    formats_.push_back(std::move(format));
}

const Format* FormatRegistry::forPath(const std::filesystem::path& path) const
{
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    for (const auto& format : formats_)
        for (const auto known : format->extensions())
            if (known == extension)
                return format.get();
    return nullptr;
}

const Format* FormatRegistry::byId(std::string_view id) const
{
    for (const auto& format : formats_)
        if (format->id() == id)
            return format.get();
    return nullptr;
}

std::string FormatRegistry::extensionList() const
{
    std::string list;
    for (const auto& format : formats_)
        for (const auto extension : format->extensions()) {
            if (!list.empty())
                list += ", ";
            list += extension;
        }
    return list;
}

}  // namespace somod
