#pragma once

#include <array>

#include "somod/runtime/reach.h"
#include "somod/runtime/user.h"

namespace somod::runtime {

struct KinematicActorOptions {
    double speed = 1200;              // mm per second
    double turnRate = 3.14159265358979;  // radians per second, turning in place
    ArmReach arm;                     // the shoulders, the arm's reach, where the hands hang
};

// The simple actor: walks at a constant speed along a smooth path (a cubic curve leaving in
// its heading) and turns in place to face where a position says; a gesture takes the
// reaching time of thesis 5.4.3 (35 frames per metre of hand travel, at least 5), then the
// hand follows its part while the part moves. It has no skeleton: its hand gets to the target
// when the target is within the arm's reach (reach.h) and stops at arm's length otherwise,
// the reach error being what is left. A target out of reach makes it walk closer first,
// unless it is attached to a part.
class KinematicActor final : public SmartObjUser {
public:
    KinematicActor(std::string name, const Vector& position, double yaw, KinematicActorOptions options = {});

    Vector position() const override
    {
        resolvePose();
        return position_;
    }
    double yaw() const override
    {
        resolvePose();
        return yaw_;
    }
    void goTo(const Target& target, World& world) override;
    void doGesture(const GestureTask& task, World& world) override;
    void update(World& world, double seconds) override;
    // Walking, the arc lengths the next look-up starts at (and the path, when the headings are
    // due a check); turning or reaching, the line with the turns and the reaching phase.
    void prefetchUpdate() const override;

    // Where a hand is now (at rest beside the body, or on its gesture's target).
    Vector hand(Hand hand, const World& world) const;
    bool following() const { return following_; }
    bool walking() const { return activity_ == Activity::Walking; }
    // How fast it walks (mm per second) and turns in place (radians per second), from the next
    // frame on (aglib's vhwalkspeed).
    double speed() const { return speed_; }
    double turnRate() const { return options_.turnRate; }
    void setSpeed(double mmPerSecond) { speed_ = options_.speed = mmPerSecond; }
    void setTurnRate(double radiansPerSecond) { options_.turnRate = radiansPerSecond; }

private:
    void setPose(const Vector& position, double yaw) override;
    void startWalking();
    void startReaching(World& world);
    void arrive();
    void walk(double distance);
    void resolvePose() const;
    void checkHeadings() const;
    Vector restingHand(Hand hand) const;
    Vector reachedHand(const World& world) const;

    enum class Activity : std::uint8_t { Idle, TurnToPath, Walking, TurnToTarget, Reaching };
    static constexpr std::size_t samples = 24;
    static constexpr std::size_t unchecked = 4;  // the walking line holds four

    // While walking, the point and the heading are worked out when read (resolvePose): the
    // point from the path parameter of the last frame; the heading from the tangent of the
    // last frame whose tangent has one (yawOf keeps the heading otherwise), looked for among
    // the parameters of the frames not checked yet. A frame computes neither, and both come
    // out as if every frame had.
    //
    // (Layout: update() reads the activity first, in the object's first cache line with the
    // base's flags and the arc look-up's place; walking reads the next line and the arc
    // lengths after it; turning and reaching, the line after those. prefetchUpdate() asks
    // for what the activity reads beyond the first line, from what that line says.)
    Activity activity_ = Activity::Idle;
    bool following_ = false;
    mutable bool positionPending_ = false;
    mutable bool yawPending_ = false;   // yawTangent_ gives the heading
    bool arcSorted_ = false;            // arc_ holds no NaN (so it does not decrease)
    mutable std::uint8_t uncheckedCount_ = 0;
    bool approaching_ = false;  // walking closer to reach gesture_
    int reachFrame_ = 0;   // the gesture's reaching phase
    std::uint32_t upper_ = 0;  // where the last look-up in arc_ ended
    // The path: a cubic Hermite curve and its arc length at evenly spaced parameters.
    double speed_;         // options_.speed
    double walked_ = 0;
    double total_ = 0;     // arc_[samples]
    double pathU_ = 0;     // the path parameter of the last frame
    mutable std::array<double, unchecked> uncheckedU_{};  // oldest first
    std::array<double, samples + 1> arc_{};
    int reachFrames_ = 0;
    bool targetTurn_ = false;
    mutable double yaw_;
    double targetYaw_ = 0;     // the target: where to face there, if targetTurn_
    double pathYaw_ = 0;
    KinematicActorOptions options_;
    mutable Vector yawTangent_ = Vector::Zero();
    mutable Vector position_;
    Vector start_ = Vector::Zero(), startTangent_ = Vector::Zero(), end_ = Vector::Zero(), endTangent_ = Vector::Zero();
    Vector targetPosition_ = Vector::Zero();
    GestureTask gesture_;
};

}  // namespace somod::runtime
