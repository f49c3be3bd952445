#pragma once

// A pre-defined motion played on the body (the Keyframe action algorithm, thesis 4.4.3 and
// 5.5): a BVH clip recorded on the actor's own skeleton, its frames turned into postures
// relative to the actor's placement and played in place: the root's path over the ground is
// taken out, its height over the clip's ground and its turn relative to the first frame's
// heading stay, so the first frame faces the actor's forward.

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "somod/formats/bvh.h"
#include "somod/runtime/actor/bvhskeleton.h"

namespace somod::runtime::actor {

class KeyframeMotion {
public:
    // Null when the clip has no frame time or no frames.
    static std::optional<KeyframeMotion> make(const bvh::Clip& clip, const ActorBody& body);

    double duration() const { return frameTime_ * static_cast<double>(roots_.size() - 1); }
    std::size_t frameCount() const { return roots_.size(); }
    // The posture at `seconds` from the start (clamped to the clip), interpolated between
    // frames, relative to the placement.
    void sample(double seconds, Eigen::Isometry3d& rootLocal, Eigen::VectorXd& angles) const;

private:
    double frameTime_ = 0;
    std::vector<Eigen::Isometry3d> roots_;
    std::vector<Eigen::VectorXd> angles_;
};

// Whether `clip` was recorded on the skeleton of `reference` (the same joints, by name, in the
// same order), so that a body built from `reference` can play it; else what differs.
std::optional<std::string> skeletonDifference(const bvh::Clip& clip, const bvh::Clip& reference);

}  // namespace somod::runtime::actor
