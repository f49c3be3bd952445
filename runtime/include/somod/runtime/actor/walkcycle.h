#pragma once

// The walk cycle of a BVH clip, played by distance (docs/actor.md): one gait cycle (two steps)
// is found in the clip, its root motion is removed (the forward progress and the heading; the
// sway and the bob stay), and the cycle is indexed by the distance its root covers, so that a
// walker placed on its path at distance d takes the frame whose root has gone d: a planted foot
// then stays where it is on a straight path.

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "somod/formats/bvh.h"
#include "somod/runtime/actor/bvhskeleton.h"

namespace somod::runtime::actor {

class WalkCycle {
public:
    // A foot carries weight while its toe is this close to the lowest it gets (mm).
    static constexpr double plantHeight = 8;

    // The cycle of `clip` for `body`; nullopt when the clip is too short to hold one.
    static std::optional<WalkCycle> extract(const bvh::Clip& clip, const ActorBody& body);

    double stride() const { return stride_; }  // mm covered by one cycle
    std::size_t firstFrame() const { return first_; }
    std::size_t frameCount() const { return progress_.size() - 1; }  // frames in one cycle
    double frameTime() const { return frameTime_; }
    // The pose at `distance` mm walked (the cycle repeats): the root relative to the walker's
    // placement (on its path, facing its heading, on the ground) and the DOF angles.
    void sample(double distance, Eigen::Isometry3d& rootLocal, Eigen::VectorXd& angles) const;
    // Whether the foot of `side` (0 left) carries weight at `distance` (the nearest frame's).
    bool footDown(double distance, int side) const;

private:
    void pinFeet(const ActorBody& body);

    std::size_t first_ = 0;
    double stride_ = 0;
    double frameTime_ = 0;
    std::vector<double> progress_;             // per frame of the cycle and one more: distance covered
    std::vector<Eigen::Vector3d> translation_;  // the root relative to the walker
    std::vector<Eigen::Quaterniond> rotation_;
    std::vector<Eigen::VectorXd> angles_;
    std::array<std::vector<bool>, 2> down_;  // by side, by frame
};

}  // namespace somod::runtime::actor
