#pragma once

// One aglib call as data (docs/aglib.md, "Natural-language shell"): what the natural-language
// shell asks of the world, shown as the Python line that runs it and run through AgWorld, so
// that what `sotool shell --nl --echo` prints is what runs.

#include <string>
#include <variant>
#include <vector>

namespace somod::runtime {

class AgWorld;

using AgValue = std::variant<int, double, std::string>;

// A call of an aglib function by its appendix-10.3 name, with its arguments in order.
struct AgCall {
    std::string function;
    std::vector<AgValue> arguments;
    // A predicate to wait on: update() is called while it returns true
    // ("while vhwalking(0): update()").
    bool whileTrue = false;
    friend bool operator==(const AgCall&, const AgCall&) = default;
};

// The call as one line of Python: sointeract(2, 0, "open_book"), vhwalk(0, 1200.0, 300.0),
// while vhwalking(0): update().
std::string python(const AgCall& call);

// Runs the call on the world as aglib's function of that name does (the functions the shell
// uses: sointeract, soexec, sowait, vhwalk, vhwalking, vhlook, update); AgError when the world
// refuses it, or when the function or its arguments are not one of those.
void run(AgWorld& world, const AgCall& call);

}  // namespace somod::runtime
