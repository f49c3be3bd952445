#include "somod/runtime/directuser.h"

#include <Eigen/Geometry>

namespace somod::runtime {

DirectUser::DirectUser(std::string name, const Vector& position, double yaw, double tolerance)
    : SmartObjUser(std::move(name)), position_(position), yaw_(yaw), tolerance_(tolerance)
{
}

void DirectUser::setPose(const Vector& position, double yaw)
{
    position_ = position;
    yaw_ = yaw;
}

void DirectUser::goTo(const Target&, World&)
{
    busy_ = false;
}

void DirectUser::doGesture(const GestureTask& task, World&)
{
    gesture_ = task;
    reaching_ = true;
    busy_ = true;
}

void DirectUser::update(World& world, double)
{
    if (reaching_) {
        const Vector target = world.gestureTarget(gesture_).translation();
        const double error = (hand_ - target).norm();
        if (error <= tolerance_) {
            reaching_ = false;
            busy_ = false;
            // The hand has a position only: it takes the target's orientation.
            Affine hand = world.gestureTarget(gesture_);
            hand.translation() = hand_;
            handTurn_ = hand.linear();
            world.reachEnded(*this, gesture_, hand, error, 0);
        }
    }
    ride(world);
    if (holding()) {
        Affine hand = Affine::Identity();
        hand.linear() = handTurn_;
        hand.translation() = hand_;
        world.handMoved(*this, hand);
    }
}

}  // namespace somod::runtime
