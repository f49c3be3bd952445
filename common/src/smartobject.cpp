#include "somod/common/smartobject.h"

#include "somod/common/catalog.h"

namespace somod {

BehaviorType behaviorType(const Behavior& behavior)
{
    // ObjectControl wins over Private; the validator reports a plan that holds both.
    const auto& catalog = Catalog::instance();
    const auto objectControl = catalog.spec(Op::ObjectControl).name;
    const auto privateMarker = catalog.spec(Op::Private).name;
    BehaviorType type = BehaviorType::UserSelectable;
    for (const auto& instruction : behavior.plan) {
        if (instruction.name == objectControl)
            return BehaviorType::ObjectControl;
        if (instruction.name == privateMarker)
            type = BehaviorType::Private;
    }
    return type;
}

std::string_view toString(BehaviorType type)
{
    switch (type) {
    case BehaviorType::UserSelectable: return "user selectable";
    case BehaviorType::Private: return "private";
    case BehaviorType::ObjectControl: return "object control";
    }
    return "?";
}

std::string_view toString(FeatureKind kind)
{
    switch (kind) {
    case FeatureKind::Part: return "part";
    case FeatureKind::Action: return "action";
    case FeatureKind::Command: return "command";
    case FeatureKind::Position: return "position";
    case FeatureKind::Gesture: return "gesture";
    case FeatureKind::Variable: return "variable";
    case FeatureKind::Behavior: return "behavior";
    case FeatureKind::StateMachine: return "state machine";
    }
    return "?";
}

std::string_view toString(Hand hand)
{
    return hand == Hand::Left ? "left" : "right";
}

}  // namespace somod
