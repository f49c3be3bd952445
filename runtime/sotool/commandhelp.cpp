#include <iostream>

#include "cli.h"
#include "cli11.h"
#include "command.h"

namespace somod::cli {
namespace {

// `sotool help COMMAND` is `sotool COMMAND --help`, for those who type the words in that order.
int help(const CLI::App& sotool, const std::string& name)
{
    const auto* described = &sotool;
    if (!name.empty()) {
        const auto named =
            sotool.get_subcommands([&name](const CLI::App* command) { return command->get_name() == name; });
        if (named.empty())
            return usageError("", "help: there is no command '" + name + "'");
        described = named.front();
    }
    std::cout << sotool.get_formatter()->make_help(described, described->get_name(), CLI::AppFormatMode::Normal);
    return success;
}

}  // namespace

Command helpCommand(CLI::App& sotool)
{
    auto name = std::make_shared<std::string>();
    auto* command = sotool.add_subcommand("help", "this help, or what a command does, its arguments and options");
    command->add_option("COMMAND", *name, "the command to describe; without it, every command is listed");
    command->footer("sotool help COMMAND says what sotool COMMAND --help says.");
    return {command, [&sotool, name] { return help(sotool, *name); }, "", "one command"};
}

}  // namespace somod::cli
