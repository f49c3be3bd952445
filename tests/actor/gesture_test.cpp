// Gestures of the articulated actor in the templates' scenarios: the push action puts the hand
// on every target (the trace's reach_end errors), the feet stay where they stand while the
// hand works, no joint leaves its limits, the head looks at the part, and the hand takes the
// gesture's shape.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "actorscenario.h"
#include "somod/runtime/actor/articulatedactor.h"

namespace somod::runtime {
namespace {

std::size_t at(int i) { return static_cast<std::size_t>(i); }

struct Watched {
    std::size_t reaches = 0;
    double worstMm = 0, worstDeg = 0;
    double worstFootMove = 0;      // mm, while gesturing
    double worstLook = 0;          // degrees between the face and the target, the nearest it gets in a gesture
    double worstLookAtReachEnd = 0;  // the same when the hand arrives
    double worstShape = 0;         // radians from the shape, at the reach's end
    bool withinLimits = true;
};

// Plays a scenario frame by frame with the articulated actor, watching its first actor.
Watched watch(const std::string& name)
{
    const auto file = test::sourceDir() / "tests" / "scenarios" / (name + ".json");
    DiagnosticSink sink(file.string());
    std::ostringstream out;
    JsonLinesTrace trace(out);
    const auto loaded = test::scenarioPlayer(file, sink, &trace);
    if (!loaded)
        return {};
    ScenarioPlayer& player = *loaded;
    const auto& actor = dynamic_cast<const ArticulatedActor&>(player.scene().user(0));
    const auto& body = [&]() -> const actor::ActorBody& {
        static std::vector<Diagnostic> d;
        static const auto kit = ActorKit::load(test::sourceDir() / "resources", d);
        return kit->model->body;
    }();
    std::vector<Diagnostic> loading;
    const auto resources = actor::discoverResources(test::sourceDir() / "resources", loading);

    Watched w;
    std::array<Eigen::Vector3d, 2> feetAtStart{};
    bool gesturing = false;
    double nearestLook = 180;
    std::vector<Eigen::Isometry3d> world;
    for (std::int64_t frame = 1; frame <= 3000; ++frame) {
        const auto lines = out.str().size();
        player.play(frame);
        if (player.scene().frame() < frame)
            break;  // done
        body.skeleton.forward(actor.pose().root, actor.pose().angles, world);
        w.withinLimits = w.withinLimits && body.skeleton.withinLimits(actor.pose().angles, 1e-9);
        const bool now = actor.push().phase() != actor::PushPhase::Idle;
        for (int side = 0; side < 2; ++side) {
            const auto foot = world[at(body.roles.ankle[at(side)])].translation();
            if (now && !gesturing)
                feetAtStart[at(side)] = foot;
            else if (now)
                w.worstFootMove = std::max(w.worstFootMove, (foot - feetAtStart[at(side)]).norm());
        }
        double look = 180;
        if (now) {
            // The look action turns the head while the hand works.
            const auto& head = world[at(body.roles.head)];
            const Eigen::Vector3d toTarget = (actor.push().hand().translation() - head.translation()).normalized();
            look = std::acos(std::clamp(head.linear().col(2).dot(toTarget), -1.0, 1.0)) * 180 / 3.14159265358979;
            nearestLook = std::min(nearestLook, look);
        } else if (gesturing) {
            w.worstLook = std::max(w.worstLook, nearestLook);
            nearestLook = 180;
        }
        gesturing = now;
        // A reach ended this frame: the hand's shape.
        std::istringstream fresh(out.str().substr(lines));
        for (std::string line; std::getline(fresh, line);) {
            const auto record = nlohmann::json::parse(line);
            if (record.value("event", "") != "reach_end")
                continue;
            ++w.reaches;
            w.worstLookAtReachEnd = std::max(w.worstLookAtReachEnd, look);
            w.worstMm = std::max(w.worstMm, record["error_mm"].get<double>());
            w.worstDeg = std::max(w.worstDeg, record["error_deg"].get<double>());
            const auto& g = player.scene().gesture(0, 0);  // every gesture of these files has one shape
            const auto* shape = resources.hand(g.handShape);
            EXPECT_NE(shape, nullptr);
            const int side = record["hand"] == "LeftHand" ? 0 : 1;
            for (const auto& [dof, angle] : shape->angles)
                w.worstShape = std::max(w.worstShape, std::fabs(actor.pose().angles[body.fingerDof(side, dof)] - angle));
        }
    }
    return w;
}

TEST(ArticulatedGestures, ReachEveryTargetOfTheDeskWithTheFeetStill)
{
    const auto w = watch("desk_every_behavior");
    EXPECT_EQ(w.reaches, 10u);
    EXPECT_LT(w.worstMm, 1.0);
    EXPECT_LT(w.worstDeg, 2.0);
    EXPECT_LT(w.worstFootMove, 5.0) << "mm";
    EXPECT_TRUE(w.withinLimits);
    EXPECT_LT(w.worstLook, 20.0) << "degrees";
    EXPECT_LT(w.worstLookAtReachEnd, 10.0) << "degrees: the head is on the target when the hand arrives";
    EXPECT_LT(w.worstShape, 1e-9);
}

TEST(ArticulatedGestures, PressTheLiftsButtons)
{
    const auto w = watch("lift_up_and_back");
    EXPECT_EQ(w.reaches, 2u);
    EXPECT_LT(w.worstLookAtReachEnd, 10.0) << "degrees";
    EXPECT_LT(w.worstMm, 1.0);
    EXPECT_LT(w.worstDeg, 2.0);
    EXPECT_TRUE(w.withinLimits);
    EXPECT_LT(w.worstShape, 1e-9);
}

}  // namespace
}  // namespace somod::runtime
