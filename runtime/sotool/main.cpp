// sotool: check, convert, inspect and play smart objects, and run aglib scripts, from the shell
// (SPEC.md section 7).
#include <algorithm>
#include <iostream>
#include <string>
#include <string_view>

#include "callerrors.h"
#include "cli.h"
#include "cli11.h"
#include "command.h"
#include "helpformat.h"
#include "somod/common/version.h"

namespace {

// How many words of argv are sotool's: all, unless the command is one that takes the words after
// its first argument as its own (sotool script FILE.py ARGS...), which get them.
int ownArguments(int argc, char** argv, const std::vector<somod::cli::Command>& commands)
{
    int word = 1;
    while (word < argc && argv[word][0] == '-')
        ++word;
    if (word == argc)
        return argc;
    const std::string name = argv[word];
    const auto command = std::find_if(commands.begin(), commands.end(),
                                      [&name](const auto& c) { return c.app->get_name() == name; });
    if (command == commands.end() || command->trailing == nullptr)
        return argc;
    for (++word; word < argc; ++word) {
        const std::string_view text = argv[word];
        if (text == "--" && word + 1 < argc) {
            ++word;
            break;
        }
        if (!text.starts_with('-'))
            break;
    }
    if (word >= argc)
        return argc;
    command->trailing->assign(argv + word + 1, argv + argc);
    return word + 1;
}

}  // namespace

int main(int argc, char** argv)
{
    using namespace somod::cli;
    CLI::App sotool("sotool: check, convert, inspect and play smart objects, and run aglib scripts", "sotool");
    // Set before the commands are added: each command takes them over.
    sotool.formatter(std::make_shared<HelpFormat>());
    sotool.set_help_flag("-h,--help", "print this help");
    sotool.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // an option given again wins
    sotool.set_version_flag("--version", std::string("sotool ") + somod::version, "print sotool's version");
    sotool.require_subcommand(1);
    const std::vector<Command> commands = {
        validateCommand(sotool),
        convertCommand(sotool),
        infoCommand(sotool),
        interactionsCommand(sotool),
        playCommand(sotool),
        scriptCommand(sotool),
        shellCommand(sotool),
        meshStatsCommand(sotool),
        helpCommand(sotool),
    };
    // After the commands, which would take it over too.
    sotool.footer("Diagnostics are one a line: FILE:LINE:COLUMN: error|warning: MESSAGE.\n"
                  "Exit codes: 0 success, 1 errors in a file, 2 unusable call.\n"
                  "sotool COMMAND --help says what a command does, its arguments and options.");
    const int parsed = ownArguments(argc, argv, commands);
    try {
        sotool.parse(parsed, argv);
    } catch (const CLI::CallForHelp&) {
        std::cout << sotool.help();
        return success;
    } catch (const CLI::CallForVersion& version) {
        std::cout << version.what() << '\n';
        return success;
    } catch (const CLI::ParseError& error) {
        return refuseCall(error, sotool, commands);
    }
    for (const auto& command : commands)
        if (command.app->parsed())
            return command.run();
    return usageError("", "no command given");  // require_subcommand(1) leaves no other way here
}
