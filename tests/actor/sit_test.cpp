// The sit action of thesis 5.5 on the chair template: the articulated actor walks to the
// chair, turns its back to it and sits: the pelvis arrives on the seat's frame, the feet stay
// where they stood, the knees bend, the arms and the column keep their angles, no joint leaves
// its limits; sent away, it stands up and walks.
#include <gtest/gtest.h>

#include <cmath>

#include "actorscenario.h"
#include "somod/runtime/actor/articulatedactor.h"

namespace somod::runtime {
namespace {

std::size_t at(int i) { return static_cast<std::size_t>(i); }

// How far a knee is bent: 180 degrees less the angle at the knee between thigh and shin.
double kneeBend(const std::vector<Eigen::Isometry3d>& world, const actor::HumanoidRoles& roles, int side)
{
    const Eigen::Vector3d hip = world[at(roles.hip[at(side)])].translation();
    const Eigen::Vector3d knee = world[at(roles.knee[at(side)])].translation();
    const Eigen::Vector3d ankle = world[at(roles.ankle[at(side)])].translation();
    const double cosine = (hip - knee).normalized().dot((ankle - knee).normalized());
    return 180 - std::acos(std::clamp(cosine, -1.0, 1.0)) * 180 / 3.14159265358979323846;
}

TEST(Sit, TheActorSitsOnTheChairWithItsFeetWhereTheyStoodAndStandsUpToLeave)
{
    const auto file = test::sourceDir() / "tests" / "scenarios" / "chair_sit_and_stand.json";
    DiagnosticSink sink(file.string());
    MemoryTrace trace;
    const auto loaded = test::scenarioPlayer(file, sink, &trace);
    ASSERT_TRUE(loaded);
    ScenarioPlayer& player = *loaded;
    const auto& actor = dynamic_cast<const ArticulatedActor&>(player.scene().user(0));
    const auto& skeleton = actor.skeleton();
    std::vector<Diagnostic> diagnostics;
    const auto kit = ActorKit::load(test::sourceDir() / "resources", diagnostics);
    ASSERT_TRUE(kit);
    const auto& roles = kit->model->body.roles;

    std::vector<Eigen::Isometry3d> world;
    std::array<Eigen::Isometry3d, 2> feet;
    Eigen::VectorXd anglesAtStart;
    bool wasSitting = false, seated = false, stoodUp = false;
    double mostBent = 0;
    std::int64_t frame = 0;
    while (player.scene().frame() == frame && frame < 2000) {
        player.play(++frame);
        skeleton.forward(actor.pose().root, actor.pose().angles, world);
        ASSERT_TRUE(skeleton.withinLimits(actor.pose().angles, 1e-9)) << "frame " << frame;
        if (actor.sitting() && !wasSitting) {
            // The first frame down: where the feet stand now is where they must stay.
            for (int side = 0; side < 2; ++side)
                feet[at(side)] = world[at(roles.ankle[at(side)])];
            anglesAtStart = actor.pose().angles;
        }
        if (actor.sitting()) {
            for (int side = 0; side < 2; ++side) {
                const auto& ankle = world[at(roles.ankle[at(side)])];
                ASSERT_LT((ankle.translation() - feet[at(side)].translation()).norm(), 1.0) << "frame " << frame;
                mostBent = std::max(mostBent, kneeBend(world, roles, side));
            }
            // Only the legs move: the column, the arms and the head keep their angles.
            for (int d = 0; d < skeleton.dofCount(); ++d) {
                const int joint = skeleton.jointOf(d);
                bool leg = false;
                for (int side = 0; side < 2; ++side)
                    leg = leg || skeleton.isAncestor(roles.hip[at(side)], joint);
                if (!leg) {
                    ASSERT_NEAR(actor.pose().angles[d], anglesAtStart[d], 1e-12) << skeleton.dof(d).name;
                }
            }
        }
        if (actor.sitting() && !actor.busy() && !seated) {
            seated = true;
            // On the seat: the pelvis where the chair's gesture puts it (the chair stands at the origin).
            const auto pelvis = actor.sit().pelvis(actor.pose());
            EXPECT_LT((pelvis.translation() - Eigen::Vector3d(0, 560, -20)).norm(), 1e-6);
            EXPECT_LT(Eigen::Quaterniond(pelvis.linear()).angularDistance(Eigen::Quaterniond::Identity()), 1e-9)
                << "it faces +z, as the seat";
            for (int side = 0; side < 2; ++side)
                EXPECT_GT(kneeBend(world, roles, side), 60) << "side " << side;
        }
        stoodUp = stoodUp || (wasSitting && !actor.sitting());
        wasSitting = actor.sitting();
    }
    EXPECT_TRUE(seated);
    EXPECT_TRUE(stoodUp);
    EXPECT_LT(mostBent, 140);
    EXPECT_FALSE(actor.sitting());
    EXPECT_LT((actor.position() - Eigen::Vector3d(0, 0, 1200)).norm(), 1e-6) << "it walked away";
    // reach_end reports how far the feet moved: nothing to speak of.
    bool reported = false;
    for (const auto& line : trace.lines)
        reported = reported || line.event == "reach_end";
    EXPECT_TRUE(reported);
    EXPECT_EQ(player.scene().requestState(player.requestId(1)).status, RequestStatus::Done);
}

}  // namespace
}  // namespace somod::runtime
