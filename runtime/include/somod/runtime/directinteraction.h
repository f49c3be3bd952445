#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "somod/runtime/scene.h"

namespace somod::runtime {

class DirectUser;

// A hand clue (thesis 7.3): where a behavior wants the hand, shown to a real person so that
// putting the virtual hand there triggers it.
struct HandClue {
    std::uint32_t instance = 0;
    std::uint32_t behavior = 0;
    GestureTask gesture;     // whose hand shape and frame the clue shows
    Affine frame;            // the gesture's hand frame now (world): it follows its part
    double distance = 0;     // from the user's hand (mm)
    bool current = false;    // the gesture of the behavior under way, not a behavior to start
};

struct DirectInteractionOptions {
    double visibilityMm = 800;  // clues farther than this from the hand are not shown
    double activationMm = 60;   // a shown clue this close to the hand triggers its behavior
};

// The interaction manager and smart object controller of thesis 7.3 (docs/semantics.md,
// "Direct interaction"), for one DirectUser of a Scene. While the user is not in a behavior,
// every available user-selectable behavior of every instance has a clue: the gesture its VrClue
// names, or else the one its first UserDoGest names; the clues within the visibility distance
// are shown, and the nearest one within the activation distance starts its behavior for the
// user. During the behavior only the clue of the gesture it waits for is shown (none while it
// does something else); the user's hand completes a gesture within the activation distance of
// it (the first one, the clue, at once). Availability is asked each frame, so clues come and go
// as the objects' state changes. After a behavior, no clue triggers until the hand has been out
// of the activation distance of every shown clue once.
class DirectInteraction {
public:
    DirectInteraction(Scene& scene, std::uint32_t user, DirectInteractionOptions options = {});

    // Once a frame, before Scene::step, after the hand moved (DirectUser::setHand): the clues
    // again, and the behavior triggered, if one is. Returns the request started.
    std::optional<std::uint32_t> update();
    const std::vector<HandClue>& clues() const { return clues_; }
    // The request of the behavior under way, if any.
    std::optional<std::uint32_t> running() const;
    DirectInteractionOptions& options() { return options_; }

    // The gesture a behavior's clue shows: its VrClue's, else its first UserDoGest's (with the
    // hand that instruction asks for); none when the plan has neither.
    static std::optional<GestureTask> clueOf(const Scene& scene, std::uint32_t instance, std::uint32_t behavior);

private:
    DirectUser& user() const;

    Scene& scene_;
    std::uint32_t user_;
    DirectInteractionOptions options_;
    std::vector<HandClue> clues_;
    std::optional<std::uint32_t> request_;
    bool armed_ = true;  // whether a clue may trigger: not until the hand has left them after a behavior
};

}  // namespace somod::runtime
