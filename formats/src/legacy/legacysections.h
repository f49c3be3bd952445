#pragma once

#include <optional>
#include <string_view>

#include "legacylexer.h"

namespace somod::legacy {

// The sections of a .so file. Description and StateMachine headers carry a second word
// (the text's type, the machine's name); the others stand alone on their line.
enum class Section {
    Info, Parts, Hierarchy, Matrices, Actions, Gestures, Positions, Commands, Variables,
    Behaviors, Intent, Description, StateMachine,
};

struct SectionName {
    Section section;
    std::string_view keyword;
    std::string_view endComment;  // what the writer puts after END
};

inline constexpr SectionName sectionNames[] = {
    {Section::Info, "INFO", "# of info"},
    {Section::Parts, "PARTS", "# of parts"},
    {Section::Hierarchy, "HIERARCHY", "# of hierarchy"},
    {Section::Matrices, "MATRICES", "# of matrices"},
    {Section::Actions, "ACTIONS", "# of actions"},
    {Section::Gestures, "GESTURES", "# of gestures"},
    {Section::Positions, "POSITIONS", "# OF POSITIONS"},
    {Section::Commands, "COMMANDS", "# of commands"},
    {Section::Variables, "VARIABLES", "# of variables"},
    {Section::Behaviors, "BEHAVIORS", "# END OF BEHAVIORS"},
    {Section::Intent, "INTENT", "# of intent"},
    {Section::Description, "DESCRIPTION", "# of description"},
    {Section::StateMachine, "STATEMACHINE", "# of state machine"},
};

inline constexpr std::string_view fileHeader = "SMART OBJECT DESCRIPTION";

// The section a line opens, when it is a well-formed section header.
std::optional<Section> sectionHeader(const Line& line);
std::string_view keyword(Section section);

}  // namespace somod::legacy
