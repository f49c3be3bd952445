#pragma once

#include <string_view>

namespace somod::json::keys {

// The keys of each record of format version 1, in the canonical order the writer uses. The
// reader lists them when it meets a key it does not know.

inline constexpr std::string_view topLevel[] = {
    "format", "version", "description", "parts", "actions", "commands", "positions",
    "gestures", "variables", "behaviors", "state_machines", "unknown_sections",
};
inline constexpr std::string_view description[] = {"name", "intent", "texts"};
inline constexpr std::string_view descriptionText[] = {"type", "text"};
inline constexpr std::string_view part[] = {"name", "file", "parent", "matrix", "mass", "center_of_mass"};
inline constexpr std::string_view action[] = {"name", "type", "matrix", "center", "axis", "angle"};
inline constexpr std::string_view matrixAction[] = {"name", "type", "matrix"};
inline constexpr std::string_view rotationAction[] = {"name", "type", "center", "axis", "angle"};
inline constexpr std::string_view command[] = {"name", "action", "part", "ini", "end", "inc"};
inline constexpr std::string_view position[] = {"name", "point", "direction"};
inline constexpr std::string_view gesture[] = {
    "name", "hand_shape", "algorithm", "part", "follow", "take", "put", "parameter", "hand_matrix", "modeled_for",
};
inline constexpr std::string_view variable[] = {"name", "value"};
inline constexpr std::string_view behavior[] = {"name", "plan"};
inline constexpr std::string_view stateMachine[] = {"name", "initial", "states", "transitions"};
inline constexpr std::string_view state[] = {"name", "x", "y", "entry"};
inline constexpr std::string_view transition[] = {"from", "to", "interaction"};
inline constexpr std::string_view unknownSection[] = {"name", "text"};

// The keys a record must have; the writer leaves the others out when they are empty.
namespace required {
inline constexpr std::string_view descriptionText[] = {"type", "text"};
inline constexpr std::string_view part[] = {"name", "file"};
inline constexpr std::string_view action[] = {"name", "type"};
inline constexpr std::string_view matrixAction[] = {"matrix"};
inline constexpr std::string_view rotationAction[] = {"center", "axis", "angle"};
inline constexpr std::string_view command[] = {"name", "action", "part", "ini", "end", "inc"};
inline constexpr std::string_view position[] = {"name", "point", "direction"};
inline constexpr std::string_view gesture[] = {
    "name", "hand_shape", "algorithm", "follow", "take", "put", "parameter", "hand_matrix", "modeled_for",
};
inline constexpr std::string_view variable[] = {"name", "value"};
inline constexpr std::string_view behavior[] = {"name"};
inline constexpr std::string_view stateMachine[] = {"name"};
inline constexpr std::string_view state[] = {"name", "x", "y"};
inline constexpr std::string_view transition[] = {"from", "to", "interaction"};
inline constexpr std::string_view unknownSection[] = {"name", "text"};
}  // namespace required

inline constexpr std::string_view formatTag = "somod";

}  // namespace somod::json::keys
