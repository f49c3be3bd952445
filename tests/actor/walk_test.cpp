// Walking (walkcycle.h, articulatedactor.h): the BVH cycle played by distance keeps a planted
// foot where it is, and the actor arrives where and when the kinematic actor does.
#include <gtest/gtest.h>

#include <cmath>

#include "actorscenario.h"
#include "somod/runtime/actor/articulatedactor.h"
#include "somod/runtime/kinematicactor.h"
#include "testpaths.h"

namespace somod::runtime {
namespace {

std::size_t at(int i) { return static_cast<std::size_t>(i); }

// A world with nothing in it: walking needs none.
class EmptyWorld final : public World {
public:
    Affine instanceFrame(std::uint32_t) const override { return Affine::Identity(); }
    Affine partFrame(std::uint32_t, std::uint32_t) const override { return Affine::Identity(); }
    const Gesture& gesture(std::uint32_t, std::uint32_t) const override { return gesture_; }
    bool partMoving(std::uint32_t, std::uint32_t) const override { return false; }
    Affine gestureTarget(const GestureTask&) const override { return Affine::Identity(); }
    void reachEnded(SmartObjUser&, const GestureTask&, const Affine&, double, double) override {}
    void handMoved(const SmartObjUser&, const Affine&) override {}

private:
    Gesture gesture_;
};

// Where the feet (the toe bases, which carry the weight) are, frame after frame, and how far a
// planted one slides: a foot is planted while it is within 6 mm of the lowest it gets (the toe
// base rolls while the heel lands and while it leaves).
struct FootTrack {
    std::array<std::vector<Eigen::Vector3d>, 2> feet;

    void add(const actor::ActorBody& body, const actor::Pose& pose)
    {
        std::vector<Eigen::Isometry3d> world;
        body.skeleton.forward(pose.root, pose.angles, world);
        for (int side = 0; side < 2; ++side)
            feet[at(side)].push_back(world[at(body.skeleton.find(side == 0 ? "LeftToeBase" : "RightToeBase"))].translation());
    }
    // The largest horizontal slide of a foot during one of its plants, and how many plants.
    double worstSlide(int& plants) const
    {
        double worst = 0;
        plants = 0;
        for (const auto& track : feet) {
            double lowest = std::numeric_limits<double>::infinity();
            for (const auto& p : track)
                lowest = std::min(lowest, p.y());
            bool planted = false;
            Eigen::Vector3d plantedAt = Eigen::Vector3d::Zero();
            for (const auto& p : track) {
                if (p.y() > lowest + 6) {
                    planted = false;
                    continue;
                }
                if (!planted) {
                    planted = true;
                    plantedAt = p;
                    ++plants;
                }
                Eigen::Vector3d slide = p - plantedAt;
                slide.y() = 0;
                worst = std::max(worst, slide.norm());
            }
        }
        return worst;
    }
};

TEST(WalkCycle, IsOneGaitCycleOfTheClip)
{
    const auto k = test::actorKit();
    ASSERT_TRUE(k);
    const auto& cycle = k->cycle;
    const double seconds = static_cast<double>(cycle.frameCount()) * cycle.frameTime();
    EXPECT_GT(seconds, 0.8);
    EXPECT_LT(seconds, 1.6);
    // Two steps of a 1.75 m walker: 1.1 to 1.8 m.
    EXPECT_GT(cycle.stride(), 1100);
    EXPECT_LT(cycle.stride(), 1800);
    EXPECT_LE(cycle.firstFrame() + cycle.frameCount(), k->model->clip.motion.frameCount);
}

// Played by distance along a straight line, at any speed, a planted foot stays put.
TEST(WalkCycle, KeepsPlantedFeetInPlaceOnAStraightWalk)
{
    const auto k = test::actorKit();
    ASSERT_TRUE(k);
    const auto& body = k->model->body;
    for (const double step : {48.0, 30.0, 80.0}) {  // mm a frame: 1.2, 0.75 and 2 m/s at 25 fps
        FootTrack track;
        for (double d = 0; d < 3 * k->cycle.stride(); d += step) {
            Eigen::Isometry3d local;
            actor::Pose pose = body.skeleton.restPose();
            k->cycle.sample(d, local, pose.angles);
            pose.root = Eigen::Translation3d(0, 0, d) * local;
            track.add(body, pose);
        }
        int plants = 0;
        const double slide = track.worstSlide(plants);
        EXPECT_GE(plants, 6) << "three cycles, two feet";
        EXPECT_LT(slide, 5.0) << "mm, at " << step << " mm a frame";
    }
}

TEST(WalkCycle, NeverLeavesTheJointLimits)
{
    const auto k = test::actorKit();
    ASSERT_TRUE(k);
    for (double d = 0; d < k->cycle.stride(); d += 10) {
        Eigen::Isometry3d local;
        Eigen::VectorXd angles;
        k->cycle.sample(d, local, angles);
        EXPECT_TRUE(k->model->body.skeleton.withinLimits(angles, 1e-9)) << d;
    }
}

// The actor walks where and when the kinematic actor does, its feet planted on the way.
TEST(ArticulatedActor, ArrivesWhereAndWhenTheKinematicActorDoes)
{
    const auto k = test::actorKit();
    ASSERT_TRUE(k);
    EmptyWorld world;
    for (const Target& target : {Target{Vector(0, 0, 4000), 0, false}, Target{Vector(2500, 0, 1800), 1.2, true},
                                 Target{Vector(-1500, 0, -2000), -2.5, true}}) {
        ArticulatedActor actor("bob", Vector(0, 0, 0), 0, k);
        KinematicActor kinematic("rob", Vector(0, 0, 0), 0);
        actor.goTo(target, world);
        kinematic.goTo(target, world);
        FootTrack track;
        int frames = 0;
        for (; actor.busy() && frames < 2000; ++frames) {
            actor.update(world, 0.04);
            kinematic.update(world, 0.04);
            if (actor.walking() && !actor.blending())
                track.add(k->model->body, actor.pose());
            EXPECT_EQ(actor.busy(), kinematic.busy()) << frames;
            EXPECT_LT((actor.position() - kinematic.position()).norm(), 1e-9) << frames;
        }
        EXPECT_FALSE(kinematic.busy());
        EXPECT_LT((actor.position() - target.position).norm(), 1e-9);
        if (target.turn) {
            EXPECT_NEAR(actor.yaw(), target.yaw, 1e-12);
        }
        int plants = 0;
        const double slide = track.worstSlide(plants);
        // Straight ahead and on the curves, a planted foot holds still.
        EXPECT_LT(slide, 5.0) << "mm";
        EXPECT_GE(plants, 2);
        // Standing again: the feet are on the ground, the root at its standing height.
        for (int i = 0; i < 20; ++i)
            actor.update(world, 0.04);
        EXPECT_NEAR((actor.pose().root.translation() - actor.position()).y(), k->model->body.hipHeight, 1e-6);
    }
}

}  // namespace
}  // namespace somod::runtime
