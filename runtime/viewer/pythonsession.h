#pragma once

#include <QString>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace somod::runtime {
class AgWorld;
}

namespace somod::viewer {

// soview's Python (docs/soview.md, "Scripts and the Python console"): the interpreter built into
// soview with aglib built in (thesis appendix 10.3), its functions acting on aglib's world; a
// script run as __main__ (as sotool script runs it) and console lines run as Python's interactive
// mode runs them, in one namespace, on the GUI thread. The interpreter is made by the first
// session of the process and stays; each session has a world and a namespace of its own.
class PythonSession {
public:
    // `script` (may be empty: the console alone) and its arguments: cmdline() returns them,
    // sys.argv holds the script and them, and the script's folder is the world's script folder.
    explicit PythonSession(std::filesystem::path script = {}, std::vector<std::string> args = {});
    ~PythonSession();
    PythonSession(const PythonSession&) = delete;
    PythonSession& operator=(const PythonSession&) = delete;

    // aglib's world now: Python's reset() makes a new one.
    runtime::AgWorld& world();
    const std::filesystem::path& script() const { return script_; }

    // What Python writes (print, tracebacks), and whether it went to sys.stderr.
    std::function<void(const QString& text, bool error)> output;
    // Called after every frame the world plays (update, sowait, ...), Python running or not.
    std::function<void()> onFrame;

    struct Outcome {
        bool raised = false;   // an exception ended it (its traceback was written)
        bool stopped = false;  // the exception was the KeyboardInterrupt stop() asked for
        QString error;         // the exception's last line ("NameError: name 'x' is not defined")
    };
    Outcome runScript();
    // One console line; `more` is set when the line opens a block that needs more lines.
    Outcome push(const QString& line, bool& more);
    // Whether a script or a console line is running now.
    bool busy() const { return busy_ > 0; }
    bool stopping() const { return stopAsked_; }
    // The Python running gets a KeyboardInterrupt: at its next frame, or at its next Python
    // instruction when it plays none.
    void stop();

private:
    struct Python;
    void frameDone();
    Outcome finish(bool raised, const QString& error);

    std::filesystem::path script_;
    std::unique_ptr<Python> python_;
    int busy_ = 0;
    bool stopAsked_ = false;
};

}  // namespace somod::viewer
