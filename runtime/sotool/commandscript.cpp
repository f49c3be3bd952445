// sotool script: an aglib script run headless by the Python interpreter built into sotool, with
// aglib built in too (docs/aglib.md).
#include "aglib.h"  // first: pybind11 before the standard containers (pybind.h)

#include <filesystem>
#include <iostream>

#include "cli.h"
#include "cli11.h"
#include "command.h"
#include "pythonfunc.h"

PYBIND11_EMBEDDED_MODULE(aglib, module)
{
    somod::python::defineAglib(module);
}

namespace somod::cli {
namespace {

namespace py = pybind11;

struct ScriptOptions {
    std::string file;
    std::vector<std::string> args;
    bool trust = false;
};

// The exit status a SystemExit asks for: its code, 0 for None; any other value is printed, as
// Python prints it, and gives 1.
int exitStatus(const py::error_already_set& exit)
{
    const py::object code = exit.value().attr("code");
    if (code.is_none())
        return success;
    if (PyLong_Check(code.ptr())) {
        int overflow = 0;
        const long status = PyLong_AsLongAndOverflow(code.ptr(), &overflow);
        return overflow != 0 ? failure : static_cast<int>(status);
    }
    py::print(code, py::arg("file") = py::module_::import("sys").attr("stderr"));
    return failure;
}

// Runs the script as __main__, with sys.argv = [FILE.py, ARGS...] and its folder first on sys.path,
// as python3 FILE.py ARGS... would.
int runScript(const ScriptOptions& options)
{
    std::error_code error;
    if (!std::filesystem::is_regular_file(options.file, error))
        return usageError("script", "script: cannot read " + options.file + ": there is no such file");
    const auto folder = std::filesystem::absolute(options.file, error).parent_path();
    py::scoped_interpreter interpreter;
    int status = success;
    try {
        const auto sys = py::module_::import("sys");
        py::list argv;
        argv.append(options.file);
        for (const auto& arg : options.args)
            argv.append(arg);
        sys.attr("argv") = argv;
        sys.attr("path").attr("insert")(0, folder.string());
        runtime::AgWorldOptions world;
        world.args = options.args;
        world.scriptFolder = folder;
        world.trustPython = options.trust;
        if (options.trust)
            world.python = python::pythonFuncHook();
        python::configureWorld(std::move(world));
        py::object globals = py::module_::import("__main__").attr("__dict__");
        py::eval_file(options.file, globals);
    } catch (py::error_already_set& raised) {
        if (raised.matches(PyExc_SystemExit)) {
            status = exitStatus(raised);
        } else {
            raised.restore();
            PyErr_Print();  // the traceback, on sys.stderr
            status = failure;
        }
    }
    if (const auto* world = python::existingWorld())
        for (const auto& note : world->scene().notes())
            std::cerr << "sotool: " << note << '\n';
    python::releaseWorld();
    return status;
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
