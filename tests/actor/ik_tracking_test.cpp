// The solver frame after frame, as the push action and bench_ik use it: a solve that starts
// where the last one ended reuses what it knows of it (the forward kinematics, the limits its
// last step left active); a pose changed since is solved from where it is.
#include <gtest/gtest.h>

#include <cmath>

#include "somod/runtime/actor/humanoid.h"
#include "somod/runtime/actor/ik.h"
#include "somod/runtime/actor/pushaction.h"

using namespace somod::runtime::actor;

namespace {

struct Reaching {
    ReferenceHumanoid human = referenceHumanoid();
    const Skeleton& s = human.skeleton;
    std::vector<int> dofs = s.chainDofs(human.roles.spineBase, human.roles.wrist[1]);
    Pose pose = s.restPose();
    Eigen::Isometry3d hand = Eigen::Isometry3d::Identity();

    // The right hand reaching forward at 1050 mm (bench_ik's start), and the solver of its 19
    // DOFs for the hand frame.
    Reaching()
    {
        PushAction push(s, human.roles);
        Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
        target.translation() = Eigen::Vector3d(-200, 1050, 380);
        target.linear() << 0, 0, 1, 0, 1, 0, 1, 0, 0;
        push.start(pose, 1, target);
        for (int f = 0; f < 100; ++f)
            push.step(pose, target);
        hand = push.hand();
    }
    void configure(IkSolver& solver, const Eigen::Isometry3d& target) const
    {
        IkTask task;
        task.joint = human.roles.wrist[1];
        task.local = human.roles.hand[1];
        task.target = target;
        solver.configure(dofs, {task});
        solver.options().minIterations = 0;
    }
};

}  // namespace

TEST(IkTracking, ASolveFromAPoseChangedSinceTheLastOneStartsFromIt)
{
    Reaching r;
    Eigen::Isometry3d target = r.hand;
    target.translation() += Eigen::Vector3d(20, -10, 15);
    IkSolver solver(r.s);
    r.configure(solver, target);
    ASSERT_TRUE(solver.solve(r.pose).converged);
    EXPECT_EQ(solver.solve(r.pose).iterations, 0);  // it starts where it ended, converged
    r.pose.root.translation() += Eigen::Vector3d(50, 0, 0);
    EXPECT_GT(solver.solve(r.pose).iterations, 0);
    EXPECT_LT((solver.effector(0).translation() - target.translation()).norm(), 0.0101);
    r.pose.angles[r.dofs[3]] += 0.01;
    EXPECT_GT(solver.solve(r.pose).iterations, 0);
    EXPECT_LT((solver.effector(0).translation() - target.translation()).norm(), 0.0101);
}

TEST(IkTracking, CarryingLimitsMatchesAFreshSolveEachFrame)
{
    // One solver tracking a loop frame by frame against one configured anew for every frame
    // (nothing known of the last solve) from the same pose: both within tolerance, and the
    // same angles to 1e-4 rad.
    Reaching r;
    IkSolver tracking(r.s), fresh(r.s);
    r.configure(tracking, r.hand);
    int onLimits = 0;
    for (int frame = 1; frame <= 250; ++frame) {
        const double phase = 2 * 3.14159265358979323846 * frame / 250.0;
        Eigen::Isometry3d target = r.hand;
        target.translation() += Eigen::Vector3d(150 * std::sin(phase), 90 * (1 - std::cos(phase)), 60 * std::sin(2 * phase));
        target.linear() = Eigen::AngleAxisd(0.25 * std::sin(phase), Eigen::Vector3d::UnitY()).toRotationMatrix() * r.hand.linear();
        tracking.task(0).target = target;
        r.configure(fresh, target);
        Pose again = r.pose;
        ASSERT_TRUE(tracking.solve(r.pose).converged) << frame;
        ASSERT_TRUE(fresh.solve(again).converged) << frame;
        EXPECT_LT((tracking.effector(0).translation() - target.translation()).norm(), 0.0101) << frame;
        EXPECT_LT((fresh.effector(0).translation() - target.translation()).norm(), 0.0101) << frame;
        EXPECT_LT((r.pose.angles - again.angles).cwiseAbs().maxCoeff(), 1e-4) << frame;
        EXPECT_TRUE(r.s.withinLimits(r.pose.angles)) << frame;
        for (const int d : r.dofs)
            onLimits += r.pose.angles[d] == r.s.dof(d).lower || r.pose.angles[d] == r.s.dof(d).upper ? 1 : 0;
    }
    EXPECT_GT(onLimits, 50);  // the loop holds the arm against its limits, so limits are carried
}
