#include <iostream>
#include <nlohmann/json.hpp>

#include "callerrors.h"
#include "cli.h"
#include "cli11.h"
#include "command.h"
#include "somod/common/availability.h"
#include "somod/common/nametable.h"
#include "somod/common/numbers.h"

namespace somod::cli {
namespace {

// Why the opening CheckVars that fail do, in the values each compared ("; " between them).
std::string reason(const Availability& availability, const NameTable& names, const std::vector<double>& values)
{
    std::string text;
    for (const auto* check : availability.failing) {
        if (!text.empty())
            text += "; ";
        text += "CheckVar";
        for (const auto& arg : check->args)
            text += " " + arg.text;
        text += " fails:";
        for (std::size_t i = 0; i < check->args.size(); ++i) {
            const auto& name = check->args[i].text;
            const auto index = names.find(FeatureKind::Variable, name);
            text += (i == 0 ? " " : ", ") + name + " is " +
                    (index ? formatShortestNumber(values[*index]) : std::string("unknown"));
        }
    }
    return text;
}

struct InteractionsOptions {
    std::string file;
    std::vector<std::string> settings;  // VAR=VALUE
    bool all = false;
    bool json = false;
};

int interactions(const InteractionsOptions& options)
{
    const auto& file = options.file;
    const auto object = load(file, std::cerr);
    if (!object)
        return failure;
    // What is available is only meaningful for an object the runtime would load.
    const auto diagnostics = check(*object, file);
    if (hasErrors(diagnostics)) {
        print(std::cerr, diagnostics, false);
        return failure;
    }
    const NameTable names(*object);
    auto values = initialValues(*object);
    for (const auto& setting : options.settings) {
        const auto equals = setting.find('=');
        const auto variable = setting.substr(0, equals);
        const auto text = setting.substr(equals + 1);
        const auto index = names.find(FeatureKind::Variable, variable);
        if (!index)
            return usageError("interactions", "interactions: the object has no variable '" + variable + "'");
        const auto number = parseNumber(text);
        if (number.ok())
            values[*index] = number.value;
        else if (const auto other = names.find(FeatureKind::Variable, text))
            values[*index] = object->variables[*other].value;
        else
            return usageError("interactions",
                              "interactions: '" + text + "' is neither a number nor a variable of the object");
    }

    nlohmann::ordered_json report = {{"available", nlohmann::ordered_json::array()},
                                     {"unavailable", nlohmann::ordered_json::array()}};
    for (const auto& behavior : object->behaviors) {
        if (behaviorType(behavior) != BehaviorType::UserSelectable)
            continue;
        const auto state = availability(names, behavior, values);
        if (options.json) {
            if (state.available)
                report["available"].push_back(behavior.name);
            else
                report["unavailable"].push_back({{"name", behavior.name}, {"reason", reason(state, names, values)}});
        } else if (state.available) {
            std::cout << behavior.name << (options.all ? "\tavailable" : "") << '\n';
        } else if (options.all) {
            std::cout << behavior.name << "\tunavailable (" << reason(state, names, values) << ")\n";
        }
    }
    if (options.json)
        std::cout << report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    return success;
}

}  // namespace

Command interactionsCommand(CLI::App& sotool)
{
    auto options = std::make_shared<InteractionsOptions>();
    auto* command =
        sotool.add_subcommand("interactions", "the user-selectable behaviors available in the given state");
    command->add_option("FILE", options->file, "a smart object (.so or .json)")->required();
    command->add_option("--set", options->settings,
                        "start from VAR set to VALUE, a number or the name of another variable (whose initial value "
                        "is taken); give it once for each variable to change")
        ->type_name("VAR=VALUE")
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
        ->check(expects("needs VAR=VALUE", [](const std::string& setting) {
            const auto equals = setting.find('=');
            return equals != std::string::npos && equals > 0;
        }));
    command->add_flag("--all", options->all, "list the unavailable behaviors too, each with the CheckVars that fail");
    command->add_flag("--json", options->json,
                      "print {\"available\": [...], \"unavailable\": [{\"name\", \"reason\"}]} instead");
    command->footer(
        "Prints one behavior a line, in file order, for the state the variables' initial values give, changed by "
        "each --set. An object with validation errors is refused, as the runtime would refuse it. "
        "docs/semantics.md says what decides availability.\n\n"
        "Exit codes: 0 listed, 1 the file cannot be read or has errors, 2 an unusable call (such as --set naming a "
        "variable the object does not have).");
    return {command, [options] { return interactions(*options); }, "a file", "one file"};
}

}  // namespace somod::cli
