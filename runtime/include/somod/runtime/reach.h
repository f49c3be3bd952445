#pragma once

#include <optional>
#include <string_view>

#include "somod/runtime/user.h"
#include "somod/runtime/world.h"

namespace somod::runtime {

// How far a standing user reaches with a hand: what UserDoGest's "makes the smart object user
// come close enough if necessary" (thesis appendix 10.1) is measured with. Both actors plan
// where to stand with it; the kinematic actor's hand also stops at `length` from the shoulder.
// The defaults are the 1.75 m test actor's, near enough to plan with (its skeleton's shoulder
// is 1446 mm up and 159 mm out; leaning its column in it reaches about 900 mm ahead of it).
struct ArmReach {
    double shoulderHeight = 1400;  // mm above the feet, standing
    double shoulderSide = 200;     // mm from the body's middle to each shoulder
    double length = 850;           // how far the hand gets from the shoulder, the column leaning in
    double hangingHand = 800;      // the hanging hand's height; knee flexion starts below it (thesis 5.4.2)
    double crouch = 500;           // how far knee flexion lowers the shoulder at most
};

// Where the shoulder of `hand` is, for a user standing at `position` facing `yaw`, when it
// reaches towards `target`: the knees lower it by as much as the target is below the hanging
// hand, up to `crouch`.
Vector shoulder(const ArmReach& arm, const Vector& position, double yaw, Hand hand, const Vector& target);

// Where a hand at the end of the arm gets towards `target`: the target, or, beyond the arm,
// the point `length` from the shoulder on the straight line to it.
Vector handReach(const ArmReach& arm, const Vector& shoulder, const Vector& target);

// Where a user standing at `position` facing `yaw` goes before it reaches `target` with
// `hand`: nothing when the target is within reach from here, or when no place on this level is
// nearer to it than here (a target high above or far below); otherwise the place on the way to
// the target, on this level and facing it, from which the target is four fifths of the arm
// away (or 200 mm short of the target's foot, when even that is too far: the target is too
// high or too low to be reached from anywhere).
std::optional<Target> approach(const ArmReach& arm, const Vector& position, double yaw, Hand hand,
                               const Vector& target);

// Where `user` goes before it performs `task`: approach() for a gesture of the hand; nothing
// for the others, nor for a user attached to a part (it rides the part and does not walk).
std::optional<Target> approachFor(const SmartObjUser& user, const ArmReach& arm, const GestureTask& task,
                                  const World& world);

// Sends `user` to the place approachFor() gives, if any; true while it walks there.
bool walkCloser(SmartObjUser& user, const ArmReach& arm, const GestureTask& task, World& world);

// Whether a gesture puts a hand on its target, so that reach applies (Sit moves the pelvis,
// Keyframe plays a clip in place).
bool reachesWithHand(std::string_view algorithm);

}  // namespace somod::runtime
