#pragma once

#include <array>

#include "somod/runtime/user.h"

namespace somod::runtime {

struct KinematicActorOptions {
    double speed = 1200;              // mm per second
    double turnRate = 3.14159265358979;  // radians per second, turning in place
    double shoulderHeight = 1400;     // where the hands rest from, mm above the feet
};

// The simple actor: walks at a constant speed along a smooth path (a cubic curve leaving in
// its heading) and turns in place to face where a position says; a gesture takes the
// reaching time of thesis 5.4.3 (35 frames per metre of hand travel, at least 5), then the
// hand follows its part while the part moves. It has no skeleton, so its hand reaches
// exactly (reach errors are 0).
class KinematicActor final : public SmartObjUser {
public:
    KinematicActor(std::string name, const Vector& position, double yaw, KinematicActorOptions options = {});

    Vector position() const override { return position_; }
    double yaw() const override { return yaw_; }
    void goTo(const Target& target, World& world) override;
    void doGesture(const GestureTask& task, World& world) override;
    void update(World& world, double seconds) override;

    // Where a hand is now (at rest beside the body, or on its gesture's target).
    Vector hand(Hand hand, const World& world) const;
    bool following() const { return following_; }

private:
    void setPose(const Vector& position, double yaw) override;
    void startWalking();
    void arrive();
    void walk(double distance);
    Vector restingHand(Hand hand) const;

    enum class Activity { Idle, TurnToPath, Walking, TurnToTarget, Reaching };
    static constexpr std::size_t samples = 24;

    KinematicActorOptions options_;
    Vector position_;
    double yaw_;
    Activity activity_ = Activity::Idle;
    Target target_;
    // The path: a cubic Hermite curve and its arc length at evenly spaced parameters.
    Vector start_ = Vector::Zero(), startTangent_ = Vector::Zero(), end_ = Vector::Zero(), endTangent_ = Vector::Zero();
    std::array<double, samples + 1> arc_{};
    double walked_ = 0;
    double pathYaw_ = 0;
    // The gesture.
    GestureTask gesture_;
    int reachFrames_ = 0;
    int reachFrame_ = 0;
    bool following_ = false;
};

}  // namespace somod::runtime
