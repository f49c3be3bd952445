// AgDialog, the natural-language shell (docs/nlshell.md), on the templates: Bob stands at
// (0, 3000) facing -z, towards the desk at the origin and the computer at (-2500, 0); the chair at
// (0, 5000) is behind him. The replies are checked line for line and call for call, then run.
#include <gtest/gtest.h>

#include "somod/runtime/agdialog.h"
#include "somod/runtime/agworld.h"

namespace somod::runtime {
namespace {

using Lines = std::vector<std::string>;

std::vector<std::string> pythonOf(const AgReply& reply)
{
    std::vector<std::string> lines;
    for (const auto& call : reply.calls)
        lines.push_back(python(call));
    return lines;
}

class Dialog : public ::testing::Test {
protected:
    Dialog()
    {
        bob = world.newActor("bob", "", 0, 3000, 0, -1);
        desk = world.newSmartObject("desk", "desk/desk.so", 0, 0);
        computer = world.newSmartObject("computer", "computer/computer.so", -2500, 0);
        chair = world.newSmartObject("chair", "chair/chair.so", 0, 5000);
    }

    // Says the sentence, runs its calls, and returns the reply; what running printed is `after`.
    AgReply say(std::string_view sentence)
    {
        auto reply = dialog.say(sentence);
        after = dialog.carryOut(reply);
        return reply;
    }

    AgWorld world;
    AgDialog dialog{world};
    int bob = -1, desk = -1, computer = -1, chair = -1;
    Lines after;
};

TEST_F(Dialog, WhatCanYouDoListsTheAvailableInteractionsOfWhatBobPerceives)
{
    EXPECT_EQ(world.perceive(bob), (std::vector<int>{desk, computer}));  // not the chair behind him
    const auto reply = say("What can you do, Bob?");
    EXPECT_EQ(reply.lines, (Lines{"desk: move_lamp", "desk: open_book", "desk: open_1", "desk: open_2",
                                  "desk: open_3", "computer: eject_floppy"}));
    EXPECT_TRUE(reply.calls.empty());
    EXPECT_EQ(dialog.actor(), bob);
    EXPECT_EQ(say("What can bob do with the computer?").lines, (Lines{"computer: eject_floppy"}));
    EXPECT_EQ(say("What can you do, Alice?").lines,
              (Lines{"I know no alice: the objects are desk, computer, chair."}));
}

TEST_F(Dialog, BobOpensTheBook)
{
    const auto reply = say("Bob, open the book.");
    EXPECT_EQ(reply.lines, (Lines{"bob: open_book (desk)"}));
    EXPECT_EQ(pythonOf(reply), (Lines{"sointeract(1, 0, \"open_book\")", "sowait(1)"}));
    EXPECT_EQ(after, Lines{});
    EXPECT_EQ(world.variable(desk, -1, "open_book"), 1);
    EXPECT_EQ(dialog.actor(), bob);
    EXPECT_EQ(dialog.object(), desk);
    // Again: it is found, and not available now.
    EXPECT_EQ(say("Bob, open the book.").lines,
              (Lines{"open_book (desk) is not available now; desk offers move_lamp, close_book, open_1, open_2, "
                     "open_3."}));
}

TEST_F(Dialog, TheActorAndTheObjectComeFromTheContext)
{
    say("Bob, open the book.");
    auto reply = say("Open the drawer.");
    EXPECT_EQ(reply.lines, (Lines{"bob: open_1 (desk)"}));
    EXPECT_EQ(pythonOf(reply), (Lines{"sointeract(1, 0, \"open_1\")", "sowait(1)"}));
    EXPECT_EQ(world.variable(desk, -1, "open_1"), 1);
    // The first drawer is open: the words fit both, the one available is chosen.
    EXPECT_EQ(say("open the drawer").lines, (Lines{"bob: open_2 (desk)"}));
    EXPECT_EQ(world.variable(desk, -1, "open_2"), 1);
    // A verb alone (thesis figure 6.10): the closest fit among what the desk has now.
    EXPECT_EQ(say("close").lines, (Lines{"bob: close_book (desk)"}));
    EXPECT_EQ(world.variable(desk, -1, "open_book"), 0);
}

TEST_F(Dialog, NumbersInTheNamesChooseTheDrawer)
{
    // open_1 and open_2 work on the parts drawer1 and drawer2, open_3 on the door.
    EXPECT_EQ(say("Bob, open the second drawer").lines, (Lines{"bob: open_2 (desk)"}));
    EXPECT_EQ(say("open drawer 1").lines, (Lines{"bob: open_1 (desk)"}));
    EXPECT_EQ(say("open the door").lines, (Lines{"bob: open_3 (desk)"}));
    const auto third = say("open the third drawer");
    EXPECT_TRUE(third.calls.empty());
    EXPECT_EQ(third.lines, (Lines{"I did not understand \"open the third drawer\": no interaction of desk has these "
                                  "words; bob can walk to or look at an object, or: move_lamp, open_book, close_1, "
                                  "close_2, close_3 (desk)."}));
}

TEST_F(Dialog, TheDescriptionNamesTheObject)
{
    // "diskette" is in the computer's intent only; "floppy" is its part.
    EXPECT_EQ(say("Bob, eject the diskette!").lines, (Lines{"bob: eject_floppy (computer)"}));
    EXPECT_EQ(world.variable(computer, -1, "floppy"), 1);  // ejected
    EXPECT_EQ(say("take the floppy").lines, (Lines{"bob: take_floppy (computer)"}));
}

TEST_F(Dialog, ANamedObjectIsTheOnlyOneSearched)
{
    EXPECT_EQ(say("Bob, open the computer").lines,
              (Lines{"I did not understand \"Bob, open the computer\": no interaction of computer has these words; "
                     "bob can walk to or look at an object, or: move_lamp, open_book, open_1, open_2, open_3 "
                     "(desk), eject_floppy (computer)."}));
}

TEST_F(Dialog, WalkToTheDeskGoesWhereItsUsersStand)
{
    const auto reply = say("Bob, walk to the desk");
    EXPECT_EQ(reply.lines, (Lines{"bob: walk to desk"}));
    // pos1 of desk.so, (0, 0, 750) facing (-0.050367, -0.001221, -0.998730).
    EXPECT_EQ(pythonOf(reply), (Lines{"vhwalk(0, 0.0, 750.0, -0.05, -0.999)", "while vhwalking(0): update()"}));
    EXPECT_EQ(after, Lines{});
    EXPECT_FALSE(world.walking(bob));
    EXPECT_NEAR(world.place(bob).x, 0, 1);
    EXPECT_NEAR(world.place(bob).z, 750, 1);
    EXPECT_EQ(pythonOf(say("go to 1200 -300.5")), (Lines{"vhwalk(0, 1200.0, -300.5)", "while vhwalking(0): update()"}));
    EXPECT_NEAR(world.place(bob).z, -300.5, 1);
}

TEST_F(Dialog, LookAtTheLampLooksWhereTheHandGoesOnIt)
{
    const auto reply = say("Bob, look at the lamp.");
    EXPECT_EQ(reply.lines, (Lines{"bob: look at lamp (desk)"}));
    // gestlamp's hand at (-450.93, 1283.09, 383.07) in the desk, which stands at the origin.
    EXPECT_EQ(pythonOf(reply), (Lines{"vhlook(0, -451.0, 383.0, 1283.0)"}));
    EXPECT_EQ(dialog.object(), desk);
    EXPECT_EQ(pythonOf(say("look at it")).size(), 1u);  // the desk, from the context
}

TEST_F(Dialog, ASentenceNotUnderstoodGetsOneLineWithWhatBobCanDo)
{
    const auto reply = say("Bob, dance with me.");
    EXPECT_TRUE(reply.calls.empty());
    EXPECT_EQ(reply.lines, (Lines{"I did not understand \"Bob, dance with me.\"; bob can walk to or look at an object, "
                                  "or: move_lamp, open_book, open_1, open_2, open_3 (desk), eject_floppy (computer)."}));
    EXPECT_EQ(say("   ").lines, Lines{});  // a blank line: no answer
}

TEST_F(Dialog, AMissingObjectIsAnsweredWithTheObjectsKnown)
{
    const auto reply = say("Bob, open the window");
    EXPECT_TRUE(reply.calls.empty());
    EXPECT_EQ(reply.lines, (Lines{"I know no window: the objects are desk, computer, chair."}));
    EXPECT_EQ(say("walk to the window").lines, (Lines{"I know no window: the objects are desk, computer, chair."}));
}

TEST_F(Dialog, ARefusedCallIsOneErrorLineAndTheCallsAfterItDoNotRun)
{
    const AgReply reply{{}, {{"sointeract", {desk, bob, std::string("fly")}}, {"sowait", {desk}}}};
    EXPECT_EQ(dialog.carryOut(reply),
              (Lines{"error: sointeract: bhname 'fly' is not an interaction of 'desk'; it offers: move_lamp, "
                     "move_lamp_back, open_book, close_book, open_1, close_1, open_2, close_2, open_3, close_3"}));
}

TEST(DialogWithoutActors, TheObjectDoesItAlone)
{
    AgWorld world;
    const int desk = world.newSmartObject("desk", "desk/desk.so");
    AgDialog dialog(world);
    const auto reply = dialog.say("open the book");
    EXPECT_EQ(reply.lines, (Lines{"desk: open_book (alone)"}));
    EXPECT_EQ(pythonOf(reply), (Lines{"soexec(0, -1, \"open_book\")", "sowait(0)"}));
    EXPECT_EQ(dialog.carryOut(reply), Lines{});
    EXPECT_EQ(world.variable(desk, -1, "open_book"), 1);
    EXPECT_EQ(dialog.say("walk to the desk").lines, (Lines{"There is no actor to walk (vhnew makes one)."}));
}

TEST(DialogWithTwoActors, WhoIsAskedUntilOneIsNamed)
{
    AgWorld world;
    world.newActor("bob", "SOLID");
    const int alice = world.newActor("alice", "SOLID", 1000, 0);
    AgDialog dialog(world);
    EXPECT_EQ(dialog.say("walk to 0 2000").lines, (Lines{"Who should do it? The actors are bob, alice."}));
    const auto reply = dialog.say("Walk to 0 2000, Alice.");
    EXPECT_EQ(pythonOf(reply), (Lines{"vhwalk(1, 0.0, 2000.0)", "while vhwalking(1): update()"}));
    EXPECT_EQ(dialog.carryOut(reply), Lines{});
    EXPECT_EQ(dialog.actor(), alice);
    EXPECT_NEAR(world.place(alice).z, 2000, 1);
}

TEST(AgCallPython, ValuesAreWrittenAsPythonReadsThem)
{
    EXPECT_EQ(python({"vhwalk", {0, 1200.0, -0.5}}), "vhwalk(0, 1200.0, -0.5)");
    EXPECT_EQ(python({"sointeract", {2, 0, std::string("say \"hi\"\\\n")}}),
              "sointeract(2, 0, \"say \\\"hi\\\"\\\\\\x0a\")");
    EXPECT_EQ(python({"update", {}}), "update()");
    EXPECT_EQ(python({"vhwalking", {3}, true}), "while vhwalking(3): update()");
}

}  // namespace
}  // namespace somod::runtime
