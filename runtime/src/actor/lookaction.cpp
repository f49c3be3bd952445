#include "somod/runtime/actor/lookaction.h"

#include <algorithm>
#include <cmath>

namespace somod::runtime::actor {
namespace {

constexpr double pi = 3.14159265358979323846;

std::size_t at(int i) { return static_cast<std::size_t>(i); }

}  // namespace

LookAction::LookAction(const Skeleton& skeleton, const HumanoidRoles& roles, double degreesPerFrame)
    : skeleton_(&skeleton), head_(roles.head), radiansPerFrame_(degreesPerFrame * pi / 180), solver_(skeleton)
{
    if (roles.head < 0 || roles.neck < 0 || !skeleton.isAncestor(roles.neck, roles.head))
        return;
    IkTask gaze;
    gaze.kind = TaskKind::Direction;
    gaze.joint = roles.head;
    gaze.localAxis = Eigen::Vector3d::UnitZ();
    gaze.required = true;  // served fully each frame, as far as the neck turns
    std::vector<int> dofs = skeleton.chainDofs(roles.neck, roles.head);
    if (dofs.empty())
        return;
    solver_.configure(std::move(dofs), {gaze});
    solver_.options().maxIterations = 10;
    ready_ = true;
}

std::optional<Eigen::Vector3d> LookAction::step(Pose& pose, const std::optional<Eigen::Vector3d>& from)
{
    if (!point_ || !ready_)
        return std::nullopt;
    skeleton_->forward(pose.root, pose.angles, world_);
    const Eigen::Vector3d eye = world_[at(head_)].translation();
    const Eigen::Vector3d towards = *point_ - eye;
    if (towards.norm() < 1e-6)
        return std::nullopt;
    const Eigen::Vector3d facing =
        from ? from->normalized() : Eigen::Vector3d((world_[at(head_)].linear() * Eigen::Vector3d::UnitZ()).normalized());
    Eigen::Vector3d goal = towards.normalized();
    const double angle = std::acos(std::clamp(facing.dot(goal), -1.0, 1.0));
    if (angle > radiansPerFrame_) {
        const Eigen::Vector3d axis = facing.cross(goal);
        if (axis.norm() > 1e-9)
            goal = Eigen::AngleAxisd(radiansPerFrame_, axis.normalized()) * facing;
    }
    solver_.task(0).worldAxis = goal;
    solver_.solve(pose);
    return goal;
}

}  // namespace somod::runtime::actor
