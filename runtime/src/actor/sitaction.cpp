#include "somod/runtime/actor/sitaction.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace somod::runtime::actor {
namespace {

std::size_t at(int index)
{
    return static_cast<std::size_t>(index);
}

}  // namespace

SitAction::SitAction(const Skeleton& skeleton, const HumanoidRoles& roles)
    : skeleton_(&skeleton), roles_(roles), legs_{IkSolver(skeleton), IkSolver(skeleton)}
{
    for (std::size_t side = 0; side < 2; ++side) {
        if (roles.hip[side] < 0 || roles.ankle[side] < 0)
            continue;
        IkTask foot;
        foot.kind = TaskKind::Frame;
        foot.joint = roles.ankle[side];
        legs_[side].configure(skeleton.chainDofs(roles.hip[side], roles.ankle[side]), {foot});
    }
}

// The pelvis frame: the root joint's position, turned like the placement (pose.root), so that
// a seat is given in the actor's own axes whatever the skeleton's joint frames are.
Eigen::Isometry3d SitAction::pelvis(const Pose& pose) const
{
    std::vector<Eigen::Isometry3d> world;
    skeleton_->forward(pose.root, pose.angles, world);
    Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
    frame.linear() = pose.root.linear();
    frame.translation() = world.front().translation();
    return frame;
}

void SitAction::start(const Pose& pose, const Eigen::Isometry3d& seat, int frames)
{
    const Eigen::Isometry3d now = pelvis(pose);
    rootInPelvis_ = now.inverse() * pose.root;
    skeleton_->forward(pose.root, pose.angles, world_);
    for (std::size_t side = 0; side < 2; ++side)
        if (roles_.ankle[side] >= 0)
            feet_[side] = world_[at(roles_.ankle[side])];
    p0_ = now.translation();
    q0_ = Eigen::Quaterniond(now.linear());
    p1_ = seat.translation();
    q1_ = Eigen::Quaterniond(seat.linear()).normalized();
    const double travel = (p1_ - p0_).norm();
    frames_ = frames > 0 ? frames : std::max(5, static_cast<int>(std::ceil(travel * 35.0 / 1000.0)));
    frame_ = 0;
    error_ = {};
    active_ = true;
}

bool SitAction::step(Pose& pose)
{
    if (!active_)
        return false;
    frame_ = std::min(frame_ + 1, frames_);
    const double t = static_cast<double>(frame_) / frames_;
    Eigen::Isometry3d anchor = Eigen::Isometry3d::Identity();
    anchor.linear() = q0_.slerp(t, q1_).toRotationMatrix();
    anchor.translation() = p0_ + (p1_ - p0_) * t;
    pose.root = anchor * rootInPelvis_;
    error_ = {};
    for (std::size_t side = 0; side < 2; ++side) {
        if (legs_[side].dofs().empty())
            continue;
        legs_[side].task(0).target = feet_[side];
        legs_[side].solve(pose);
        const Eigen::Isometry3d foot = legs_[side].effector(0);
        error_.millimetres = std::max(error_.millimetres, (foot.translation() - feet_[side].translation()).norm());
        const double angle = Eigen::Quaterniond(foot.linear()).angularDistance(Eigen::Quaterniond(feet_[side].linear()));
        error_.degrees = std::max(error_.degrees, angle * 180 / 3.14159265358979323846);
    }
    return frame_ == frames_ && std::exchange(active_, false);
}

}  // namespace somod::runtime::actor
