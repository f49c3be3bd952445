// PythonFunc's text run in the embedded interpreter within a time budget (pythonfunc.h).
//
// The budget: a watchdog thread waits for the call's deadline, then takes the interpreter's lock
// and raises PythonFuncTimeout into the calling thread with PyThreadState_SetAsyncExc; the thread
// meets it at its next check between bytecodes (every loop's backward jump, every call). Unlike
// a trace function (sys.settrace) it costs nothing while the call is within its budget, leaves the
// trace to debuggers, and stops loops that run no new line; unlike Py_AddPendingCall it works on
// any thread (CPython 3.11 does not wake the main thread for a pending call posted by a thread
// that is not Python's). The watchdog raises only while the call runs, seen under the
// interpreter's lock: the call sets `ended` before it lets the lock go to join the watchdog, and
// an exception raised too late to be met is cleared. PythonFuncTimeout is a BaseException, as
// KeyboardInterrupt is, so that `except Exception` lets it through; the watchdog raises it
// again every 10 ms until the call has ended.
#include "pybind.h"  // first: pybind11 before the standard containers

#include "pythonfunc.h"

#include <condition_variable>
#include <mutex>
#include <thread>

namespace py = pybind11;

namespace somod::python {
namespace {

py::object timeoutType()
{
    return py::module_::import("aglib").attr("PythonFuncTimeout");
}

// Stops the calling thread's Python code with `timeout` once the budget has run out, until the
// call has ended. Made and dropped with the interpreter's lock held.
class Watchdog {
public:
    Watchdog(std::chrono::milliseconds budget, PyObject* timeout)
        : caller_(PyThread_get_thread_ident()), timeout_(timeout), thread_([this, budget] { watch(budget); })
    {
    }
    ~Watchdog()
    {
        {
            const std::lock_guard lock(mutex_);
            ended_ = true;
        }
        wake_.notify_one();
        {
            const py::gil_scoped_release unlocked;  // the watchdog may be waiting for the lock
            thread_.join();
        }
        PyThreadState_SetAsyncExc(caller_, nullptr);  // one raised as the call ended
    }
    Watchdog(const Watchdog&) = delete;
    Watchdog& operator=(const Watchdog&) = delete;

private:
    void watch(std::chrono::milliseconds budget)
    {
        auto deadline = std::chrono::steady_clock::now() + budget;
        for (;;) {
            {
                std::unique_lock lock(mutex_);
                if (wake_.wait_until(lock, deadline, [this] { return ended_; }))
                    return;
            }
            const PyGILState_STATE state = PyGILState_Ensure();
            {
                const std::lock_guard lock(mutex_);
                if (!ended_)
                    PyThreadState_SetAsyncExc(caller_, timeout_);
            }
            PyGILState_Release(state);
            deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(10);
        }
    }

    unsigned long caller_;
    PyObject* timeout_;
    std::mutex mutex_;
    std::condition_variable wake_;
    bool ended_ = false;
    std::thread thread_;  // last: it starts once the others are made
};

// The names the call sees: aglib's public ones (`from aglib import *`), then the script's.
py::dict callNamespace(bool seeScript)
{
    py::dict names;
    names["__builtins__"] = py::module_::import("builtins");
    names["__name__"] = "__pythonfunc__";
    const auto copy = [&names](const py::dict& from) {
        for (const auto& [key, value] : from) {
            const auto name = py::str(key).cast<std::string>();
            if (!name.starts_with('_'))
                names[key] = value;
        }
    };
    copy(py::module_::import("aglib").attr("__dict__"));
    if (seeScript)
        copy(py::module_::import("__main__").attr("__dict__"));
    return names;
}

// "ZeroDivisionError: division by zero", as the last line of a traceback says it.
std::string describe(const py::error_already_set& error)
{
    std::string text = py::handle(error.type()).attr("__name__").cast<std::string>();
    try {
        const auto message = py::str(error.value()).cast<std::string>();
        if (!message.empty())
            text += ": " + message;
    } catch (py::error_already_set&) {
    }
    return text;
}

}  // namespace

std::optional<std::string> runPythonFunc(std::string_view code, const PythonFuncOptions& options)
{
    py::gil_scoped_acquire gil;
    try {
        const auto names = callNamespace(options.seeScript);
        const auto compiled = py::reinterpret_steal<py::object>(
            Py_CompileString(std::string(code).c_str(), "<PythonFunc>", Py_file_input));
        if (!compiled)
            throw py::error_already_set();
        const auto timeout = timeoutType();
        std::optional<py::error_already_set> raised;
        {
            const Watchdog watchdog(options.budget, timeout.ptr());
            if (!py::reinterpret_steal<py::object>(PyEval_EvalCode(compiled.ptr(), names.ptr(), names.ptr())))
                raised.emplace();
        }
        if (raised && raised->matches(timeout))
            return "PythonFunc ran over its " + std::to_string(options.budget.count()) + " ms budget";
        if (raised)
            throw std::move(*raised);
    } catch (py::error_already_set& error) {
        if (error.matches(PyExc_KeyboardInterrupt))
            PyErr_SetInterrupt();  // Ctrl-C stops the script at its next check, not only this call
        return describe(error);
    }
    return std::nullopt;
}

std::function<std::optional<std::string>(int so, std::string_view call)> pythonFuncHook(PythonFuncOptions options)
{
    return [options](int, std::string_view call) { return runPythonFunc(call, options); };
}

}  // namespace somod::python
