#include "somod/runtime/directinteraction.h"

#include <algorithm>

#include "somod/runtime/directuser.h"

namespace somod::runtime {

DirectInteraction::DirectInteraction(Scene& scene, std::uint32_t user, DirectInteractionOptions options)
    : scene_(scene), user_(user), options_(options)
{
}

DirectUser& DirectInteraction::user() const
{
    return dynamic_cast<DirectUser&>(scene_.user(user_));
}

std::optional<GestureTask> DirectInteraction::clueOf(const Scene& scene, std::uint32_t instance, std::uint32_t behavior)
{
    const auto& definition = scene.instance(instance).definition();
    const auto& plan = definition.behaviors()[behavior].plan;
    const auto vrClue = std::find_if(plan.begin(), plan.end(), [](const auto& i) { return i.op == Op::VrClue; });
    const auto gesture = vrClue != plan.end() ? vrClue : std::find_if(plan.begin(), plan.end(), [](const auto& i) {
        return i.op == Op::UserDoGest;
    });
    if (gesture == plan.end())
        return std::nullopt;
    GestureTask task;
    task.instance = instance;
    task.gesture = definition.operand(gesture->args[0]).index;
    task.hand = definition.model().gestures[task.gesture].modeledFor;
    if (gesture->op == Op::UserDoGest && gesture->argc > 1)
        task.hand = definition.operand(gesture->args[1]).text == "LeftHand" ? Hand::Left : Hand::Right;
    return task;
}

std::optional<std::uint32_t> DirectInteraction::running() const
{
    if (request_ && !scene_.requestState(*request_).ended_())
        return request_;
    return std::nullopt;
}

std::optional<std::uint32_t> DirectInteraction::update()
{
    DirectUser& hand = user();
    hand.setTolerance(options_.activationMm);
    clues_.clear();
    const auto clueAt = [&](std::uint32_t instance, std::uint32_t behavior, const GestureTask& task, bool current) {
        HandClue clue;
        clue.instance = instance;
        clue.behavior = behavior;
        clue.gesture = task;
        clue.frame = scene_.gestureTarget(task);
        clue.distance = (clue.frame.translation() - hand.hand()).norm();
        clue.current = current;
        return clue;
    };
    if (const auto request = running()) {
        // Only the gesture the behavior waits for.
        if (const auto reaching = hand.reaching()) {
            const auto& state = scene_.requestState(*request);
            clues_.push_back(clueAt(state.instance, state.behavior, *reaching, true));
        }
        return std::nullopt;
    }
    request_.reset();
    for (std::uint32_t i = 0; i < scene_.instanceCount(); ++i) {
        const auto& instance = scene_.instance(i);
        const auto& definition = instance.definition();
        for (std::uint32_t b = 0; b < definition.behaviors().size(); ++b) {
            if (!definition.available(b, instance.variables))
                continue;
            if (const auto task = clueOf(scene_, i, b)) {
                auto clue = clueAt(i, b, *task, false);
                if (clue.distance <= options_.visibilityMm)
                    clues_.push_back(clue);
            }
        }
    }
    const auto nearest = std::min_element(clues_.begin(), clues_.end(),
                                          [](const auto& a, const auto& b) { return a.distance < b.distance; });
    const bool onAClue = nearest != clues_.end() && nearest->distance <= options_.activationMm;
    // After a behavior the hand must leave the clues first: a behavior whose clue is where the
    // last one left the hand (a switch's on and off) does not start by itself.
    if (!armed_) {
        armed_ = !onAClue;
        return std::nullopt;
    }
    if (!onAClue)
        return std::nullopt;
    std::string error;
    const auto& name = scene_.instance(nearest->instance).definition().behaviors()[nearest->behavior].name;
    request_ = scene_.request(nearest->instance, name, user_, error);
    armed_ = false;
    return request_;
}

}  // namespace somod::runtime
