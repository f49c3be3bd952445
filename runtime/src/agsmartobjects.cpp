// AgWorld's smart objects: loading them, asking for interactions, waiting, and reading their
// behaviors and variables (agworld.h, docs/aglib.md).
#include <algorithm>
#include <system_error>

#include "agactor.h"
#include "agchecks.h"
#include "somod/runtime/agworld.h"

namespace somod::runtime {

using namespace ag;

namespace {

// An object's interactions (its user-selectable behaviors) in file order, by behavior index:
// what sonumbhs counts and bhindex numbers, whatever the object's state.
std::vector<std::uint32_t> interactionsOf(const Definition& definition)
{
    std::vector<std::uint32_t> found;
    const auto behaviors = definition.behaviors();
    for (std::uint32_t b = 0; b < behaviors.size(); ++b)
        if (behaviors[b].type == BehaviorType::UserSelectable)
            found.push_back(b);
    return found;
}

std::string listed(const Definition& definition, const std::vector<std::uint32_t>& behaviors)
{
    std::string names;
    for (const auto b : behaviors)
        names += (names.empty() ? "" : ", ") + std::string(definition.behaviors()[b].name);
    return names.empty() ? "none" : names;
}

}  // namespace

void AgWorld::setSoPath(const std::filesystem::path& folder)
{
    std::error_code error;
    const auto absolute = std::filesystem::absolute(folder, error);
    if (folder.empty() || error || !std::filesystem::is_directory(absolute, error))
        refuse("sopath", "path '" + folder.string() + "' is not a folder");
    soPath_ = absolute.lexically_normal();
}

std::filesystem::path AgWorld::findFile(std::string_view function, std::string_view argument, const std::string& file,
                                        const std::vector<std::filesystem::path>& folders) const
{
    if (file.empty())
        refuse(function, std::string(argument) + " must name a file");
    const std::filesystem::path path(file);
    std::error_code error;
    if (path.is_absolute()) {
        if (!std::filesystem::is_regular_file(path, error))
            refuse(function, std::string(argument) + " '" + file + "' is not a file");
        return path.lexically_normal();
    }
    std::string looked;
    for (const auto& folder : folders) {
        if (folder.empty())
            continue;
        const auto candidate = (folder / path).lexically_normal();
        if (std::filesystem::is_regular_file(candidate, error))
            return candidate;
        looked += (looked.empty() ? "" : " nor in ") + folder.string();
    }
    refuse(function, std::string(argument) + " '" + file + "' was found neither in " + looked);
}

// Each file is loaded once and shared by the objects made from it, as a scenario's are.
std::shared_ptr<const Definition> AgWorld::loadDefinition(const std::filesystem::path& file)
{
    std::error_code error;
    auto key = std::filesystem::weakly_canonical(file, error);
    if (error)
        key = file;
    auto& definition = definitions_[key];
    if (definition)
        return definition;
    std::vector<Diagnostic> diagnostics;
    bool readable = false;
    definition = Definition::load(file, diagnostics, &readable);
    if (definition)
        return definition;
    definitions_.erase(key);
    const auto first = std::find_if(diagnostics.begin(), diagnostics.end(),
                                    [](const Diagnostic& d) { return d.severity == Severity::Error; });
    refuse("sonew", "sofile '" + file.string() + "' " + (readable ? "is not valid: " : "cannot be read: ") +
                        (first == diagnostics.end() ? std::string("no reason given") : first->toString()));
}

int AgWorld::newSmartObject(std::string name, const std::string& file, double px, double pz, double ox, double oz)
{
    constexpr std::string_view function = "sonew";
    outsidePythonFunc(function);
    coordinate(function, "px", px);
    coordinate(function, "pz", pz);
    const double yaw = facing(function, ox, oz).value_or(0);
    if (!name.empty())
        uniqueName(function, name, {});
    const auto path = findFile(function, "sofile", file, {soPath_, options_.scriptFolder});
    auto definition = loadDefinition(path);
    name = uniqueName(function, std::move(name), path.stem().string());
    const auto instance = scene_->place(std::move(definition), name, {px, currentY_, pz}, yaw);
    return add(false, instance, std::move(name));
}

// An interaction asked for by an actor, or by none (the object alone).
std::uint32_t AgWorld::ask(std::string_view function, int so, std::optional<int> vh, std::string_view name, int index)
{
    outsidePythonFunc(function);
    const auto& object = smartObject(function, "so", so);
    std::optional<std::uint32_t> user;
    if (vh) {
        if (*vh == -1 && function == "sointeract")
            refuse(function, "vh -1 is not a virtual human (soexec asks for an interaction of the object alone)");
        user = actorEntry(function, "vh", *vh).index;
    }
    const auto& instance = scene_->instance(object.index);
    const auto& definition = instance.definition();
    const auto interactions = interactionsOf(definition);
    std::string behavior;
    if (index >= 0) {
        if (static_cast<std::size_t>(index) >= interactions.size())
            refuse(function, "bhindex " + std::to_string(index) + " is out of range: '" + instance.name() + "' has " +
                                 std::to_string(interactions.size()) + " interactions (" +
                                 listed(definition, interactions) + ")");
        behavior = definition.behaviors()[interactions[static_cast<std::size_t>(index)]].name;
    } else if (!name.empty()) {
        const auto found = definition.behavior(name);
        if (!found || definition.behaviors()[*found].type != BehaviorType::UserSelectable)
            refuse(function, "bhname '" + std::string(name) + "' is not an interaction of '" + instance.name() + "'" +
                                 (found ? " (it is a private or object control behavior)" : "") +
                                 "; it offers: " + listed(definition, interactions));
        behavior = name;
    } else {
        const auto available = scene_->interactions(object.index);
        if (available.empty())
            refuse(function, "'" + instance.name() + "' has no interaction available now (it offers: " +
                                 listed(definition, interactions) + ")");
        behavior = available.front();
    }
    std::string error;
    const auto request = scene_->request(object.index, behavior, user, error);
    if (!request)
        refuse(function, error);
    opened(*request);
    return *request;
}

std::uint32_t AgWorld::interact(int so, int vh, std::string_view name, int index)
{
    return ask("sointeract", so, vh, name, index);
}

std::uint32_t AgWorld::exec(int so, int index, std::string_view name)
{
    return ask("soexec", so, std::nullopt, name, index);
}

bool AgWorld::interacting(int so, int vh) const
{
    constexpr std::string_view function = "sointeracting";
    const auto instance = smartObject(function, "so", so).index;
    const std::uint32_t user = vh == -1 ? none : actorEntry(function, "vh", vh).index;
    const auto& open = user == none ? open_ : openOf(user);
    return std::any_of(open.begin(), open.end(), [&](std::uint32_t request) {
        const auto& state = scene_->requestState(request);
        return !state.ended_() && !state.walkTo && state.instance == instance &&
               (user == none || state.user.value_or(none) == user);
    });
}

bool AgWorld::hasOpenInteraction(std::uint32_t user) const
{
    const auto& open = openOf(user);
    return std::any_of(open.begin(), open.end(), [&](std::uint32_t request) {
        const auto& state = scene_->requestState(request);
        return !state.ended_() && !state.walkTo && state.user.value_or(none) == user;
    });
}

void AgWorld::wait(int so)
{
    constexpr std::string_view function = "sowait";
    outsidePythonFunc(function);
    smartObject(function, "so", so);
    for (std::int64_t frames = 0; interacting(so); ++frames) {
        if (frames >= options_.waitLimit)
            refuse(function, "'" + name(so) + "' still has interactions running after " + std::to_string(frames) +
                                 " frames; sowait gave up waiting",
                   AgError::Kind::Runtime);
        if (options_.poll && frames % 25 == 24)
            options_.poll();
        step();
    }
}

int AgWorld::interactionCount(int so) const
{
    const auto& object = smartObject("sonumbhs", "so", so);
    return static_cast<int>(interactionsOf(scene_->instance(object.index).definition()).size());
}

const std::string& AgWorld::interactionName(int so, int index) const
{
    const auto& object = smartObject("sobhname", "so", so);
    const auto& definition = scene_->instance(object.index).definition();
    const auto interactions = interactionsOf(definition);
    if (index < 0 || static_cast<std::size_t>(index) >= interactions.size())
        refuse("sobhname", "bhid " + std::to_string(index) + " is out of range: '" + name(so) + "' has " +
                               std::to_string(interactions.size()) + " interactions");
    return definition.model().behaviors[interactions[static_cast<std::size_t>(index)]].name;
}

int AgWorld::variableCount(int so) const
{
    const auto& object = smartObject("sonumvars", "so", so);
    return static_cast<int>(scene_->instance(object.index).variables.size());
}

const std::string& AgWorld::variableName(int so, int index) const
{
    const auto& object = smartObject("sovarname", "so", so);
    const auto& variables = scene_->instance(object.index).definition().model().variables;
    if (index < 0 || static_cast<std::size_t>(index) >= variables.size())
        refuse("sovarname", "varid " + std::to_string(index) + " is out of range: '" + name(so) + "' has " +
                                std::to_string(variables.size()) + " variables");
    return variables[static_cast<std::size_t>(index)].name;
}

double AgWorld::variable(int so, int index, std::string_view variableName) const
{
    constexpr std::string_view function = "sogetvar";
    const auto& object = smartObject(function, "so", so);
    const auto& instance = scene_->instance(object.index);
    if (index >= 0) {
        if (static_cast<std::size_t>(index) >= instance.variables.size())
            refuse(function, "varid " + std::to_string(index) + " is out of range: '" + instance.name() + "' has " +
                                 std::to_string(instance.variables.size()) + " variables");
        return instance.variables[static_cast<std::size_t>(index)];
    }
    if (variableName.empty())
        refuse(function, "varname must name a variable when varid is negative");
    const auto found = instance.definition().names().find(FeatureKind::Variable, variableName);
    if (!found) {
        std::string known;
        for (const auto& v : instance.definition().model().variables)
            known += (known.empty() ? "" : ", ") + v.name;
        refuse(function, "varname '" + std::string(variableName) + "' is not a variable of '" + instance.name() +
                             "'; it has " + (known.empty() ? std::string("none") : known));
    }
    return instance.variables[*found];
}

std::vector<std::string_view> AgWorld::availableInteractions(int so) const
{
    return scene_->interactions(smartObject("availableInteractions", "so", so).index);
}

}  // namespace somod::runtime
