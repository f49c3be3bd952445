#pragma once

// The articulated skeleton of an actor: a tree of joints, each with a fixed offset and rest
// rotation and any number of revolute degrees of freedom (DOFs). Millimetres, y up, radians,
// column vectors (p' = T * p). No Qt.
//
// Two skeletons are built into this: actor::referenceHumanoid() (humanoid.h, the thesis'
// joints of appendix 10.5.2, used by the IK tests and bench_ik) and the test actor that the
// actor helper builds from resources' walkfwd.bvh (bvh*.h), with its joint-role mapping.
// The IK solver (ik.h) and the push action (pushaction.h) see only this API and HumanoidRoles.
//
// A joint's world frame:
//   world[j] = world[parent] * Translation(offset) * restRotation * R(axis_0, a_0) * R(axis_1, a_1) ...
// where a_k are the joint's DOF angles in order and R(axis, a) a rotation of a about the unit
// axis (in the frame reached so far, so the joint's local frame). The root joint (parent -1)
// takes `root` (the actor's free placement) as its parent frame. Joints are added parents
// first, so a joint's index is greater than its parent's; DOFs are numbered joint by joint.

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace somod::runtime::actor {

// A revolute degree of freedom about `axis` (unit, in the joint's local frame), with limits in
// radians (lower <= 0 <= upper is usual but not required; lower <= upper).
struct Dof {
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    double lower = -3.14159265358979;
    double upper = 3.14159265358979;
    std::string name;  // the thesis' name where it has one ("SHOULDER_FLEXION"), else free
};

struct Joint {
    std::string name;
    int parent = -1;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // from the parent joint, in its frame, at rest
    Eigen::Quaterniond restRotation = Eigen::Quaterniond::Identity();
    std::vector<Dof> dofs;
};

// A posture: the root's placement and one angle per DOF (Skeleton::dofCount()).
struct Pose {
    Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
    Eigen::VectorXd angles;
};

// Where every joint and every DOF is, for one pose: joints[j] is joint j's world frame after
// all its DOFs; axes[d] is DOF d's unit axis in world coordinates, pivoting about the origin of
// its joint (joints[jointOf(d)].translation()).
struct Frames {
    std::vector<Eigen::Isometry3d> joints;
    std::vector<Eigen::Vector3d> axes;
};

class Skeleton {
public:
    // Adds a joint; its parent must be -1 (only for the first joint) or an existing joint,
    // its name unique and not empty, its DOF axes non-zero (they are normalised) and
    // lower <= upper. Throws std::invalid_argument otherwise. Returns the joint's index.
    int addJoint(Joint joint);

    int find(std::string_view name) const;  // the joint's index, -1 if none
    int jointCount() const { return static_cast<int>(joints_.size()); }
    int dofCount() const { return static_cast<int>(dofJoint_.size()); }
    const Joint& joint(int j) const { return joints_[static_cast<std::size_t>(j)]; }
    const std::vector<Joint>& joints() const { return joints_; }
    int firstDof(int j) const { return firstDof_[static_cast<std::size_t>(j)]; }
    int jointOf(int dof) const { return dofJoint_[static_cast<std::size_t>(dof)]; }
    const Dof& dof(int d) const;
    int findDof(std::string_view jointName, std::string_view dofName) const;  // -1 if none
    // Whether `ancestor` is `joint` or lies on its path to the root.
    bool isAncestor(int ancestor, int joint) const;

    // Every DOF of the joints on the path from `base` down to `end`, both included, root side
    // first. Empty when base is not an ancestor of end.
    std::vector<int> chainDofs(int base, int end) const;

    // All angles 0 at the identity placement (the rest pose), and the limits as vectors.
    Pose restPose() const;
    Eigen::VectorXd lowerLimits() const;
    Eigen::VectorXd upperLimits() const;
    void clampToLimits(Eigen::VectorXd& angles) const;
    bool withinLimits(const Eigen::VectorXd& angles, double slack = 0) const;

    // World frames of all joints (world is resized to jointCount()).
    void forward(const Eigen::Isometry3d& root, const Eigen::VectorXd& angles,
                 std::vector<Eigen::Isometry3d>& world) const;
    // The same, with the DOFs' world axes (frames is resized as needed; reuse it to avoid
    // allocating).
    void forward(const Pose& pose, Frames& frames) const;

    // The 6 x dofs.size() Jacobian of a point fixed on `joint` (localPoint in the joint's
    // frame) with respect to the listed DOFs, at `frames`: rows 0-2 the point's linear
    // velocity (mm per radian), rows 3-5 the joint's angular velocity (radians per radian),
    // both in world coordinates. A DOF that does not move the joint has a zero column.
    void jacobian(const Frames& frames, int joint, const Eigen::Vector3d& localPoint,
                  const std::vector<int>& dofs, Eigen::Ref<Eigen::MatrixXd> out) const;

private:
    std::vector<Joint> joints_;
    std::vector<int> firstDof_;
    std::vector<int> dofJoint_;
};

// Which joints play the thesis' roles (appendix 10.5.2), for one skeleton. The IK set-up of
// the push action reads only these. -1 where the skeleton has no such joint. Index 0 is the
// left side, 1 the right. A joint may carry several DOFs (a BVH joint has three).
struct HumanoidRoles {
    int spineBase = -1;   // the lowest spine joint the push animates (VL1 in the thesis)
    int vt5 = -1;         // kept in place at low priority
    int vc8 = -1;         // kept vertical at low priority (the top of the column)
    int neck = -1;
    int head = -1;
    std::array<int, 2> clavicle{-1, -1};
    std::array<int, 2> shoulder{-1, -1};
    std::array<int, 2> elbow{-1, -1};
    std::array<int, 2> wrist{-1, -1};   // the hand's joint: the end effector
    std::array<int, 2> hip{-1, -1};
    std::array<int, 2> knee{-1, -1};
    std::array<int, 2> ankle{-1, -1};   // the foot's joint, kept planted in knee flexion
    // The hand frame of the gestures' matrices in the wrist joint's frame. The convention
    // (read off the templates' gestures): x toward the fingers, y toward the thumb, z = x * y,
    // so the palm faces +z on the left hand and -z on the right. A skeleton whose joints are
    // aligned with the actor (x left, y up, z forward) with the arms hanging at rest, thumbs
    // forward, uses handAtRest().
    std::array<Eigen::Isometry3d, 2> hand{Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};

    static Eigen::Isometry3d handAtRest();
};

}  // namespace somod::runtime::actor
