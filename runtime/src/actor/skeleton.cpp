#include "somod/runtime/actor/skeleton.h"

#include <algorithm>
#include <stdexcept>

namespace somod::runtime::actor {

int Skeleton::addJoint(Joint joint)
{
    const int index = jointCount();
    if (joint.name.empty())
        throw std::invalid_argument("a skeleton joint needs a name");
    if (find(joint.name) >= 0)
        throw std::invalid_argument("the skeleton already has a joint named '" + joint.name + "'");
    if (index == 0 ? joint.parent != -1 : (joint.parent < 0 || joint.parent >= index))
        throw std::invalid_argument("joint '" + joint.name + "' needs an existing parent (only the first joint is the root)");
    for (Dof& dof : joint.dofs) {
        const double length = dof.axis.norm();
        if (!(length > 1e-12))
            throw std::invalid_argument("joint '" + joint.name + "' has a degree of freedom without an axis");
        if (!(dof.lower <= dof.upper))
            throw std::invalid_argument("joint '" + joint.name + "' has a degree of freedom whose lower limit exceeds its upper one");
        dof.axis /= length;
    }
    joint.restRotation.normalize();
    firstDof_.push_back(dofCount());
    for (std::size_t k = 0; k < joint.dofs.size(); ++k)
        dofJoint_.push_back(index);
    joints_.push_back(std::move(joint));
    return index;
}

int Skeleton::find(std::string_view name) const
{
    for (std::size_t j = 0; j < joints_.size(); ++j)
        if (joints_[j].name == name)
            return static_cast<int>(j);
    return -1;
}

const Dof& Skeleton::dof(int d) const
{
    const int j = jointOf(d);
    return joints_[static_cast<std::size_t>(j)].dofs[static_cast<std::size_t>(d - firstDof(j))];
}

int Skeleton::findDof(std::string_view jointName, std::string_view dofName) const
{
    const int j = find(jointName);
    if (j < 0)
        return -1;
    const auto& dofs = joint(j).dofs;
    for (std::size_t k = 0; k < dofs.size(); ++k)
        if (dofs[k].name == dofName)
            return firstDof(j) + static_cast<int>(k);
    return -1;
}

bool Skeleton::isAncestor(int ancestor, int joint) const
{
    for (int j = joint; j >= 0; j = joints_[static_cast<std::size_t>(j)].parent)
        if (j == ancestor)
            return true;
    return false;
}

std::vector<int> Skeleton::chainDofs(int base, int end) const
{
    std::vector<int> path;
    if (base < 0 || end < 0 || base >= jointCount() || end >= jointCount() || !isAncestor(base, end))
        return {};
    for (int j = end;; j = joint(j).parent) {
        path.push_back(j);
        if (j == base)
            break;
    }
    std::reverse(path.begin(), path.end());
    std::vector<int> dofs;
    for (const int j : path)
        for (std::size_t k = 0; k < joint(j).dofs.size(); ++k)
            dofs.push_back(firstDof(j) + static_cast<int>(k));
    return dofs;
}

Pose Skeleton::restPose() const
{
    return Pose{Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(dofCount())};
}

Eigen::VectorXd Skeleton::lowerLimits() const
{
    Eigen::VectorXd limits(dofCount());
    for (int d = 0; d < dofCount(); ++d)
        limits[d] = dof(d).lower;
    return limits;
}

Eigen::VectorXd Skeleton::upperLimits() const
{
    Eigen::VectorXd limits(dofCount());
    for (int d = 0; d < dofCount(); ++d)
        limits[d] = dof(d).upper;
    return limits;
}

void Skeleton::clampToLimits(Eigen::VectorXd& angles) const
{
    for (int d = 0; d < dofCount(); ++d)
        angles[d] = std::clamp(angles[d], dof(d).lower, dof(d).upper);
}

bool Skeleton::withinLimits(const Eigen::VectorXd& angles, double slack) const
{
    if (angles.size() != dofCount())
        return false;
    for (int d = 0; d < dofCount(); ++d)
        if (!(angles[d] >= dof(d).lower - slack && angles[d] <= dof(d).upper + slack))
            return false;
    return true;
}

void Skeleton::forward(const Eigen::Isometry3d& root, const Eigen::VectorXd& angles,
                       std::vector<Eigen::Isometry3d>& world) const
{
    world.resize(joints_.size());
    for (std::size_t j = 0; j < joints_.size(); ++j) {
        const Joint& joint = joints_[j];
        const Eigen::Isometry3d& parent = joint.parent < 0 ? root : world[static_cast<std::size_t>(joint.parent)];
        Eigen::Isometry3d frame = parent * Eigen::Translation3d(joint.offset) * joint.restRotation;
        int d = firstDof_[j];
        for (const Dof& dof : joint.dofs)
            frame.rotate(Eigen::AngleAxisd(angles[d++], dof.axis));
        world[j] = frame;
    }
}

void Skeleton::forward(const Pose& pose, Frames& frames) const
{
    frames.joints.resize(joints_.size());
    frames.axes.resize(dofJoint_.size());
    for (std::size_t j = 0; j < joints_.size(); ++j) {
        const Joint& joint = joints_[j];
        const Eigen::Isometry3d& parent =
            joint.parent < 0 ? pose.root : frames.joints[static_cast<std::size_t>(joint.parent)];
        Eigen::Isometry3d frame = parent * Eigen::Translation3d(joint.offset) * joint.restRotation;
        int d = firstDof_[j];
        for (const Dof& dof : joint.dofs) {
            frames.axes[static_cast<std::size_t>(d)] = frame.linear() * dof.axis;
            frame.rotate(Eigen::AngleAxisd(pose.angles[d], dof.axis));
            ++d;
        }
        frames.joints[j] = frame;
    }
}

void Skeleton::jacobian(const Frames& frames, int joint, const Eigen::Vector3d& localPoint,
                        const std::vector<int>& dofs, Eigen::Ref<Eigen::MatrixXd> out) const
{
    const Eigen::Vector3d point = frames.joints[static_cast<std::size_t>(joint)] * localPoint;
    for (std::size_t c = 0; c < dofs.size(); ++c) {
        const int d = dofs[c];
        const Eigen::Index column = static_cast<Eigen::Index>(c);
        const int owner = jointOf(d);
        if (!isAncestor(owner, joint)) {
            out.col(column).setZero();
            continue;
        }
        const Eigen::Vector3d& axis = frames.axes[static_cast<std::size_t>(d)];
        const Eigen::Vector3d pivot = frames.joints[static_cast<std::size_t>(owner)].translation();
        out.col(column).head<3>() = axis.cross(point - pivot);
        out.col(column).tail<3>() = axis;
    }
}

Eigen::Isometry3d HumanoidRoles::handAtRest()
{
    Eigen::Matrix3d axes;
    axes.col(0) = -Eigen::Vector3d::UnitY();  // fingers down
    axes.col(1) = Eigen::Vector3d::UnitZ();   // thumb forward
    axes.col(2) = -Eigen::Vector3d::UnitX();  // x * y
    Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
    frame.linear() = axes;
    return frame;
}

}  // namespace somod::runtime::actor
