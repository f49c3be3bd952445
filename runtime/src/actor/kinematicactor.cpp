#include "somod/runtime/kinematicactor.h"

#include <algorithm>
#include <cmath>

#include "somod/runtime/actor/walkpath.h"

namespace somod::runtime {

KinematicActor::KinematicActor(std::string name, const Vector& position, double yaw, KinematicActorOptions options)
    : SmartObjUser(std::move(name)), speed_(options.speed), yaw_(yaw), options_(options), position_(position)
{
}

void KinematicActor::setPose(const Vector& position, double yaw)
{
    position_ = position;
    yaw_ = yaw;
    positionPending_ = yawPending_ = false;
    uncheckedCount_ = 0;
}

// The newest unchecked frame whose tangent has a heading gives the heading; if none has, the
// one found before still does.
void KinematicActor::checkHeadings() const
{
    for (auto k = uncheckedCount_; k-- > 0;) {
        const Vector tangent = hermiteTangent(start_, startTangent_, end_, endTangent_, uncheckedU_[k]);
        if (hasYaw(tangent)) {
            yawTangent_ = tangent;
            yawPending_ = true;
            break;
        }
    }
    uncheckedCount_ = 0;
}

void KinematicActor::resolvePose() const
{
    if (positionPending_) {
        position_ = hermite(start_, startTangent_, end_, endTangent_, pathU_);
        positionPending_ = false;
    }
    if (uncheckedCount_ > 0)
        checkHeadings();
    if (yawPending_) {
        yaw_ = std::atan2(yawTangent_.x(), yawTangent_.z());  // yawOf, which has a yaw here
        yawPending_ = false;
    }
}

void KinematicActor::goTo(const Target& target, World&)
{
    resolvePose();
    following_ = false;
    approaching_ = false;
    targetPosition_ = target.position;
    targetYaw_ = target.yaw;
    targetTurn_ = target.turn;
    busy_ = true;
    const Vector travel = target.position - position_;
    if (travel.norm() < 1e-6) {
        arrive();
        return;
    }
    activity_ = turnBeforeWalking(travel, yaw_, pathYaw_) ? Activity::TurnToPath : Activity::Walking;
    if (activity_ == Activity::Walking)
        startWalking();
}

void KinematicActor::startWalking()
{
    resolvePose();
    start_ = position_;
    end_ = targetPosition_;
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
    total_ = arc_[samples];
    upper_ = 0;
    // A NaN would make every later sum NaN, the last one too.
    arcSorted_ = !std::isnan(total_);
}

void KinematicActor::prefetchUpdate() const
{
    switch (activity_) {
    case Activity::Idle: return;
    case Activity::Walking:
        __builtin_prefetch(&arc_[upper_ == 0 ? 0 : upper_ - 1]);
        __builtin_prefetch(&arc_[std::min<std::size_t>(upper_, samples)]);
        if (uncheckedCount_ == unchecked) {
            __builtin_prefetch(&start_);
            __builtin_prefetch(&endTangent_);
        }
        return;
    case Activity::TurnToPath:
    case Activity::TurnToTarget:
    case Activity::Reaching: __builtin_prefetch(&reachFrames_); return;
    }
}

// Moves `distance` further along the path, at constant speed by arc length.
void KinematicActor::walk(double distance)
{
    walked_ += distance;
    if (walked_ >= total_) {
        resolvePose();
        position_ = end_;
        yaw_ = yawOf(end_ - start_, yaw_);
        const Vector tangent = hermiteTangent(start_, startTangent_, end_, endTangent_, 1);
        yaw_ = yawOf(tangent, yaw_);
        arrive();
        return;
    }
    // upper_bound: the walk only goes on, so the search goes on from where it ended, as long
    // as everything before that is still not above (the arc lengths do not decrease).
    std::size_t upper = upper_;
    if (arcSorted_ && (upper == 0 || !(walked_ < arc_[upper - 1]))) [[likely]] {
        while (upper <= samples && !(walked_ < arc_[upper]))
            ++upper;
    } else {
        upper = static_cast<std::size_t>(std::upper_bound(arc_.begin(), arc_.end(), walked_) - arc_.begin());
    }
    upper_ = static_cast<std::uint32_t>(upper);
    const auto i = std::max<std::size_t>(1, upper);
    const double span = arc_[i] - arc_[i - 1];
    const double fraction = span > 0 ? (walked_ - arc_[i - 1]) / span : 0;
    const double u = (static_cast<double>(i - 1) + fraction) / samples;
    pathU_ = u;
    positionPending_ = true;
    if (uncheckedCount_ == unchecked)
        checkHeadings();
    uncheckedU_[uncheckedCount_++] = u;
}

// At the target: done, unless the position asks to face a direction the actor does not face yet.
void KinematicActor::arrive()
{
    if (targetTurn_ && wrapAngle(targetYaw_ - yaw_) != 0) {
        activity_ = Activity::TurnToTarget;
        return;
    }
    activity_ = Activity::Idle;
    busy_ = false;
}

// Out of reach, and free to walk, the actor first goes closer (reach.h).
void KinematicActor::doGesture(const GestureTask& task, World& world)
{
    resolvePose();
    following_ = false;
    gesture_ = task;
    approaching_ = walkCloser(*this, options_.arm, task, world);
    if (approaching_)
        return;
    startReaching(world);
}

// The reaching phase, from the hand's rest to as near the target as the arm gets.
void KinematicActor::startReaching(World& world)
{
    busy_ = true;
    activity_ = Activity::Reaching;
    const double travel = (reachedHand(world) - restingHand(gesture_.hand)).norm();
    reachFrames_ = std::max(5, static_cast<int>(std::ceil(travel * 35.0 / 1000.0)));
    reachFrame_ = 0;
}

// Where the gesture's hand gets now: on the target, or at arm's length towards it.
Vector KinematicActor::reachedHand(const World& world) const
{
    const Vector target = world.gestureTarget(gesture_).translation();
    if (!reachesWithHand(world.gesture(gesture_.instance, gesture_.gesture).algorithm))
        return target;
    return handReach(options_.arm, shoulder(options_.arm, position(), yaw(), gesture_.hand, target), target);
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
    case Activity::Walking: walk(speed_ * seconds); break;
    case Activity::TurnToTarget:
        if (!targetTurn_ || turnTowards(yaw_, targetYaw_, options_.turnRate * seconds)) {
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
            // The hand is as near the target as it gets; a part it takes keeps its place
            // before the actor.
            Affine hand = world.gestureTarget(gesture_);
            const Vector reached = reachedHand(world);
            const double error = (hand.translation() - reached).norm();
            hand.translation() = reached;
            const bool held = holding().has_value();
            world.reachEnded(*this, gesture_, hand, error, 0);
            if (holding() && !held)
                heldHand() = placement(position(), yaw()).inverse() * hand;
        }
        break;
    }
    if (approaching_ && activity_ == Activity::Idle) {
        approaching_ = false;
        startReaching(world);
    }
    // The hand lets go once the part it follows has stopped and a new instruction comes.
    ride(world);
    if (holding())
        world.handMoved(*this, placement(position(), yaw()) * heldHand());
}

Vector KinematicActor::restingHand(Hand hand) const
{
    resolvePose();
    const double side = hand == Hand::Right ? -1 : 1;  // facing +z with y up, the right is -x
    const Vector local(side * options_.arm.shoulderSide, options_.arm.hangingHand, 150);
    return placement(position_, yaw_) * local;
}

Vector KinematicActor::hand(Hand which, const World& world) const
{
    if ((activity_ == Activity::Reaching || following_) && which == gesture_.hand) {
        const Vector rest = restingHand(which);
        const Vector goal = reachedHand(world);
        if (following_)
            return goal;
        const double t = std::min(1.0, static_cast<double>(reachFrame_) / reachFrames_);
        return rest + (goal - rest) * t;
    }
    return restingHand(which);
}

}  // namespace somod::runtime
