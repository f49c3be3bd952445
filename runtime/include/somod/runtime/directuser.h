#pragma once

#include <optional>

#include "somod/runtime/user.h"

namespace somod::runtime {

// A real person interacting directly (thesis chapter 7), driven by a tracked hand: the plan
// cannot move a person, so UserGoTo completes at once (it tells where to stand), and a
// gesture completes when the hand comes within `tolerance` of the gesture's target. The hand
// clues of chapter 7 are DirectInteraction's (directinteraction.h).
class DirectUser final : public SmartObjUser {
public:
    DirectUser(std::string name, const Vector& position, double yaw, double tolerance = 50);

    Vector position() const override { return position_; }
    double yaw() const override { return yaw_; }
    void goTo(const Target& target, World& world) override;
    void doGesture(const GestureTask& task, World& world) override;
    void update(World& world, double seconds) override;

    // Where the tracked hand is (world, mm); set by the application every frame.
    void setHand(const Vector& hand) { hand_ = hand; }
    void setBody(const Vector& position, double yaw) { setPose(position, yaw); }
    const Vector& hand() const { return hand_; }
    // How close the hand must come to a gesture's target to complete it (mm).
    void setTolerance(double mm) { tolerance_ = mm; }
    double tolerance() const { return tolerance_; }
    // The gesture the user is asked to reach now, if any (its hand clue is the one shown).
    std::optional<GestureTask> reaching() const
    {
        return reaching_ ? std::optional<GestureTask>(gesture_) : std::nullopt;
    }

private:
    void setPose(const Vector& position, double yaw) override;

    Vector position_;
    double yaw_;
    double tolerance_;
    Vector hand_ = Vector::Zero();
    GestureTask gesture_;
    bool reaching_ = false;
    Eigen::Matrix3d handTurn_ = Eigen::Matrix3d::Identity();  // the hand's turn when its last reach ended
};

}  // namespace somod::runtime
