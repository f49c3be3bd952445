#pragma once

// The look action: the neck and head turn towards a point at a bounded rate (a glance, not a
// snap), and are solved there fully each frame, as far as the neck's limits allow. The push
// action looks at what the hand works on; an articulated actor looks where a script says
// (aglib's vhlook).

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "somod/runtime/actor/ik.h"
#include "somod/runtime/actor/skeleton.h"

namespace somod::runtime::actor {

class LookAction {
public:
    LookAction(const Skeleton& skeleton, const HumanoidRoles& roles, double degreesPerFrame = 12);

    // Where to look (world); nullopt stops.
    void look(std::optional<Eigen::Vector3d> point) { point_ = point; }
    const std::optional<Eigen::Vector3d>& point() const { return point_; }

    // Turns the head of `pose` towards the point by at most the rate, from where the head faces
    // in `pose`, or from `from` (world) when given: a pose made anew each frame (a walk cycle's)
    // faces the clip's way, so the glance goes on from where it got the frame before. Returns the
    // direction the head was turned to, or nullopt when there is nothing to look at.
    std::optional<Eigen::Vector3d> step(Pose& pose, const std::optional<Eigen::Vector3d>& from = std::nullopt);

private:
    const Skeleton* skeleton_;
    int head_ = -1;
    double radiansPerFrame_;
    IkSolver solver_;
    bool ready_ = false;
    std::optional<Eigen::Vector3d> point_;
    std::vector<Eigen::Isometry3d> world_;
};

}  // namespace somod::runtime::actor
