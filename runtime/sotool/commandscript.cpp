// sotool script: an aglib script run headless by the Python interpreter built into sotool, with
// aglib built in too (docs/aglib.md).
#include "embeddedpython.h"  // first: pybind11 before the standard containers (pybind.h)

#include <filesystem>

#include "cli.h"
#include "cli11.h"
#include "command.h"

namespace somod::cli {
namespace {

struct ScriptOptions {
    std::string file;
    std::vector<std::string> args;
    bool trust = false;
};

// Runs the script as __main__, with sys.argv = [FILE.py, ARGS...] and its folder first on sys.path,
// as python3 FILE.py ARGS... would.
int runScript(const ScriptOptions& options)
{
    std::error_code error;
    if (!std::filesystem::is_regular_file(options.file, error))
        return usageError("script", "script: cannot read " + options.file + ": there is no such file");
    return runPython({options.file, options.args, options.trust}, [&](pybind11::object& globals) {
        pybind11::eval_file(options.file, globals);
        return success;
    });
}

}  // namespace

Command scriptCommand(CLI::App& sotool)
{
    auto options = std::make_shared<ScriptOptions>();
    auto* command = sotool.add_subcommand("script", "run an aglib script (Python) headless");
    command->add_flag("--trust", options->trust,
                      "let the objects' PythonFunc instructions run, each with aglib and the script's names, "
                      "sogetcur() giving the calling object, within 100 ms; without it each is skipped and reported");
    command->add_option("FILE.py", options->file, "the script; it imports aglib (thesis appendix 10.3)")->required();
    command->add_option("ARGS", options->args,
                        "the script's own arguments, options too: cmdline() returns them joined by spaces, and "
                        "sys.argv holds FILE.py and them");
    command->footer("The script prints what it prints; the simulation advances only in update, sowait and the other "
                    "calls that play frames. The functions are described in docs/aglib.md.\n\n"
                    "Exit codes: 0 the script ran to its end, 1 it raised (the traceback is on standard error; "
                    "sys.exit(N) exits with N), 2 an unusable call.");
    return {command, [options] { return runScript(*options); }, "a script file", "", &options->args};
}

}  // namespace somod::cli
