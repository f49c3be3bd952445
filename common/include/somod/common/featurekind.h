#pragma once

#include <string_view>

namespace somod {

// The kinds of named things an instruction or feature may refer to.
enum class FeatureKind { Part, Action, Command, Position, Gesture, Variable, Behavior, StateMachine };
inline constexpr int featureKindCount = 8;
std::string_view toString(FeatureKind kind);  // "part", "action", ...

}  // namespace somod
