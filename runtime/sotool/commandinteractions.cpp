#include <iostream>
#include <nlohmann/json.hpp>

#include "cli.h"
#include "somod/common/availability.h"
#include "somod/common/nametable.h"
#include "somod/common/numbers.h"

namespace somod::cli {
namespace {

// Why the deciding CheckVar fails, in the values it compared.
std::string reason(const Availability& availability, const NameTable& names, const std::vector<double>& values)
{
    if (availability.available || !availability.deciding)
        return {};
    const auto& check = *availability.deciding;
    std::string text = "CheckVar";
    for (const auto& arg : check.args)
        text += " " + arg.text;
    text += " fails:";
    for (std::size_t i = 0; i < check.args.size(); ++i) {
        const auto& name = check.args[i].text;
        const auto index = names.find(FeatureKind::Variable, name);
        text += (i == 0 ? " " : ", ") + name + " is " +
                (index ? formatShortestNumber(values[*index]) : std::string("unknown"));
    }
    return text;
}

}  // namespace

int interactions(const Arguments& args)
{
    bool all = false;
    bool json = false;
    std::vector<std::string> files;
    std::vector<std::string> settings;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const auto& arg = args[i];
        if (arg == "--all")
            all = true;
        else if (arg == "--json")
            json = true;
        else if (arg == "--set") {
            if (i + 1 == args.size())
                return usageError("interactions: --set needs VAR=VALUE");
            settings.push_back(args[++i]);
        } else if (arg.starts_with("--set="))
            settings.push_back(arg.substr(6));
        else if (arg.starts_with("--"))
            return usageError("interactions: unknown option '" + arg + "'");
        else
            files.push_back(arg);
    }
    if (files.size() != 1)
        return usageError("interactions takes one file");
    const auto object = load(files[0], std::cerr);
    if (!object)
        return failure;
    // What is available is only meaningful for an object the runtime would load.
    const auto diagnostics = check(*object, files[0]);
    if (hasErrors(diagnostics)) {
        print(std::cerr, diagnostics, false);
        return failure;
    }
    const NameTable names(*object);
    auto values = initialValues(*object);
    for (const auto& setting : settings) {
        const auto equals = setting.find('=');
        if (equals == std::string::npos || equals == 0)
            return usageError("interactions: --set takes VAR=VALUE, found '" + setting + "'");
        const auto variable = setting.substr(0, equals);
        const auto text = setting.substr(equals + 1);
        const auto index = names.find(FeatureKind::Variable, variable);
        if (!index)
            return usageError("interactions: the object has no variable '" + variable + "'");
        const auto number = parseNumber(text);
        if (number.ok())
            values[*index] = number.value;
        else if (const auto other = names.find(FeatureKind::Variable, text))
            values[*index] = object->variables[*other].value;
        else
            return usageError("interactions: '" + text + "' is neither a number nor a variable of the object");
    }

    nlohmann::ordered_json report = {{"available", nlohmann::ordered_json::array()},
                                     {"unavailable", nlohmann::ordered_json::array()}};
    for (const auto& behavior : object->behaviors) {
        if (behaviorType(behavior) != BehaviorType::UserSelectable)
            continue;
        const auto state = availability(names, behavior, values);
        if (json) {
            if (state.available)
                report["available"].push_back(behavior.name);
            else
                report["unavailable"].push_back({{"name", behavior.name}, {"reason", reason(state, names, values)}});
        } else if (state.available) {
            std::cout << behavior.name << (all ? "\tavailable" : "") << '\n';
        } else if (all) {
            std::cout << behavior.name << "\tunavailable (" << reason(state, names, values) << ")\n";
        }
    }
    if (json)
        std::cout << report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    return success;
}

}  // namespace somod::cli
