#pragma once

// The sit action of thesis 5.5: the knee-flexion constraints of the push action (each foot
// held where it stands, position and orientation) while the skeleton's root joint, the pelvis,
// is carried along the straight line from where it is to the seat, its turn slerped; the
// frames are 35 per metre of pelvis travel (at least 5) unless a duration is given. The arms
// and the column keep their angles, for other actions to animate. The seat is a frame: its
// origin is where the pelvis goes, its rotation turns the actor's standing frame (x left,
// y up, z forward), so a seat facing +z in object coordinates has the identity's rotation.

#include <array>

#include <Eigen/Geometry>

#include "somod/runtime/actor/ik.h"
#include "somod/runtime/actor/pushaction.h"
#include "somod/runtime/actor/skeleton.h"

namespace somod::runtime::actor {

class SitAction {
public:
    SitAction(const Skeleton& skeleton, const HumanoidRoles& roles);

    // From `pose` (standing or not) towards `seat` (world), in `frames` frames (0: by travel).
    void start(const Pose& pose, const Eigen::Isometry3d& seat, int frames = 0);
    // One frame; true on the frame the pelvis arrives (error() is then set). Afterwards the
    // pose stays seated.
    bool step(Pose& pose);
    bool active() const { return active_; }
    int frames() const { return frames_; }
    // When it arrived: how far the feet were from where they stood (the largest of the two,
    // mm and degrees); the pelvis itself is placed, not solved for.
    const ReachError& error() const { return error_; }
    // The pelvis frame, in the convention of the seat, for `pose`.
    Eigen::Isometry3d pelvis(const Pose& pose) const;

private:
    const Skeleton* skeleton_;
    HumanoidRoles roles_;
    std::array<IkSolver, 2> legs_;
    std::array<Eigen::Isometry3d, 2> feet_;  // where each ankle stood at the start
    Eigen::Isometry3d rootInPelvis_ = Eigen::Isometry3d::Identity();  // pose.root in the pelvis frame
    Eigen::Vector3d p0_, p1_;
    Eigen::Quaterniond q0_, q1_;
    int frames_ = 0;
    int frame_ = 0;
    bool active_ = false;
    ReachError error_;
    std::vector<Eigen::Isometry3d> world_;
};

}  // namespace somod::runtime::actor
