#include "somod/runtime/reach.h"

#include <algorithm>
#include <cmath>

namespace somod::runtime {
namespace {

// The share of the arm's length an approach leaves between the shoulder and the target, so
// that the hand arrives with the arm not quite stretched.
constexpr double comfortableShare = 0.8;
// How near to the foot of a target that cannot be reached from anywhere an approach goes.
constexpr double nearestMm = 200;

// How far the knees lower the shoulder for a target at height `targetY`, standing at `floorY`.
double kneeFlexion(const ArmReach& arm, double floorY, double targetY)
{
    return std::clamp(floorY + arm.hangingHand - targetY, 0.0, arm.crouch);
}

}  // namespace

Vector shoulder(const ArmReach& arm, const Vector& position, double yaw, Hand hand, const Vector& target)
{
    const double side = hand == Hand::Right ? -1 : 1;  // facing +z with y up, the right is -x
    const double height = arm.shoulderHeight - kneeFlexion(arm, position.y(), target.y());
    return placement(position, yaw) * Vector(side * arm.shoulderSide, height, 0);
}

Vector handReach(const ArmReach& arm, const Vector& shoulder, const Vector& target)
{
    const Vector toTarget = target - shoulder;
    const double distance = toTarget.norm();
    return distance <= arm.length ? target : Vector(shoulder + toTarget * (arm.length / distance));
}

std::optional<Target> approach(const ArmReach& arm, const Vector& position, double yaw, Hand hand,
                               const Vector& target)
{
    const Vector from = shoulder(arm, position, yaw, hand, target);
    if ((target - from).norm() <= arm.length)
        return std::nullopt;
    const Vector across(target.x() - position.x(), 0, target.z() - position.z());
    const double away = across.norm();
    // Facing the target from `ahead` of its foot, the shoulder is `shoulderSide` beside the
    // line to it and `rise` below it (an approach stays on this level: the same height).
    const double rise = target.y() - from.y();
    const double reach = comfortableShare * arm.length;
    const double square = reach * reach - arm.shoulderSide * arm.shoulderSide - rise * rise;
    const double ahead = std::max(nearestMm, square > 0 ? std::sqrt(square) : 0.0);
    if (!(away > ahead + 1))
        return std::nullopt;
    const Vector direction = across / away;
    return Target{position + direction * (away - ahead), yawOf(direction, yaw), true};
}

std::optional<Target> approachFor(const SmartObjUser& user, const ArmReach& arm, const GestureTask& task,
                                  const World& world)
{
    if (user.attachment() || !reachesWithHand(world.gesture(task.instance, task.gesture).algorithm))
        return std::nullopt;
    return approach(arm, user.position(), user.yaw(), task.hand, world.gestureTarget(task).translation());
}

bool walkCloser(SmartObjUser& user, const ArmReach& arm, const GestureTask& task, World& world)
{
    const auto closer = approachFor(user, arm, task, world);
    if (!closer)
        return false;
    user.goTo(*closer, world);
    return user.busy();
}

bool reachesWithHand(std::string_view algorithm)
{
    return algorithm != "Sit" && algorithm != "Keyframe";
}

}  // namespace somod::runtime
