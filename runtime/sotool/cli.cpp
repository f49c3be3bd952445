#include "cli.h"

#include <iostream>

#include "somod/common/validator.h"
#include "somod/formats/fileio.h"

namespace somod::cli {

void print(std::ostream& out, const std::vector<Diagnostic>& diagnostics, bool warnings)
{
    for (const auto& diagnostic : diagnostics)
        if (warnings || diagnostic.severity == Severity::Error)
            out << diagnostic.toString() << '\n';
}

int usageError(std::string_view command, const std::string& message)
{
    std::cerr << "sotool: " << message << '\n';
    if (command.empty())
        std::cerr << "(sotool --help lists the commands)\n";
    else
        std::cerr << "(sotool " << command << " --help lists its arguments and options)\n";
    return unusable;
}

std::optional<SmartObject> load(const std::filesystem::path& path, std::ostream& out)
{
    auto result = readSmartObject(path);
    print(out, result.diagnostics);
    return std::move(result.object);
}

std::vector<Diagnostic> check(const SmartObject& object, const std::filesystem::path& path)
{
    ValidationOptions options;
    options.objectFolder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
    return somod::validate(object, path.string(), options);
}

}  // namespace somod::cli
