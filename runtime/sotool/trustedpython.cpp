// The interpreter of sotool play --trust (trustedpython.h).
#include "aglib.h"  // first: pybind11 before the standard containers (pybind.h)

#include "trustedpython.h"

#include "pythonfunc.h"

namespace somod::cli {

namespace py = pybind11;

struct TrustedPython::State {
    runtime::AgWorld* world = nullptr;  // aglib's current world, a view of the player's scene
};

TrustedPython::TrustedPython() : state_(std::make_unique<State>())
{
    py::initialize_interpreter();
    const auto sys = py::module_::import("sys");
    sys.attr("stdout") = sys.attr("stderr");
}

TrustedPython::~TrustedPython()
{
    python::releaseWorld();
    py::finalize_interpreter();
}

runtime::PythonHook TrustedPython::hook()
{
    return [state = state_.get()](std::uint32_t instance, std::string_view call) -> std::optional<std::string> {
        if (!state->world)
            return "no Python interpreter is available";
        return state->world->runPythonFunc(instance, call);
    };
}

void TrustedPython::view(runtime::Scene& scene)
{
    runtime::AgWorldOptions options;
    options.trustPython = true;
    options.python = python::pythonFuncHook({.seeScript = false});
    auto world = std::make_unique<runtime::AgWorld>(scene, std::move(options));
    state_->world = world.get();
    python::adoptWorld(std::move(world));
}

}  // namespace somod::cli
