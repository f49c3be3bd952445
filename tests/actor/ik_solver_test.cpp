// The prioritised damped-least-squares solver: convergence, priorities, limits, determinism,
// and that a solve allocates nothing.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <new>
#include <random>

#include "ik_support.h"
#include "somod/runtime/actor/humanoid.h"
#include "somod/runtime/actor/ik.h"
#include "somod/runtime/actor/pushaction.h"

using namespace somod::runtime::actor;
using somod::test::angleBetween;
using somod::test::degrees;

namespace {

std::atomic<long> allocations{0};

}  // namespace

void* operator new(std::size_t size)
{
    ++allocations;
    if (void* p = std::malloc(size ? size : 1))
        return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size)
{
    ++allocations;
    if (void* p = std::malloc(size ? size : 1))
        return p;
    throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept
{
    ++allocations;
    return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept
{
    ++allocations;
    return std::malloc(size ? size : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

struct Arm {
    ReferenceHumanoid human = referenceHumanoid();
    std::vector<int> dofs = human.skeleton.chainDofs(human.roles.spineBase, human.roles.wrist[1]);

    IkTask handTask(const Eigen::Isometry3d& target) const
    {
        IkTask task;
        task.joint = human.roles.wrist[1];
        task.local = human.roles.hand[1];
        task.target = target;
        return task;
    }
    // The hand frame for a pose drawn inside the limits: a target the arm can reach.
    Eigen::Isometry3d reachable(std::mt19937& random, Pose& drawn) const
    {
        const Skeleton& s = human.skeleton;
        drawn = s.restPose();
        for (const int d : dofs) {
            std::uniform_real_distribution<double> within(s.dof(d).lower, s.dof(d).upper);
            drawn.angles[d] = 0.6 * within(random);
        }
        std::vector<Eigen::Isometry3d> world;
        s.forward(drawn.root, drawn.angles, world);
        return world[static_cast<std::size_t>(human.roles.wrist[1])] * human.roles.hand[1];
    }
    Eigen::Isometry3d hand(const Pose& pose) const
    {
        std::vector<Eigen::Isometry3d> world;
        human.skeleton.forward(pose.root, pose.angles, world);
        return world[static_cast<std::size_t>(human.roles.wrist[1])] * human.roles.hand[1];
    }
};

}  // namespace

TEST(IkSolver, ReachesFramesTheArmCanTake)
{
    Arm arm;
    std::mt19937 random(7);
    IkSolver solver(arm.human.skeleton);
    solver.options().maxIterations = 200;
    int converged = 0;
    for (int trial = 0; trial < 40; ++trial) {
        Pose drawn;
        const Eigen::Isometry3d target = arm.reachable(random, drawn);
        solver.configure(arm.dofs, {arm.handTask(target)});
        Pose pose = arm.human.skeleton.restPose();
        const IkResult result = solver.solve(pose);
        const Eigen::Isometry3d hand = arm.hand(pose);
        if (result.converged) {
            ++converged;
            EXPECT_LT((hand.translation() - target.translation()).norm(), 0.02);
            EXPECT_LT(angleBetween(hand.linear(), target.linear()), 2e-4);
        }
        EXPECT_TRUE(arm.human.skeleton.withinLimits(pose.angles)) << trial;
    }
    // From rest a few drawn targets may end in a local minimum against the limits.
    EXPECT_GE(converged, 36);
}

TEST(IkSolver, LowerPriorityDoesNotDisturbTheHand)
{
    Arm arm;
    const Skeleton& s = arm.human.skeleton;
    std::mt19937 random(3);
    Pose drawn;
    const Eigen::Isometry3d target = arm.reachable(random, drawn);
    std::vector<Eigen::Isometry3d> rest;
    s.forward(Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(s.dofCount()), rest);
    IkTask spine;
    spine.kind = TaskKind::Position;
    spine.joint = arm.human.roles.vt5;
    spine.priority = 1;
    spine.required = false;
    spine.target = rest[static_cast<std::size_t>(arm.human.roles.vt5)];
    // A spine target far off, which the hand would have to give way to at equal priority.
    spine.target.translation() += Eigen::Vector3d(0, 0, 300);
    IkSolver solver(s);
    solver.options().maxIterations = 200;
    solver.configure(arm.dofs, {arm.handTask(target), spine});
    Pose pose = s.restPose();
    // Frame after frame (posture improves over frames; the hand converges in each).
    for (int frame = 0; frame < 40; ++frame) {
        const IkResult result = solver.solve(pose);
        EXPECT_TRUE(result.converged) << frame;
        EXPECT_LT((arm.hand(pose).translation() - target.translation()).norm(), 0.02) << frame;
    }
    // The spine moved towards its target as far as the hand allowed.
    std::vector<Eigen::Isometry3d> world;
    s.forward(pose.root, pose.angles, world);
    EXPECT_GT(world[static_cast<std::size_t>(arm.human.roles.vt5)].translation().z(), 5.0);
}

TEST(IkSolver, UnreachableTargetsEndAtABestEffort)
{
    Arm arm;
    const Skeleton& s = arm.human.skeleton;
    IkSolver solver(s);
    for (const Eigen::Vector3d& far : {Eigen::Vector3d(-300, 1200, 3000), Eigen::Vector3d(-2000, -500, 0),
                                       Eigen::Vector3d(0, 4000, 0), Eigen::Vector3d(-100, 1200, 100)}) {
        Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
        target.translation() = far;
        solver.configure(arm.dofs, {arm.handTask(target)});
        Pose pose = s.restPose();
        IkResult result;
        for (int frame = 0; frame < 60; ++frame)
            result = solver.solve(pose);
        const Eigen::Isometry3d start = arm.hand(s.restPose());
        const Eigen::Isometry3d end = arm.hand(pose);
        EXPECT_TRUE(pose.angles.allFinite());
        EXPECT_TRUE(std::isfinite(result.positionError));
        EXPECT_TRUE(s.withinLimits(pose.angles));
        EXPECT_LT((end.translation() - far).norm(), (start.translation() - far).norm()) << far.transpose();
        // Solved again from where it ended, it stays (a settled best effort, no oscillation).
        Pose again = pose;
        solver.solve(again);
        EXPECT_LT((arm.hand(again).translation() - end.translation()).norm(), 5.0) << far.transpose();
    }
}

TEST(IkSolver, NeverExceedsAJointLimit)
{
    Arm arm;
    const Skeleton& s = arm.human.skeleton;
    std::mt19937 random(11);
    std::uniform_real_distribution<double> around(-900, 900);
    IkSolver solver(s);
    Pose pose = s.restPose();
    for (int trial = 0; trial < 100; ++trial) {
        Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
        target.translation() = Eigen::Vector3d(around(random), 1100 + around(random), around(random));
        target.linear() = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
        solver.configure(arm.dofs, {arm.handTask(target)});
        solver.solve(pose);  // warm start from the last one
        ASSERT_TRUE(s.withinLimits(pose.angles)) << trial;
    }
}

TEST(IkSolver, SameInputsGiveIdenticalBits)
{
    Arm arm;
    std::mt19937 random(5);
    Pose drawn;
    const Eigen::Isometry3d target = arm.reachable(random, drawn);
    Pose first = arm.human.skeleton.restPose();
    Pose second = arm.human.skeleton.restPose();
    IkSolver a(arm.human.skeleton);
    IkSolver b(arm.human.skeleton);
    a.configure(arm.dofs, {arm.handTask(target)});
    b.configure(arm.dofs, {arm.handTask(target)});
    a.solve(first);
    b.solve(second);
    ASSERT_EQ(first.angles.size(), second.angles.size());
    EXPECT_EQ(std::memcmp(first.angles.data(), second.angles.data(),
                          static_cast<std::size_t>(first.angles.size()) * sizeof(double)), 0);
}

TEST(IkSolver, SolvingAllocatesNothing)
{
    Arm arm;
    std::mt19937 random(9);
    Pose drawn;
    const Eigen::Isometry3d target = arm.reachable(random, drawn);
    IkSolver solver(arm.human.skeleton);
    IkTask spine;
    spine.kind = TaskKind::Direction;
    spine.joint = arm.human.roles.vc8;
    spine.priority = 1;
    spine.required = false;
    solver.configure(arm.dofs, {arm.handTask(target), spine});
    Pose pose = arm.human.skeleton.restPose();
    const long before = allocations.load();
    solver.solve(pose);
    solver.task(0).target.translation() += Eigen::Vector3d(5, 0, 0);
    solver.solve(pose);
    EXPECT_EQ(allocations.load() - before, 0);
}

TEST(IkSolver, APushActionFrameAllocatesNothing)
{
    // The push action's per-frame work (the solves, the look, the hand) once started.
    Arm arm;
    PushAction push(arm.human.skeleton, arm.human.roles);
    Pose pose = arm.human.skeleton.restPose();
    Eigen::Isometry3d target = arm.hand(pose);
    target.translation() += Eigen::Vector3d(-50, 300, 350);
    push.look(target.translation());
    push.start(pose, 1, target);
    push.step(pose, target);
    const long before = allocations.load();
    for (int frame = 0; frame < 40; ++frame) {
        target.translation().z() += 2;
        push.step(pose, target);
    }
    EXPECT_EQ(allocations.load() - before, 0);
    EXPECT_EQ(push.phase(), PushPhase::Following);
}
