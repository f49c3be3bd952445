// soview's Python: the embedded interpreter with aglib built in, a script and console lines run in
// one namespace, what they write handed on, and a stop that reaches them (pythonsession.h).
#include "aglib.h"  // first: pybind11 (and Python's headers) before Qt's and the standard containers

#include "pythonsession.h"

#include <iostream>

PYBIND11_EMBEDDED_MODULE(aglib, module)
{
    somod::python::defineAglib(module);
}

namespace somod::viewer {
namespace {

namespace py = pybind11;

// The stop asked for while Python runs, raised by the interpreter at its next instruction (a
// pending call: it works without Python's own signal handlers, which soview does not install so
// that Ctrl-C in a terminal still ends it).
bool interruptPending = false;

int raisePendingInterrupt(void*)
{
    if (!interruptPending)
        return 0;
    interruptPending = false;
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    return -1;
}

// A file object for sys.stdout and sys.stderr that hands what is written to `write`.
py::object makeWriter(std::function<void(const std::string&)> write)
{
    py::dict scope;
    py::exec(R"(
class Writer:
    def __init__(self, write):
        self._write = write
    def write(self, text):
        self._write(str(text))
        return len(text)
    def flush(self):
        pass
    def isatty(self):
        return False
)",
             scope);
    return scope["Writer"](py::cpp_function(std::move(write)));
}

QString lastLineOf(const py::error_already_set& raised)
{
    const auto lines = py::module_::import("traceback").attr("format_exception_only")(raised.type(), raised.value());
    return QString::fromStdString(py::str("").attr("join")(lines).cast<std::string>()).trimmed();
}

}  // namespace

struct PythonSession::Python {
    py::dict globals;  // the script's and the console's namespace
    py::object console;
    py::object out, err;
};

PythonSession::PythonSession(std::filesystem::path script, std::vector<std::string> args)
    : script_(std::move(script))
{
    if (!Py_IsInitialized())
        py::initialize_interpreter(false);
    python_ = std::make_unique<Python>();
    const auto sys = py::module_::import("sys");
    py::list argv;
    argv.append(script_.string());
    for (const auto& arg : args)
        argv.append(arg);
    sys.attr("argv") = argv;
    std::error_code error;
    const auto folder = script_.empty() ? std::filesystem::current_path(error)
                                        : std::filesystem::absolute(script_, error).parent_path();
    if (!script_.empty())
        sys.attr("path").attr("insert")(0, folder.string());

    auto& p = *python_;
    p.globals["__name__"] = "__main__";
    p.globals["__builtins__"] = py::module_::import("builtins");
    const auto write = [this](bool isError) {
        return [this, isError](const std::string& text) {
            if (output)
                output(QString::fromStdString(text), isError);
            else
                (isError ? std::cerr : std::cout) << text << std::flush;
        };
    };
    p.out = makeWriter(write(false));
    p.err = makeWriter(write(true));
    sys.attr("stdout") = p.out;
    sys.attr("stderr") = p.err;
    // As in ACE's shell, the functions are at hand without an import.
    py::exec("from aglib import *", p.globals);
    p.console = py::module_::import("code").attr("InteractiveConsole")(p.globals, "<console>");

    runtime::AgWorldOptions options;
    options.args = std::move(args);
    options.scriptFolder = folder;
    options.onFrame = [this] { frameDone(); };
    python::configureWorld(std::move(options));
    python::world();
}

PythonSession::~PythonSession()
{
    python::releaseWorld();
    const auto sys = py::module_::import("sys");  // the writers call this session
    sys.attr("stdout") = sys.attr("__stdout__");
    sys.attr("stderr") = sys.attr("__stderr__");
    python_->globals.clear();  // what the script made goes with its world
}

runtime::AgWorld& PythonSession::world()
{
    return python::world();
}

void PythonSession::frameDone()
{
    if (onFrame)
        onFrame();
    if (busy_ > 0 && stopAsked_) {
        interruptPending = false;
        PyErr_SetNone(PyExc_KeyboardInterrupt);
        throw py::error_already_set();
    }
}

void PythonSession::stop()
{
    if (busy_ == 0)
        return;
    stopAsked_ = true;
    interruptPending = true;
    Py_AddPendingCall(raisePendingInterrupt, nullptr);
}

PythonSession::Outcome PythonSession::finish(bool raised, const QString& error)
{
    Outcome outcome{raised, raised && stopAsked_ && error.startsWith("KeyboardInterrupt"), error};
    if (--busy_ == 0) {
        interruptPending = false;
        stopAsked_ = false;
    }
    // Both streams again: a script may have replaced them.
    const auto sys = py::module_::import("sys");
    sys.attr("stdout") = python_->out;
    sys.attr("stderr") = python_->err;
    return outcome;
}

PythonSession::Outcome PythonSession::runScript()
{
    ++busy_;
    try {
        python_->globals["__file__"] = script_.string();
        py::eval_file(script_.string(), python_->globals);
    } catch (py::error_already_set& raised) {
        if (raised.matches(PyExc_SystemExit))  // sys.exit(): the script's end
            return finish(false, {});
        const QString error = lastLineOf(raised);
        raised.restore();
        PyErr_Print();  // the traceback, on sys.stderr
        return finish(true, error);
    }
    return finish(false, {});
}

PythonSession::Outcome PythonSession::push(const QString& line, bool& more)
{
    ++busy_;
    const auto sys = py::module_::import("sys");
    sys.attr("last_value") = py::none();
    more = false;
    try {
        // Python's interactive mode: an expression's value echoed, a block asking for more lines,
        // an exception's traceback written (code.InteractiveConsole).
        more = python_->console.attr("push")(line.toStdString()).cast<bool>();
    } catch (py::error_already_set& raised) {  // exit(), or the console itself failing
        const QString error = raised.matches(PyExc_SystemExit)
                                  ? QString("SystemExit: soview stays open (close the window to quit)")
                                  : lastLineOf(raised);
        python_->err.attr("write")(error.toStdString() + "\n");
        return finish(true, error);
    }
    const py::object value = sys.attr("last_value");
    if (value.is_none())
        return finish(false, {});
    const auto lines = py::module_::import("traceback").attr("format_exception_only")(value.get_type(), value);
    return finish(true, QString::fromStdString(py::str("").attr("join")(lines).cast<std::string>()).trimmed());
}

}  // namespace somod::viewer
