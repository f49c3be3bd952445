// sotool: check, convert and inspect smart objects from the shell (SPEC.md section 7).
#include <iostream>
#include <string_view>

#include "cli.h"

namespace {

constexpr std::string_view help = R"(sotool: check, convert and inspect smart objects

  sotool validate FILE... [--no-warnings]
      check each file; exit 0 when valid (warnings allowed), 1 on errors
  sotool convert IN OUT
      convert between formats, chosen by extension (.so, .json)
  sotool info FILE [--json]
      the features of an object, counted and named
  sotool interactions FILE [--set VAR=VALUE]... [--all] [--json]
      the user-selectable behaviors available in the given state
  sotool play SCENARIO.json [--trace FILE.jsonl] [--frames N] [--actor kinematic|articulated] [--trust]
      play a scenario and print its final state as JSON
  sotool mesh-stats FILE [--json]
      a mesh file read with Assimp: counts, mean degree, bytes per triangle of each structure

Diagnostics are one a line: FILE:LINE:COLUMN: error|warning: MESSAGE.
Exit codes: 0 success, 1 errors in a file, 2 unusable call.
)";

}  // namespace

int main(int argc, char** argv)
{
    using namespace somod::cli;
    if (argc < 2)
        return usageError("no command given");
    const std::string_view command = argv[1];
    const Arguments args(argv + 2, argv + argc);
    if (command == "--help" || command == "-h" || command == "help") {
        std::cout << help;
        return success;
    }
    if (command == "--version") {
        std::cout << "sotool 0.1.0\n";
        return success;
    }
    if (command == "validate")
        return validate(args);
    if (command == "convert")
        return convert(args);
    if (command == "info")
        return info(args);
    if (command == "interactions")
        return interactions(args);
    if (command == "play")
        return play(args);
    if (command == "mesh-stats")
        return meshStats(args);
    return usageError("unknown command '" + std::string(command) + "'");
}
