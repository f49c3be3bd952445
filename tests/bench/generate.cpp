#include "generate.h"

#include <string>

#include "somod/common/numbers.h"

namespace somod::bench {
namespace {

std::string name(const char* prefix, std::size_t index)
{
    return std::string(prefix) + std::to_string(index);
}

Argument arg(std::string text)
{
    return {std::move(text), {}};
}

}  // namespace

SmartObject generateObject(std::size_t behaviors, std::size_t instructionsPerBehavior)
{
    SmartObject o;
    o.description.name = "generated_" + std::to_string(behaviors);
    o.description.intent = "A generated object for benchmarks.";
    const std::size_t parts = std::max<std::size_t>(1, behaviors / 10);
    const std::size_t fifth = std::max<std::size_t>(1, behaviors / 5);
    for (std::size_t i = 0; i < parts; ++i) {
        Part part{.name = name("part", i), .file = name("geometry/part", i) + ".iv"};
        if (i > 0)
            part.parent = name("part", (i - 1) / 2);
        part.matrix.at(3, 0) = static_cast<double>(i) * 10.5;
        o.parts.push_back(std::move(part));
        Action action{.name = name("action", i)};
        if (i % 2 == 0) {
            action.matrix.at(3, 2) = -826.997253 - static_cast<double>(i);
        } else {
            action.type = ActionType::Rotation;
            action.center = {1.5, 980.25, -0.001039};
            action.axis = {0, 1, 0};
            action.angle = 0.8;
        }
        o.actions.push_back(std::move(action));
        Gesture gesture{.name = name("gesture", i), .handShape = "DrawerPull", .algorithm = "ActionDefault",
                        .part = name("part", i), .follow = true, .parameter = 0.08};
        gesture.handMatrix.at(3, 0) = -500;
        gesture.handMatrix.at(3, 1) = 893.711975;
        o.gestures.push_back(std::move(gesture));
    }
    for (std::size_t i = 0; i < fifth; ++i) {
        o.commands.push_back({.name = name("cmd", i), .action = name("action", i % parts),
                              .part = name("part", (i * 7) % parts), .ini = 0, .end = 1, .inc = 0.05});
        o.positions.push_back({.name = name("pos", i / 2), .point = {static_cast<double>(i), 0, 750.5},
                               .direction = {-0.050367, -0.001221, -0.998730}});
        o.variables.push_back({.name = name("var", i), .value = static_cast<double>(i % 3)});
    }
    o.variables.push_back({.name = "one", .value = 1});
    const std::size_t positionNames = (fifth + 1) / 2;
    for (std::size_t b = 0; b < behaviors; ++b) {
        Behavior behavior{.name = name("behavior", b)};
        auto& plan = behavior.plan;
        const auto var = [&](std::size_t k) { return name("var", (b + k) % fifth); };
        plan.push_back({.name = b % 4 == 0 ? "Private" : "CheckVar",
                        .args = b % 4 == 0 ? std::vector<Argument>{} : std::vector{arg(var(0)), arg("one")}});
        for (std::size_t k = 1; plan.size() < instructionsPerBehavior; ++k) {
            switch (k % 9) {
            case 1: plan.push_back({.name = "UserGoTo", .args = {arg(name("pos", (b + k) % positionNames))}}); break;
            case 2:
                plan.push_back({.name = "UserDoGest", .args = {arg(name("gesture", (b + k) % parts)), arg("LeftHand")}});
                break;
            case 3: plan.push_back({.name = "SetVar", .args = {arg(var(k)), arg("one")}}); break;
            case 4: plan.push_back({.name = "If", .args = {arg(var(k)), arg("one")}}); break;
            case 5: plan.push_back({.name = "DoCmd", .args = {arg(name("cmd", (b + k) % fifth))}}); break;
            case 6: plan.push_back({.name = "Else"}); break;
            case 7:
                plan.push_back({.name = "IncVar", .args = {arg(var(k)), arg(formatLegacyNumber(-1.0))}});
                plan.push_back({.name = "EndIf"});
                break;
            case 8:
                // Calls go to earlier behaviors only, so there is no cycle.
                plan.push_back({.name = b > 0 ? "DoBh" : "Pause",
                                .args = b > 0 ? std::vector{arg(name("behavior", (b * 31 + k) % b))} : std::vector<Argument>{}});
                break;
            default: plan.push_back({.name = "Pause"}); break;
            }
        }
        // Close an If that the cut at instructionsPerBehavior left open.
        int depth = 0;
        for (const auto& instruction : plan)
            depth += instruction.name == "If" ? 1 : instruction.name == "EndIf" ? -1 : 0;
        for (; depth > 0; --depth)
            plan.push_back({.name = "EndIf"});
        o.behaviors.push_back(std::move(behavior));
    }
    return o;
}

}  // namespace somod::bench
