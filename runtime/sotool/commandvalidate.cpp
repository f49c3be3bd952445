#include <iostream>

#include "cli.h"
#include "somod/formats/fileio.h"

namespace somod::cli {

// Reader and validator diagnostics of each file on standard output: they are this
// command's output.
int validate(const Arguments& args)
{
    bool warnings = true;
    std::vector<std::string> files;
    for (const auto& arg : args) {
        if (arg == "--no-warnings")
            warnings = false;
        else if (arg.starts_with("--"))
            return usageError("validate: unknown option '" + arg + "'");
        else
            files.push_back(arg);
    }
    if (files.empty())
        return usageError("validate: no file given");
    bool anyError = false;
    for (const auto& file : files) {
        auto result = readSmartObject(file);
        print(std::cout, result.diagnostics, warnings);
        if (!result.ok()) {
            anyError = true;
            continue;
        }
        const auto diagnostics = check(*result.object, file);
        print(std::cout, diagnostics, warnings);
        anyError = anyError || hasErrors(diagnostics);
    }
    return anyError ? failure : success;
}

}  // namespace somod::cli
