// Where a user goes to reach a gesture's target (reach.h): nowhere when the arm gets there from
// here, on the way to the target until four fifths of the arm are left, 200 mm short of the foot
// of a target too high for any place; the knees lower the shoulder for a low target.
#include <gtest/gtest.h>

#include <cmath>

#include "somod/runtime/reach.h"

namespace somod::runtime {
namespace {

const ArmReach arm;  // the defaults: shoulders 1400 mm up and 200 mm aside, 850 mm of reach

TEST(Reach, TheShoulderIsBesideAndAboveTheFeetAndLowersForALowTarget)
{
    // Facing +z, the right shoulder is at -x.
    EXPECT_TRUE(shoulder(arm, Vector::Zero(), 0, Hand::Right, Vector(0, 1200, 500)).isApprox(Vector(-200, 1400, 0)));
    EXPECT_TRUE(shoulder(arm, Vector::Zero(), 0, Hand::Left, Vector(0, 1200, 500)).isApprox(Vector(200, 1400, 0)));
    // 300 mm below the hanging hand: 300 mm lower; far below, at most `crouch` lower.
    EXPECT_NEAR(shoulder(arm, Vector::Zero(), 0, Hand::Right, Vector(0, 500, 500)).y(), 1100, 1e-9);
    EXPECT_NEAR(shoulder(arm, Vector::Zero(), 0, Hand::Right, Vector(0, -2000, 500)).y(), 900, 1e-9);
    // On a floor 5400 mm up (the lift's upper floor), from that floor.
    EXPECT_NEAR(shoulder(arm, Vector(0, 5400, 0), 0, Hand::Right, Vector(0, 6600, 500)).y(), 6800, 1e-9);
}

TEST(Reach, TheHandStopsAtArmsLength)
{
    const Vector from(0, 1400, 0);
    EXPECT_TRUE(handReach(arm, from, Vector(0, 1400, 600)).isApprox(Vector(0, 1400, 600)));
    EXPECT_TRUE(handReach(arm, from, Vector(0, 1400, 4000)).isApprox(Vector(0, 1400, 850)));
}

TEST(Reach, NoApproachWhenTheTargetIsWithinReach)
{
    EXPECT_FALSE(approach(arm, Vector::Zero(), 0, Hand::Right, Vector(-200, 1400, 840)));
    EXPECT_FALSE(approach(arm, Vector::Zero(), 0, Hand::Right, Vector(300, 1200, 400)));
}

TEST(Reach, AFarTargetIsApproachedUntilFourFifthsOfTheArmAreLeft)
{
    const Vector target(3000, 1200, 4000);
    const auto place = approach(arm, Vector::Zero(), 0, Hand::Right, target);
    ASSERT_TRUE(place);
    // On the straight line to the target, on the floor, facing it.
    EXPECT_NEAR(place->position.y(), 0, 1e-9);
    EXPECT_NEAR(place->position.x() * 4000, place->position.z() * 3000, 1e-6);
    EXPECT_TRUE(place->turn);
    EXPECT_NEAR(place->yaw, std::atan2(3000, 4000), 1e-12);
    const Vector from = shoulder(arm, place->position, place->yaw, Hand::Right, target);
    EXPECT_NEAR((target - from).norm(), 0.8 * arm.length, 1e-6);
    // From there, no further approach.
    EXPECT_FALSE(approach(arm, place->position, place->yaw, Hand::Right, target));
}

TEST(Reach, ATargetTooHighForAnyPlaceIsApproachedTo200MillimetresOfItsFoot)
{
    const Vector target(0, 2600, 3000);
    const auto place = approach(arm, Vector::Zero(), 0, Hand::Right, target);
    ASSERT_TRUE(place);
    EXPECT_TRUE(place->position.isApprox(Vector(0, 0, 2800)));
    // Still out of reach from there; and no nearer place is offered.
    const Vector from = shoulder(arm, place->position, place->yaw, Hand::Right, target);
    EXPECT_GT((target - from).norm(), arm.length);
    EXPECT_FALSE(approach(arm, place->position, place->yaw, Hand::Right, target));
}

TEST(Reach, OnlyGesturesOfTheHandReach)
{
    EXPECT_TRUE(reachesWithHand("ActionDefault"));
    EXPECT_TRUE(reachesWithHand("Reach"));
    EXPECT_FALSE(reachesWithHand("Sit"));
    EXPECT_FALSE(reachesWithHand("Keyframe"));
}

}  // namespace
}  // namespace somod::runtime
