// sotool shell: lines on standard input, Python (ACE's console, thesis figure 6.3) or, with --nl,
// sentences (the natural-language shell of thesis 6.5), over the aglib built into sotool
// (docs/aglib.md). Each line's orders run to their end before the next line is read.
#include "embeddedpython.h"  // first: pybind11 before the standard containers (pybind.h)

#include <filesystem>
#include <iostream>

#include "cli.h"
#include "cli11.h"
#include "command.h"
#include "somod/runtime/agdialog.h"

namespace somod::cli {
namespace {

namespace py = pybind11;

struct ShellOptions {
    bool nl = false;
    bool echo = false;
    std::string setup;
    std::vector<std::string> args;
};

// Everything goes out through Python's sys.stdout, so that what Python prints and what the
// shell prints come in the order they were written.
void out(const std::string& line)
{
    py::module_::import("sys").attr("stdout").attr("write")(line + "\n");
}

void flush()
{
    py::module_::import("sys").attr("stdout").attr("flush")();
}

// A line of standard input without its end, or none at its end. The prompt is for a terminal.
std::optional<std::string> readLine(const char* prompt)
{
    const auto sys = py::module_::import("sys");
    if (sys.attr("stdin").attr("isatty")().cast<bool>()) {
        sys.attr("stderr").attr("write")(prompt);
        sys.attr("stderr").attr("flush")();
    }
    auto line = sys.attr("stdin").attr("readline")().cast<std::string>();
    if (line.empty())
        return std::nullopt;
    if (line.back() == '\n')
        line.pop_back();
    return line;
}

// Plays frames until every interaction and walk asked for has ended, as if the simulation ran
// while the next line is typed; gives up after the world's sowait limit.
void settle()
{
    auto* world = python::existingWorld();
    if (!world)
        return;
    for (std::int64_t frames = 0; !world->scene().idle(); ++frames) {
        if (frames >= world->options().waitLimit) {
            std::cerr << "sotool: shell: requests still running after " << frames << " frames; going on\n";
            return;
        }
        world->update();
    }
}

// Each sentence answered, and its calls run as the Python that --echo shows.
void naturalLanguage(const ShellOptions& options, py::object& globals)
{
    runtime::AgDialog dialog(python::world());
    while (const auto sentence = readLine("> ")) {
        const auto reply = dialog.say(*sentence);
        if (options.echo)
            for (const auto& call : reply.calls)
                out(">>> " + runtime::python(call));
        for (const auto& line : reply.lines)
            out(line);
        const auto first = python::world().scene().requestCount();
        for (const auto& call : reply.calls) {
            try {
                py::exec(runtime::python(call), globals);
            } catch (py::error_already_set& raised) {
                if (raised.matches(PyExc_KeyboardInterrupt) || raised.matches(PyExc_SystemExit))
                    throw;
                out("error: " + py::str(raised.value()).cast<std::string>());
                break;
            }
        }
        for (const auto& line : dialog.outcome(first))
            out(line);
        flush();
    }
}

// A console as Python's interactive mode: a statement may take several lines, an expression's
// value is printed, an error's traceback goes to standard error and the next line is read.
// Returns whether any line raised.
bool pythonConsole(const ShellOptions& options, py::object& globals)
{
    py::exec(R"(
import code as _code

class _Console(_code.InteractiveConsole):
    failed = False
    def showtraceback(self, *args, **kwargs):
        self.failed = True
        super().showtraceback(*args, **kwargs)
    def showsyntaxerror(self, *args, **kwargs):
        self.failed = True
        super().showsyntaxerror(*args, **kwargs)
)",
             globals);
    auto console = globals["_Console"](py::arg("locals") = globals, py::arg("filename") = "<stdin>");
    py::exec("del _Console, _code", globals);
    bool more = false;
    while (const auto line = readLine(more ? "... " : ">>> ")) {
        if (options.echo)
            out((more ? "... " : ">>> ") + *line);
        more = console.attr("push")(*line).cast<bool>();
        if (!more)
            settle();
        flush();
    }
    if (more)
        console.attr("push")("");
    return console.attr("failed").cast<bool>();
}

int runShell(const ShellOptions& options)
{
    std::error_code error;
    if (!options.setup.empty() && !std::filesystem::is_regular_file(options.setup, error))
        return usageError("shell", "shell: cannot read " + options.setup + ": there is no such file");
    return runPython({options.setup, options.args, false}, [&](py::object& globals) {
        py::exec("from aglib import *", globals);
        if (!options.setup.empty())
            py::eval_file(options.setup, globals);
        flush();
        int status = success;
        try {
            if (options.nl)
                naturalLanguage(options, globals);
            else if (pythonConsole(options, globals))
                status = failure;
        } catch (py::error_already_set& raised) {
            if (!raised.matches(PyExc_KeyboardInterrupt))
                throw;
            status = failure;
        }
        flush();
        return status;
    });
}

}  // namespace

Command shellCommand(CLI::App& sotool)
{
    auto options = std::make_shared<ShellOptions>();
    auto* command = sotool.add_subcommand("shell", "Python or natural-language lines on standard input (aglib)");
    command->add_flag("--nl", options->nl,
                      "sentences instead of Python: \"What can you do, Bob?\", \"Bob, open the book.\", \"walk to "
                      "the desk\", \"look at the lamp\"");
    command->add_flag("--echo", options->echo,
                      "print the Python each sentence runs (with --nl), or each line read (without), after >>> ");
    command->add_option("--script", options->setup, "a Python file run first, to make the actors and the objects")
        ->type_name("SETUP.py");
    command->add_option("ARGS", options->args,
                        "what cmdline() returns, joined by spaces (sys.argv holds SETUP.py and them); after --, "
                        "words that begin with - too");
    command->footer("Each line's orders run to their end before the next line is read (an interaction, a walk; "
                    "in Python, every interaction and walk asked for), so the same input gives the same output. "
                    "The sentences understood are described in docs/aglib.md.\n\n"
                    "Exit codes: 0 the input ended, 1 the setup raised (its traceback is on standard error) or, "
                    "without --nl, a line did; exit(N) exits with N; 2 an unusable call.");
    return {command, [options] { return runShell(*options); }, "", ""};
}

}  // namespace somod::cli
