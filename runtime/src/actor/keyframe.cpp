#include "somod/runtime/actor/keyframe.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace somod::runtime::actor {

std::optional<KeyframeMotion> KeyframeMotion::make(const bvh::Clip& clip, const ActorBody& body)
{
    const auto n = clip.motion.frameCount;
    if (n == 0 || !(clip.motion.frameTime > 0))
        return std::nullopt;
    KeyframeMotion motion;
    motion.frameTime_ = clip.motion.frameTime;
    motion.roots_.resize(n);
    motion.angles_.resize(n);
    for (std::size_t f = 0; f < n; ++f)
        body.clipPose(clip, f, motion.roots_[f], motion.angles_[f]);
    // The clip's ground: the lowest any joint gets.
    double ground = std::numeric_limits<double>::infinity();
    std::vector<Eigen::Isometry3d> world;
    for (std::size_t f = 0; f < n; ++f) {
        body.skeleton.forward(motion.roots_[f], motion.angles_[f], world);
        for (const auto& frame : world)
            ground = std::min(ground, frame.translation().y());
    }
    // The first frame's heading: where the root's forward axis points over the ground.
    const Eigen::Vector3d forward = motion.roots_.front().linear() * Eigen::Vector3d::UnitZ();
    const double heading = std::hypot(forward.x(), forward.z()) > 1e-9 ? std::atan2(forward.x(), forward.z()) : 0;
    for (auto& root : motion.roots_) {
        const Eigen::Vector3d at = root.translation();
        const Eigen::Isometry3d spot =
            Eigen::Translation3d(at.x(), ground, at.z()) * Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitY());
        root = spot.inverse() * root;
    }
    return motion;
}

void KeyframeMotion::sample(double seconds, Eigen::Isometry3d& rootLocal, Eigen::VectorXd& angles) const
{
    const double position = std::clamp(seconds / frameTime_, 0.0, static_cast<double>(roots_.size() - 1));
    const auto a = static_cast<std::size_t>(std::floor(position));
    const auto b = std::min(a + 1, roots_.size() - 1);
    const double t = position - static_cast<double>(a);
    const Eigen::Quaterniond qa(roots_[a].linear()), qb(roots_[b].linear());
    rootLocal = Eigen::Translation3d(roots_[a].translation() * (1 - t) + roots_[b].translation() * t) * qa.slerp(t, qb);
    angles = angles_[a] * (1 - t) + angles_[b] * t;
}

std::optional<std::string> skeletonDifference(const bvh::Clip& clip, const bvh::Clip& reference)
{
    if (clip.joints.size() != reference.joints.size())
        return "it has " + std::to_string(clip.joints.size()) + " joints, the actor's skeleton " +
               std::to_string(reference.joints.size());
    for (std::size_t j = 0; j < clip.joints.size(); ++j)
        if (clip.joints[j].name != reference.joints[j].name || clip.joints[j].parent != reference.joints[j].parent)
            return "its joint " + std::to_string(j + 1) + " is '" + clip.joints[j].name + "' where the actor's skeleton has '" +
                   reference.joints[j].name + "'";
    return std::nullopt;
}

}  // namespace somod::runtime::actor
