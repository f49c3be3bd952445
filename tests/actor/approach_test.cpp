// UserDoGest's "come close enough" with the articulated actor (reach.h): from the place the
// approach stops at, the push action puts the hand on targets high and low, ahead, beside and
// behind; what stays out of reach fails with the body's own miss.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <cmath>
#include <sstream>

#include "actorscenario.h"
#include "somod/runtime/actor/articulatedactor.h"

namespace somod::runtime {
namespace {

// A world holding one gesture of the hand at a fixed target; it keeps what the reach reported.
class OneTargetWorld final : public World {
public:
    explicit OneTargetWorld(const Affine& target) : target_(target)
    {
        gesture_.name = "press";
        gesture_.algorithm = "ActionDefault";
        gesture_.handShape = "ButtonPress";
    }
    Affine instanceFrame(std::uint32_t) const override { return Affine::Identity(); }
    Affine partFrame(std::uint32_t, std::uint32_t) const override { return Affine::Identity(); }
    const Gesture& gesture(std::uint32_t, std::uint32_t) const override { return gesture_; }
    bool partMoving(std::uint32_t, std::uint32_t) const override { return false; }
    Affine gestureTarget(const GestureTask&) const override { return target_; }
    void reachEnded(SmartObjUser&, const GestureTask&, const Affine&, double errorMm, double) override
    {
        error = errorMm;
    }
    void handMoved(const SmartObjUser&, const Affine&) override {}

    std::optional<double> error;

private:
    Affine target_;
    Gesture gesture_;
};

// A button at `height`, 3 m from an actor at the origin facing +z, `bearing` degrees to its
// left; the hand's fingers point away from the actor, the thumb up (as the templates' presses).
Affine buttonAt(double height, double bearingDegrees)
{
    const double bearing = bearingDegrees * 3.14159265358979323846 / 180;
    const Vector away(std::sin(bearing), 0, std::cos(bearing));
    Affine target = Affine::Identity();
    target.linear().col(0) = away;
    target.linear().col(1) = Vector::UnitY();
    target.linear().col(2) = away.cross(Vector::UnitY());
    target.translation() = away * 3000 + Vector(0, height, 0);
    return target;
}

TEST(ArticulatedApproach, FromWhereItStopsTheHandGetsToTargetsHighAndLowAllAround)
{
    for (const double height : {400.0, 800.0, 1200.0, 1600.0, 2000.0}) {
        for (const double bearing : {0.0, 90.0, 180.0, -135.0}) {
            SCOPED_TRACE("height " + std::to_string(height) + ", bearing " + std::to_string(bearing));
            OneTargetWorld world(buttonAt(height, bearing));
            ArticulatedActor actor("ann", Vector::Zero(), 0, test::actorKit());
            actor.doGesture({0, 0, Hand::Right}, world);
            int frames = 0;
            for (; frames < 1000 && !world.error; ++frames)
                actor.update(world, 0.04);
            ASSERT_TRUE(world.error);
            EXPECT_LT(*world.error, 1.0);
            // It walked: 3 m is beyond any arm.
            EXPECT_GT(actor.position().norm(), 1500);
            EXPECT_FALSE(actor.busy());
        }
    }
}

// The scenario of tests/scenarios: the high push and the push seen from the mat stay out of
// reach; each request fails with the miss its reach_end reports, more than the tolerance.
TEST(ArticulatedApproach, WhatStaysOutOfReachFailsWithTheBodysOwnMiss)
{
    const auto file = test::sourceDir() / "tests" / "scenarios" / "gesture_out_of_reach.json";
    DiagnosticSink sink(file.string());
    std::ostringstream out;
    JsonLinesTrace trace(out);
    const auto player = test::scenarioPlayer(file, sink, &trace);
    ASSERT_TRUE(player);
    player->play();
    std::istringstream lines(out.str());
    std::size_t misses = 0;
    for (std::string line; std::getline(lines, line);) {
        const auto record = nlohmann::json::parse(line);
        if (record.value("event", "") != "reach_end")
            continue;
        const double missed = record["error_mm"].get<double>();
        EXPECT_GT(missed, SceneOptions{}.reachToleranceMm) << line;
        const std::string reason = "gesture '" + record["gesture"].get<std::string>() + "' out of reach by " +
                                   std::to_string(std::lround(missed)) + " mm";
        const auto request = record["actor"] == "ann" ? 0 : 1;
        const auto& state = player->scene().requestState(player->requestId(static_cast<std::size_t>(request)));
        EXPECT_EQ(state.status, RequestStatus::Failed);
        EXPECT_EQ(state.reason, reason);
        ++misses;
    }
    EXPECT_EQ(misses, 2u);
}

}  // namespace
}  // namespace somod::runtime
