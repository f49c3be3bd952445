#pragma once

// The push action of thesis 5.4: a gesture's hand reaches its target along the straight line
// with a slerped orientation (35 frames per metre of hand travel, at least 5; 5.4.3), then
// follows the target while the part moves. The IK set-up is the constraint distribution of
// 5.4.2: the hand at high priority over the spine, clavicle and arm (appendix 10.5.2), VT5
// kept in place and VC8 vertical at low priority (the column may twist); when the target is
// below the resting hand, knee flexion: the hips, knees and ankles join, both feet are held
// where they stand (highest priority) and the pelvis may move down. A look task turns the
// neck and head towards a point. Whether a part rides with the hand (take, put) is the
// runtime's business: the actor reports hand() to the scene (docs/runtime.md).

#include <array>
#include <optional>

#include <Eigen/Geometry>

#include "somod/runtime/actor/ik.h"
#include "somod/runtime/actor/lookaction.h"
#include "somod/runtime/actor/skeleton.h"

namespace somod::runtime::actor {

struct PushOptions {
    double framesPerMetre = 35;
    int minimumFrames = 5;
    double maxRootDrop = 600;        // mm the pelvis may move down in knee flexion
    double kneeShare = 0.6;          // of the target's depth below the resting hand, taken by the knees
    bool followOrientation = true;   // the hand turns with a turning part (the thesis keeps it)
    double lookDegreesPerFrame = 12; // how fast the head turns towards what the hand works on
    IkOptions ik;
};

enum class PushPhase : std::uint8_t { Idle, Reaching, Following };

struct ReachError {
    double millimetres = 0;
    double degrees = 0;
};

class PushAction {
public:
    PushAction(const Skeleton& skeleton, const HumanoidRoles& roles, PushOptions options = {});

    // Starts a gesture with `hand` (0 left, 1 right) from `pose` (standing: the pose's root is
    // where the feet are planted) towards `target`, the hand frame's world transform
    // (HumanoidRoles::hand). Decides the knee flexion and the reaching frames.
    void start(const Pose& pose, int hand, const Eigen::Isometry3d& target);
    // One frame. `target` is the gesture's target now (it moves with its part while
    // following). Returns true on the frame the reaching phase ends (reachError() is then
    // set); the action then follows until stop().
    bool step(Pose& pose, const Eigen::Isometry3d& target);
    void stop() { phase_ = PushPhase::Idle; }

    PushPhase phase() const { return phase_; }
    bool kneeFlexion() const { return kneeFlexion_; }
    int reachFrames() const { return frames_; }
    int frame() const { return frame_; }
    // How far the hand was from the target when the reaching phase ended.
    const ReachError& reachError() const { return reachError_; }
    // The hand frame's world transform after the last step (or start).
    const Eigen::Isometry3d& hand() const { return hand_; }
    const IkResult& lastSolve() const { return lastSolve_; }
    // The resting hand's height (mm, world) under which knee flexion engages, for `pose`.
    double restingHandHeight(const Pose& pose, int hand) const;

    // Look: the head and neck turn towards `point` (world) after each step; nullopt stops.
    void look(std::optional<Eigen::Vector3d> point) { look_.look(point); }

private:
    void bendKnees(Pose& pose) const;
    double legReach(const Pose& pose);
    Eigen::Isometry3d handNow(const Pose& pose);

    const Skeleton* skeleton_;
    HumanoidRoles roles_;
    PushOptions options_;
    IkSolver solver_;                     // the hand and the column
    std::array<IkSolver, 2> legSolvers_;  // each foot held in knee flexion
    LookAction look_;
    PushPhase phase_ = PushPhase::Idle;
    bool kneeFlexion_ = false;
    int handSide_ = 1;
    int frames_ = 0;
    int frame_ = 0;
    int handTask_ = 0;
    int rootTask_ = 0;
    double drop_ = 0;
    Eigen::Vector3d pelvisStanding_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d p0_, p1_;
    Eigen::Quaterniond q0_, q1_;
    Eigen::Isometry3d desired_ = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d lastTarget_ = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d hand_ = Eigen::Isometry3d::Identity();
    ReachError reachError_;
    IkResult lastSolve_;
    std::vector<Eigen::Isometry3d> world_;
    Eigen::VectorXd previous_;  // the angles one frame back
};

}  // namespace somod::runtime::actor
