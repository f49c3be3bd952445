// The resources folder (resources.h, hand.h; thesis 4.4.3): scanning finds every hand shape
// and action algorithm, a broken file is left out with its line and column, and a shape
// modeled for one hand gives the other hand its mirror image.
#include <gtest/gtest.h>

#include <fstream>

#include "somod/runtime/actor/bvhskeleton.h"
#include "somod/runtime/actor/resources.h"
#include "testpaths.h"

namespace somod::runtime::actor {
namespace {

std::filesystem::path resources() { return test::sourceDir() / "resources"; }

TEST(ActorResources, FindsEveryHandShapeAndActionAlgorithm)
{
    std::vector<Diagnostic> diagnostics;
    const auto found = discoverResources(resources(), diagnostics);
    for (const auto& d : diagnostics)
        ADD_FAILURE() << d.toString();
    std::vector<std::string> hands, actions;
    for (const auto& h : found.hands)
        hands.push_back(h.name);
    for (const auto& a : found.actions)
        actions.push_back(a.name);
    EXPECT_EQ(hands, (std::vector<std::string>{"ButtonPress", "DrawerPull", "Flat", "Grasp", "Point"}));
    EXPECT_EQ(actions, (std::vector<std::string>{"ActionDefault", "Keyframe", "PartialSpine", "Reach", "Sit"}));
    EXPECT_EQ(found.hand("ButtonPress")->modeledFor, Hand::Left);
    EXPECT_FALSE(found.action("Sit")->parameters.empty());
    EXPECT_EQ(found.hand("Walk"), nullptr);
    // Every shape the templates' gestures name, and every algorithm, is there.
    for (const auto& name : test::appendixObjects) {
        const auto object = test::readObject(test::templatePath(name));
        for (const auto& g : object.gestures) {
            EXPECT_NE(found.hand(g.handShape), nullptr) << name << ": " << g.handShape;
            EXPECT_NE(found.action(g.algorithm), nullptr) << name << ": " << g.algorithm;
        }
    }
    // Every angle a shape names is a finger DOF of the test actor.
    std::vector<Diagnostic> loading;
    const auto model = loadActorModel(resources() / "actors" / "walkfwd.mapping.json", loading);
    ASSERT_TRUE(model);
    for (const auto& shape : found.hands)
        for (const auto& [dof, angle] : shape.angles)
            EXPECT_GE(model->body.fingerDof(0, dof), 0) << shape.name << ": " << dof;
}

// A folder of resources with one file written by the test.
struct Folder {
    std::filesystem::path path = std::filesystem::path(testing::TempDir()) / "somod-resources";
    Folder()
    {
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path / "hands");
        std::filesystem::create_directories(path / "actions");
    }
    void write(const std::string& name, const std::string& text) const { std::ofstream(path / name) << text; }
    std::vector<std::string> diagnostics() const
    {
        std::vector<Diagnostic> found;
        discoverResources(path, found);
        std::vector<std::string> lines;
        for (const auto& d : found)
            lines.push_back(d.toString().substr(path.string().size() + 1));
        return lines;
    }
};

const std::string hand = R"({
  "format": "somod-hand-shape",
  "version": 1,
  "name": "Fist",
  "modeled_for": "right",
  "angles": {"INDEX1_FLEX": 1.2}
}
)";

std::string with(std::string text, const std::string& from, const std::string& to)
{
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

TEST(ActorResources, LeavesBrokenFilesOutWithTheirLineAndColumn)
{
    using Lines = std::vector<std::string>;
    {
        Folder folder;
        folder.write("hands/fist.json", hand);
        EXPECT_EQ(folder.diagnostics(), Lines{});
    }
    // A misspelt key: it is not known, and what it should have been is missing.
    {
        Folder folder;
        folder.write("hands/fist.json", with(hand, "\"angles\"", "\"angels\""));
        EXPECT_EQ(folder.diagnostics(),
                  (Lines{"hands/fist.json:6:3: error: unknown key 'angels' in a hand shape; expected format, version, "
                         "name, description, modeled_for, angles",
                         "hands/fist.json:1:1: error: a hand shape needs \"angles\""}));
    }
    const std::map<std::string, std::string> broken = {
        {with(hand, "\"right\"", "\"both\""),
         "hands/fist.json:5:18: error: \"modeled_for\" is \"left\" or \"right\", found \"both\""},
        {with(hand, "1.2}", "12}"), "hands/fist.json:6:29: error: the angle of INDEX1_FLEX must be from -3.2 to 3.2 radians"},
        {with(hand, "1.2}", "\"1.2\"}"),
         "hands/fist.json:6:29: error: the angle of INDEX1_FLEX must be a finite number, found a string"},
        {with(hand, "\"name\": \"Fist\",\n", ""), "hands/fist.json:1:1: error: a hand shape needs \"name\""},
        {with(hand, "\"version\": 1", "\"version\": 3"),
         "hands/fist.json:3:14: error: version 3 of somod-hand-shape is not known; this reader reads version 1"},
        {with(hand, "1.2}", "1.2"), "hands/fist.json:7:2: error: invalid JSON: expected ',' or '}' after an object "
                                    "member, found the end of the file; the file may be truncated"},
        {"", "hands/fist.json:1:1: error: the file is empty"},
        {"[1]", "hands/fist.json:1:1: error: the file must hold a JSON object, found an array"},
    };
    for (const auto& [text, expected] : broken) {
        Folder folder;
        folder.write("hands/fist.json", text);
        EXPECT_EQ(folder.diagnostics(), Lines{expected}) << text;
    }
    {
        Folder folder;
        folder.write("hands/a.json", hand);
        folder.write("hands/b.json", hand);
        EXPECT_EQ(folder.diagnostics(), Lines{"hands/b.json:1:1: error: 'Fist' is already defined by a.json; this file is "
                                              "left out"});
    }
    {
        Folder folder;
        folder.write("actions/sit.json", R"({"format": "somod-action-algorithm", "version": 1, "name": "Sit",
 "description": "sits", "parameters": [{"name": "height", "description": "how high"}]})");
        EXPECT_EQ(folder.diagnostics(),
                  Lines{"actions/sit.json:2:49: error: a parameter names one of the gesture's fields (parameter, part, "
                        "follow, take, put, hand_shape, hand_matrix), found \"height\""});
    }
    {
        Folder folder;
        std::filesystem::remove_all(folder.path / "actions");
        EXPECT_EQ(folder.diagnostics(), Lines{"actions:1:1: error: the resources folder has no actions/ folder"});
    }
}

// The fingers of a shape on the left hand and on the right are mirror images of each other
// across the body's middle (x negated in the actor's frame at rest).
TEST(HandShapes, GiveTheOtherHandTheMirrorImage)
{
    std::vector<Diagnostic> diagnostics;
    const auto model = loadActorModel(resources() / "actors" / "walkfwd.mapping.json", diagnostics);
    const auto found = discoverResources(resources(), diagnostics);
    ASSERT_TRUE(model);
    const auto& body = model->body;
    for (const auto* name : {"Grasp", "Point", "DrawerPull"}) {
        Pose pose = body.standing(Eigen::Isometry3d::Identity());
        for (int side = 0; side < 2; ++side)
            shapeHand(body, *found.hand(name), side, 1, pose.angles);
        std::vector<Eigen::Isometry3d> world;
        body.skeleton.forward(pose.root, pose.angles, world);
        for (const auto* finger : {"ThumbTip", "IndexTip", "MiddleTip", "RingTip", "PinkyTip"}) {
            const Eigen::Vector3d left = world[static_cast<std::size_t>(body.skeleton.find(std::string("Left") + finger))].translation();
            const Eigen::Vector3d right = world[static_cast<std::size_t>(body.skeleton.find(std::string("Right") + finger))].translation();
            // The BVH's two sides are mirror images to about a micrometre of its own numbers.
            EXPECT_LT((left - Eigen::Vector3d(-right.x(), right.y(), right.z())).norm(), 0.1) << name << " " << finger;
        }
        // And the shape bends the fingers: an index tip of a curled finger is nearer the wrist.
        Pose flat = body.standing(Eigen::Isometry3d::Identity());
        std::vector<Eigen::Isometry3d> open;
        body.skeleton.forward(flat.root, flat.angles, open);
        const auto wrist = static_cast<std::size_t>(body.roles.wrist[0]);
        const auto tip = static_cast<std::size_t>(body.skeleton.find("LeftMiddleTip"));
        EXPECT_LT((world[tip].translation() - world[wrist].translation()).norm(),
                  (open[tip].translation() - open[wrist].translation()).norm() - 20)
            << name;
    }
}

}  // namespace
}  // namespace somod::runtime::actor
