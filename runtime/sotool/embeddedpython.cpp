// The interpreter sotool script and sotool shell run (embeddedpython.h).
#include "embeddedpython.h"

#include <filesystem>
#include <iostream>

#include "cli.h"
#include "pythonfunc.h"

PYBIND11_EMBEDDED_MODULE(aglib, module)
{
    somod::python::defineAglib(module);
}

namespace somod::cli {
namespace {

namespace py = pybind11;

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

}  // namespace

int runPython(const PythonRun& run, const std::function<int(py::object& globals)>& body)
{
    std::error_code error;
    py::scoped_interpreter interpreter;
    int status = success;
    try {
        const auto sys = py::module_::import("sys");
        py::list argv;
        argv.append(run.file);
        for (const auto& arg : run.args)
            argv.append(arg);
        sys.attr("argv") = argv;
        runtime::AgWorldOptions world;
        world.args = run.args;
        world.trustPython = run.trust;
        if (run.trust)  // a trusted script's PythonFuncs run in this interpreter (docs/aglib.md)
            world.python = python::pythonFuncHook();
        world.scriptFolder = std::filesystem::current_path(error);
        if (!run.file.empty()) {
            world.scriptFolder = std::filesystem::absolute(run.file, error).parent_path();
            sys.attr("path").attr("insert")(0, world.scriptFolder.string());
        }
        python::configureWorld(std::move(world));
        py::object globals = py::module_::import("__main__").attr("__dict__");
        status = body(globals);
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

}  // namespace somod::cli
