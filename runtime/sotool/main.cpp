// sotool: check, convert and inspect smart objects from the shell (SPEC.md section 7).
#include <iostream>

#include "callerrors.h"
#include "cli.h"
#include "cli11.h"
#include "command.h"
#include "helpformat.h"
#include "somod/common/version.h"

int main(int argc, char** argv)
{
    using namespace somod::cli;
    CLI::App sotool("sotool: check, convert and inspect smart objects", "sotool");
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
        meshStatsCommand(sotool),
        helpCommand(sotool),
    };
    // After the commands, which would take it over too.
    sotool.footer("Diagnostics are one a line: FILE:LINE:COLUMN: error|warning: MESSAGE.\n"
                  "Exit codes: 0 success, 1 errors in a file, 2 unusable call.\n"
                  "sotool COMMAND --help says what a command does, its arguments and options.");
    try {
        sotool.parse(argc, argv);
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
