// The test actor's body (bvhskeleton.h) from resources/actors/walkfwd.mapping.json and its
// BVH: a 1.75 m skeleton with the thesis' roles, fingers, and the clip's frames as its poses.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "somod/runtime/actor/bvhskeleton.h"
#include "testpaths.h"

namespace somod::runtime::actor {
namespace {

std::filesystem::path mappingPath() { return test::sourceDir() / "resources" / "actors" / "walkfwd.mapping.json"; }

std::shared_ptr<const ActorModel> testActor()
{
    std::vector<Diagnostic> diagnostics;
    auto model = loadActorModel(mappingPath(), diagnostics);
    for (const auto& d : diagnostics)
        ADD_FAILURE() << d.toString();
    return model;
}

std::size_t at(int i) { return static_cast<std::size_t>(i); }

TEST(ActorBody, IsTheWalkSkeletonScaledToOneSeventyFive)
{
    const auto model = testActor();
    ASSERT_TRUE(model);
    const auto& body = model->body;
    // 25 BVH joints, the top of the head, 20 finger joints a hand (with their tips).
    EXPECT_EQ(body.skeleton.jointCount(), 25 + 1 + 2 * 20);
    EXPECT_NEAR(body.height(), 1750, 1e-6);
    // Inches, near enough: the walk's units are about 25 mm.
    EXPECT_NEAR(body.scale, 24.9, 0.3);
    // The hips stand about a metre up; the head joint (the skull's base) about 1.55 m.
    EXPECT_NEAR(body.hipHeight, 1017, 5);
    std::vector<Eigen::Isometry3d> world;
    const Pose standing = body.standing(Eigen::Isometry3d::Identity());
    body.skeleton.forward(standing.root, standing.angles, world);
    EXPECT_NEAR(world[at(body.roles.head)].translation().y(), 1551, 5);
    // Arms hang at rest: the wrists are below the hips, beside the thighs, thumbs forward.
    for (int side = 0; side < 2; ++side) {
        const auto wrist = world[at(body.roles.wrist[at(side)])].translation();
        EXPECT_LT(wrist.y(), 950) << side;
        EXPECT_GT(wrist.y(), 700) << side;
        EXPECT_NEAR(std::fabs(wrist.x()), 290, 60) << side;
        EXPECT_EQ(wrist.x() > 0, side == 0) << "x is the actor's left";
        const Eigen::Isometry3d hand = world[at(body.roles.wrist[at(side)])] * body.roles.hand[at(side)];
        EXPECT_GT(hand.linear().col(0).dot(-Eigen::Vector3d::UnitY()), 0.95) << "fingers down";
        EXPECT_GT(hand.linear().col(1).dot(Eigen::Vector3d::UnitZ()), 0.99) << "thumb forward";
        // The same as the reference humanoid's convention (skeleton.h).
        EXPECT_TRUE(hand.linear().isApprox(HumanoidRoles::handAtRest().linear(), 0.25)) << side;
    }
}

TEST(ActorBody, GivesEveryRoleOfTheThesis)
{
    const auto model = testActor();
    ASSERT_TRUE(model);
    const auto& body = model->body;
    const auto& s = body.skeleton;
    const auto& r = body.roles;
    EXPECT_EQ(s.joint(r.spineBase).name, "Spine");
    EXPECT_EQ(s.joint(r.vt5).name, "Spine2");
    EXPECT_EQ(s.joint(r.vc8).name, "Spine3");
    EXPECT_EQ(s.joint(r.head).name, "Head");
    EXPECT_EQ(s.joint(r.wrist[0]).name, "LeftHand");
    EXPECT_EQ(s.joint(r.ankle[1]).name, "RightFoot");
    for (const auto* dof : {"VL1_TILT", "VT5_ROLL", "VT5_TORSION"})
        EXPECT_GE(s.findDof("Spine", dof) + s.findDof("Spine2", dof), -1) << dof;
    for (const auto* dof : {"SHOULDER_FLEXION", "SHOULDER_ABDUCT", "SHOULDER_TWISTING"})
        EXPECT_GE(s.findDof("RightArm", dof), 0) << dof;
    EXPECT_GE(s.findDof("LeftForeArm", "ELBOW_FLEXION"), 0);
    EXPECT_GE(s.findDof("LeftHand", "WRIST_PIVOT"), 0);
    EXPECT_GE(s.findDof("LeftUpLeg", "HIP_FLEXION"), 0);
    EXPECT_GE(s.findDof("RightLeg", "KNEE_FLEXION"), 0);
    EXPECT_GE(s.findDof("RightFoot", "ANKLE_FLEXION"), 0);
    // The push's chain (spine to a wrist) and the legs fit the solver.
    const auto arm = s.chainDofs(r.spineBase, r.wrist[1]);
    const auto leg = s.chainDofs(r.hip[0], r.ankle[0]);
    EXPECT_EQ(arm.size(), 24u);
    EXPECT_LE(arm.size() + 2 * leg.size(), 48u);
    // Fingers: five a hand, the same DOF names on both sides.
    EXPECT_EQ(body.fingerDofNames.size(), 4u + 4u * 4u);
    EXPECT_EQ(body.fingerDofs[0].size(), body.fingerDofs[1].size());
    EXPECT_GE(body.fingerDof(1, "INDEX2_FLEX"), 0);
    EXPECT_EQ(s.joint(s.jointOf(body.fingerDof(1, "INDEX2_FLEX"))).name, "RightIndex2");
    EXPECT_EQ(s.joint(s.jointOf(body.fingerDof(0, "THUMB1_FLEX"))).name, "LeftThumb1");
}

// The clip's rotations split into the DOFs exactly: composing the angles back gives each
// joint's frame as the BVH has it.
TEST(ActorBody, PosesTheClipsFramesExactly)
{
    const auto model = testActor();
    ASSERT_TRUE(model);
    const auto& body = model->body;
    const auto& clip = model->clip;
    for (const std::size_t frame : {0u, 31u, 77u, 124u}) {
        Eigen::Isometry3d root;
        Eigen::VectorXd angles;
        body.clipPose(clip, frame, root, angles);
        std::vector<Eigen::Isometry3d> ours;
        body.skeleton.forward(root, angles, ours);
        // The BVH's own forward kinematics, scaled.
        std::vector<Eigen::Isometry3d> theirs(clip.joints.size());
        for (std::size_t j = 0; j < clip.joints.size(); ++j) {
            const auto& key = clip.key(frame, j);
            Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
            local.translate(Eigen::Vector3d(key.translation[0], key.translation[1], key.translation[2]) * body.scale);
            local.rotate(Eigen::Quaterniond(key.rotation[0], key.rotation[1], key.rotation[2], key.rotation[3]));
            theirs[j] = clip.joints[j].parent < 0 ? local : theirs[at(clip.joints[j].parent)] * local;
        }
        for (std::size_t j = 0; j < clip.joints.size(); ++j) {
            const int s = body.skeleton.find(clip.joints[j].name);
            ASSERT_GE(s, 0);
            EXPECT_LT((ours[at(s)].translation() - theirs[j].translation()).norm(), 0.01)
                << clip.joints[j].name << " at frame " << frame;
        }
    }
}

TEST(ActorBody, SplitsRotationsAboutAnyOrderOfAxes)
{
    const std::vector<std::vector<Eigen::Vector3d>> orders = {
        {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()},
        {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()},
        {-Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitX()}};
    for (const auto& axes : orders) {
        const std::vector<double> angles = {0.4, -0.7, 1.1};
        Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
        for (std::size_t i = 0; i < 3; ++i)
            q = q * Eigen::Quaterniond(Eigen::AngleAxisd(angles[i], axes[i]));
        const auto split = splitRotation(q, axes);
        for (std::size_t i = 0; i < 3; ++i)
            EXPECT_NEAR(split[i], angles[i], 1e-12);
    }
}

// A mapping with a mistake, written next to a copy of the BVH.
std::string refusedMapping(const std::string& name, const std::string& from, const std::string& to)
{
    const auto folder = std::filesystem::path(testing::TempDir()) / "somod-mapping";
    std::filesystem::create_directories(folder);
    std::filesystem::copy_file(test::sourceDir() / "resources" / "actors" / "walkfwd.bvh", folder / "walkfwd.bvh",
                               std::filesystem::copy_options::overwrite_existing);
    std::string text = test::readText(mappingPath());
    const auto atText = text.find(from);
    EXPECT_NE(atText, std::string::npos) << from;
    if (atText != std::string::npos)
        text.replace(atText, from.size(), to);
    std::ofstream(folder / name, std::ios::binary) << text;
    std::vector<Diagnostic> diagnostics;
    EXPECT_FALSE(loadActorModel(folder / name, diagnostics));
    EXPECT_EQ(diagnostics.size(), 1u);
    if (diagnostics.empty())
        return "";
    auto line = diagnostics.front().toString();
    return line.substr(line.find(name));
}

TEST(ActorMapping, RefusesMistakesAtTheirLineAndColumn)
{
    EXPECT_EQ(refusedMapping("format.json", "\"somod-actor-mapping\"", "\"somod-hand-shape\""),
              "format.json:2:13: error: this is not a somod-actor-mapping file (\"format\" is \"somod-hand-shape\")");
    EXPECT_EQ(refusedMapping("version.json", "\"version\": 1", "\"version\": 2"),
              "version.json:3:14: error: version 2 of somod-actor-mapping is not known; this reader reads version 1");
    EXPECT_EQ(refusedMapping("height.json", "\"height_mm\": 1750", "\"height_mm\": 17500"),
              "height.json:7:16: error: \"height_mm\" must be from 100 to 10000 millimetres");
    EXPECT_EQ(refusedMapping("joint.json", "\"Spine1\": {", "\"Spline1\": {"),
              "joint.json:19:5: error: the BVH (walkfwd.bvh) has no joint 'Spline1'");
    EXPECT_EQ(refusedMapping("axis.json", "\"VL1_ROLL\", \"axis\": [0, 0, 1]", "\"VL1_ROLL\", \"axis\": [0, 1, 1]"),
              "axis.json:17:16: error: a DOF of BVH joint 'Spine' must turn about one of its axes ([1, 0, 0] to [0, 0, "
              "-1]) so that the motion splits into it");
    EXPECT_EQ(refusedMapping("twice.json", "\"VL1_TILT\", \"axis\": [1, 0, 0]", "\"VL1_TILT\", \"axis\": [0, 0, -1]"),
              "twice.json:17:115: error: joint 'Spine' has two DOFs about the same axis");
    EXPECT_EQ(refusedMapping("limits.json", "\"limits\": [-0.2618, 0.2618]}", "\"limits\": [0.2618, -0.2618]}"),
              "limits.json:17:66: error: \"limits\" has its lower limit above its upper one");
    EXPECT_EQ(refusedMapping("role.json", "\"vt5\": \"Spine2\"", "\"vt5\": \"Spine9\""),
              "role.json:9:43: error: role vt5 names 'Spine9', which the skeleton does not have");
    EXPECT_EQ(refusedMapping("parent.json", "\"parent\": \"Head\"", "\"parent\": \"Hat\""),
              "parent.json:88:5: error: joint 'HeadTop' hangs under 'Hat', which the skeleton does not have");
    EXPECT_EQ(refusedMapping("top.json", "\"top\": \"HeadTop\"", "\"top\": \"Hat\""),
              "top.json:8:10: error: the top of the head \"Hat\" is not a joint of the skeleton");
    EXPECT_EQ(refusedMapping("wrist.json", "\"wrist\": [\"LeftHand\"", "\"wrist\": [\"LeftPaw\""),
              "wrist.json:9:237: error: role wrist names 'LeftPaw', which the skeleton does not have (the fingers hang "
              "under it)");
    EXPECT_EQ(refusedMapping("key.json", "\"top\": \"HeadTop\",", "\"top\": \"HeadTop\", \"tail\": 1,"),
              "key.json:8:21: error: unknown key 'tail' in the mapping; expected format, version, name, description, "
              "bvh, height_mm, top, roles, hand_frame, joints, extra_joints, fingers");
    EXPECT_EQ(refusedMapping("syntax.json", "\"top\": \"HeadTop\",", "\"top\": \"HeadTop\""),
              "syntax.json:9:3: error: invalid JSON: expected ',' or '}' after an object member, found a string");
}

}  // namespace
}  // namespace somod::runtime::actor
