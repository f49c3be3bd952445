#include <iostream>

#include "cli.h"
#include "cli11.h"
#include "command.h"
#include "somod/formats/fileio.h"

namespace somod::cli {
namespace {

struct ConvertOptions {
    std::filesystem::path in;
    std::filesystem::path out;
};

// Converts without validating: a work in progress converts too, and nothing is lost.
int convert(const ConvertOptions& options)
{
    const auto& in = options.in;
    const auto& out = options.out;
    const auto& registry = FormatRegistry::builtin();
    if (!registry.forPath(in))
        return usageError("convert", "convert: cannot tell the format of '" + in.string() + "' (somod reads " +
                                         registry.extensionList() + ")");
    if (!registry.forPath(out))
        return usageError("convert", "convert: cannot tell the format of '" + out.string() + "' (somod writes " +
                                         registry.extensionList() + ")");
    const auto object = load(in, std::cerr);
    if (!object)
        return failure;
    const auto diagnostics = writeSmartObject(*object, out);
    print(std::cerr, diagnostics);
    return hasErrors(diagnostics) ? failure : success;
}

}  // namespace

Command convertCommand(CLI::App& sotool)
{
    auto options = std::make_shared<ConvertOptions>();
    auto* command = sotool.add_subcommand(
        "convert", "convert between formats, chosen by extension (" + FormatRegistry::builtin().extensionList() + ")");
    command->add_option("IN", options->in, "the smart object to read")->required();
    command->add_option("OUT", options->out, "the file to write; it is replaced only once it is written whole")
        ->required();
    command->footer(
        "The object is not validated, so work in progress converts too, and nothing is lost (docs/formats.md). "
        "What OUT's format cannot hold is reported on standard error.\n\n"
        "Exit codes: 0 converted, 1 IN cannot be read or OUT cannot be written, 2 an unusable call (such as a "
        "format that cannot be told from an extension).");
    return {command, [options] { return convert(*options); }, "an input and an output file",
            "an input and an output file"};
}

}  // namespace somod::cli
