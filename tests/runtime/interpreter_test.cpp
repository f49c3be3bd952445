// The meaning of each instruction and of the scheduler (SPEC.md sections 4 and 5), on small
// objects made for one point each, and on the templates.
#include <sstream>

#include "runtimetest.h"

namespace somod::runtime {
namespace {

using test::compileTemplate;
using test::compileText;
using test::request;
using test::runUntilIdle;
using test::variable;

const std::string variables = "VARIABLES\nzero 0\none 1\ntwo 2\nresult 0\nflag 0\nEND\n";

std::shared_ptr<const Definition> plans(const std::string& behaviors, const std::string& more = "")
{
    return compileText("SMART OBJECT DESCRIPTION\n" + variables + more + "BEHAVIORS :\n" + behaviors + "END\n");
}

TEST(Interpreter, ACommandTakesOneFramePerIncrementAndKeepsItsParameter)
{
    Scene scene;
    const auto desk = scene.place(compileTemplate("desk"), "desk", Vector::Zero(), 0);
    const auto id = request(scene, desk, "open_1");
    const auto frames = runUntilIdle(scene);
    EXPECT_EQ(scene.requestState(id).status, RequestStatus::Done);
    // 0 to 1 by 0.05: 20 frames of movement, seen done by the thread on the 21st.
    EXPECT_EQ(frames, 21);
    const auto& instance = scene.instance(desk);
    ASSERT_EQ(instance.definition().pairs().size(), 5u);
    EXPECT_EQ(variable(scene, desk, "open_1"), 1);
    // The drawer moved by the whole translation: its part frame is 200 mm along z.
    const auto drawer = *instance.definition().names().find(FeatureKind::Part, "drawer1");
    EXPECT_TRUE(instance.partFrame(drawer).translation().isApprox(Vector(0, 0, 200)));
    // Now open_1 is unavailable and close_1 available.
    const auto offered = scene.interactions(desk);
    EXPECT_EQ(std::count(offered.begin(), offered.end(), "open_1"), 0);
    EXPECT_EQ(std::count(offered.begin(), offered.end(), "close_1"), 1);
}

TEST(Interpreter, UnavailableWhenTheOpeningCheckVarFailsAtTheStart)
{
    Scene scene;
    const auto desk = scene.place(compileTemplate("desk"), "desk", Vector::Zero(), 0);
    const auto id = request(scene, desk, "close_1");
    scene.step();
    EXPECT_EQ(scene.requestState(id).status, RequestStatus::Unavailable);
    EXPECT_TRUE(scene.idle());
}

TEST(Interpreter, EveryCheckVarThatOpensThePlanDecidesAvailability)
{
    const auto definition = plans("BEHAVIOR both\n  CheckVar flag one\n  CheckVar result zero\n  SetVar result two\nEND\n"
                                  "BEHAVIOR raise\n  SetVar flag one\nEND\n"
                                  "BEHAVIOR late\n  CheckVar zero zero\n  Pause\n  CheckVar flag one\nEND\n"
                                  "BEHAVIOR indexed\n  UseIndex two\n  CheckVar flag one\n  CheckVar result zero\nEND\n",
                                  "VARIABLES\nflag_2 1\nEND\n");
    Scene scene;
    const auto object = scene.place(definition, "o", Vector::Zero(), 0);
    const auto offered = [&](const std::string& name) {
        const auto list = scene.interactions(object);
        return std::count(list.begin(), list.end(), name) == 1;
    };
    // flag = 0 fails the first condition of both, result = 0 holds the second: unavailable.
    EXPECT_FALSE(offered("both"));
    const auto refused = request(scene, object, "both");
    // The CheckVar after the Pause does not decide: late starts, and that CheckVar stops it.
    EXPECT_TRUE(offered("late"));
    const auto late = request(scene, object, "late");
    // UseIndex two makes the first CheckVar of indexed check flag_2 (1): available.
    EXPECT_TRUE(offered("indexed"));
    const auto indexed = request(scene, object, "indexed");
    runUntilIdle(scene);
    EXPECT_EQ(scene.requestState(refused).status, RequestStatus::Unavailable);
    EXPECT_EQ(scene.requestState(late).status, RequestStatus::Stopped);
    EXPECT_EQ(scene.requestState(indexed).status, RequestStatus::Done);
    // Both hold: both runs.
    request(scene, object, "raise");
    runUntilIdle(scene);
    EXPECT_TRUE(offered("both"));
    const auto ran = request(scene, object, "both");
    runUntilIdle(scene);
    EXPECT_EQ(scene.requestState(ran).status, RequestStatus::Done);
    EXPECT_EQ(variable(scene, object, "result"), 2);
    // Now the first holds and the second (result = 2) does not: unavailable again, by the
    // compiled pairs and through UseIndex alike.
    EXPECT_FALSE(offered("both"));
    EXPECT_FALSE(offered("indexed"));
    const auto again = request(scene, object, "both");
    const auto indexedAgain = request(scene, object, "indexed");
    runUntilIdle(scene);
    EXPECT_EQ(scene.requestState(again).status, RequestStatus::Unavailable);
    EXPECT_EQ(scene.requestState(indexedAgain).status, RequestStatus::Unavailable);
}

TEST(Interpreter, ACheckVarReturnsToTheCallerAndStopsOnlyItsOwnBehavior)
{
    const auto definition = plans("BEHAVIOR inner\n  Private\n  CheckVar one zero\n  SetVar flag one\nEND\n"
                                  "BEHAVIOR outer\n  DoBh inner\n  SetVar result two\nEND\n"
                                  "BEHAVIOR self\n  CheckVar zero zero\n  Pause\n  CheckVar one zero\n  SetVar flag one\nEND\n");
    Scene scene;
    const auto object = scene.place(definition, "o", Vector::Zero(), 0);
    const auto outer = request(scene, object, "outer");
    const auto self = request(scene, object, "self");
    runUntilIdle(scene);
    EXPECT_EQ(scene.requestState(outer).status, RequestStatus::Done);
    EXPECT_EQ(variable(scene, object, "result"), 2);  // the caller went on
    EXPECT_EQ(scene.requestState(self).status, RequestStatus::Stopped);
    EXPECT_EQ(variable(scene, object, "flag"), 0);
}

TEST(Interpreter, IfElseIfElseRunsOneBranchAndNestedBlocksSkipWhole)
{
    const auto definition = plans("BEHAVIOR pick\n"
                                  "  If zero one\n    SetVar result one\n"
                                  "  ElseIf two one\n    SetVar result one\n"
                                  "  ElseIf one one\n    If zero zero\n      IncVar result 10\n    Else\n"
                                  "      IncVar result 100\n    EndIf\n    IncVar result 1\n"
                                  "  Else\n    SetVar result two\n  EndIf\n  IncVar flag 1\nEND\n");
    Scene scene;
    const auto object = scene.place(definition, "o", Vector::Zero(), 0);
    request(scene, object, "pick");
    runUntilIdle(scene);
    EXPECT_EQ(variable(scene, object, "result"), 11);
    EXPECT_EQ(variable(scene, object, "flag"), 1);
}

TEST(Interpreter, UseIndexRenamesOnlyTheNextIndexedInstruction)
{
    const auto definition = plans("BEHAVIOR indexed\n  UseIndex two\n  Pause\n  SetVar result one\n"
                                  "  SetVar flag one\nEND\n",
                                  "VARIABLES\nresult_2 0\nflag_2 0\nEND\n");
    Scene scene;
    const auto object = scene.place(definition, "o", Vector::Zero(), 0);
    request(scene, object, "indexed");
    runUntilIdle(scene);
    // Pause is not indexed: the UseIndex waits for SetVar, which becomes SetVar result_2 one
    // (one has no one_2, so it stays); the next SetVar is plain again.
    EXPECT_EQ(variable(scene, object, "result_2"), 1);
    EXPECT_EQ(variable(scene, object, "result"), 0);
    EXPECT_EQ(variable(scene, object, "flag"), 1);
    EXPECT_EQ(variable(scene, object, "flag_2"), 0);
}

TEST(Interpreter, WaitVarWaitsForAnotherThread)
{
    const auto definition = plans("BEHAVIOR waiter\n  WaitVar flag one\n  SetVar result two\nEND\n"
                                  "BEHAVIOR setter\n  Pause\n  Pause\n  SetVar flag one\nEND\n");
    Scene scene;
    const auto object = scene.place(definition, "o", Vector::Zero(), 0);
    request(scene, object, "waiter");
    request(scene, object, "setter");
    scene.step();
    scene.step();
    EXPECT_EQ(variable(scene, object, "result"), 0);
    runUntilIdle(scene);
    EXPECT_EQ(variable(scene, object, "result"), 2);
}

// Local instructions of one thread run without interruption up to its next long one, so
// "check, then set" is atomic: two requests in one frame press the button once.
TEST(Interpreter, CheckThenSetIsAtomicAcrossThreads)
{
    const auto definition = plans("BEHAVIOR press\n  Pause\n  CheckVar flag zero\n  SetVar flag one\n"
                                  "  IncVar result 1\n  Pause\nEND\n");
    Scene scene;
    const auto object = scene.place(definition, "o", Vector::Zero(), 0);
    const auto first = request(scene, object, "press");
    const auto second = request(scene, object, "press");
    runUntilIdle(scene);
    EXPECT_EQ(variable(scene, object, "result"), 1);
    EXPECT_EQ(scene.requestState(first).status, RequestStatus::Done);
    EXPECT_EQ(scene.requestState(second).status, RequestStatus::Stopped);
}

TEST(Interpreter, ARunawayThreadFailsAndTheOthersGoOn)
{
    // The loop passes through a branch, so the validator cannot prove it never yields.
    const auto definition = plans("BEHAVIOR spin\n  If flag one\n    Pause\n  EndIf\n  IncVar result 1\n"
                                  "  DoBh spin\nEND\n"
                                  "BEHAVIOR count\n  Pause\n  IncVar two 1\n  Pause\nEND\n");
    SceneOptions options;
    options.localInstructionBudget = 1000;
    Scene scene(options);
    const auto object = scene.place(definition, "o", Vector::Zero(), 0);
    const auto spin = request(scene, object, "spin");
    const auto count = request(scene, object, "count");
    runUntilIdle(scene);
    EXPECT_EQ(scene.requestState(spin).status, RequestStatus::Failed);
    EXPECT_EQ(scene.requestState(spin).reason,
              "behavior 'spin' ran 1000 instructions in one frame without a long one; it was stopped (an endless "
              "DoBh recursion?)");
    EXPECT_EQ(scene.requestState(count).status, RequestStatus::Done);
    EXPECT_EQ(variable(scene, object, "two"), 3);
}

TEST(Interpreter, DeepRecursionFailsAtTheCallDepthLimit)
{
    const auto definition = plans("BEHAVIOR dive\n  Pause\n  DoBh dive\n  Pause\nEND\n");
    SceneOptions options;
    options.callDepthLimit = 50;
    Scene scene(options);
    const auto object = scene.place(definition, "o", Vector::Zero(), 0);
    const auto id = request(scene, object, "dive");
    runUntilIdle(scene);
    EXPECT_EQ(scene.requestState(id).status, RequestStatus::Failed);
    EXPECT_EQ(scene.requestState(id).reason, "behaviors call each other more than 50 deep (DoBh dive)");
}

TEST(Interpreter, ATailCallLoopsWithoutGrowingTheStack)
{
    const auto definition = plans("BEHAVIOR loop\n  IncVar result 1\n  CheckVar flag zero\n  Pause\n"
                                  "  DoBh loop\nEND\n");
    SceneOptions options;
    options.callDepthLimit = 5;
    Scene scene(options);
    const auto object = scene.place(definition, "o", Vector::Zero(), 0);
    const auto id = request(scene, object, "loop");
    for (int i = 0; i < 100; ++i)
        scene.step();
    EXPECT_EQ(scene.requestState(id).status, RequestStatus::Running);
    EXPECT_EQ(variable(scene, object, "result"), 100);
}

TEST(Interpreter, ObjectControlRunsFromPlacementAndRestartsTheFrameAfterItEnds)
{
    const auto definition = plans("BEHAVIOR tick\n  ObjectControl\n  IncVar result 1\n  Pause\nEND\n");
    Scene scene;
    const auto object = scene.place(definition, "o", Vector::Zero(), 0);
    EXPECT_TRUE(scene.idle());
    for (int i = 0; i < 30; ++i)
        scene.step();
    // Each run takes two frames (the increment and Pause, then the end), and the next starts
    // the frame after: 15 runs in 30 frames.
    EXPECT_EQ(variable(scene, object, "result"), 15);
    EXPECT_TRUE(scene.idle());
}

TEST(Interpreter, PythonFuncIsSkippedUnlessTrusted)
{
    const auto definition = plans("BEHAVIOR py\n  PythonFunc print('hello')\n  SetVar result one\nEND\n");
    {
        Scene scene;
        const auto object = scene.place(definition, "o", Vector::Zero(), 0);
        request(scene, object, "py");
        runUntilIdle(scene);
        EXPECT_EQ(variable(scene, object, "result"), 1);
        ASSERT_EQ(scene.notes().size(), 1u);
        EXPECT_EQ(scene.notes()[0], "o: PythonFunc 'print('hello')' skipped: the file is not trusted");
    }
    std::vector<std::string> calls;
    SceneOptions options;
    options.trustPython = true;
    options.python = [&](std::uint32_t, std::string_view call) {
        calls.emplace_back(call);
        return std::nullopt;
    };
    Scene trusted(options);
    const auto object = trusted.place(definition, "o", Vector::Zero(), 0);
    request(trusted, object, "py");
    runUntilIdle(trusted);
    EXPECT_EQ(calls, std::vector<std::string>{"print('hello')"});
    EXPECT_TRUE(trusted.notes().empty());
}

// The error a PythonFunc's call returns is its request's reason; the plan goes no further.
TEST(Interpreter, AFailedPythonFuncFailsItsRequestWithTheError)
{
    const auto definition = plans("BEHAVIOR py\n  PythonFunc 1/0\n  SetVar result one\nEND\n");
    SceneOptions options;
    options.trustPython = true;
    options.python = [](std::uint32_t, std::string_view) -> std::optional<std::string> {
        return "ZeroDivisionError: division by zero";
    };
    Scene scene(options);
    const auto object = scene.place(definition, "o", Vector::Zero(), 0);
    const auto id = request(scene, object, "py");
    runUntilIdle(scene);
    EXPECT_EQ(scene.requestState(id).status, RequestStatus::Failed);
    EXPECT_EQ(scene.requestState(id).reason, "ZeroDivisionError: division by zero");
    EXPECT_EQ(variable(scene, object, "result"), 0);
    EXPECT_TRUE(scene.notes().empty());
}

TEST(Interpreter, UserPropertiesAreLowerCaseAndCounted)
{
    const auto definition = plans("BEHAVIOR props\n  UserAddProp Has Fruit\n  UserAddProp has fruit\n"
                                  "  UserAddProp key\n  UserDelProp KEY\n  UserNumProp result HAS FRUIT\nEND\n");
    Scene scene;
    const auto object = scene.place(definition, "o", Vector::Zero(), 0);
    const auto bob = scene.addUser(std::make_unique<KinematicActor>("bob", Vector::Zero(), 0));
    request(scene, object, "props", bob);
    runUntilIdle(scene);
    EXPECT_EQ(variable(scene, object, "result"), 2);
    EXPECT_EQ(scene.user(bob).properties(), (std::vector<std::string>{"has fruit", "has fruit"}));
}

TEST(Interpreter, WaitUserPropWaitsForEveryUserOfTheObject)
{
    const auto definition = plans("BEHAVIOR gate\n  WaitUserProp ticket\n  SetVar result one\nEND\n"
                                  "BEHAVIOR buy\n  Pause\n  Pause\n  UserAddProp TICKET\n  Pause\nEND\n");
    Scene scene;
    const auto object = scene.place(definition, "o", Vector::Zero(), 0);
    const auto bob = scene.addUser(std::make_unique<KinematicActor>("bob", Vector::Zero(), 0));
    request(scene, object, "buy", bob);
    request(scene, object, "gate");
    scene.step();
    scene.step();
    EXPECT_EQ(variable(scene, object, "result"), 0);
    runUntilIdle(scene);
    EXPECT_EQ(variable(scene, object, "result"), 1);
}

TEST(Interpreter, UserGoToGivesEachUserTheLeastUsedSlot)
{
    Scene scene;
    const auto door = scene.place(compileTemplate("autodoor"), "door", Vector::Zero(), 0);
    std::vector<std::uint32_t> actors;
    for (int i = 0; i < 3; ++i)
        actors.push_back(scene.addUser(std::make_unique<KinematicActor>(
            "a" + std::to_string(i), Vector(-3000, 0, 300.0 * i), 3.14159265358979 / 2)));
    for (const auto actor : actors)
        request(scene, door, "enter", actor);
    scene.step();
    const auto& instance = scene.instance(door);
    // The four pos_in slots are the first four positions: three get one user each.
    EXPECT_EQ(std::vector<std::uint32_t>(instance.slotUsers.begin(), instance.slotUsers.begin() + 4),
              (std::vector<std::uint32_t>{1, 1, 1, 0}));
    runUntilIdle(scene);
    EXPECT_EQ(std::count(instance.slotUsers.begin(), instance.slotUsers.end(), 0u),
              static_cast<std::ptrdiff_t>(instance.slotUsers.size()));
}

TEST(Interpreter, UserGetClosestPicksTheSideTheUserIsOn)
{
    Scene scene;
    const auto door = scene.place(compileTemplate("autodoor"), "door", Vector(5000, 0, 0), 180);
    // Turned half around and moved, pos_in_2 (450, 0, 150 in the door's frame) is at x = 4550.
    const auto near = scene.addUser(std::make_unique<KinematicActor>("near", Vector(4000, 0, 0), 0));
    request(scene, door, "enter", near);
    scene.step();
    EXPECT_EQ(variable(scene, door, "tmp"), 2);
}

TEST(Interpreter, TheSameScenePlayedTwiceGivesTheSameTrace)
{
    const auto play = [] {
        std::ostringstream out;
        JsonLinesTrace trace(out);
        SceneOptions options;
        options.trace = &trace;
        Scene scene(options);
        const auto door = scene.place(compileTemplate("autodoor"), "door", Vector::Zero(), 0);
        for (int i = 0; i < 3; ++i) {
            const auto actor = scene.addUser(std::make_unique<KinematicActor>(
                "a" + std::to_string(i), Vector(-2500 - 200.0 * i, 0, 150.0 * i), 1.57));
            request(scene, door, "enter", actor);
        }
        runUntilIdle(scene);
        return out.str();
    };
    const auto first = play();
    EXPECT_GT(std::count(first.begin(), first.end(), '\n'), 40);
    EXPECT_EQ(play(), first);
}

TEST(Interpreter, ARequestForWhatIsNotSelectableIsRefused)
{
    Scene scene;
    const auto door = scene.place(compileTemplate("autodoor"), "door", Vector::Zero(), 0);
    std::string error;
    EXPECT_FALSE(scene.request(door, "open", std::nullopt, error));
    EXPECT_EQ(error, "'open' is not user selectable; it offers: enter");
    EXPECT_FALSE(scene.request(door, "fly", std::nullopt, error));
    EXPECT_EQ(error, "the object offers no interaction 'fly'; it offers: enter");
}

}  // namespace
}  // namespace somod::runtime
