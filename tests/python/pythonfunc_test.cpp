// PythonFunc in the embedded interpreter (runtime/python/pythonfunc.h, docs/aglib.md): aglib in
// its namespace, sogetcur() the calling object, the Python error as the reason, the time budget.
#include "pybind.h"  // first: pybind11 before the standard containers

#include <gtest/gtest.h>

#include "aglib.h"
#include "pythonfunc.h"
#include "testpaths.h"

PYBIND11_EMBEDDED_MODULE(aglib, module)
{
    somod::python::defineAglib(module);
}

namespace somod::python {
namespace {

namespace py = pybind11;
using namespace std::chrono_literals;

// One interpreter for the whole program, as sotool has.
class Interpreter : public ::testing::Environment {
public:
    void SetUp() override { interpreter_ = std::make_unique<py::scoped_interpreter>(); }
    void TearDown() override
    {
        releaseWorld();
        interpreter_.reset();
    }

private:
    std::unique_ptr<py::scoped_interpreter> interpreter_;
};
const auto* const environment = ::testing::AddGlobalTestEnvironment(new Interpreter);

py::object mainGlobal(const char* name)
{
    return py::module_::import("__main__").attr(name);
}

TEST(PythonFunc, RunsWithAglibInItsNamespace)
{
    EXPECT_EQ(runPythonFunc("import __main__; __main__.seen = (numvos(), sogetcur())"), std::nullopt);
    EXPECT_EQ(py::str(mainGlobal("seen")).cast<std::string>(), "(0, -1)");
}

TEST(PythonFunc, AnErrorIsTheLastLineOfItsTraceback)
{
    EXPECT_EQ(runPythonFunc("1 / 0"), "ZeroDivisionError: division by zero");
    EXPECT_EQ(runPythonFunc("undefined()"), "NameError: name 'undefined' is not defined");
    EXPECT_EQ(runPythonFunc("raise KeyError"), "KeyError");
    EXPECT_EQ(runPythonFunc("vhwalk(7, 0, 0)"), "ValueError: vhwalk: vh 7 does not exist (there is no virtual object yet)");
    EXPECT_EQ(runPythonFunc("import sys; sys.exit(3)"), "SystemExit: 3");
    const auto syntax = runPythonFunc("print('unclosed'");
    ASSERT_TRUE(syntax);
    EXPECT_EQ(syntax->rfind("SyntaxError: ", 0), 0u) << *syntax;
}

// Each call has a namespace of its own: what one assigns, the next does not see; the script's
// names (the thesis' "external defined python function") are seen by all.
TEST(PythonFunc, EachCallHasItsOwnNamespaceOverTheScripts)
{
    EXPECT_EQ(runPythonFunc("kept = 1"), std::nullopt);
    EXPECT_EQ(runPythonFunc("kept"), "NameError: name 'kept' is not defined");
    py::exec("calls = []\ndef on_open(n): calls.append(n)\n");
    EXPECT_EQ(runPythonFunc("on_open(2)"), std::nullopt);
    EXPECT_EQ(py::str(mainGlobal("calls")).cast<std::string>(), "[2]");
    EXPECT_EQ(runPythonFunc("on_open(3)", {.seeScript = false}), "NameError: name 'on_open' is not defined");
}

// A runaway call is stopped by its budget, even one that catches Exception; the interpreter
// goes on, and a later call is not hit by the stop meant for the earlier one.
TEST(PythonFunc, ARunawayCallIsStoppedByItsBudget)
{
    EXPECT_EQ(runPythonFunc("while True: pass", {.budget = 50ms}), "PythonFunc ran over its 50 ms budget");
    EXPECT_EQ(runPythonFunc("exec('while True:\\n try:\\n  pass\\n except Exception:\\n  pass')", {.budget = 20ms}),
              "PythonFunc ran over its 20 ms budget");
    EXPECT_EQ(runPythonFunc("issubclass(PythonFuncTimeout, BaseException) or 1 / 0"), std::nullopt);
    for (int i = 0; i < 20; ++i)
        ASSERT_EQ(runPythonFunc("sum(range(20000))"), std::nullopt);
    EXPECT_EQ(runPythonFunc("x = sum(range(1000))"), std::nullopt);
}

// In a trusted world, sogetcur() is the object whose plan calls, and a raising call fails its
// request with the Python error.
TEST(PythonFunc, InAWorldSogetcurIsTheCallingObject)
{
    runtime::AgWorldOptions options;
    options.scriptFolder = test::sourceDir() / "tests" / "scenarios" / "objects";
    options.trustPython = true;
    options.python = pythonFuncHook();
    configureWorld(options);
    py::exec("from aglib import *\nlines = []\ndef print(*words): lines.append(' '.join(str(w) for w in words))\n");
    auto& w = world();
    w.newActor("ann", "SOLID", 0, 2000, 0, -1);
    const int desk = w.newSmartObject("desk", "pydesk/pydesk.so");
    w.interact(desk, 0, "open_1");
    const auto jam = w.exec(desk, -1, "jam");
    const auto spin = w.exec(desk, -1, "spin");
    w.wait(desk);
    EXPECT_EQ(py::str(mainGlobal("lines")).cast<std::string>(), "['desk open_1 is 1.0']");
    EXPECT_EQ(w.current(), desk);
    EXPECT_EQ(w.scene().requestState(jam).reason, "ZeroDivisionError: division by zero");
    EXPECT_EQ(w.scene().requestState(spin).reason, "PythonFunc ran over its 100 ms budget");
    EXPECT_EQ(w.variable(desk, -1, "open_3"), 0);
    EXPECT_EQ(w.runPythonFunc(w.instanceOf(desk), "reset()"),
              "RuntimeError: reset: cannot be called from a PythonFunc: its world is running it");
    releaseWorld();
}

}  // namespace
}  // namespace somod::python
