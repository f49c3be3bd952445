#pragma once

// The embedded interpreter for `sotool play --trust` (docs/aglib.md, "PythonFunc"): the
// scenario's PythonFuncs run with aglib acting on a view of the player's scene, so that
// sogetcur() is the calling object and sogetvar, voname, vogetpos read the scenario's world.
// Standard output is the final state's, so what they print goes to standard error.

#include <memory>

#include "somod/runtime/scene.h"

namespace somod::cli {

class TrustedPython {
public:
    TrustedPython();   // starts the interpreter
    ~TrustedPython();  // drops the view, then ends the interpreter
    TrustedPython(const TrustedPython&) = delete;
    TrustedPython& operator=(const TrustedPython&) = delete;

    // SceneOptions::python for the player's scene; calls before view() are refused.
    runtime::PythonHook hook();
    // The scene the PythonFuncs see, once loaded; it must outlive this.
    void view(runtime::Scene& scene);

private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace somod::cli
