// The skeleton: building it, forward kinematics, Jacobians; the reference humanoid.
#include <gtest/gtest.h>

#include <stdexcept>

#include "ik_support.h"
#include "somod/runtime/actor/humanoid.h"
#include "somod/runtime/actor/skeleton.h"

using namespace somod::runtime::actor;

namespace {

Skeleton twoLinks()
{
    Skeleton s;
    s.addJoint(Joint{"base", -1, {0, 0, 0}, Eigen::Quaterniond::Identity(), {Dof{Eigen::Vector3d::UnitZ(), -1, 1, "yaw"}}});
    s.addJoint(Joint{"elbow", 0, {100, 0, 0}, Eigen::Quaterniond::Identity(),
                     {Dof{Eigen::Vector3d::UnitZ(), -2, 2, "bend"}, Dof{Eigen::Vector3d::UnitX(), -2, 2, "twist"}}});
    s.addJoint(Joint{"tip", 1, {50, 0, 0}, Eigen::Quaterniond::Identity(), {}});
    return s;
}

}  // namespace

TEST(Skeleton, RefusesJointsItCannotPlace)
{
    Skeleton s;
    EXPECT_THROW(s.addJoint(Joint{"a", 0, {}, Eigen::Quaterniond::Identity(), {}}), std::invalid_argument);
    s.addJoint(Joint{"root", -1, {}, Eigen::Quaterniond::Identity(), {}});
    EXPECT_THROW(s.addJoint(Joint{"second root", -1, {}, Eigen::Quaterniond::Identity(), {}}), std::invalid_argument);
    EXPECT_THROW(s.addJoint(Joint{"root", 0, {}, Eigen::Quaterniond::Identity(), {}}), std::invalid_argument);
    EXPECT_THROW(s.addJoint(Joint{"", 0, {}, Eigen::Quaterniond::Identity(), {}}), std::invalid_argument);
    EXPECT_THROW(s.addJoint(Joint{"far", 5, {}, Eigen::Quaterniond::Identity(), {}}), std::invalid_argument);
    EXPECT_THROW(s.addJoint(Joint{"axisless", 0, {}, Eigen::Quaterniond::Identity(), {Dof{Eigen::Vector3d::Zero(), 0, 1, ""}}}),
                 std::invalid_argument);
    EXPECT_THROW(s.addJoint(Joint{"inverted", 0, {}, Eigen::Quaterniond::Identity(), {Dof{Eigen::Vector3d::UnitX(), 1, 0, ""}}}),
                 std::invalid_argument);
    EXPECT_EQ(s.jointCount(), 1);
}

TEST(Skeleton, NumbersDofsJointByJoint)
{
    const Skeleton s = twoLinks();
    EXPECT_EQ(s.dofCount(), 3);
    EXPECT_EQ(s.firstDof(1), 1);
    EXPECT_EQ(s.jointOf(2), 1);
    EXPECT_EQ(s.find("tip"), 2);
    EXPECT_EQ(s.find("nose"), -1);
    EXPECT_EQ(s.findDof("elbow", "twist"), 2);
    EXPECT_EQ(s.chainDofs(1, 2), (std::vector<int>{1, 2}));
    EXPECT_TRUE(s.chainDofs(2, 1).empty());
}

TEST(Skeleton, ForwardComposesOffsetsAndRotations)
{
    const Skeleton s = twoLinks();
    Pose pose = s.restPose();
    pose.root.translation() = Eigen::Vector3d(0, 10, 0);
    pose.angles << 3.14159265358979 / 2, 3.14159265358979 / 2, 0;
    std::vector<Eigen::Isometry3d> world;
    s.forward(pose.root, pose.angles, world);
    EXPECT_TRUE(world[1].translation().isApprox(Eigen::Vector3d(0, 110, 0), 1e-9));
    EXPECT_TRUE(world[2].translation().isApprox(Eigen::Vector3d(-50, 110, 0), 1e-9));
}

TEST(Skeleton, JacobianMatchesFiniteDifferences)
{
    const ReferenceHumanoid human = referenceHumanoid();
    const Skeleton& s = human.skeleton;
    Pose pose = s.restPose();
    for (int d = 0; d < s.dofCount(); ++d)
        pose.angles[d] = 0.3 * std::sin(d + 1.0);
    s.clampToLimits(pose.angles);
    const int wrist = human.roles.wrist[1];
    const std::vector<int> dofs = s.chainDofs(human.roles.spineBase, wrist);
    Frames frames;
    s.forward(pose, frames);
    Eigen::MatrixXd j(6, static_cast<Eigen::Index>(dofs.size()));
    const Eigen::Vector3d point(10, -20, 30);
    s.jacobian(frames, wrist, point, dofs, j);
    const double h = 1e-6;
    for (std::size_t c = 0; c < dofs.size(); ++c) {
        Pose moved = pose;
        moved.angles[dofs[c]] += h;
        Frames after;
        s.forward(moved, after);
        const Eigen::Vector3d velocity =
            (after.joints[static_cast<std::size_t>(wrist)] * point - frames.joints[static_cast<std::size_t>(wrist)] * point) / h;
        const Eigen::AngleAxisd turn(after.joints[static_cast<std::size_t>(wrist)].linear() *
                                     frames.joints[static_cast<std::size_t>(wrist)].linear().transpose());
        const Eigen::Vector3d omega = turn.axis() * turn.angle() / h;
        EXPECT_LT((velocity - j.col(static_cast<Eigen::Index>(c)).head<3>()).norm(), 1e-3) << "DOF " << dofs[c];
        EXPECT_LT((omega - j.col(static_cast<Eigen::Index>(c)).tail<3>()).norm(), 1e-5) << "DOF " << dofs[c];
    }
    // A DOF of the other arm does not move this wrist.
    Eigen::MatrixXd other(6, 1);
    s.jacobian(frames, wrist, point, {s.firstDof(human.roles.shoulder[0])}, other);
    EXPECT_EQ(other.norm(), 0.0);
}

TEST(ReferenceHumanoid, HasTheThesisJointsAndHeight)
{
    const ReferenceHumanoid human = referenceHumanoid();
    const Skeleton& s = human.skeleton;
    std::vector<Eigen::Isometry3d> world;
    s.forward(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(s.dofCount()), world);
    EXPECT_NEAR(world[static_cast<std::size_t>(s.find("HeadTop"))].translation().y(), 1750, 1e-9);
    EXPECT_NEAR(world[static_cast<std::size_t>(s.find("l_toe"))].translation().y(), 10, 1e-9);
    // Appendix 10.5.2: 19 DOFs from VL1 to a wrist, 3 per leg (hip, knee, ankle flexion).
    for (std::size_t side = 0; side < 2; ++side) {
        EXPECT_EQ(s.chainDofs(human.roles.spineBase, human.roles.wrist[side]).size(), 19u);
        EXPECT_EQ(s.chainDofs(human.roles.hip[side], human.roles.ankle[side]).size(), 3u);
    }
    for (const char* name : {"VL1", "VL2", "VL3", "VT4", "VT5", "VC8"})
        EXPECT_GE(s.find(name), 0) << name;
    EXPECT_GE(s.findDof("r_shoulder", "SHOULDER_TWISTING"), 0);
    EXPECT_GE(s.findDof("l_knee", "KNEE_FLEXION"), 0);
    // The left hand hangs on the left (+x), fingers down, thumb forward.
    const Eigen::Isometry3d hand = world[static_cast<std::size_t>(human.roles.wrist[0])] * human.roles.hand[0];
    EXPECT_GT(hand.translation().x(), 0);
    EXPECT_TRUE(hand.linear().col(0).isApprox(-Eigen::Vector3d::UnitY()));
    EXPECT_TRUE(hand.linear().col(1).isApprox(Eigen::Vector3d::UnitZ()));
}

TEST(ReferenceHumanoid, LimitsComeFromTheTable)
{
    const ReferenceHumanoid human = referenceHumanoid();
    const Skeleton& s = human.skeleton;
    const Dof& knee = s.dof(s.findDof("r_knee", "KNEE_FLEXION"));
    EXPECT_NEAR(knee.lower, 0, 1e-12);
    EXPECT_NEAR(knee.upper * somod::test::degrees, 160, 1e-9);
    const Dof& twist = s.dof(s.findDof("l_shoulder", "SHOULDER_TWISTING"));
    EXPECT_NEAR(twist.lower * somod::test::degrees, -90, 1e-9);
    EXPECT_NEAR(twist.upper * somod::test::degrees, 120, 1e-9);
    for (const LimitEntry& entry : referenceLimits())
        EXPECT_LE(entry.lowerDeg, entry.upperDeg) << entry.dof;
}
