#include "callerrors.h"

#include <cctype>

#include "cli.h"

namespace somod::cli {
namespace {

// CLI11's own message, begun in lower case as sotool's messages are.
std::string lowered(std::string text)
{
    if (!text.empty())
        text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
    return text;
}

// What an option takes, for an error that names it first ("--frames: ...", as CLI11's
// ValidationError and ArgumentMismatch do); empty when the error names no option of `command`.
std::string optionNeeds(const CLI::ParseError& error, CLI::App& command)
{
    const std::string what = error.what();
    const auto colon = what.find(": ");
    auto* option = colon == std::string::npos ? nullptr : command.get_option_no_throw(what.substr(0, colon));
    if (option == nullptr)
        return {};
    if (dynamic_cast<const CLI::ValidationError*>(&error) != nullptr)
        return option->get_name() + " " + what.substr(colon + 2);
    try {
        std::string missing;  // a value left out is described as an empty one
        return option->get_name() + " " + (*option->get_validator())(missing);
    } catch (const CLI::OptionNotFound&) {
        return option->get_name() + " needs a value";
    }
}

int refuseCommandCall(const CLI::ParseError& error, CLI::App& sotool, const Command& command)
{
    const auto name = command.app->get_name();
    // Left over: an option the command does not have, or an argument too many.
    auto extras = command.app->remaining();
    if (!extras.empty()) {
        if (extras.front().size() > 1 && extras.front().starts_with('-'))
            return usageError(name, name + ": unknown option '" + extras.front() + "'");
        if (!command.takes.empty())
            return usageError(name, name + " takes " + command.takes);
    } else {
        extras = sotool.remaining();  // after "--", what the command does not take is left to sotool
    }
    if (!extras.empty())
        return usageError(name, name + ": unexpected argument '" + extras.front() + "'");
    if (dynamic_cast<const CLI::RequiredError*>(&error) != nullptr)
        return usageError(name, name + " needs " + command.needs);
    if (const auto needs = optionNeeds(error, *command.app); !needs.empty())
        return usageError(name, name + ": " + needs);
    return usageError(name, name + ": " + lowered(error.what()));
}

}  // namespace

CLI::Validator expects(std::string what, std::function<bool(const std::string& value)> accepts)
{
    return CLI::Validator(
        [what, accepts = std::move(accepts)](const std::string& value) {
            return accepts(value) ? std::string() : what;
        },
        "");
}

int refuseCall(const CLI::ParseError& error, CLI::App& sotool, const std::vector<Command>& commands)
{
    if (const auto chosen = sotool.get_subcommands(); !chosen.empty())
        for (const auto& command : commands)
            if (command.app == chosen.front())
                return refuseCommandCall(error, sotool, command);
    if (const auto extras = sotool.remaining(); !extras.empty())
        return usageError("", (extras.front().starts_with('-') ? "unknown option '" : "unknown command '") +
                                  extras.front() + "'");
    if (dynamic_cast<const CLI::RequiredError*>(&error) != nullptr)
        return usageError("", "no command given");
    return usageError("", lowered(error.what()));
}

}  // namespace somod::cli
