#include <iostream>
#include <nlohmann/json.hpp>

#include "cli.h"
#include "cli11.h"
#include "command.h"
#include "somod/common/nametable.h"
#include "somod/common/numbers.h"

namespace somod::cli {
namespace {

// Names with how many features share each (position slots, command lines).
struct NameCount {
    std::string_view name;
    std::size_t count;
};

std::vector<NameCount> grouped(const NameTable& names, FeatureKind kind)
{
    std::vector<NameCount> groups;
    for (const auto name : names.names(kind))
        groups.push_back({name, names.findAll(kind, name).size()});
    return groups;
}

void printList(std::ostream& out, std::string_view title, std::size_t count, const std::vector<std::string>& items)
{
    out << title << " (" << count << ")";
    for (std::size_t i = 0; i < items.size(); ++i)
        out << (i == 0 ? ": " : ", ") << items[i];
    out << '\n';
}

template <typename Feature, typename Describe>
std::vector<std::string> describeAll(const std::vector<Feature>& features, Describe&& describe)
{
    std::vector<std::string> items;
    for (const auto& feature : features)
        items.push_back(describe(feature));
    return items;
}

std::vector<std::string> describeGroups(const std::vector<NameCount>& groups, std::string_view unit)
{
    std::vector<std::string> items;
    for (const auto& group : groups)
        items.push_back(group.count == 1 ? std::string(group.name)
                                         : std::string(group.name) + " (" + std::to_string(group.count) + " " +
                                               std::string(unit) + ")");
    return items;
}

nlohmann::ordered_json toJson(const SmartObject& object, const std::string& file, const std::vector<Diagnostic>& diagnostics)
{
    const NameTable names(object);
    const auto commands = grouped(names, FeatureKind::Command);
    const auto positions = grouped(names, FeatureKind::Position);
    nlohmann::ordered_json json;
    json["file"] = file;
    json["name"] = object.description.name;
    json["intent"] = object.description.intent;
    json["counts"] = {{"parts", object.parts.size()},
                      {"actions", object.actions.size()},
                      {"commands", commands.size()},
                      {"command_lines", object.commands.size()},
                      {"positions", positions.size()},
                      {"position_slots", object.positions.size()},
                      {"gestures", object.gestures.size()},
                      {"variables", object.variables.size()},
                      {"behaviors", object.behaviors.size()},
                      {"state_machines", object.stateMachines.size()},
                      {"unknown_sections", object.unknownSections.size()}};
    json["parts"] = nlohmann::ordered_json::array();
    for (const auto& part : object.parts)
        json["parts"].push_back({{"name", part.name}, {"file", part.file}, {"parent", part.parent}});
    json["actions"] = nlohmann::ordered_json::array();
    for (const auto& action : object.actions)
        json["actions"].push_back({{"name", action.name}, {"type", action.type == ActionType::Matrix ? "matrix" : "rotation"}});
    json["commands"] = nlohmann::ordered_json::array();
    for (const auto& group : commands)
        json["commands"].push_back({{"name", group.name}, {"lines", group.count}});
    json["positions"] = nlohmann::ordered_json::array();
    for (const auto& group : positions)
        json["positions"].push_back({{"name", group.name}, {"slots", group.count}});
    json["gestures"] = nlohmann::ordered_json::array();
    for (const auto& gesture : object.gestures)
        json["gestures"].push_back(gesture.name);
    json["variables"] = nlohmann::ordered_json::array();
    for (const auto& variable : object.variables)
        json["variables"].push_back({{"name", variable.name}, {"value", variable.value}});
    json["behaviors"] = nlohmann::ordered_json::array();
    for (const auto& behavior : object.behaviors)
        json["behaviors"].push_back({{"name", behavior.name}, {"type", toString(behaviorType(behavior))}});
    json["state_machines"] = nlohmann::ordered_json::array();
    for (const auto& machine : object.stateMachines)
        json["state_machines"].push_back(machine.name);
    std::size_t errors = 0;
    for (const auto& d : diagnostics)
        errors += d.severity == Severity::Error ? 1 : 0;
    json["validation"] = {{"errors", errors}, {"warnings", diagnostics.size() - errors}};
    return json;
}

void printText(std::ostream& out, const SmartObject& object, const std::string& file,
               const std::vector<Diagnostic>& diagnostics)
{
    const NameTable names(object);
    out << file << ": smart object";
    if (!object.description.name.empty())
        out << " '" << object.description.name << "'";
    out << '\n';
    if (!object.description.intent.empty())
        out << "intent: " << object.description.intent << '\n';
    printList(out, "parts", object.parts.size(), describeAll(object.parts, [](const Part& p) { return p.name; }));
    printList(out, "actions", object.actions.size(), describeAll(object.actions, [](const Action& a) {
                  return a.name + (a.type == ActionType::Matrix ? " (matrix)" : " (rotation)");
              }));
    const auto commands = grouped(names, FeatureKind::Command);
    printList(out, "commands", commands.size(), describeGroups(commands, "lines"));
    const auto positions = grouped(names, FeatureKind::Position);
    printList(out, "positions", positions.size(), describeGroups(positions, "slots"));
    printList(out, "gestures", object.gestures.size(),
              describeAll(object.gestures, [](const Gesture& g) { return g.name; }));
    printList(out, "variables", object.variables.size(), describeAll(object.variables, [](const Variable& v) {
                  return v.name + " = " + formatShortestNumber(v.value);
              }));
    printList(out, "behaviors", object.behaviors.size(), describeAll(object.behaviors, [](const Behavior& b) {
                  const auto type = behaviorType(b);
                  return type == BehaviorType::UserSelectable ? b.name : b.name + " (" + std::string(toString(type)) + ")";
              }));
    printList(out, "state machines", object.stateMachines.size(),
              describeAll(object.stateMachines, [](const StateMachine& m) { return m.name; }));
    if (!object.unknownSections.empty())
        printList(out, "unknown sections", object.unknownSections.size(),
                  describeAll(object.unknownSections, [](const UnknownSection& s) { return s.name; }));
    std::size_t errors = 0;
    for (const auto& d : diagnostics)
        errors += d.severity == Severity::Error ? 1 : 0;
    out << "validation: " << errors << (errors == 1 ? " error, " : " errors, ") << diagnostics.size() - errors
        << (diagnostics.size() - errors == 1 ? " warning" : " warnings") << " (sotool validate lists them)\n";
}

struct InfoOptions {
    std::string file;
    bool json = false;
};

int info(const InfoOptions& options)
{
    const auto& file = options.file;
    const auto object = load(file, std::cerr);
    if (!object)
        return failure;
    const auto diagnostics = check(*object, file);
    if (options.json)
        std::cout << toJson(*object, file, diagnostics).dump(2, ' ', false, nlohmann::json::error_handler_t::replace)
                  << '\n';
    else
        printText(std::cout, *object, file, diagnostics);
    return success;
}

}  // namespace

Command infoCommand(CLI::App& sotool)
{
    auto options = std::make_shared<InfoOptions>();
    auto* command = sotool.add_subcommand("info", "the features of an object, counted and named");
    command->add_option("FILE", options->file, "a smart object (.so or .json)")->required();
    command->add_flag("--json", options->json,
                      "print the same as one JSON object (counts, parts, actions, commands, positions, gestures, "
                      "variables, behaviors, state_machines, validation)");
    command->footer(
        "Lists the parts, the actions, the commands with their number of lines, the positions with their number "
        "of slots, the gestures, the variables with their initial values, the behaviors with their type, the state "
        "machines, and how many errors and warnings the validator finds (sotool validate lists them).\n\n"
        "Exit codes: 0 listed, 1 the file cannot be read, 2 an unusable call.");
    return {command, [options] { return info(*options); }, "a file", "one file"};
}

}  // namespace somod::cli
