// Direct interaction (thesis chapter 7, docs/semantics.md): the hand clues of the desk template
// shown and triggered by a DirectUser's hand.
#include <algorithm>

#include "runtimetest.h"
#include "somod/runtime/directinteraction.h"
#include "somod/runtime/directuser.h"

namespace somod::runtime {
namespace {

struct DeskAndHand {
    Scene scene;
    std::uint32_t desk = 0;
    std::uint32_t user = 0;
    DeskAndHand()
    {
        desk = scene.place(test::compileTemplate("desk"), "desk", Vector(0, 0, 0), 0);
        user = scene.addUser(std::make_unique<DirectUser>("you", Vector(0, 0, 1200), 180));
    }
    DirectUser& hand() { return dynamic_cast<DirectUser&>(scene.user(user)); }
    std::uint32_t behavior(const std::string& name) const { return *scene.instance(desk).definition().behavior(name); }
    // Where a behavior's clue is now.
    Vector clueOf(const std::string& name) const
    {
        const auto task = DirectInteraction::clueOf(scene, desk, behavior(name));
        EXPECT_TRUE(task) << name;
        return scene.gestureTarget(*task).translation();
    }
};

bool shows(const DirectInteraction& direct, std::uint32_t behavior)
{
    return std::any_of(direct.clues().begin(), direct.clues().end(),
                       [&](const HandClue& c) { return c.behavior == behavior && !c.current; });
}

// One frame as an application runs it: the hand, the manager, the scene.
void frame(DeskAndHand& d, DirectInteraction& direct, const Vector& hand)
{
    d.hand().setHand(hand);
    direct.update();
    d.scene.step();
}

TEST(DirectInteraction, TheClueIsTheVrCluesGestureElseTheFirstUserDoGests)
{
    DeskAndHand d;
    const auto& definition = d.scene.instance(d.desk).definition();
    const auto clue = DirectInteraction::clueOf(d.scene, d.desk, d.behavior("open_1"));
    ASSERT_TRUE(clue);
    EXPECT_EQ(definition.model().gestures[clue->gesture].name, "gest1");  // open_1's VrClue
    EXPECT_EQ(clue->hand, Hand::Left);  // gest1 is modeled for the left hand
}

TEST(DirectInteraction, AHandAtAClosedDrawersClueOpensItAndItsCloseClueComesOnlyThen)
{
    DeskAndHand d;
    DirectInteraction direct(d.scene, d.user, {800, 60});
    // Far from the desk: no clue.
    frame(d, direct, Vector(0, 1000, 5000));
    EXPECT_TRUE(direct.clues().empty());
    // 300 mm in front of the first drawer's handle: its open clue shows, its close clue does not
    // (close_1 is not available while the drawer is closed); nothing starts.
    const Vector handle = d.clueOf("open_1");
    frame(d, direct, handle + Vector(0, 0, 300));
    EXPECT_TRUE(shows(direct, d.behavior("open_1")));
    EXPECT_FALSE(shows(direct, d.behavior("close_1")));
    EXPECT_FALSE(direct.running());
    EXPECT_EQ(test::variable(d.scene, d.desk, "open_1"), 0);

    // The hand on the clue: open_1 starts for the hand's user and runs to its end.
    frame(d, direct, handle);
    ASSERT_TRUE(direct.running());
    const auto started = *direct.running();
    EXPECT_EQ(d.scene.requestState(started).behavior, d.behavior("open_1"));
    EXPECT_EQ(d.scene.requestState(started).user, std::optional<std::uint32_t>(d.user));
    // During the behavior only the gesture it waits for shows, if any.
    for (int i = 0; i < 200 && direct.running(); ++i) {
        frame(d, direct, handle);
        EXPECT_LE(direct.clues().size(), 1u);
        for (const auto& clue : direct.clues())
            EXPECT_TRUE(clue.current);
    }
    EXPECT_FALSE(direct.running());
    EXPECT_EQ(toString(d.scene.requestState(started).status), "done");
    test::runUntilIdle(d.scene);
    EXPECT_EQ(test::variable(d.scene, d.desk, "open_1"), 1);

    // Now the drawer is open: open_1's clue is gone and close_1's is on the drawer, moved with it.
    frame(d, direct, handle + Vector(0, 0, 100));
    EXPECT_FALSE(shows(direct, d.behavior("open_1")));
    EXPECT_TRUE(shows(direct, d.behavior("close_1")));
    const Vector opened = d.clueOf("close_1");
    EXPECT_GT((opened - handle).norm(), 100);
    // Putting the hand there closes it again.
    frame(d, direct, opened);
    ASSERT_TRUE(direct.running());
    for (int i = 0; i < 400 && direct.running(); ++i)
        frame(d, direct, opened);
    test::runUntilIdle(d.scene);
    EXPECT_EQ(test::variable(d.scene, d.desk, "open_1"), 0);
}

TEST(DirectInteraction, AfterABehaviorTheHandMustLeaveTheCluesBeforeAnotherStarts)
{
    // The lamp's move and move back share one clue that does not move: holding the hand there
    // moves the lamp once, not back and forth.
    DeskAndHand d;
    DirectInteraction direct(d.scene, d.user, {800, 60});
    const Vector lamp = d.clueOf("move_lamp");
    for (int i = 0; i < 300; ++i)
        frame(d, direct, lamp);
    test::runUntilIdle(d.scene);
    EXPECT_EQ(test::variable(d.scene, d.desk, "lampmoved"), 1);
    EXPECT_EQ(d.scene.requestCount(), 1u);
    // Away and back: now it moves back.
    frame(d, direct, lamp + Vector(0, 0, 400));
    for (int i = 0; i < 300; ++i)
        frame(d, direct, d.clueOf("move_lamp_back"));
    test::runUntilIdle(d.scene);
    EXPECT_EQ(test::variable(d.scene, d.desk, "lampmoved"), 0);
    EXPECT_EQ(d.scene.requestCount(), 2u);
}

TEST(DirectInteraction, TheVisibilityAndActivationDistancesAreSettable)
{
    DeskAndHand d;
    DirectInteraction direct(d.scene, d.user, {100, 10});
    const Vector handle = d.clueOf("open_1");
    frame(d, direct, handle + Vector(0, 0, 300));
    EXPECT_FALSE(shows(direct, d.behavior("open_1")));  // beyond 100 mm
    direct.options().visibilityMm = 400;
    frame(d, direct, handle + Vector(0, 0, 30));
    EXPECT_TRUE(shows(direct, d.behavior("open_1")));
    EXPECT_FALSE(direct.running());  // 30 mm is not within 10 mm
    frame(d, direct, handle + Vector(0, 0, 5));
    EXPECT_TRUE(direct.running());
}

}  // namespace
}  // namespace somod::runtime
