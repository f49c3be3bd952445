#include "somod/runtime/kinematicactor.h"

#include <algorithm>
#include <cmath>

namespace somod::runtime {
namespace {

constexpr double pi = 3.14159265358979323846;

double wrapAngle(double angle)
{
    while (angle > pi)
        angle -= 2 * pi;
    while (angle < -pi)
        angle += 2 * pi;
    return angle;
}

Vector hermite(const Vector& p0, const Vector& m0, const Vector& p1, const Vector& m1, double u)
{
    const double u2 = u * u, u3 = u2 * u;
    return (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * m1;
}

Vector hermiteTangent(const Vector& p0, const Vector& m0, const Vector& p1, const Vector& m1, double u)
{
    const double u2 = u * u;
    return (6 * u2 - 6 * u) * p0 + (3 * u2 - 4 * u + 1) * m0 + (-6 * u2 + 6 * u) * p1 + (3 * u2 - 2 * u) * m1;
}

// Turns `yaw` towards `goal` by at most `step`; returns true when it got there.
bool turnTowards(double& yaw, double goal, double step)
{
    const double difference = wrapAngle(goal - yaw);
    if (std::fabs(difference) <= step) {
        yaw = goal;
        return true;
    }
    yaw = wrapAngle(yaw + std::copysign(step, difference));
    return false;
}

}  // namespace

KinematicActor::KinematicActor(std::string name, const Vector& position, double yaw, KinematicActorOptions options)
    : SmartObjUser(std::move(name)), options_(options), position_(position), yaw_(yaw)
{
}

void KinematicActor::setPose(const Vector& position, double yaw)
{
    position_ = position;
    yaw_ = yaw;
}

void KinematicActor::goTo(const Target& target, World&)
{
    following_ = false;
    target_ = target;
    busy_ = true;
    const Vector travel = target.position - position_;
    if (travel.norm() < 1e-6) {
        arrive();
        return;
    }
    // Far off the heading, turn first, so that the path does not swing behind the actor.
    pathYaw_ = yawOf(travel, yaw_);
    activity_ = std::fabs(wrapAngle(pathYaw_ - yaw_)) > pi / 3 ? Activity::TurnToPath : Activity::Walking;
    if (activity_ == Activity::Walking)
        startWalking();
}

void KinematicActor::startWalking()
{
    start_ = position_;
    end_ = target_.position;
    const double length = (end_ - start_).norm();
    const Vector heading(std::sin(yaw_), 0, std::cos(yaw_));
    startTangent_ = heading * length;
    endTangent_ = (end_ - start_).normalized() * length;
    arc_[0] = 0;
    Vector previous = start_;
    for (std::size_t i = 1; i <= samples; ++i) {
        const Vector point = hermite(start_, startTangent_, end_, endTangent_, static_cast<double>(i) / samples);
        arc_[i] = arc_[i - 1] + (point - previous).norm();
        previous = point;
    }
    walked_ = 0;
}

// Moves `distance` further along the path, at constant speed by arc length.
void KinematicActor::walk(double distance)
{
    walked_ += distance;
    const double total = arc_[samples];
    if (walked_ >= total) {
        position_ = end_;
        yaw_ = yawOf(end_ - start_, yaw_);
        const Vector tangent = hermiteTangent(start_, startTangent_, end_, endTangent_, 1);
        yaw_ = yawOf(tangent, yaw_);
        arrive();
        return;
    }
    const auto upper = std::upper_bound(arc_.begin(), arc_.end(), walked_);
    const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, upper - arc_.begin()));
    const double span = arc_[i] - arc_[i - 1];
    const double fraction = span > 0 ? (walked_ - arc_[i - 1]) / span : 0;
    const double u = (static_cast<double>(i - 1) + fraction) / samples;
    position_ = hermite(start_, startTangent_, end_, endTangent_, u);
    yaw_ = yawOf(hermiteTangent(start_, startTangent_, end_, endTangent_, u), yaw_);
}

// At the target: done, unless the position asks to face a direction the actor does not face yet.
void KinematicActor::arrive()
{
    if (target_.turn && wrapAngle(target_.yaw - yaw_) != 0) {
        activity_ = Activity::TurnToTarget;
        return;
    }
    activity_ = Activity::Idle;
    busy_ = false;
}

void KinematicActor::doGesture(const GestureTask& task, World& world)
{
    following_ = false;
    gesture_ = task;
    busy_ = true;
    activity_ = Activity::Reaching;
    const double travel = (world.gestureTarget(task).translation() - restingHand(task.hand)).norm();
    reachFrames_ = std::max(5, static_cast<int>(std::ceil(travel * 35.0 / 1000.0)));
    reachFrame_ = 0;
}

void KinematicActor::update(World& world, double seconds)
{
    switch (activity_) {
    case Activity::Idle: break;
    case Activity::TurnToPath:
        if (turnTowards(yaw_, pathYaw_, options_.turnRate * seconds)) {
            activity_ = Activity::Walking;
            startWalking();
        }
        break;
    case Activity::Walking: walk(options_.speed * seconds); break;
    case Activity::TurnToTarget:
        if (!target_.turn || turnTowards(yaw_, target_.yaw, options_.turnRate * seconds)) {
            activity_ = Activity::Idle;
            busy_ = false;
        }
        break;
    case Activity::Reaching:
        if (++reachFrame_ >= reachFrames_) {
            activity_ = Activity::Idle;
            busy_ = false;
            const Gesture& g = world.gesture(gesture_.instance, gesture_.gesture);
            following_ = g.follow && !g.part.empty();
            world.reachEnded(*this, gesture_, 0, 0);
        }
        break;
    }
    // The hand lets go once the part it follows has stopped and a new instruction comes.
    ride(world);
}

Vector KinematicActor::restingHand(Hand hand) const
{
    const double side = hand == Hand::Right ? -1 : 1;  // facing +z with y up, the right is -x
    const Vector local(side * 200, options_.shoulderHeight - 600, 150);
    return placement(position_, yaw_) * local;
}

Vector KinematicActor::hand(Hand which, const World& world) const
{
    if ((activity_ == Activity::Reaching || following_) && which == gesture_.hand) {
        const Vector rest = restingHand(which);
        const Vector goal = world.gestureTarget(gesture_).translation();
        if (following_)
            return goal;
        const double t = std::min(1.0, static_cast<double>(reachFrame_) / reachFrames_);
        return rest + (goal - rest) * t;
    }
    return restingHand(which);
}

}  // namespace somod::runtime
