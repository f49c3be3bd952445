// The Keyframe action algorithm: a gesture plays a BVH clip of resources/actors on the
// articulated actor's body, in place, at the gesture's speed; the scenario player refuses a
// gesture that names a clip the actor does not have.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <utility>

#include "actorscenario.h"
#include "somod/runtime/actor/articulatedactor.h"

namespace somod::runtime {
namespace {

TEST(Keyframe, TheWalkClipIsOneTheActorCanPlay)
{
    std::vector<Diagnostic> diagnostics;
    const auto kit = ActorKit::load(test::sourceDir() / "resources", diagnostics);
    ASSERT_TRUE(kit);
    const auto* walk = kit->keyframe("walkfwd");
    ASSERT_NE(walk, nullptr);
    const auto& clip = kit->model->clip;
    EXPECT_EQ(walk->frameCount(), clip.motion.frameCount);
    EXPECT_NEAR(walk->duration(), clip.motion.frameTime * static_cast<double>(clip.motion.frameCount - 1), 1e-12);
    EXPECT_EQ(kit->keyframe("wave"), nullptr);
}

TEST(Keyframe, TheStagePlaysTheClipInPlaceAtEachGesturesSpeed)
{
    const auto file = test::sourceDir() / "tests" / "scenarios" / "keyframe_stage.json";
    DiagnosticSink sink(file.string());
    MemoryTrace trace;
    auto player = test::scenarioPlayer(file, sink, &trace);
    ASSERT_TRUE(player);
    const auto& actor = dynamic_cast<const ArticulatedActor&>(player->scene().user(0));
    std::vector<Diagnostic> diagnostics;
    const auto kit = ActorKit::load(test::sourceDir() / "resources", diagnostics);
    const auto* walk = kit->keyframe("walkfwd");
    ASSERT_NE(walk, nullptr);

    std::size_t played = 0;
    double lastTime = -1;
    bool blended = true;  // the posture of a frame whose blend ended in it is still blended
    for (std::int64_t frame = 1; player->scene().frame() == frame - 1 && frame < 2000; ++frame) {
        player->play(frame);
        const bool wasBlended = std::exchange(blended, actor.blending());
        if (!actor.playingKeyframe() || wasBlended || actor.blending())
            continue;
        // The posture is the clip's at the actor's clip time; the root stays over the spot.
        Eigen::Isometry3d root;
        Eigen::VectorXd angles;
        walk->sample(actor.keyframeTime(), root, angles);
        ASSERT_TRUE(actor.pose().angles.isApprox(angles, 1e-12)) << "frame " << frame;
        Eigen::Vector3d offset = actor.pose().root.translation() - actor.position();
        offset.y() = 0;
        ASSERT_LT(offset.norm(), 1e-6) << "frame " << frame;
        if (actor.keyframeTime() != lastTime)
            ++played;
        lastTime = actor.keyframeTime();
    }
    EXPECT_GT(played, 100u);
    // Each gesture lasts the clip's duration over its speed (1, then 2), at 25 frames a second.
    std::vector<std::int64_t> starts, ends;
    for (const auto& line : trace.lines) {
        if (line.instruction == "UserDoGest")
            starts.push_back(line.frame);
        if (line.event == "reach_end")
            ends.push_back(line.frame);
    }
    ASSERT_EQ(starts.size(), 2u);
    ASSERT_EQ(ends.size(), 2u);
    EXPECT_NEAR(static_cast<double>(ends[0] - starts[0]), walk->duration() * 25, 1.5);
    EXPECT_NEAR(static_cast<double>(ends[1] - starts[1]), walk->duration() * 25 / 2, 1.5);
    EXPECT_EQ(player->scene().requestState(player->requestId(0)).status, RequestStatus::Done);
}

TEST(Keyframe, AGestureThatNamesAClipTheActorLacksIsRefusedBeforePlaying)
{
    const auto folder = std::filesystem::temp_directory_path() / "somod_keyframe_test";
    std::filesystem::create_directories(folder);
    auto text = test::readText(test::sourceDir() / "tests" / "scenarios" / "objects" / "stage.so");
    const auto at = text.find("walk_fast       walkfwd");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 23, "walk_fast       wave   ");
    std::ofstream(folder / "stage.so") << text;
    std::filesystem::copy_file(test::sourceDir() / "tests" / "scenarios" / "objects" / "stage.iv", folder / "stage.iv",
                               std::filesystem::copy_options::overwrite_existing);
    std::ofstream(folder / "scenario.json")
        << R"({"objects": [{"name": "stage", "file": "stage.so"}], "actors": [{"name": "ann"}],
              "requests": [{"frame": 0, "actor": "ann", "object": "stage", "interaction": "perform"}]})";
    DiagnosticSink sink((folder / "scenario.json").string());
    auto player = test::scenarioPlayer(folder / "scenario.json", sink, nullptr,
                                       ScenarioPlayer::Actors::Articulated, /*load=*/false);
    ASSERT_TRUE(player);
    EXPECT_FALSE(player->load(sink));
    ASSERT_FALSE(sink.diagnostics().empty());
    const auto message = sink.diagnostics().back().toString();
    EXPECT_NE(message.find("stage.so:20:17: error: gesture 'walk_fast' plays the keyframe clip 'wave', which "),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("does not hold (it holds walkfwd)"), std::string::npos) << message;
    std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace somod::runtime
