#pragma once

#include <vector>

#include "somod/common/smartobject.h"

namespace somod::editor {

// The feature type of each FeatureKind, and the list of it in an object, so that one
// template serves every kind of feature in the editor.
template <FeatureKind Kind>
struct FeatureTraits;

#define SOMOD_FEATURE(kind, Type, member)                                        \
    template <>                                                                \
    struct FeatureTraits<FeatureKind::kind> {                                  \
        using Feature = Type;                                                  \
        static std::vector<Type>& list(SmartObject& o) { return o.member; }     \
        static const std::vector<Type>& list(const SmartObject& o) { return o.member; } \
    };
SOMOD_FEATURE(Part, Part, parts)
SOMOD_FEATURE(Action, Action, actions)
SOMOD_FEATURE(Command, CommandLine, commands)
SOMOD_FEATURE(Position, Position, positions)
SOMOD_FEATURE(Gesture, Gesture, gestures)
SOMOD_FEATURE(Variable, Variable, variables)
SOMOD_FEATURE(Behavior, Behavior, behaviors)
SOMOD_FEATURE(StateMachine, StateMachine, stateMachines)
#undef SOMOD_FEATURE

template <FeatureKind Kind>
using FeatureType = typename FeatureTraits<Kind>::Feature;

template <FeatureKind Kind>
auto& featureList(SmartObject& object)
{
    return FeatureTraits<Kind>::list(object);
}

template <FeatureKind Kind>
const auto& featureList(const SmartObject& object)
{
    return FeatureTraits<Kind>::list(object);
}

// Calls `f` with the FeatureKind as a compile-time constant.
template <typename F>
decltype(auto) withKind(FeatureKind kind, F&& f)
{
    switch (kind) {
    case FeatureKind::Part: return f(std::integral_constant<FeatureKind, FeatureKind::Part>{});
    case FeatureKind::Action: return f(std::integral_constant<FeatureKind, FeatureKind::Action>{});
    case FeatureKind::Command: return f(std::integral_constant<FeatureKind, FeatureKind::Command>{});
    case FeatureKind::Position: return f(std::integral_constant<FeatureKind, FeatureKind::Position>{});
    case FeatureKind::Gesture: return f(std::integral_constant<FeatureKind, FeatureKind::Gesture>{});
    case FeatureKind::Variable: return f(std::integral_constant<FeatureKind, FeatureKind::Variable>{});
    case FeatureKind::Behavior: return f(std::integral_constant<FeatureKind, FeatureKind::Behavior>{});
    case FeatureKind::StateMachine: break;
    }
    return f(std::integral_constant<FeatureKind, FeatureKind::StateMachine>{});
}

inline constexpr FeatureKind allFeatureKinds[] = {
    FeatureKind::Part,     FeatureKind::Action,   FeatureKind::Command,  FeatureKind::Position,
    FeatureKind::Gesture,  FeatureKind::Variable, FeatureKind::Behavior, FeatureKind::StateMachine,
};

}  // namespace somod::editor
