// The scenario suite (SPEC.md sections 4-7): each tests/scenarios/NAME.json played by the
// ScenarioPlayer ends in exactly the state of NAME.expected.json, plays the same trace each
// time, and its trace shows what the scenario is about.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "somod/runtime/reach.h"
#include "somod/runtime/scenario.h"
#include "testpaths.h"

namespace somod::runtime {
namespace {

std::filesystem::path scenarioFolder() { return test::sourceDir() / "tests" / "scenarios"; }

bool isExpected(const std::filesystem::path& file) { return file.string().ends_with(".expected.json"); }

// The scenarios that have an expected final state, by name, sorted.
std::vector<std::string> scenarioNames()
{
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(scenarioFolder())) {
        const auto& file = entry.path();
        if (file.extension() == ".json" && !isExpected(file) &&
            std::filesystem::exists(scenarioFolder() / (file.stem().string() + ".expected.json")))
            names.push_back(file.stem().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::string joined(const std::vector<Diagnostic>& diagnostics)
{
    std::string text;
    for (const auto& diagnostic : diagnostics)
        text += diagnostic.toString() + '\n';
    return text;
}

// Reads and loads a scenario, failing the test (and giving null) on any error.
std::unique_ptr<ScenarioPlayer> load(const std::string& name, SceneOptions options = {})
{
    const auto file = scenarioFolder() / (name + ".json");
    DiagnosticSink sink(file.string());
    auto scenario = readScenario(file, sink);
    EXPECT_TRUE(scenario) << joined(sink.diagnostics());
    if (!scenario)
        return nullptr;
    auto player = std::make_unique<ScenarioPlayer>(std::move(*scenario), std::move(options));
    const bool loaded = player->load(sink);
    EXPECT_TRUE(loaded) << joined(sink.diagnostics());
    return loaded ? std::move(player) : nullptr;
}

// Where two texts first differ, as "line N: 'a' / 'b'", for a readable failure.
std::string firstDifference(const std::string& a, const std::string& b)
{
    std::istringstream left(a), right(b);
    std::string l, r;
    for (int line = 1;; ++line) {
        const bool moreLeft = static_cast<bool>(std::getline(left, l));
        const bool moreRight = static_cast<bool>(std::getline(right, r));
        if (!moreLeft && !moreRight)
            return "no difference";
        if (!moreLeft || !moreRight || l != r)
            return "line " + std::to_string(line) + ": '" + (moreLeft ? l : "<end>") + "' / '" +
                   (moreRight ? r : "<end>") + "'";
    }
}

TEST(ScenarioSuite, HasAtLeastEightScenariosEachWithItsExpectedState)
{
    EXPECT_GE(scenarioNames().size(), 8u);
    for (const auto& entry : std::filesystem::directory_iterator(scenarioFolder())) {
        const auto& file = entry.path();
        if (file.extension() == ".json" && !isExpected(file)) {
            EXPECT_TRUE(std::filesystem::exists(scenarioFolder() / (file.stem().string() + ".expected.json")))
                << file << " has no expected final state";
        }
    }
}

class ScenarioFile : public testing::TestWithParam<std::string> {};

TEST_P(ScenarioFile, EndsInTheExpectedState)
{
    const auto player = load(GetParam());
    ASSERT_TRUE(player);
    player->play();
    // The expected file is what `sotool play` prints: the final state and a newline.
    const auto actual = player->finalState() + '\n';
    const auto expected = test::readText(scenarioFolder() / (GetParam() + ".expected.json"));
    EXPECT_TRUE(actual == expected) << "first difference (actual / expected): " << firstDifference(actual, expected)
                                    << "\n--- actual:\n" << actual << "--- expected:\n" << expected;
}

// writeScenario (a viewer saving what was done): each scenario written out, saved in another
// folder and read back plays to the same final state, byte for byte.
TEST_P(ScenarioFile, WrittenAndReadBackEndsTheSame)
{
    const auto file = scenarioFolder() / (GetParam() + ".json");
    DiagnosticSink sink(file.string());
    auto scenario = readScenario(file, sink);
    ASSERT_TRUE(scenario);
    const auto folder = std::filesystem::temp_directory_path() / ("somod-written-" + GetParam());
    std::filesystem::create_directories(folder);
    const auto written = folder / "again.json";
    {
        std::ofstream out(written);
        out << writeScenario(*scenario, folder);
    }
    DiagnosticSink again(written.string());
    auto read = readScenario(written, again);
    ASSERT_TRUE(read) << joined(again.diagnostics()) << test::readText(written);
    EXPECT_EQ(read->objects.size(), scenario->objects.size());
    EXPECT_EQ(read->requests.size(), scenario->requests.size());
    ScenarioPlayer original(std::move(*scenario), {}), replayed(std::move(*read), {});
    ASSERT_TRUE(original.load(sink));
    ASSERT_TRUE(replayed.load(again)) << joined(again.diagnostics());
    original.play();
    replayed.play();
    EXPECT_EQ(replayed.finalState(), original.finalState());
    std::filesystem::remove_all(folder);
}

TEST_P(ScenarioFile, PlaysTheSameTraceTwice)
{
    std::string traces[2], states[2];
    for (int run = 0; run < 2; ++run) {
        std::ostringstream out;
        JsonLinesTrace trace(out);
        SceneOptions options;
        options.trace = &trace;
        const auto player = load(GetParam(), options);
        ASSERT_TRUE(player);
        player->play();
        traces[run] = out.str();
        states[run] = player->finalState();
    }
    EXPECT_FALSE(traces[0].empty());
    EXPECT_TRUE(traces[0] == traces[1]) << firstDifference(traces[0], traces[1]);
    EXPECT_EQ(states[0], states[1]);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ScenarioFile, testing::ValuesIn(scenarioNames()),
                         [](const testing::TestParamInfo<std::string>& parameter) { return parameter.param; });

// A scenario played with its trace kept in memory.
struct Recorded {
    explicit Recorded(const std::string& name, SceneOptions options = {})
    {
        options.trace = &trace;
        player = load(name, std::move(options));
    }
    const Scene& scene() const { return player->scene(); }
    const RequestState& request(std::size_t index) const
    {
        return player->scene().requestState(player->requestId(index));
    }
    std::vector<MemoryTrace::Line> select(const std::function<bool(const MemoryTrace::Line&)>& keep) const
    {
        std::vector<MemoryTrace::Line> kept;
        std::copy_if(trace.lines.begin(), trace.lines.end(), std::back_inserter(kept), keep);
        return kept;
    }
    std::vector<MemoryTrace::Line> instructions(const std::string& name, const std::string& args = {}) const
    {
        return select([&](const auto& l) { return l.instruction == name && (args.empty() || l.text == args); });
    }
    std::vector<MemoryTrace::Line> events(const std::string& name) const
    {
        return select([&](const auto& l) { return l.event == name; });
    }
    // The thread that started the request for `behavior` (the first one, if several).
    std::uint32_t threadOf(const std::string& behavior) const
    {
        for (const auto& line : events("request_start"))
            if (line.behavior == behavior)
                return line.thread;
        ADD_FAILURE() << "no request_start for " << behavior;
        return 0;
    }

    MemoryTrace trace;  // before the player, which writes to it
    std::unique_ptr<ScenarioPlayer> player;
};

// Each actor walks through the autodoor: one `DoCmd opendoor` before anyone walks out, one
// `DoCmd closedoor` once every actor has arrived on the other side.
void expectOneOpeningAndOneClosingAfterEveryone(const std::string& name, std::size_t actors)
{
    SCOPED_TRACE(name);
    Recorded r(name);
    ASSERT_TRUE(r.player);
    r.player->play();
    const auto opens = r.instructions("DoCmd", "opendoor");
    const auto closes = r.instructions("DoCmd", "closedoor");
    ASSERT_EQ(opens.size(), 1u);
    ASSERT_EQ(closes.size(), 1u);
    const auto starts = r.events("request_start");
    ASSERT_EQ(starts.size(), actors);
    for (const auto& start : starts) {
        SCOPED_TRACE("thread " + std::to_string(start.thread));
        const auto& lines = r.trace.lines;
        const auto own = [&](const MemoryTrace::Line& l) { return l.thread == start.thread; };
        // The last UserGoTo (to the far side) starts after the door began to open, and the
        // thread's next line (its arrival) comes no later than the closing.
        const auto last = std::find_if(lines.rbegin(), lines.rend(), [&](const auto& l) {
            return own(l) && l.instruction == "UserGoTo";
        });
        ASSERT_NE(last, lines.rend());
        EXPECT_TRUE(last->text == "pos_out" || last->text == "pos_out_2") << last->text;
        EXPECT_GE(last->frame, opens[0].frame);
        const auto arrival = std::find_if(last.base(), lines.end(), own);
        ASSERT_NE(arrival, lines.end());
        EXPECT_LT(last->frame, closes[0].frame);
        EXPECT_LE(arrival->frame, closes[0].frame);
    }
    for (const auto& end : r.events("request_end"))
        EXPECT_EQ(end.status, "done");
}

TEST(ScenarioTrace, ThreeActorsOneOpeningOneClosingAfterTheLast)
{
    expectOneOpeningAndOneClosingAfterEveryone("three_actors_through_the_door", 3);
}

TEST(ScenarioTrace, OppositeSidesOneOpeningOneClosingAfterBoth)
{
    expectOneOpeningAndOneClosingAfterEveryone("two_actors_opposite_sides", 2);
    // Each went to the other side, by the plan for its side.
    Recorded r("two_actors_opposite_sides");
    ASSERT_TRUE(r.player);
    r.player->play();
    const auto goes = r.instructions("UserGoTo");
    std::set<std::string> targets;
    for (const auto& line : goes)
        targets.insert(line.text);
    EXPECT_EQ(targets, (std::set<std::string>{"pos_in", "pos_out", "pos_in_2", "pos_out_2"}));
}

// Frame by frame: the actor is attached to the cabin while it moves, rides it (its height is
// the cabin's), and gets off at 5400 mm on the way up and at 0 on the way back.
TEST(ScenarioTrace, TheActorRidesTheCabinUpAndBack)
{
    Recorded r("lift_up_and_back");
    ASSERT_TRUE(r.player);
    const auto& scene = r.scene();
    const auto& lift = scene.instance(0);
    const auto cabin = lift.definition().names().find(FeatureKind::Part, "cabine");
    ASSERT_TRUE(cabin);
    const auto& actor = scene.user(0);
    const double floorOfCabin = lift.partFrame(*cabin).translation().y();
    struct Ride {
        Vector on = Vector::Zero(), off = Vector::Zero();
        int movingFrames = 0;
    };
    std::vector<Ride> rides;
    bool attached = false;
    Vector before = actor.position();
    for (std::int64_t frame = 1; frame <= 2000; ++frame) {
        before = actor.position();
        r.player->play(frame);
        const bool cabinMoving = lift.partMoving(*cabin);
        if (actor.attachment()) {
            EXPECT_EQ(actor.attachment()->part, *cabin);
            if (!attached)
                rides.push_back({before, Vector::Zero(), 0});  // where it got on
            rides.back().movingFrames += cabinMoving ? 1 : 0;
            EXPECT_NEAR(actor.position().y(), lift.partFrame(*cabin).translation().y() - floorOfCabin, 1e-6)
                << "frame " << frame;
        } else {
            EXPECT_FALSE(cabinMoving) << "the cabin moves without its rider at frame " << frame;
            if (attached)
                rides.back().off = actor.position();
        }
        attached = actor.attachment().has_value();
        if (r.player->requestId(1) != none && r.request(1).ended_())
            break;
    }
    ASSERT_EQ(rides.size(), 2u);
    EXPECT_NEAR(rides[0].on.y(), 0, 1e-6);
    EXPECT_NEAR(rides[0].off.y(), 5400, 1e-6);
    EXPECT_NEAR(rides[1].on.y(), 5400, 1e-6);
    EXPECT_NEAR(rides[1].off.y(), 0, 1e-6);
    for (const auto& ride : rides) {
        // 0 to 1 by 0.025: the cabin moves 40 frames, the last of which ends the command.
        EXPECT_EQ(ride.movingFrames, 39);
        // The cabin moves straight up and down: the rider keeps its place in it.
        EXPECT_NEAR(ride.on.x(), ride.off.x(), 1e-6);
        EXPECT_NEAR(ride.on.z(), ride.off.z(), 1e-6);
    }
    EXPECT_FALSE(actor.attachment());
    EXPECT_EQ(r.request(0).status, RequestStatus::Done);
    EXPECT_EQ(r.request(1).status, RequestStatus::Done);
}

// A walk, a second request of the same actor (it waits for the first), a request with
// `after` and a later `frame` (the frame decides) and one with `after` and an earlier frame
// (the end of the other decides).
TEST(ScenarioTrace, RequestsOfOneActorQueueAndAfterKeepsItsFrame)
{
    Recorded r("walk_and_queue");
    ASSERT_TRUE(r.player);
    r.player->play();
    const auto& walk = r.request(0);
    const auto& enter = r.request(1);
    const auto& later = r.request(2);
    const auto& back = r.request(3);
    EXPECT_EQ(walk.started, 0);
    EXPECT_GT(walk.ended, 0);
    EXPECT_EQ(enter.started, walk.ended + 1);
    EXPECT_GT(150, walk.ended);
    EXPECT_EQ(later.started, 150);
    EXPECT_EQ(back.started, enter.ended + 1);
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_EQ(r.request(i).status, RequestStatus::Done) << i;
    // The door opened for each passage.
    EXPECT_EQ(r.instructions("DoCmd", "opendoor").size(), 2u);
    EXPECT_EQ(r.instructions("DoCmd", "closedoor").size(), 2u);
}

// WaitVar between two requests: ann waits at the line until bob has set the signal, and
// goes on at the next frame.
TEST(ScenarioTrace, WaitVarHoldsOneRequestUntilAnotherSetsTheVariable)
{
    Recorded r("signal_waitvar");
    ASSERT_TRUE(r.player);
    r.player->play();
    const auto ann = r.threadOf("wait_for_signal");
    const auto bob = r.threadOf("give_signal");
    const auto waits = r.instructions("WaitVar");
    const auto sets = r.instructions("SetVar", "signal true");
    ASSERT_EQ(waits.size(), 1u);
    ASSERT_EQ(sets.size(), 1u);
    EXPECT_EQ(waits[0].thread, ann);
    EXPECT_EQ(sets[0].thread, bob);
    EXPECT_LT(waits[0].frame + 10, sets[0].frame);  // a real wait
    const auto beyond = r.instructions("UserGoTo", "beyond");
    ASSERT_EQ(beyond.size(), 1u);
    EXPECT_EQ(beyond[0].frame, sets[0].frame + 1);
}

// An object control behavior starts when the object is placed and again at the frame after
// it ends, each time in a new thread, with no user and no request.
TEST(ScenarioTrace, ObjectControlStartsAgainTheFrameAfterItEnds)
{
    Recorded r("object_control_counter");
    ASSERT_TRUE(r.player);
    r.player->play();
    const auto counts = r.instructions("IncVar", "ticks 1.00");
    ASSERT_EQ(counts.size(), 10u);
    for (std::size_t i = 0; i < counts.size(); ++i) {
        EXPECT_EQ(counts[i].frame, static_cast<std::int64_t>(2 * i)) << i;  // IncVar, Pause: ends one frame later
        if (i > 0) {
            EXPECT_GT(counts[i].thread, counts[i - 1].thread);
        }
    }
    EXPECT_EQ(r.events("request_start").size(), 1u);  // only wait_ten's
    EXPECT_EQ(r.request(0).status, RequestStatus::Done);
}

// Runaway plans end "failed" in the frame they run away, with a reason naming the
// behavior; the actor is free for its next request and the other actor goes on.
TEST(ScenarioTrace, RunawayPlansFailWithoutStoppingTheOthers)
{
    Recorded r("runaway_plan");
    ASSERT_TRUE(r.player);
    r.player->play();
    const auto& spin = r.request(1);
    const auto& dig = r.request(3);
    EXPECT_EQ(spin.status, RequestStatus::Failed);
    EXPECT_EQ(spin.started, spin.ended);
    EXPECT_NE(spin.reason.find("'spin'"), std::string::npos) << spin.reason;
    EXPECT_EQ(dig.status, RequestStatus::Failed);
    EXPECT_EQ(dig.started, dig.ended);
    EXPECT_NE(dig.reason.find("dig"), std::string::npos) << dig.reason;
    EXPECT_EQ(r.request(2).started, spin.ended + 1);
    EXPECT_EQ(r.request(2).status, RequestStatus::Done);
    EXPECT_EQ(r.request(0).status, RequestStatus::Done);
    EXPECT_GT(r.request(0).ended, dig.ended);
}

// PythonFunc is skipped and reported unless the file is trusted and there is an interpreter.
TEST(ScenarioTrace, PythonFuncRunsOnlyWhenTrusted)
{
    {
        Recorded r("python_skipped");
        ASSERT_TRUE(r.player);
        r.player->play();
        EXPECT_EQ(r.events("python_skipped").size(), 1u);
        EXPECT_EQ(r.scene().notes(),
                  std::vector<std::string>{"py: PythonFunc 'print('hello')' skipped: the file is not trusted"});
    }
    {
        SceneOptions options;
        options.trustPython = true;
        Recorded r("python_skipped", options);
        ASSERT_TRUE(r.player);
        r.player->play();
        EXPECT_EQ(r.scene().notes(), std::vector<std::string>{
                                         "py: PythonFunc 'print('hello')' skipped: no Python interpreter is available"});
    }
    {
        std::vector<std::string> calls;
        SceneOptions options;
        options.trustPython = true;
        options.python = [&](std::uint32_t, std::string_view call) {
            calls.emplace_back(call);
            return std::nullopt;
        };
        Recorded r("python_skipped", options);
        ASSERT_TRUE(r.player);
        r.player->play();
        EXPECT_EQ(calls, std::vector<std::string>{"print('hello')"});
        EXPECT_TRUE(r.scene().notes().empty());
        EXPECT_TRUE(r.events("python_skipped").empty());
        EXPECT_EQ(r.request(0).status, RequestStatus::Done);
    }
}

// UseIndex with the side a user comes from: the second user's plan runs count_2.
TEST(ScenarioTrace, UseIndexChoosesTheSecondNames)
{
    Recorded r("useindex_two_way");
    ASSERT_TRUE(r.player);
    r.player->play();
    const auto seconds = r.select([](const auto& l) { return l.behavior == "count_2"; });
    ASSERT_FALSE(seconds.empty());
    for (const auto& line : seconds)
        EXPECT_EQ(line.thread, r.events("request_start").at(1).thread);
    const auto firsts = r.select([](const auto& l) { return l.behavior == "count"; });
    ASSERT_FALSE(firsts.empty());
    EXPECT_EQ(firsts.front().thread, r.events("request_start").at(0).thread);
}

// The reach_end events of a scenario's trace, in order (SPEC.md section 7: each carries its
// gesture and how far the hand ended from the target).
std::vector<nlohmann::json> reachEnds(const std::string& name)
{
    std::ostringstream out;
    JsonLinesTrace trace(out);
    SceneOptions options;
    options.trace = &trace;
    const auto player = load(name, options);
    if (!player)
        return {};
    player->play();
    std::vector<nlohmann::json> ends;
    std::istringstream lines(out.str());
    for (std::string line; std::getline(lines, line);)
        if (auto record = nlohmann::json::parse(line); record.value("event", "") == "reach_end")
            ends.push_back(std::move(record));
    return ends;
}

// How far a user's hand would have to go from its shoulder to a gesture's target now.
double armNeeded(const Scene& scene, std::uint32_t user, std::uint32_t instance, const std::string& gesture)
{
    const auto& actor = scene.user(user);
    const auto index = scene.instance(instance).definition().names().find(FeatureKind::Gesture, gesture);
    EXPECT_TRUE(index) << gesture;
    const Vector target = scene.gestureTarget({instance, index.value_or(0), Hand::Right}).translation();
    return (target - shoulder(ArmReach{}, actor.position(), actor.yaw(), Hand::Right, target)).norm();
}

// UserDoGest with the target beyond the arm (no UserGoTo before it): each actor walks until it
// is within reach, then reaches the push exactly; the plan goes on and the bell rings twice.
TEST(ScenarioTrace, AGestureOutOfReachMakesTheUserComeCloseEnough)
{
    Recorded r("gesture_comes_close_enough");
    ASSERT_TRUE(r.player);
    const auto& scene = r.scene();
    const Vector annStart = scene.user(0).position();
    EXPECT_GT(armNeeded(scene, 0, 0, "press_low"), 3000);
    EXPECT_GT(armNeeded(scene, 1, 0, "press_low"), 2000);
    r.player->play();
    EXPECT_EQ(r.request(0).status, RequestStatus::Done);
    EXPECT_EQ(r.request(1).status, RequestStatus::Done);
    EXPECT_EQ(scene.instance(0).variables[0], 2);  // rings
    // Both walked (more than three metres for ann) and stand where the push is within reach,
    // with the arm not quite stretched.
    EXPECT_GT((scene.user(0).position() - annStart).norm(), 3000);
    for (std::uint32_t user = 0; user < 2; ++user) {
        const double needed = armNeeded(scene, user, 0, "press_low");
        EXPECT_LT(needed, ArmReach{}.length) << user;
        EXPECT_NEAR(needed, 0.8 * ArmReach{}.length, 1) << user;
    }
    const auto ends = reachEnds("gesture_comes_close_enough");
    ASSERT_EQ(ends.size(), 2u);
    for (const auto& end : ends)
        EXPECT_EQ(end["error_mm"].get<double>(), 0) << end.dump();
    // The gesture's instruction started the walk: ann's reach ends after more than 3 m at
    // 1.2 m/s (62 frames).
    const auto gestures = r.instructions("UserDoGest");
    ASSERT_EQ(gestures.size(), 2u);
    EXPECT_GT(ends[0]["frame"].get<std::int64_t>(), gestures[0].frame + 62);
}

// When coming closer cannot help, the gesture fails its request with how far it missed, as the
// reach_end says: the high push is out of reach from anywhere (ann goes 200 mm short of the
// wall below it, then reaches in vain), and bob, attached to the mat, does not walk at all.
// Neither plan goes on past its gesture.
TEST(ScenarioTrace, AGestureStillOutOfReachFailsWithHowFar)
{
    Recorded r("gesture_out_of_reach");
    ASSERT_TRUE(r.player);
    const auto& scene = r.scene();
    const Vector bobStart = scene.user(1).position();
    r.player->play();
    const auto ends = reachEnds("gesture_out_of_reach");
    ASSERT_EQ(ends.size(), 2u);
    std::map<std::string, double> missed;
    for (const auto& end : ends)
        missed[end["gesture"].get<std::string>()] = end["error_mm"].get<double>();
    // ann: shoulder 1400 mm up and 200 mm aside, 200 mm before the wall; the push 2600 mm up.
    const double annMiss = std::hypot(200.0, 200.0, 1200.0) - ArmReach{}.length;
    EXPECT_NEAR(missed["press_high"], annMiss, 1);
    EXPECT_GT(missed["press_low"], 2500);
    EXPECT_EQ(r.request(0).status, RequestStatus::Failed);
    EXPECT_EQ(r.request(0).reason,
              "gesture 'press_high' out of reach by " + std::to_string(std::lround(missed["press_high"])) + " mm");
    EXPECT_EQ(r.request(1).status, RequestStatus::Failed);
    EXPECT_EQ(r.request(1).reason,
              "gesture 'press_low' out of reach by " + std::to_string(std::lround(missed["press_low"])) + " mm");
    const Vector ann = scene.user(0).position();
    EXPECT_NEAR(std::hypot(ann.x(), ann.z() - 60), 200, 1e-6);
    EXPECT_EQ(scene.user(1).position(), bobStart);
    EXPECT_TRUE(scene.user(1).attachment());
    EXPECT_TRUE(r.instructions("DoCmd").empty());
    EXPECT_EQ(scene.instance(0).variables[0], 0);  // rings
    for (const auto& end : r.events("request_end"))
        EXPECT_EQ(end.status, "failed");
}

}  // namespace
}  // namespace somod::runtime

namespace somod::runtime {
namespace {

// Scene::threadStates: where each plan thread is, as a viewer's panel shows it.
TEST(SceneThreads, SayWhichInstructionEachThreadIsAtAndWhatItWaitsFor)
{
    const auto player = load("computer_floppy");
    ASSERT_TRUE(player);
    EXPECT_TRUE(player->scene().threadStates().empty());
    // A few frames in, ann is walking to press the eject button: the eject request's thread
    // waits for her at its UserGoTo.
    player->play(5);
    const auto states = player->scene().threadStates();
    ASSERT_EQ(states.size(), 1u);
    const auto& state = states.front();
    EXPECT_EQ(state.request, player->requestId(0));
    const auto& model = player->scene().instance(state.instance).definition().model();
    EXPECT_EQ(model.behaviors[state.behavior].name, "eject_floppy");
    EXPECT_EQ(model.behaviors[state.behavior].plan[state.instruction].name, "UserGoTo");
    EXPECT_EQ(state.waitingFor, "its user");
    // Ann, sent to the position the UserGoTo names.
    EXPECT_EQ(state.user, 0u);
    EXPECT_EQ(state.root, state.behavior);
    ASSERT_LT(state.slot, model.positions.size());
    EXPECT_EQ(model.positions[state.slot].name, model.behaviors[state.behavior].plan[state.instruction].args.at(0).text);
    player->play();
    EXPECT_TRUE(player->scene().threadStates().empty());
}

// Trace records carry, for a program that links the runtime, the request, instance, behavior and
// instruction they come from: each executed instruction is the one its plan has at that index.
TEST(SceneThreads, TraceRecordsSayWhichRequestAndInstructionTheyComeFrom)
{
    struct Indexed final : TraceSink {
        const Scene* scene = nullptr;
        int instructions = 0, checked = 0, reaches = 0;
        void write(const TraceRecord& record) override
        {
            if (record.instruction.empty()) {
                if (record.event == "reach_end") {
                    ++reaches;
                    EXPECT_NE(record.request, ~0u);
                    EXPECT_NE(record.instructionIndex, ~0u);
                }
                if (record.event == "request_end") {
                    EXPECT_NE(record.request, ~0u);
                }
                return;
            }
            ++instructions;
            ASSERT_LT(record.instance, scene->instanceCount());
            const auto& model = scene->instance(record.instance).definition().model();
            ASSERT_LT(record.behaviorIndex, model.behaviors.size());
            const auto& behavior = model.behaviors[record.behaviorIndex];
            EXPECT_EQ(behavior.name, record.behavior);
            ASSERT_LT(record.instructionIndex, behavior.plan.size());
            EXPECT_EQ(behavior.plan[record.instructionIndex].name, record.instruction);
            EXPECT_EQ(behavior.plan[record.instructionIndex].location.line, record.line);
            checked += record.request != ~0u;  // the scenario's requests, not object control
        }
    } sink;
    SceneOptions options;
    options.trace = &sink;
    const auto player = load("computer_floppy", options);
    ASSERT_TRUE(player);
    sink.scene = &player->scene();
    player->play();
    EXPECT_GT(sink.instructions, 20);
    EXPECT_GT(sink.checked, 20);
    EXPECT_GE(sink.reaches, 4);
}

}  // namespace
}  // namespace somod::runtime
