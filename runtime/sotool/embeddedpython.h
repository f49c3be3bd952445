#pragma once

// What sotool script and sotool shell share: the Python interpreter built into sotool, with
// aglib built in, and the world its functions act on (docs/aglib.md).
#include "aglib.h"  // first: pybind11 before the standard containers (pybind.h)

#include <functional>
#include <string>
#include <vector>

namespace somod::cli {

struct PythonRun {
    std::string file;               // the script run as __main__ (sys.argv[0]); may be empty
    std::vector<std::string> args;  // cmdline(), and sys.argv after the file
    bool trust = false;             // PythonFunc may run
};

// Starts the interpreter, sets sys.argv and sys.path and the world's options as python3 FILE
// ARGS... would (the script's folder, else the current one), and calls `body` with __main__'s
// globals. Returns its status; a SystemExit's code; 1 with the traceback on standard error when
// Python raises. The scene's notes go to standard error; the world is dropped before the
// interpreter ends.
int runPython(const PythonRun& run, const std::function<int(pybind11::object& globals)>& body);

}  // namespace somod::cli
