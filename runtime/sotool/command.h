#pragma once

#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace somod::cli {

// One sotool command. Its file declares the subcommand on the app (what it does, its arguments
// and options, bound to a struct of its own) and returns what runs it once the call is parsed.
struct Command {
    CLI::App* app = nullptr;
    std::function<int()> run;  // the exit code
    // Its arguments in the messages about a call with too few or too many of them:
    // "play needs a scenario file", "play takes one scenario file" (empty when there is no most).
    std::string needs;
    std::string takes;
    // For a command whose words after its first argument are not sotool's but its own (script:
    // the script's, options too): they are put here, unparsed.
    std::vector<std::string>* trailing = nullptr;
};

// The commands, one file each (commandNAME.cpp), in the order `sotool --help` lists them.
Command validateCommand(CLI::App& sotool);
Command convertCommand(CLI::App& sotool);
Command infoCommand(CLI::App& sotool);
Command interactionsCommand(CLI::App& sotool);
Command playCommand(CLI::App& sotool);
Command scriptCommand(CLI::App& sotool);
Command shellCommand(CLI::App& sotool);
Command meshStatsCommand(CLI::App& sotool);
Command helpCommand(CLI::App& sotool);

}  // namespace somod::cli
