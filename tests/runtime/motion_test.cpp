// Object animation and the kinematic actor: actions interpolate as SPEC.md section 4 says,
// parts follow the hierarchy and the instance's place, actors walk and reach on time.
#include <cmath>

#include "runtimetest.h"
#include "somod/runtime/directuser.h"
#include "somod/runtime/transform.h"

namespace somod::runtime {
namespace {

constexpr double pi = 3.14159265358979323846;

TEST(Motion, MatrixActionsMoveLinearly)
{
    const auto desk = somod::test::readObject(somod::test::templatePath("desk"));
    const ActionMotion translate(desk.actions[0]);
    EXPECT_TRUE(translate.at(0).isApprox(Affine::Identity()));
    EXPECT_TRUE(translate.at(0.5).translation().isApprox(Vector(0, 0, 100)));
    EXPECT_TRUE(translate.at(1).translation().isApprox(Vector(0, 0, 200)));
}

TEST(Motion, MatrixActionsTurnBySlerp)
{
    Action quarter;
    quarter.matrix = {0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 100, 0, 0, 1};  // 90 degrees about y, row vectors
    const ActionMotion motion(quarter);
    const Affine half = motion.at(0.5);
    const Eigen::AngleAxisd turn(half.rotation());
    EXPECT_NEAR(turn.angle(), pi / 4, 1e-12);
    EXPECT_TRUE(turn.axis().isApprox(Vector::UnitY()) || turn.axis().isApprox(-Vector::UnitY()));
    EXPECT_TRUE(half.translation().isApprox(Vector(50, 0, 0)));
    // At 1 it is the file's matrix: +x goes to what the row (1 0 0) maps it to.
    EXPECT_TRUE((motion.at(1).linear() * Vector::UnitX()).isApprox(Vector(0, 0, -1)));
}

TEST(Motion, RotationActionsTurnAboutTheirCentre)
{
    Action hinge{.name = "hinge", .type = ActionType::Rotation, .center = {100, 0, 0}, .axis = {0, 2, 0}, .angle = pi};
    const ActionMotion motion(hinge);
    const auto near = [](const Vector& a, const Vector& b) { return (a - b).norm() < 1e-9; };
    EXPECT_TRUE(near(motion.at(1) * Vector(200, 0, 0), Vector(0, 0, 0)));
    EXPECT_TRUE(near(motion.at(0.5) * Vector(200, 0, 0), Vector(100, 0, -100)));
    EXPECT_TRUE(near(motion.at(0.5) * Vector(100, 50, 0), Vector(100, 50, 0)));
}

TEST(Motion, ActionsActInThePartsFrameAndChildrenFollowTheirParent)
{
    // The lift's button is scaled by its positioning matrix: a 50 mm press is 50 mm in the
    // button's own units, about 8 mm in the lift's.
    Scene scene;
    const auto lift = scene.place(test::compileTemplate("lift"), "lift", Vector::Zero(), 0);
    test::request(scene, lift, "press");
    const auto& instance = scene.instance(lift);
    const auto button = *instance.definition().names().find(FeatureKind::Part, "button1");
    const auto pair = instance.definition().pairsOfPart(button).front();
    while (instance.parameter(pair) < 1)
        scene.step();
    EXPECT_NEAR(instance.partFrame(button).translation().z(), -50 * 0.183531, 1e-9);
    test::runUntilIdle(scene);
    EXPECT_NEAR(instance.partFrame(button).translation().z(), 0.0, 1e-9);  // and back

    const auto definition = test::compileText("PARTS\nbase base.iv\nlid lid.iv\nEND\nHIERARCHY\nbase lid\nEND\n"
                                              "ACTIONS\nslide matrix\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 100 1\nEND\n"
                                              "COMMANDS\nmove slide base 0 1 0.5\nEND\n"
                                              "BEHAVIORS :\nBEHAVIOR go\n  DoCmd move\nEND\nEND\n");
    Scene nested;
    const auto object = nested.place(definition, "o", Vector(1000, 0, 0), 90);
    test::request(nested, object, "go");
    test::runUntilIdle(nested);
    // The lid rides with its parent; the instance is turned 90 degrees: +z goes to +x.
    const auto& placed = nested.instance(object);
    EXPECT_TRUE(placed.partFrame(1).translation().isApprox(Vector(1100, 0, 0)));
    EXPECT_TRUE(placed.partFrame(0).translation().isApprox(Vector(1100, 0, 0)));
}

TEST(Motion, TheActorWalksAtItsSpeedAndEndsExactlyOnTheTarget)
{
    Scene scene;
    const auto bob = scene.addUser(std::make_unique<KinematicActor>("bob", Vector(0, 0, 0), 0));
    const auto walk = scene.walk(bob, Vector(0, 0, 2400));
    const auto frames = test::runUntilIdle(scene);
    // 2400 mm at 1200 mm/s is 2 s: 50 frames at 25 Hz, and the frame that sees it done.
    EXPECT_EQ(frames, 50);
    EXPECT_EQ(scene.requestState(walk).status, RequestStatus::Done);
    EXPECT_TRUE(scene.user(bob).position().isApprox(Vector(0, 0, 2400)));
}

TEST(Motion, TheActorTurnsFirstWhenTheTargetIsBehindAndFacesThePositionsDirection)
{
    Scene scene;
    const auto desk = scene.place(test::compileTemplate("desk"), "desk", Vector::Zero(), 0);
    // pos1 is at (0, 0, 750) facing about -z; start behind the desk facing away from it.
    const auto bob = scene.addUser(std::make_unique<KinematicActor>("bob", Vector(0, 0, 2750), 0));
    const auto id = test::request(scene, desk, "open_1", bob);
    test::runUntilIdle(scene);
    EXPECT_EQ(scene.requestState(id).status, RequestStatus::Done);
    const auto& actor = scene.user(bob);
    EXPECT_TRUE(actor.position().isApprox(Vector(0, 0, 750)));
    EXPECT_NEAR(actor.yaw(), std::atan2(-0.050367, -0.998730), 1e-9);
}

TEST(Motion, AGestureTakesThirtyFiveFramesPerMetreOfHandTravel)
{
    Scene scene;
    const auto desk = scene.place(test::compileTemplate("desk"), "desk", Vector::Zero(), 0);
    auto actor = std::make_unique<KinematicActor>("bob", Vector(0, 0, 750), std::atan2(-0.050367, -0.998730));
    const Vector rest = actor->hand(Hand::Left, scene);
    const auto bob = scene.addUser(std::move(actor));
    const GestureTask task{desk, 0, Hand::Left};  // gest1
    const double travel = (scene.gestureTarget(task).translation() - rest).norm();
    const int expected = std::max(5, static_cast<int>(std::ceil(travel * 35 / 1000)));
    scene.user(bob).doGesture(task, scene);
    int frames = 0;
    while (scene.user(bob).busy()) {
        scene.user(bob).update(scene, 0.04);
        ++frames;
    }
    EXPECT_EQ(frames, expected);
    EXPECT_GE(expected, 5);
}

TEST(Motion, ADirectUserCompletesAGestureWhenItsHandArrives)
{
    Scene scene;
    const auto desk = scene.place(test::compileTemplate("desk"), "desk", Vector::Zero(), 0);
    auto owned = std::make_unique<DirectUser>("hand", Vector(0, 0, 750), 0);
    DirectUser* user = owned.get();
    const auto id = scene.addUser(std::move(owned));
    const auto request = test::request(scene, desk, "open_1", id);
    for (int i = 0; i < 10; ++i)
        scene.step();
    EXPECT_EQ(scene.requestState(request).status, RequestStatus::Running);
    EXPECT_EQ(test::variable(scene, desk, "open_1"), 0);
    user->setHand(scene.gestureTarget({desk, 0, Hand::Left}).translation() + Vector(10, 0, 0));
    test::runUntilIdle(scene);
    EXPECT_EQ(scene.requestState(request).status, RequestStatus::Done);
    EXPECT_EQ(test::variable(scene, desk, "open_1"), 1);
}

}  // namespace
}  // namespace somod::runtime
