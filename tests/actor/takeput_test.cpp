// Take and put (thesis 4.4.3) in the computer template's diskette scenario, after the script
// of appendix 10.4: the actor ejects the diskette, takes it, walks away with it in its hand,
// comes back, puts it where it came from and pushes it in. Both actors, frame by frame.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "actorscenario.h"
#include "somod/runtime/actor/articulatedactor.h"

namespace somod::runtime {
namespace {

constexpr double pi = 3.14159265358979323846;

double angleDegrees(const Affine& a, const Affine& b)
{
    const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
    return qa.angularDistance(qb) * 180 / pi;
}

struct Floppy {
    explicit Floppy(ScenarioPlayer::Actors actors)
    {
        const auto file = test::sourceDir() / "tests" / "scenarios" / "computer_floppy.json";
        DiagnosticSink sink(file.string());
        player = test::scenarioPlayer(file, sink, &trace, actors);
        if (!player)
            return;
        part = *scene().instance(0).definition().names().find(FeatureKind::Part, "floppy");
        rest = scene().partFrame(0, part);
    }
    const Scene& scene() const { return player->scene(); }
    Affine floppy() const { return scene().partFrame(0, part); }
    // The frame of the first event `name`.
    std::int64_t frameOf(const std::string& name) const
    {
        for (const auto& line : trace.lines)
            if (line.event == name)
                return line.frame;
        ADD_FAILURE() << "no " << name << " event";
        return -1;
    }

    MemoryTrace trace;
    std::unique_ptr<ScenarioPlayer> player;
    std::uint32_t part = 0;
    Affine rest = Affine::Identity();
};

void takesCarriesAndPutsBack(ScenarioPlayer::Actors actors)
{
    Floppy f(actors);
    ASSERT_TRUE(f.player);
    // Play to the take; the ejected diskette is where the hierarchy puts it.
    std::int64_t frame = 0;
    while (f.trace.lines.empty() || f.trace.lines.back().event != "take") {
        f.player->play(++frame);
        ASSERT_LT(frame, 400) << "no take";
    }
    ASSERT_TRUE(f.scene().user(0).holding());
    EXPECT_EQ(f.scene().user(0).holding()->part, f.part);
    EXPECT_EQ(f.scene().user(0).holding()->hand, Hand::Left);
    const Affine ejected = f.scene().instance(0).homeFrame(f.part);
    EXPECT_NEAR((ejected.translation() - f.rest.translation()).norm(), 60, 1e-6) << "the eject command moves it 60 mm";
    EXPECT_NEAR((f.floppy().translation() - ejected.translation()).norm(), 0, 1e-6) << "taking does not move it";

    // Carried: the diskette keeps its place in the hand while the actor walks 1.5 m away.
    const auto* articulated = dynamic_cast<const ArticulatedActor*>(&f.scene().user(0));
    const auto inHand = [&] {
        const Affine hand = articulated ? Affine(articulated->handFrame(0).matrix())
                                        : placement(f.scene().user(0).position(), f.scene().user(0).yaw());
        return Affine(hand.inverse() * f.floppy());
    };
    f.player->play(++frame);
    const Affine grip = inHand();
    double farthest = 0;
    while (f.scene().user(0).holding()) {
        const Affine now = inHand();
        ASSERT_LT((now.translation() - grip.translation()).norm(), 1e-6) << "frame " << frame;
        ASSERT_LT(angleDegrees(now, grip), 1e-6) << "frame " << frame;
        farthest = std::max(farthest, (f.floppy().translation() - ejected.translation()).norm());
        ASSERT_TRUE(f.scene().instance(0).homeFrame(f.part).isApprox(ejected)) << "the hierarchy keeps its place";
        f.player->play(++frame);
        ASSERT_LT(frame, 800) << "never put back";
    }
    EXPECT_GT(farthest, 1400) << "it went with the actor";

    // Put back where it was taken from (the hand reaches the same target), in the hierarchy again.
    EXPECT_GE(frame, f.frameOf("put"));
    EXPECT_LT((f.floppy().translation() - ejected.translation()).norm(), 1.0);
    EXPECT_LT(angleDegrees(f.floppy(), ejected), 0.1);
    EXPECT_TRUE(f.floppy().isApprox(f.scene().instance(0).homeFrame(f.part)));
    EXPECT_FALSE(f.scene().instance(0).carried(f.part));

    // Pushed in: it is at rest again, within the hand's error.
    f.player->play();
    EXPECT_LT((f.floppy().translation() - f.rest.translation()).norm(), 1.0);
    for (std::size_t r = 0; r < 5; ++r)
        EXPECT_EQ(f.scene().requestState(f.player->requestId(r)).status, RequestStatus::Done) << r;
    EXPECT_TRUE(f.scene().notes().empty()) << f.scene().notes().front();
}

TEST(TakePut, TheKinematicActorCarriesTheDisketteAndPutsItBack)
{
    takesCarriesAndPutsBack(ScenarioPlayer::Actors::Kinematic);
}

TEST(TakePut, TheArticulatedActorCarriesTheDisketteInItsHandAndPutsItBack)
{
    takesCarriesAndPutsBack(ScenarioPlayer::Actors::Articulated);
}

// Only the hand that holds a part can put it: bob's put fails its request, and ann, who holds
// the diskette, still does, until she puts it back herself.
TEST(TakePut, APutByAUserWhoDoesNotHoldThePartFailsItsRequest)
{
    const auto folder = std::filesystem::temp_directory_path() / "somod_takeput_test";
    std::filesystem::create_directories(folder);
    const auto file = folder / "two_actors.json";
    {
        std::ofstream out(file);
        out << R"({"frames": 2000,
  "objects": [{"name": "computer", "file": ")"
            << (test::sourceDir() / "templates" / "computer" / "computer.so").string() << R"(", "position": [0, 0, 0]}],
  "actors": [{"name": "ann", "position": [0, 0, 1500], "yaw": 180}, {"name": "bob", "position": [800, 0, 1500]}],
  "requests": [
    {"frame": 0, "actor": "ann", "object": "computer", "interaction": "eject_floppy"},
    {"frame": 0, "actor": "ann", "object": "computer", "interaction": "take_floppy", "after": 0},
    {"frame": 0, "actor": "bob", "object": "computer", "interaction": "put_floppy", "after": 1},
    {"frame": 0, "actor": "ann", "object": "computer", "interaction": "put_floppy", "after": 2}]})";
    }
    DiagnosticSink sink(file.string());
    const auto loaded = test::scenarioPlayer(file, sink, nullptr, ScenarioPlayer::Actors::Kinematic);
    ASSERT_TRUE(loaded);
    ScenarioPlayer& player = *loaded;
    player.play();
    const auto& scene = player.scene();
    const auto& bob = scene.requestState(player.requestId(2));
    EXPECT_EQ(bob.status, RequestStatus::Failed);
    EXPECT_EQ(bob.reason, "put 'put_floppy': bob does not hold part 'floppy'");
    EXPECT_EQ(scene.requestState(player.requestId(3)).status, RequestStatus::Done);
    EXPECT_FALSE(scene.user(0).holding());
    EXPECT_FALSE(scene.user(1).holding());
    const auto part = *scene.instance(0).definition().names().find(FeatureKind::Part, "floppy");
    EXPECT_FALSE(scene.instance(0).carried(part));
    std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace somod::runtime
