#include <cmath>
#include <filesystem>
#include <map>
#include <unordered_map>

#include "context.h"
#include "somod/common/numbers.h"

namespace somod::validation {
namespace {

// Action algorithms the runtime knows until resources/actions/ describes them (thesis 4.4.3).
constexpr std::string_view knownAlgorithms[] = {"ActionDefault", "PartialSpine", "Reach", "Sit", "Keyframe"};

bool isAffine(const Matrix4& matrix)
{
    return matrix.at(0, 3) == 0 && matrix.at(1, 3) == 0 && matrix.at(2, 3) == 0 && matrix.at(3, 3) == 1;
}

void checkAffine(Context& context, const Matrix4& matrix, SourceLocation where, const Subject& about,
                 const std::string& what)
{
    if (!isAffine(matrix))
        context.warning(where, about, "the matrix of " + what +
                                          " is not a rigid placement: its last column should be 0 0 0 1");
}

// A part file must stay inside the object's folder: an object from elsewhere must not make
// somod read arbitrary files.
void checkPartFile(Context& context, const Part& part, const Subject& about)
{
    const std::string what = "part " + inQuotes(part.name);
    if (part.file.empty()) {
        context.error(part.location, about, what + " has no geometry file");
        return;
    }
    const std::filesystem::path file(part.file);
    if (file.is_absolute()) {
        context.error(part.fileLocation, about,
                      "the geometry file of " + what + " is an absolute path " + inQuotes(part.file) +
                          "; part files are relative to the object's folder");
        return;
    }
    const auto normal = file.lexically_normal();
    if (!normal.empty() && *normal.begin() == "..") {
        context.error(part.fileLocation, about, "the geometry file " + inQuotes(part.file) + " of " + what +
                                                    " lies outside the object's folder");
        return;
    }
    if (context.options.objectFolder.empty())
        return;
    std::error_code code;
    const auto folder = std::filesystem::weakly_canonical(context.options.objectFolder, code);
    const auto resolved = std::filesystem::weakly_canonical(context.options.objectFolder / normal, code);
    if (!code) {
        const auto relative = resolved.lexically_relative(folder);
        if (relative.empty() || *relative.begin() == "..") {
            context.error(part.fileLocation, about, "the geometry file " + inQuotes(part.file) + " of " + what +
                                                        " leads outside the object's folder through a link");
            return;
        }
    }
    if (!std::filesystem::is_regular_file(context.options.objectFolder / normal, code))
        context.warning(part.fileLocation, about, "the geometry file " + inQuotes(part.file) + " of " + what +
                                                      " does not exist; a placeholder box stands in for it");
}

// Parents form a forest: every parent exists and no chain of parents comes back to itself.
void checkHierarchy(Context& context)
{
    const auto& parts = context.object.parts;
    std::vector<std::int64_t> parentOf(parts.size(), -1);
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const auto& part = parts[i];
        if (part.parent.empty())
            continue;
        const auto parent = context.names.find(FeatureKind::Part, part.parent);
        if (!parent) {
            context.error(part.parentLocation.known() ? part.parentLocation : part.location,
                          subject(FeatureKind::Part, i),
                          "the parent of part " + inQuotes(part.name) + " names no part " + inQuotes(part.parent));
            continue;
        }
        parentOf[i] = *parent;
    }
    // Walk up from each part; a walk that meets itself has found a cycle.
    std::vector<std::size_t> walk(parts.size(), 0);
    for (std::size_t start = 0; start < parts.size(); ++start) {
        if (walk[start] != 0)
            continue;
        const std::size_t stamp = start + 1;
        auto node = static_cast<std::int64_t>(start);
        while (node >= 0 && walk[static_cast<std::size_t>(node)] == 0) {
            walk[static_cast<std::size_t>(node)] = stamp;
            node = parentOf[static_cast<std::size_t>(node)];
        }
        if (node < 0 || walk[static_cast<std::size_t>(node)] != stamp)
            continue;
        std::string cycle = inQuotes(parts[static_cast<std::size_t>(node)].name);
        for (auto n = parentOf[static_cast<std::size_t>(node)]; n != node; n = parentOf[static_cast<std::size_t>(n)])
            cycle += " -> " + inQuotes(parts[static_cast<std::size_t>(n)].name);
        cycle += " -> " + inQuotes(parts[static_cast<std::size_t>(node)].name);
        const auto& part = parts[static_cast<std::size_t>(node)];
        context.error(part.parentLocation.known() ? part.parentLocation : part.location,
                      subject(FeatureKind::Part, static_cast<std::size_t>(node)),
                      parentOf[static_cast<std::size_t>(node)] == node
                          ? "part " + inQuotes(part.name) + " is its own parent"
                          : "the parts " + cycle + " are each other's parents: the hierarchy has a cycle");
    }
}

}  // namespace

void checkParts(Context& context)
{
    const auto& parts = context.object.parts;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const auto& part = parts[i];
        const auto about = subject(FeatureKind::Part, i);
        checkPartFile(context, part, about);
        if (part.mass && *part.mass < 0)
            context.error(part.location, about, "the mass of part " + inQuotes(part.name) + " is negative");
        checkAffine(context, part.matrix, part.matrixLocation.known() ? part.matrixLocation : part.location, about,
                    "part " + inQuotes(part.name));
    }
    checkHierarchy(context);
}

void checkActions(Context& context)
{
    const auto& actions = context.object.actions;
    for (std::size_t i = 0; i < actions.size(); ++i) {
        const auto& action = actions[i];
        const auto about = subject(FeatureKind::Action, i);
        const std::string what = "action " + inQuotes(action.name);
        const auto where = action.dataLocation.known() ? action.dataLocation : action.location;
        if (action.type == ActionType::Rotation) {
            const auto& a = action.axis;
            if (a[0] == 0 && a[1] == 0 && a[2] == 0)
                context.error(where, about, "rotation " + what + " has an axis of zero length");
        } else {
            checkAffine(context, action.matrix, where, about, what);
        }
    }
}

void checkCommands(Context& context)
{
    // Which (action, part) pairs each command moves, to find a pair moved twice at once.
    std::map<std::tuple<std::string_view, std::string_view, std::string_view>, std::size_t> moved;
    const auto& commands = context.object.commands;
    for (std::size_t i = 0; i < commands.size(); ++i) {
        const auto& command = commands[i];
        const auto about = subject(FeatureKind::Command, i);
        const std::string what = "command " + inQuotes(command.name);
        if (!context.names.contains(FeatureKind::Action, command.action))
            context.error(command.actionLocation, about, what + " names no action " + inQuotes(command.action));
        if (!context.names.contains(FeatureKind::Part, command.part))
            context.error(command.partLocation, about, what + " names no part " + inQuotes(command.part));
        const auto [it, inserted] = moved.try_emplace({command.name, command.action, command.part}, i);
        if (!inserted) {
            Message message(what + " moves action " + inQuotes(command.action) + " of part " + inQuotes(command.part) +
                            " twice");
            const auto first = commands[it->second].location;
            if (first.known())
                message += " (also ";
            message.cite(subject(FeatureKind::Command, it->second), first.known() ? "on " + lineText(first) : "");
            if (first.known())
                message += ")";
            context.error(command.location, about, std::move(message));
        }
        const auto incWhere = command.incLocation.known() ? command.incLocation : command.location;
        if (command.ini == command.end) {
            context.warning(command.location, about, what + " does nothing: its ini equals its end");
        } else if (!(command.inc > 0)) {
            context.error(incWhere, about,
                          what + " can never reach its end: inc must be greater than 0 (it is the step per frame; "
                                 "ini and end give the direction), found " +
                              formatShortestNumber(command.inc));
        } else {
            const double frames = std::ceil(std::fabs(command.end - command.ini) / command.inc);
            if (frames > 100000)
                context.warning(incWhere, about, what + " takes " +
                                                     (frames < 1e18 ? std::to_string(static_cast<long long>(frames))
                                                                    : formatShortestNumber(frames)) +
                                                     " frames to reach its end, over an hour at 25 frames per second");
        }
    }
}

void checkGestures(Context& context)
{
    const auto& gestures = context.object.gestures;
    for (std::size_t i = 0; i < gestures.size(); ++i) {
        const auto& gesture = gestures[i];
        const auto about = subject(FeatureKind::Gesture, i);
        const std::string what = "gesture " + inQuotes(gesture.name);
        if (gesture.handShape.empty())
            context.error(gesture.location, about, what + " has no hand shape");
        if (!gesture.part.empty() && !context.names.contains(FeatureKind::Part, gesture.part))
            context.error(gesture.partLocation, about, what + " names no part " + inQuotes(gesture.part));
        if (gesture.part.empty() && (gesture.follow || gesture.take || gesture.put))
            context.error(gesture.location, about,
                          what + (gesture.follow ? " follows" : gesture.take ? " takes" : " puts") +
                              " a part but names none");
        if (gesture.take && gesture.put)
            context.warning(gesture.location, about, what + " both takes and puts its part");
        bool known = false;
        std::string list;
        for (const auto algorithm : knownAlgorithms) {
            known = known || algorithm == gesture.algorithm;
            list += (list.empty() ? "" : ", ") + std::string(algorithm);
        }
        if (!known)
            context.warning(gesture.algorithmLocation.known() ? gesture.algorithmLocation : gesture.location, about,
                            what + " uses the action algorithm " + inQuotes(gesture.algorithm) +
                                ", which somod does not know (known: " + list + ")");
        checkAffine(context, gesture.handMatrix, gesture.location, about, "the hand of " + what);
    }
}

void checkStateMachines(Context& context)
{
    const auto& machines = context.object.stateMachines;
    for (std::size_t i = 0; i < machines.size(); ++i) {
        const auto& machine = machines[i];
        const auto about = subject(FeatureKind::StateMachine, i);
        const std::string what = "state machine " + inQuotes(machine.name);
        std::unordered_map<std::string_view, std::uint32_t> states;
        for (const auto& state : machine.states) {
            if (!states.try_emplace(state.name, state.location.line).second)
                context.error(state.location, about, what + " has two states named " + inQuotes(state.name));
            if (!state.entryBehavior.empty()) {
                context.use(FeatureKind::Behavior, state.entryBehavior, false);
                if (!context.names.contains(FeatureKind::Behavior, state.entryBehavior))
                    context.error(state.location, about, "state " + inQuotes(state.name) + " of " + what +
                                                             " names no behavior " + inQuotes(state.entryBehavior));
            }
        }
        if (machine.initialState.empty() && !machine.states.empty())
            context.warning(machine.location, about, what + " has no initial state");
        else if (!machine.initialState.empty() && !states.contains(machine.initialState))
            context.error(machine.location, about, what + " starts in state " + inQuotes(machine.initialState) +
                                                       ", which it does not have");
        for (const auto& transition : machine.transitions) {
            for (const auto& end : {transition.from, transition.to})
                if (!states.contains(end))
                    context.error(transition.location, about,
                                  "a transition of " + what + " names no state " + inQuotes(end));
            context.use(FeatureKind::Behavior, transition.interaction, false);
            const auto behavior = context.names.find(FeatureKind::Behavior, transition.interaction);
            if (!behavior)
                context.error(transition.location, about,
                              "a transition of " + what + " names no behavior " + inQuotes(transition.interaction));
            else if (context.types[*behavior] != BehaviorType::UserSelectable)
                context.warning(transition.location, about,
                                "a transition of " + what + " is labelled by " + inQuotes(transition.interaction) +
                                    ", which users cannot select");
        }
    }
}

}  // namespace somod::validation
