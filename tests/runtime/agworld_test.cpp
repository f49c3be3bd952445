// AgWorld, the runtime under aglib (docs/aglib.md): ids, places, smart objects, actors and the
// appendix 10.4 scripts, called from C++ as the Python module calls them.
#include <gtest/gtest.h>

#include <cmath>

#include "somod/runtime/actor/articulatedactor.h"
#include "somod/runtime/agworld.h"
#include "testpaths.h"

namespace somod::runtime {
namespace {

const auto objects = somod::test::sourceDir() / "tests" / "scenarios" / "objects";

AgWorldOptions inObjects()
{
    AgWorldOptions options;
    options.scriptFolder = objects;
    return options;
}

// The message of the AgError `call` raises, "" when it raises none; `kind` is checked.
template <typename Call>
std::string refusal(Call call, AgError::Kind kind = AgError::Kind::Value)
{
    try {
        call();
    } catch (const AgError& error) {
        EXPECT_EQ(error.kind(), kind) << error.what();
        return error.what();
    }
    return "";
}

TEST(AgWorld, ActorsAndObjectsShareOneIdSpaceInCreationOrder)
{
    AgWorld world;
    EXPECT_EQ(world.newActor("bob", "SOLID"), 0);
    EXPECT_EQ(world.newSmartObject("door", "autodoor/autodoor.so"), 1);
    EXPECT_EQ(world.newActor("", "SOLID"), 2);
    EXPECT_EQ(world.newSmartObject("", "autodoor/autodoor.so", 3000), 3);
    EXPECT_EQ(world.objectCount(), 4);
    EXPECT_EQ(world.name(2), "vh2");
    EXPECT_EQ(world.name(3), "autodoor");
    EXPECT_EQ(world.find("door"), 1);
    EXPECT_EQ(world.find("nobody"), -1);
    EXPECT_TRUE(world.isActor(0));
    EXPECT_FALSE(world.isSmartObject(0));
    EXPECT_TRUE(world.isSmartObject(1));
    EXPECT_EQ(refusal([&] { world.name(4); }), "voname: vo 4 does not exist (the ids are 0 to 3)");
    EXPECT_EQ(refusal([&] { world.isActor(-1); }), "voisvh: vo -1 does not exist (the ids are 0 to 3)");
    EXPECT_EQ(refusal([&] { world.newActor("door"); }), "vhnew: name 'door' is taken by vo 1");
    EXPECT_EQ(refusal([&] { world.walk(1, 0, 0); }),
              "vhwalk: vh 1 is not a virtual human (it is the smart object 'door')");
    EXPECT_EQ(refusal([&] { world.interactionCount(0); }),
              "sonumbhs: so 0 is not a smart object (it is the virtual human 'bob')");
    EXPECT_EQ(world.userOf(2), 1u);
    EXPECT_EQ(world.instanceOf(3), 1u);
    EXPECT_EQ(world.idOfUser(1), 2);
    EXPECT_EQ(world.idOfInstance(0), 1);
}

TEST(AgWorld, PlacesAreMillimetresWithTheFacingOnTheFloor)
{
    AgWorld world;
    world.setCurrentY(250);
    const int bob = world.newActor("bob", "SOLID", 1000, -500, 1, 0);  // facing +x: yaw 90
    auto place = world.place(bob);
    EXPECT_DOUBLE_EQ(place.x, 1000);
    EXPECT_DOUBLE_EQ(place.z, -500);
    EXPECT_DOUBLE_EQ(place.y, 250);
    EXPECT_DOUBLE_EQ(place.ox, 1);
    EXPECT_DOUBLE_EQ(place.oz, 0);
    EXPECT_NEAR(world.scene().user(0).yaw(), std::acos(-1.0) / 2, 1e-12);
    world.setPlace(bob, 10, 20);  // the facing kept, the current y taken
    place = world.place(bob);
    EXPECT_DOUBLE_EQ(place.ox, 1);
    world.setPlace(bob, 10, 20, 0, -1, 0.0);
    place = world.place(bob);
    EXPECT_DOUBLE_EQ(place.y, 0);
    EXPECT_NEAR(place.oz, -1, 1e-12);
    const int computer = world.newSmartObject("computer", "computer/computer.so");
    world.setPlace(computer, 1500, 1500, -1, 0);
    EXPECT_NEAR(world.scene().instance(0).yaw(), -std::acos(-1.0) / 2, 1e-12);
    EXPECT_DOUBLE_EQ(world.globalMatrix(computer).translation().x(), 1500);
    EXPECT_DOUBLE_EQ(world.globalMatrix(computer).translation().y(), 250);
    EXPECT_EQ(refusal([&] { world.setPlace(bob, std::nan(""), 0); }), "vosetpos: x must be a finite number, not nan");
    EXPECT_EQ(refusal([&] { world.setPlace(bob, 0, 2e9); }),
              "vosetpos: z 2000000000 mm is farther than 1000000000 mm from the origin");
}

// Appendix 10.4, the first script: an actor walking in circles, a new walk whenever the last ended.
TEST(AgWorld, WalksInCircles)
{
    AgWorld world;
    const int vh = world.newActor("bob", "SOLID");
    const double radius = 2000;
    double angle = 0;
    int walks = 0;
    while (angle <= 6.4) {
        if (!world.walking(vh)) {
            angle += 0.5;
            world.walk(vh, radius * std::sin(angle), radius * std::cos(angle));
            EXPECT_TRUE(world.walking(vh));
            ++walks;
        }
        world.update();
        ASSERT_LT(world.lastFrame(), 5000);
    }
    EXPECT_EQ(walks, 13);
    while (world.walking(vh))  // the script ends on its way to the last point
        world.update();
    const auto place = world.place(vh);
    EXPECT_NEAR(place.x, radius * std::sin(6.5), 1e-6);
    EXPECT_NEAR(place.z, radius * std::cos(6.5), 1e-6);
}

TEST(AgWorld, ANewWalkTakesThePlaceOfTheOneOnTheWayAndStopStopsIt)
{
    AgWorld world;
    const int vh = world.newActor("bob", "SOLID");
    world.walk(vh, 0, 5000);
    world.update(25);
    world.walk(vh, 0, -3000, 0, 1);  // back, and turn to face +z there
    world.update(200);
    auto place = world.place(vh);
    EXPECT_NEAR(place.z, -3000, 1e-6);
    EXPECT_NEAR(place.oz, 1, 1e-9);
    EXPECT_FALSE(world.walking(vh));
    world.walk(vh, 0, 0);
    world.update(10);
    EXPECT_TRUE(world.stop(vh, "walk"));
    EXPECT_FALSE(world.stop(vh, "walk"));
    const double stoppedAt = world.place(vh).z;
    world.update(10);
    EXPECT_DOUBLE_EQ(world.place(vh).z, stoppedAt);
    EXPECT_GT(stoppedAt, -3000);
    EXPECT_LT(stoppedAt, 0);
    EXPECT_EQ(world.scene().requestState(2).status, RequestStatus::Stopped);
}

TEST(AgWorld, WalkSpeedIsMillimetresAndDegreesPerSecond)
{
    AgWorld world;
    const int slow = world.newActor("slow", "SOLID");
    const int fast = world.newActor("fast", "SOLID", 1000);
    world.setWalkSpeed(fast, 2400);
    world.setWalkSpeed(fast, 0, 90);  // 0 keeps the linear speed
    world.walk(slow, 0, 2400);
    world.walk(fast, 1000, 2400);
    world.update(26);
    EXPECT_TRUE(world.walking(slow));
    EXPECT_FALSE(world.walking(fast));
    EXPECT_EQ(refusal([&] { world.setWalkSpeed(fast, -1); }),
              "vhwalkspeed: lin -1 is negative (mm per second; 0 keeps the speed)");
}

// Appendix 10.4, the second script: two actors and the automatic door, the first interaction
// available for each.
TEST(AgWorld, TwoActorsGoThroughTheAutomaticDoor)
{
    AgWorld world;
    const int vh1 = world.newActor("", "SOLID", 1000, 0);
    const int vh2 = world.newActor("", "SOLID", 1200, 0);
    const int door = world.newSmartObject("", "autodoor/autodoor.so");
    world.interact(door, vh1);
    world.interact(door, vh2);
    EXPECT_TRUE(world.interacting(door));
    EXPECT_TRUE(world.interacting(door, vh2));
    world.wait(door);
    EXPECT_FALSE(world.interacting(door));
    for (const int vh : {vh1, vh2}) {
        EXPECT_LT(world.place(vh).x, -600);
        EXPECT_EQ(world.scene().requestState(static_cast<std::uint32_t>(vh)).status, RequestStatus::Done);
    }
    EXPECT_EQ(world.variable(door, -1, "state_open"), 0);
    EXPECT_EQ(world.variable(door, -1, "state_passing"), 0);
}

// Appendix 10.4, the third script: the diskette taken out, carried away and put back.
TEST(AgWorld, TheDisketteIsTakenOutAndPutBack)
{
    AgWorld world;
    world.setCamera({Vector(2578, 1354, 194), Vector(-2805, 497, 3242), 0, 45, -1});
    const int vh1 = world.newActor("vh1");
    const int vo = world.newSmartObject("computer", "computer/computer.so");
    world.setPlace(vo, 1500, 1500, -1, 0);
    world.interact(vo, vh1, "eject_floppy");
    world.wait(vo);
    EXPECT_EQ(world.variable(vo, -1, "floppy"), 1);
    world.interact(vo, vh1, "take_floppy");
    world.wait(vo);
    const Vector inHand = world.globalMatrix(vo, {-1, "floppy"}).translation();
    world.walk(vh1, 0, 0);
    world.update(50);
    EXPECT_GT((world.globalMatrix(vo, {-1, "floppy"}).translation() - inHand).norm(), 500);  // it went along
    world.interact(vo, vh1, "put_floppy");
    world.wait(vo);
    world.interact(vo, vh1, "push_floppy");
    world.wait(vo);
    EXPECT_EQ(world.variable(vo, -1, "floppy"), 0);
    for (std::uint32_t r = 0; r < world.scene().requestCount(); ++r)
        EXPECT_EQ(world.scene().requestState(r).status, RequestStatus::Done) << r;
    const auto place = world.place(vh1);  // at the computer's front position, facing it
    EXPECT_NEAR(place.x, 780, 1e-6);
    EXPECT_NEAR(place.z, 1500, 1e-6);
    EXPECT_NEAR(place.ox, 1, 1e-9);
}

TEST(AgWorld, InteractionsByIndexByNameOrTheFirstAvailable)
{
    AgWorld world(inObjects());
    const int bob = world.newActor("bob", "SOLID");
    const int computer = world.newSmartObject("computer", "computer/computer.so");
    EXPECT_EQ(world.interactionCount(computer), 4);
    EXPECT_EQ(world.interactionName(computer, 2), "put_floppy");
    EXPECT_EQ(world.availableInteractions(computer), std::vector<std::string_view>{"eject_floppy"});
    world.interact(computer, bob, {}, 0);
    world.wait(computer);
    EXPECT_EQ(world.availableInteractions(computer), (std::vector<std::string_view>{"take_floppy", "push_floppy"}));
    world.exec(computer, 3);  // push_floppy, the object alone
    world.wait(computer);
    EXPECT_EQ(world.variable(computer, 0), 0);
    EXPECT_EQ(world.variableCount(computer), 4);
    EXPECT_EQ(world.variableName(computer, 3), "in_hand");
    EXPECT_EQ(refusal([&] { world.interact(computer, bob, "fly"); }),
              "sointeract: bhname 'fly' is not an interaction of 'computer'; it offers: eject_floppy, take_floppy, "
              "put_floppy, push_floppy");
    EXPECT_EQ(refusal([&] { world.interact(computer, bob, {}, 4); }),
              "sointeract: bhindex 4 is out of range: 'computer' has 4 interactions (eject_floppy, take_floppy, "
              "put_floppy, push_floppy)");
    EXPECT_EQ(refusal([&] { world.interact(computer, -1); }),
              "sointeract: vh -1 is not a virtual human (soexec asks for an interaction of the object alone)");
    EXPECT_EQ(refusal([&] { world.variable(computer, -1, "nothing"); }),
              "sogetvar: varname 'nothing' is not a variable of 'computer'; it has floppy, inside, ejected, in_hand");
    EXPECT_EQ(refusal([&] { world.variableName(computer, 4); }),
              "sovarname: varid 4 is out of range: 'computer' has 4 variables");
    EXPECT_EQ(refusal([&] { world.interactionName(computer, -1); }),
              "sobhname: bhid -1 is out of range: 'computer' has 4 interactions");
    const int door = world.newSmartObject("door", "autodoor/autodoor.so");
    EXPECT_EQ(refusal([&] { world.exec(door, -1, "open"); }),
              "soexec: bhname 'open' is not an interaction of 'door' (it is a private or object control behavior); "
              "it offers: enter");
}

TEST(AgWorld, ObjectFilesAreFoundOnThePathThenInTheScriptsFolderAndMustBeValid)
{
    AgWorld world(inObjects());
    EXPECT_EQ(world.newSmartObject("signal", "signal.so"), 0);  // not a template: the script's folder
    EXPECT_EQ(world.soPath().filename(), "templates");
    world.setSoPath(objects);
    EXPECT_EQ(world.newSmartObject("", "counter.so"), 1);
    EXPECT_EQ(refusal([&] { world.newSmartObject("", "nothing.so"); }),
              "sonew: sofile 'nothing.so' was found neither in " + objects.string() + " nor in " + objects.string());
    const auto broken = refusal([&] { world.newSmartObject("", "broken.so"); });
    EXPECT_EQ(broken.substr(0, 52), "sonew: sofile '" + (objects / "broken.so").string().substr(0, 37));
    EXPECT_NE(broken.find("' is not valid: " + (objects / "broken.so").string() + ":"), std::string::npos) << broken;
    EXPECT_NE(broken.find(": error: "), std::string::npos) << broken;
    EXPECT_EQ(refusal([&] { world.setSoPath(objects / "nothing"); }),
              "sopath: path '" + (objects / "nothing").string() + "' is not a folder");
}

TEST(AgWorld, SowaitGivesUpAfterItsLimit)
{
    auto options = inObjects();
    options.waitLimit = 100;
    AgWorld world(options);
    const int bob = world.newActor("bob", "SOLID");
    const int signal = world.newSmartObject("signal", "signal.so");
    world.interact(signal, bob, "wait_for_signal");
    EXPECT_EQ(refusal([&] { world.wait(signal); }, AgError::Kind::Runtime),
              "sowait: 'signal' still has interactions running after 100 frames; sowait gave up waiting");
    EXPECT_EQ(world.lastFrame(), 100);
    EXPECT_EQ(refusal([&] { world.setPlace(bob, 0, 0); }),
              "vosetpos: vo 0 is in an interaction; it can be moved once that has ended");
}

// soview draws each frame there, and stops a script by throwing from it.
TEST(AgWorld, OnFrameFollowsEveryFramePlayedAndMayCutACallShort)
{
    auto options = inObjects();
    std::vector<std::int64_t> frames;
    AgWorld* shown = nullptr;
    options.onFrame = [&] {
        frames.push_back(shown->lastFrame());
        if (frames.size() == 30)
            throw std::runtime_error("stopped");
    };
    AgWorld world(options);
    shown = &world;
    const int bob = world.newActor("bob", "SOLID");
    world.update(3);
    EXPECT_EQ(frames, (std::vector<std::int64_t>{1, 2, 3}));
    world.walk(bob, 5000, 0);
    EXPECT_THROW(world.update(100), std::runtime_error);
    EXPECT_EQ(world.lastFrame(), 30);
    EXPECT_TRUE(world.walking(bob));
}

TEST(AgWorld, APythonFuncTellsWhichObjectCalled)
{
    auto options = inObjects();
    options.trustPython = true;
    std::vector<std::string> calls;
    options.python = [&](int so, std::string_view call) {
        calls.push_back(std::to_string(so) + " " + std::string(call));
        return std::nullopt;
    };
    AgWorld world(options);
    EXPECT_EQ(world.current(), -1);
    world.newActor("bob", "SOLID");
    const int greeter = world.newSmartObject("greeter", "python.so");
    world.exec(greeter);
    world.wait(greeter);
    EXPECT_EQ(world.current(), greeter);
    EXPECT_EQ(calls, std::vector<std::string>{"1 print('hello')"});
}

// Inside a PythonFunc the world reads, but what would change the scene mid-frame is refused.
TEST(AgWorld, APythonFuncCannotChangeTheSimulation)
{
    auto options = inObjects();
    options.trustPython = true;
    AgWorld* self = nullptr;
    std::vector<std::string> refusals;
    options.python = [&](int so, std::string_view) -> std::optional<std::string> {
        refusals.push_back(refusal([&] { self->update(); }, AgError::Kind::Runtime));
        refusals.push_back(refusal([&] { self->exec(so); }, AgError::Kind::Runtime));
        refusals.push_back(refusal([&] { self->newActor("ann", "SOLID"); }, AgError::Kind::Runtime));
        EXPECT_EQ(self->variable(so, -1, "after"), 0);
        return std::nullopt;
    };
    AgWorld world(options);
    self = &world;
    const int greeter = world.newSmartObject("greeter", "python.so");
    world.exec(greeter);
    world.wait(greeter);
    EXPECT_FALSE(world.inPythonFunc());
    EXPECT_EQ(world.variable(greeter, -1, "after"), 1);
    const std::string why = ": cannot be called from a PythonFunc: it would change the simulation in the middle of a frame";
    EXPECT_EQ(refusals, (std::vector<std::string>{"update" + why, "soexec" + why, "vhnew" + why}));
}

// A world over a scene another owns: its instances, then its actors, in order.
TEST(AgWorld, AViewOfASceneNumbersItsObjectsThenItsActors)
{
    auto options = inObjects();
    AgWorld owner(options);
    owner.newActor("bob", "SOLID", 100, 200);
    owner.newSmartObject("greeter", "python.so");
    int called = -2;
    options.python = [&](int so, std::string_view) -> std::optional<std::string> {
        called = so;
        return std::nullopt;
    };
    AgWorld view(owner.scene(), options);
    EXPECT_EQ(view.objectCount(), 2);
    EXPECT_EQ(view.find("greeter"), 0);
    EXPECT_EQ(view.find("bob"), 1);
    EXPECT_TRUE(view.isActor(1));
    EXPECT_EQ(view.place(1).x, 100);
    EXPECT_EQ(view.current(), -1);
    EXPECT_EQ(view.runPythonFunc(0, "f()"), std::nullopt);
    EXPECT_EQ(called, 0);
    EXPECT_EQ(view.current(), 0);
}

TEST(AgWorld, PerceptionIsRangeAndFieldOfViewAroundTheFacing)
{
    AgWorld world;
    const int bob = world.newActor("bob", "SOLID");         // at the origin, facing +z
    const int ahead = world.newActor("ahead", "SOLID", 0, 5000);
    const int aside = world.newActor("aside", "SOLID", 5000, 5000);  // 45 degrees off
    const int behind = world.newSmartObject("behind", "autodoor/autodoor.so", 0, -1000);
    const int far = world.newSmartObject("far", "autodoor/autodoor.so", 0, 12000);
    EXPECT_EQ(world.perceive(bob), (std::vector<int>{ahead, aside}));
    EXPECT_EQ(world.perceive(bob, 20000, 60), (std::vector<int>{ahead, far}));
    EXPECT_EQ(world.perceive(bob), (std::vector<int>{ahead, far}));  // the last settings
    EXPECT_EQ(world.perceive(bob, -1, 360), (std::vector<int>{ahead, aside, behind, far}));
    world.setSeeable(far, false);
    EXPECT_EQ(world.perceive(bob), (std::vector<int>{ahead, aside, behind}));
    EXPECT_EQ(refusal([&] { world.perceive(bob, 1, 361); }), "vhperceive: fov 361 is more than 360 degrees");
}

TEST(AgWorld, TheArticulatedActorLooksPlaysClipsAndShowsItsJoints)
{
    AgWorld world;
    const int ann = world.newActor("ann");
    const auto* body = dynamic_cast<const ArticulatedActor*>(&world.scene().user(0));
    ASSERT_NE(body, nullptr);
    const auto headFacing = [&] {
        return Vector(world.globalMatrix(ann, {-1, "Head"}).linear() * Vector::UnitZ());
    };
    world.update();
    EXPECT_LT(headFacing().x(), 0.2);
    world.look(ann, 3000, 0, 1600);  // to its left, +x
    world.update(20);
    EXPECT_GT(headFacing().x(), 0.5);
    EXPECT_TRUE(world.stop(ann, "look"));
    EXPECT_FALSE(world.stop(ann, "look"));
    const Affine local = world.localMatrix(ann, {-1, "Head"});
    const Affine neck = world.globalMatrix(ann, {-1, "Neck"});
    EXPECT_TRUE((neck * local).isApprox(world.globalMatrix(ann, {-1, "Head"}), 1e-9));
    EXPECT_TRUE(world.localMatrix(ann, {0, {}}).isApprox(world.globalMatrix(ann).inverse() *
                                                          world.globalMatrix(ann, {0, {}}), 1e-9));

    world.loadKeyframe(ann, "steps", "walkfwd.bvh");
    world.play(ann, "steps");
    EXPECT_TRUE(world.playing(ann, "steps"));
    EXPECT_FALSE(world.playing(ann, "walkfwd"));  // the kit's own clip, not played
    world.update(5);
    EXPECT_TRUE(body->playingKeyframe());
    EXPECT_TRUE(world.stop(ann, "steps"));
    EXPECT_FALSE(world.playing(ann, "steps"));
    world.play(ann, "walkfwd");
    world.update(200);  // the clip is shorter than 8 s: it ends, and the actor stands again
    EXPECT_FALSE(world.playing(ann, "walkfwd"));
    EXPECT_FALSE(body->playingKeyframe());

    EXPECT_EQ(refusal([&] { world.play(ann, "dance"); }),
              "vhplay: keyframe_name 'dance' is not loaded for vh 0 (vhloadkf loads one)");
    EXPECT_TRUE(refusal([&] { world.globalMatrix(ann, {-1, "Tail"}); })
                    .starts_with("vogetglobalmat: jointid 'Tail' is not a joint of the virtual human 'ann'; it has "
                                 "Hips, Spine, Spine1, "));
    const int solid = world.newActor("solid", "SOLID");
    EXPECT_EQ(refusal([&] { world.loadKeyframe(solid, "steps", "walkfwd.bvh"); }),
              "vhloadkf: vh 1 is a solid actor: it has no body to play keyframes");
    EXPECT_EQ(refusal([&] { world.localMatrix(solid, {3, {}}); }),
              "vogetlocalmat: vo 1 is a solid actor: it has no joints");
    EXPECT_EQ(refusal([&] { world.newActor("x", "sports-man"); }),
              "vhnew: inffile 'sports-man' is not an actor somod has: '' is the test actor, 'SOLID' a solid "
              "(kinematic) one");
}

TEST(AgWorld, AvoidanceHoldsAFollowerBackAndLetsTheLeaderGo)
{
    const auto follow = [](bool avoid) {
        AgWorld world;
        const int leader = world.newActor("leader", "SOLID", 0, 1000);
        const int follower = world.newActor("follower", "SOLID", 0, 0);
        world.setWalkSpeed(leader, 600);
        if (avoid)
            world.setAvoidance({true});
        world.walk(leader, 0, 6000);
        world.walk(follower, 0, 5000);
        int closest = 100000;
        for (int frame = 0; frame < 400 && (world.walking(leader) || world.walking(follower)); ++frame) {
            world.update();
            closest = std::min(closest, static_cast<int>(world.place(leader).z - world.place(follower).z));
        }
        EXPECT_FALSE(world.walking(follower));
        return closest;
    };
    EXPECT_LT(follow(false), 0);    // overtaken, through the leader
    EXPECT_GT(follow(true), 900);  // kept behind (it looks every third frame), until the leader stands
    AgWorld world;
    EXPECT_EQ(refusal([&] { world.setAvoidance({true, 1400, 10, 700, 0}); }),
              "avoidwalkcol: freq 0 is not 1 or more (frames between looks)");
}

TEST(AgWorld, CommandLineAndViewSettings)
{
    AgWorldOptions options;
    options.args = {"a", "b c"};
    AgWorld world(options);
    EXPECT_EQ(world.commandLine(), "a b c");
    world.showFloor(false);
    world.showAxis(true);
    world.setLight(1, Vector(0, -1, 0), Vector(1, 1, 0.5));
    EXPECT_FALSE(world.view().floor);
    EXPECT_TRUE(world.view().lights[1].has_value());
    EXPECT_EQ(refusal([&] { world.setLight(2, Vector(0, -1, 0), Vector(1, 1, 1)); }),
              "setlight: id 2 is not a light (the ids are 0 and 1)");
    EXPECT_EQ(refusal([&] { world.setLight(0, Vector(0, -1, 0), Vector(1, 2, 1)); }),
              "setlight: g 2 is not between 0 and 1");
    EXPECT_EQ(refusal([&] { world.update(-1); }), "update: n must be 0 or more, not -1");
    world.update(0);
    EXPECT_EQ(world.lastFrame(), 0);
}

}  // namespace
}  // namespace somod::runtime
