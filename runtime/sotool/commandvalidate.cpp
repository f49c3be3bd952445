#include <iostream>

#include "cli.h"
#include "cli11.h"
#include "command.h"
#include "somod/formats/fileio.h"

namespace somod::cli {
namespace {

struct ValidateOptions {
    std::vector<std::string> files;
    bool noWarnings = false;
};

// Reader and validator diagnostics of each file on standard output: they are this
// command's output.
int validate(const ValidateOptions& options)
{
    const bool warnings = !options.noWarnings;
    bool anyError = false;
    for (const auto& file : options.files) {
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

}  // namespace

Command validateCommand(CLI::App& sotool)
{
    auto options = std::make_shared<ValidateOptions>();
    auto* command =
        sotool.add_subcommand("validate", "check each file; exit 0 when valid (warnings allowed), 1 on errors");
    command->add_option("FILE", options->files,
                        "a smart object (.so or .json); its part files are looked for from its folder")
        ->required();
    command->add_flag("--no-warnings", options->noWarnings, "print the errors only");
    command->footer(
        "Each file is read with the format its extension names and checked as the runtime would check it: "
        "references, arguments, If blocks, the part hierarchy, command reachability, part files, unused features "
        "(docs/validation.md). What is found is this command's output, on standard output, one a line:\n"
        "FILE:LINE:COLUMN: error|warning: MESSAGE\n\n"
        "Exit codes: 0 every file is valid (warnings allowed), 1 a file has errors or cannot be read, 2 an "
        "unusable call.");
    return {command, [options] { return validate(*options); }, "a file", ""};
}

}  // namespace somod::cli
