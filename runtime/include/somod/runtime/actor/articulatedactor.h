#pragma once

// The articulated test actor (issue 4, docs/actor.md): the user of smart objects that `sotool
// play --actor articulated` puts in a scene. It goes where the kinematic actor goes and when
// (the same path, speed and turns: walkpath.h), with its skeleton walking the BVH cycle in step
// with the distance covered; a gesture is the push action (pushaction.h) with the look and
// hand actions beside it, and the reach_end it reports carries the hand's remaining error. A
// target out of reach (reach.h) makes it walk closer first, unless it is attached to a part.

#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "somod/runtime/actor/bvhskeleton.h"
#include "somod/runtime/actor/ik.h"
#include "somod/runtime/actor/keyframe.h"
#include "somod/runtime/actor/lookaction.h"
#include "somod/runtime/actor/pushaction.h"
#include "somod/runtime/actor/resources.h"
#include "somod/runtime/actor/sitaction.h"
#include "somod/runtime/actor/walkcycle.h"
#include "somod/runtime/actor/walkpath.h"
#include "somod/runtime/reach.h"
#include "somod/runtime/user.h"

namespace somod::runtime {

// What every articulated actor of a scene shares, loaded once: the body, its walk cycle and
// the resources (hand shapes, action algorithms).
struct ActorKit {
    std::shared_ptr<const actor::ActorModel> model;
    actor::WalkCycle cycle;
    actor::ActorResources resources;
    // The clips a Keyframe gesture can play, by name (the .bvh files of actors/ recorded on
    // the actor's skeleton, the walk among them).
    std::map<std::string, actor::KeyframeMotion, std::less<>> keyframes;
    const actor::KeyframeMotion* keyframe(std::string_view name) const
    {
        const auto it = keyframes.find(name);
        return it == keyframes.end() ? nullptr : &it->second;
    }

    // resources/actors/walkfwd.mapping.json, the other clips of actors/, and the hands/ and
    // actions/ folders of `folder`.
    static std::shared_ptr<const ActorKit> load(const std::filesystem::path& folder, std::vector<Diagnostic>& diagnostics);
    // A BVH file recorded on this body's skeleton, as a clip it plays (aglib's vhloadkf); nullopt,
    // with the reader's diagnostics or a warning saying why, when it is not one.
    std::optional<actor::KeyframeMotion> readKeyframe(const std::filesystem::path& file,
                                                      std::vector<Diagnostic>& diagnostics) const;
};

struct ArticulatedActorOptions {
    double speed = 1200;                      // mm per second, as the kinematic actor
    double turnRate = 3.14159265358979;       // radians per second, turning in place
    double blendSeconds = 0.3;                // from one posture source to the next
    double standUpSeconds = 1.0;              // from a seat to standing (or walking)
    // Where to stand to reach a gesture's target (the same as the kinematic actor's, so that
    // both go to the same places); the push action then reaches as far as the body does.
    ArmReach arm;
};

class ArticulatedActor final : public SmartObjUser {
public:
    ArticulatedActor(std::string name, const Vector& position, double yaw, std::shared_ptr<const ActorKit> kit,
                     ArticulatedActorOptions options = {});

    Vector position() const override { return position_; }
    double yaw() const override { return yaw_; }
    void goTo(const Target& target, World& world) override;
    void doGesture(const GestureTask& task, World& world) override;
    void update(World& world, double seconds) override;

    // The skeleton's posture now (world), and the gestures' hand frame of a side (0 left).
    const actor::Pose& pose() const { return pose_; }
    const actor::Skeleton& skeleton() const { return kit_->model->body.skeleton; }
    const ActorKit& kit() const { return *kit_; }
    Eigen::Isometry3d handFrame(int side) const;
    bool following() const { return following_; }
    bool walking() const { return activity_ == Activity::Walking; }
    // Whether the posture is still going over from the last source (standing, walking, a gesture).
    bool blending() const { return blend_ > 0; }
    // The distance walked since the actor was made (the walk cycle's clock).
    double distanceWalked() const { return distance_; }
    const actor::PushAction& push() const { return push_; }
    // Sitting (a gesture performed by the Sit algorithm): going down, or seated until the
    // actor is sent somewhere, when it stands up on its way.
    bool sitting() const { return sitting_ || seated_; }
    const actor::SitAction& sit() const { return sit_; }
    // Playing a Keyframe gesture's clip (and holding its last frame until the next instruction).
    bool playingKeyframe() const { return keyframe_ != nullptr; }
    double keyframeTime() const { return keyTime_; }

    // What a script asks of the actor beside its interactions (aglib, docs/aglib.md):
    // Walking and turning speeds (mm and radians per second), from the next frame on.
    double speed() const { return options_.speed; }
    double turnRate() const { return options_.turnRate; }
    void setSpeed(double mmPerSecond) { options_.speed = mmPerSecond; }
    void setTurnRate(double radiansPerSecond) { options_.turnRate = radiansPerSecond; }
    // Whether a gesture's head turns to what the hand works on (on by default).
    void useLook(bool on) { useLook_ = on; }
    // Looks at a point (world) while it stands, walks or plays a clip, until nullopt; a gesture
    // looks at its own target instead, unless useLook(false).
    void lookAt(std::optional<Eigen::Vector3d> point);
    const std::optional<Eigen::Vector3d>& lookingAt() const { return look_.point(); }
    // Plays a clip in place, apart from any plan (the clip must outlive the playing); a walk or a
    // gesture ends it, as does its end, after which the actor stands again.
    void play(const actor::KeyframeMotion& clip);
    const actor::KeyframeMotion* playing() const { return freePlay_ ? keyframe_ : nullptr; }
    void stopPlaying();

private:
    enum class Activity : std::uint8_t { Idle, TurnToPath, Walking, TurnToTarget, Reaching };
    static constexpr std::size_t samples = 24;

    void setPose(const Vector& position, double yaw) override;
    void startWalking();
    void walk(double distance);
    void arrive();
    void startGesture(World& world);
    void stopGesture();
    void standUp();
    void endReach(World& world, const Eigen::Isometry3d& frame, const actor::ReachError& error);
    // The posture this frame from what the actor does, blended from the last source's.
    void pose(World& world, double seconds);
    void startBlend();

    std::shared_ptr<const ActorKit> kit_;
    ArticulatedActorOptions options_;
    Vector position_;
    double yaw_;
    Activity activity_ = Activity::Idle;
    Target target_;
    WalkPath<samples> path_;
    double walked_ = 0;
    std::size_t upper_ = 0;
    double pathYaw_ = 0;
    double distance_ = 0;
    // The gesture.
    actor::PushAction push_;
    GestureTask gesture_;
    bool gesturing_ = false;   // the push action drives the arm (reaching or holding)
    bool following_ = false;
    bool reached_ = false;
    bool approaching_ = false;  // walking closer to reach gesture_
    int handSide_ = 1;
    const actor::HandShape* shape_ = nullptr;
    Eigen::VectorXd fingersFrom_;
    // A keyframe clip, its time and speed.
    const actor::KeyframeMotion* keyframe_ = nullptr;
    double keyTime_ = 0;
    double keySpeed_ = 1;
    bool keyDone_ = false;
    bool freePlay_ = false;  // played by play(), not by a gesture
    void stopKeyframe();
    // Sitting.
    actor::SitAction sit_;
    bool sitting_ = false;  // going down
    bool seated_ = false;
    double secondsPerFrame_ = 0.04;
    // Walking: the toe of a foot that is down stays where it went down (leg IK), also on a
    // curve, where the body turns over it.
    void plantFeet();
    std::array<actor::IkSolver, 2> legs_;
    std::array<std::optional<Eigen::Vector3d>, 2> planted_;
    // The posture, and the one blended from (relative to the placement).
    actor::Pose pose_;
    Eigen::Isometry3d blendRoot_ = Eigen::Isometry3d::Identity();
    Eigen::VectorXd blendAngles_;
    double blend_ = 0;  // the weight of the blended-from posture, down to 0
    double blendSeconds_ = 0.3;  // how long the current blend takes
    // The look a script asked for, and where the head was turned to in the last frame it looked.
    actor::LookAction look_;
    std::optional<Eigen::Vector3d> gaze_;
    bool useLook_ = true;
    void applyLook();
};

}  // namespace somod::runtime
