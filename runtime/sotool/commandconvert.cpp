#include <iostream>

#include "cli.h"
#include "somod/formats/fileio.h"

namespace somod::cli {

// Converts without validating: a work in progress converts too, and nothing is lost.
int convert(const Arguments& args)
{
    if (args.size() != 2)
        return usageError("convert takes an input and an output file");
    const std::filesystem::path in = args[0];
    const std::filesystem::path out = args[1];
    const auto& registry = FormatRegistry::builtin();
    if (!registry.forPath(in))
        return usageError("convert: cannot tell the format of '" + in.string() + "' (somod reads " +
                          registry.extensionList() + ")");
    if (!registry.forPath(out))
        return usageError("convert: cannot tell the format of '" + out.string() + "' (somod writes " +
                          registry.extensionList() + ")");
    const auto object = load(in, std::cerr);
    if (!object)
        return failure;
    const auto diagnostics = writeSmartObject(*object, out);
    print(std::cerr, diagnostics);
    return hasErrors(diagnostics) ? failure : success;
}

}  // namespace somod::cli
