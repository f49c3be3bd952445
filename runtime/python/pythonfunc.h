#pragma once

// PythonFunc (issue 16, docs/aglib.md): a smart object's stored Python text run in the embedded
// interpreter, with aglib's functions in its namespace, within a time budget. The application
// decides whether the file is trusted; this only runs what it is given.

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace somod::python {

struct PythonFuncOptions {
    // A call still running after this is stopped: an exception is raised into it.
    std::chrono::milliseconds budget{100};
    // Whether the call sees the names of the running script (__main__) beside aglib's: the
    // thesis' PythonFunc is "a call to an external defined python function", the script's.
    bool seeScript = true;
};

// Runs one PythonFunc's text in a namespace of its own (aglib's names, then the script's; what
// it assigns is dropped at its end). Nothing when it ran, or why it failed, as its request's
// reason: "ZeroDivisionError: division by zero", "PythonFunc ran over its 100 ms budget".
// Takes the interpreter's lock; the budget stops Python code run on the interpreter's main
// thread (sotool's, a viewer's), and code blocked in C when it comes back to Python.
std::optional<std::string> runPythonFunc(std::string_view code, const PythonFuncOptions& options = {});

// AgWorldOptions::python for a trusted world: each call run by runPythonFunc.
std::function<std::optional<std::string>(int so, std::string_view call)> pythonFuncHook(PythonFuncOptions options = {});

}  // namespace somod::python
