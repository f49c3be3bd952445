// The push action of thesis 5.4 on the reference humanoid: the templates' gestures, the
// reaching time, knee flexion with planted feet, following, limits, determinism.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <functional>

#include "ik_support.h"
#include "somod/runtime/actor/humanoid.h"
#include "somod/runtime/actor/pushaction.h"

using namespace somod::runtime::actor;
using somod::test::angleBetween;
using somod::test::degrees;

namespace {

struct Actor {
    ReferenceHumanoid human = referenceHumanoid();
    Pose standing(const Eigen::Isometry3d& where) const
    {
        Pose pose = human.skeleton.restPose();
        pose.root = where;
        return pose;
    }
    Eigen::Isometry3d joint(const Pose& pose, int j) const
    {
        std::vector<Eigen::Isometry3d> world;
        human.skeleton.forward(pose.root, pose.angles, world);
        return world[static_cast<std::size_t>(j)];
    }
    // The actor's frame: a target `ahead` mm in front, `side` mm to the left (of the actor), at `height`.
    static Eigen::Isometry3d inFront(double ahead, double side, double height)
    {
        Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
        target.translation() = Eigen::Vector3d(side, height, ahead);
        // Fingers forward, thumb up: the right hand's frame.
        target.linear().col(0) = Eigen::Vector3d::UnitZ();
        target.linear().col(1) = Eigen::Vector3d::UnitY();
        target.linear().col(2) = Eigen::Vector3d::UnitX();
        return target;
    }
};

// Runs the reaching phase to its end; returns the frames it took.
int reach(PushAction& push, Pose& pose, const Eigen::Isometry3d& target, const std::function<void(const Pose&)>& each = {})
{
    int frames = 0;
    for (bool ended = false; !ended && frames < 1000; ++frames) {
        ended = push.step(pose, target);
        if (each)
            each(pose);
    }
    return frames;
}

}  // namespace

TEST(PushAction, ReachesEveryTemplateGesture)
{
    Actor actor;
    const auto cases = somod::test::templateGestures();
    ASSERT_EQ(cases.size(), 8u);
    for (const auto& c : cases) {
        PushAction push(actor.human.skeleton, actor.human.roles);
        Pose pose = actor.standing(c.actor);
        push.start(pose, c.hand, c.target);
        reach(push, pose, c.target);
        const Eigen::Isometry3d hand = push.hand();
        EXPECT_LT(push.reachError().millimetres, 1.0) << c.name;
        EXPECT_LT(push.reachError().degrees, 2.0) << c.name;
        EXPECT_LT((hand.translation() - c.target.translation()).norm(), 1.0) << c.name;
        EXPECT_LT(angleBetween(hand.linear(), c.target.linear()) * degrees, 2.0) << c.name;
        EXPECT_TRUE(actor.human.skeleton.withinLimits(pose.angles)) << c.name;
    }
}

TEST(PushAction, ReachingTakes35FramesPerMetreAtLeastFive)
{
    Actor actor;
    const Pose pose = actor.standing(Eigen::Isometry3d::Identity());
    PushAction push(actor.human.skeleton, actor.human.roles);
    const Eigen::Isometry3d hand = actor.joint(pose, actor.human.roles.wrist[1]) * actor.human.roles.hand[1];
    Eigen::Isometry3d target = hand;
    target.translation() += Eigen::Vector3d(0, 400, 400);  // 566 mm away: 19.8 frames
    push.start(pose, 1, target);
    EXPECT_EQ(push.reachFrames(), 20);
    Pose moving = pose;
    EXPECT_EQ(reach(push, moving, target), 20);
    target = hand;
    target.translation() += Eigen::Vector3d(0, 0, 30);
    push.start(pose, 1, target);
    EXPECT_EQ(push.reachFrames(), 5);
}

TEST(PushAction, KneeFlexionEngagesOnlyBelowTheRestingHand)
{
    Actor actor;
    const Pose pose = actor.standing(Eigen::Isometry3d::Identity());
    PushAction push(actor.human.skeleton, actor.human.roles);
    const double resting = push.restingHandHeight(pose, 1);
    EXPECT_NEAR(resting, 849, 1e-9);
    const int knee = actor.human.skeleton.findDof("r_knee", "KNEE_FLEXION");
    for (const double height : {resting + 150, resting + 5}) {
        Pose moving = pose;
        const Eigen::Isometry3d target = Actor::inFront(350, -180, height);
        push.start(moving, 1, target);
        EXPECT_FALSE(push.kneeFlexion()) << height;
        reach(push, moving, target);
        EXPECT_EQ(moving.angles[knee], 0.0) << height;
        EXPECT_EQ(moving.root.translation().y(), 0.0) << height;
    }
    for (const double height : {resting - 5, resting - 300, 300.0}) {
        Pose moving = pose;
        const Eigen::Isometry3d target = Actor::inFront(350, -180, height);
        push.start(moving, 1, target);
        EXPECT_TRUE(push.kneeFlexion()) << height;
        reach(push, moving, target);
        EXPECT_LT(push.reachError().millimetres, 1.0) << height;
        EXPECT_LT(push.reachError().degrees, 2.0) << height;
        if (height < 400) {
            EXPECT_GT(moving.angles[knee], 0.1) << height;
            EXPECT_LT(moving.root.translation().y(), -20.0) << height;
        }
    }
}

TEST(PushAction, FeetStayPlantedDuringALowReach)
{
    Actor actor;
    const Pose pose = actor.standing(Eigen::Isometry3d(Eigen::Translation3d(300, 0, -200)));
    PushAction push(actor.human.skeleton, actor.human.roles);
    const Skeleton& s = actor.human.skeleton;
    const std::array<int, 4> footJoints{s.find("l_ankle"), s.find("l_toe"), s.find("r_ankle"), s.find("r_toe")};
    std::array<Eigen::Isometry3d, 4> feet;
    for (std::size_t k = 0; k < 4; ++k)
        feet[k] = actor.joint(pose, footJoints[k]);
    Eigen::Isometry3d target = Actor::inFront(380, -150, 250);
    target.translation() += pose.root.translation();
    Pose moving = pose;
    push.start(moving, 1, target);
    ASSERT_TRUE(push.kneeFlexion());
    double worst = 0;
    auto check = [&](const Pose& now) {
        for (std::size_t k = 0; k < 4; ++k)
            worst = std::max(worst, (actor.joint(now, footJoints[k]).translation() - feet[k].translation()).norm());
        EXPECT_TRUE(actor.human.skeleton.withinLimits(now.angles));
    };
    reach(push, moving, target, check);
    // Following a drawer that closes by 200 mm.
    for (int frame = 1; frame <= 20; ++frame) {
        Eigen::Isometry3d moved = target;
        moved.translation().z() -= 10.0 * frame;
        push.step(moving, moved);
        check(moving);
    }
    EXPECT_LT(worst, 5.0);
    EXPECT_LT(push.reachError().millimetres, 1.0);
}

TEST(PushAction, TheHandFollowsAMovingTarget)
{
    Actor actor;
    const Pose pose = actor.standing(Eigen::Isometry3d::Identity());
    PushAction push(actor.human.skeleton, actor.human.roles);
    const Eigen::Isometry3d target = Actor::inFront(350, -200, 1000);
    Pose moving = pose;
    push.start(moving, 1, target);
    reach(push, moving, target);
    EXPECT_EQ(push.phase(), PushPhase::Following);
    for (int frame = 1; frame <= 25; ++frame) {
        Eigen::Isometry3d moved = target;
        moved.translation() += Eigen::Vector3d(0, 0, 8.0 * frame);  // pulling a drawer out by 200 mm
        push.step(moving, moved);
        EXPECT_LT((push.hand().translation() - moved.translation()).norm(), 1.0) << frame;
        EXPECT_LT(angleBetween(push.hand().linear(), moved.linear()) * degrees, 2.0) << frame;
    }
}

TEST(PushAction, UnreachableTargetsEndWithoutNaN)
{
    Actor actor;
    const Pose pose = actor.standing(Eigen::Isometry3d::Identity());
    PushAction push(actor.human.skeleton, actor.human.roles);
    for (const Eigen::Isometry3d& target : {Actor::inFront(2000, 0, 1200), Actor::inFront(300, -200, -400),
                                            Actor::inFront(-800, 0, 2500)}) {
        Pose moving = pose;
        push.start(moving, 1, target);
        reach(push, moving, target);
        EXPECT_TRUE(moving.angles.allFinite());
        EXPECT_TRUE(moving.root.matrix().allFinite());
        EXPECT_TRUE(std::isfinite(push.reachError().millimetres));
        EXPECT_GT(push.reachError().millimetres, 10.0);
        EXPECT_TRUE(actor.human.skeleton.withinLimits(moving.angles));
    }
}

TEST(PushAction, SameInputsTwiceGiveIdenticalBits)
{
    Actor actor;
    const auto cases = somod::test::templateGestures();
    auto run = [&](std::vector<double>& trace) {
        for (const auto& c : cases) {
            PushAction push(actor.human.skeleton, actor.human.roles);
            Pose pose = actor.standing(c.actor);
            push.look(c.target.translation());
            push.start(pose, c.hand, c.target);
            reach(push, pose, c.target, [&](const Pose& now) {
                trace.insert(trace.end(), now.angles.data(), now.angles.data() + now.angles.size());
            });
            trace.push_back(push.reachError().millimetres);
        }
    };
    std::vector<double> first, second;
    run(first);
    run(second);
    ASSERT_EQ(first.size(), second.size());
    EXPECT_EQ(std::memcmp(first.data(), second.data(), first.size() * sizeof(double)), 0);
}

TEST(PushAction, LooksAtThePointItIsGiven)
{
    Actor actor;
    Pose pose = actor.standing(Eigen::Isometry3d::Identity());
    PushAction push(actor.human.skeleton, actor.human.roles);
    const Eigen::Isometry3d target = Actor::inFront(400, -300, 900);
    push.look(target.translation());
    push.start(pose, 1, target);
    reach(push, pose, target);
    const Eigen::Isometry3d head = actor.joint(pose, actor.human.roles.head);
    const Eigen::Vector3d towards = (target.translation() - head.translation()).normalized();
    const double before = std::acos(Eigen::Vector3d::UnitZ().dot(towards));
    const double after = std::acos(std::clamp(head.linear().col(2).dot(towards), -1.0, 1.0));
    EXPECT_LT(after, 0.5 * before);
}
