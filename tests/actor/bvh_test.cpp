// The BVH reader (formats/bvh.h) on the test actor's real walk and on broken copies of it:
// each broken file gives one diagnostic at its line and column.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>

#include "somod/formats/bvh.h"
#include "testpaths.h"

namespace somod {
namespace {

std::filesystem::path walkPath() { return test::sourceDir() / "resources" / "actors" / "walkfwd.bvh"; }
std::string walkText() { return test::readText(walkPath()); }

// The first `count` lines of `text`.
std::string firstLines(const std::string& text, int count)
{
    std::size_t end = 0;
    for (int i = 0; i < count && end != std::string::npos; ++i)
        end = text.find('\n', end + 1);
    return text.substr(0, end == std::string::npos ? text.size() : end + 1);
}

std::string replaced(std::string text, const std::string& from, const std::string& to)
{
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos)
        text.replace(at, from.size(), to);
    return text;
}

// The one diagnostic reading `text` gives, as FILE:LINE:COLUMN: error: MESSAGE.
std::string refused(const std::string& text)
{
    const auto result = bvh::parse(text, "walk.bvh");
    EXPECT_FALSE(result.ok());
    EXPECT_EQ(result.diagnostics.size(), 1u);
    return result.diagnostics.empty() ? "" : result.diagnostics.front().toString();
}

TEST(BvhReader, ReadsTheWalkOfTheTestActor)
{
    const auto result = bvh::read(walkPath());
    ASSERT_TRUE(result.ok()) << (result.diagnostics.empty() ? "" : result.diagnostics[0].toString());
    EXPECT_TRUE(result.diagnostics.empty());
    const auto& clip = *result.clip;
    // 25 joints (Hips to the toes' ends), no End Sites in this file.
    ASSERT_EQ(clip.joints.size(), 25u);
    const std::vector<std::string> names = {"Hips", "Spine", "Spine1", "Spine2", "Spine3", "Neck", "Head",
                                            "LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand",
                                            "RightShoulder", "RightArm", "RightForeArm", "RightHand",
                                            "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase", "LeftToe_End",
                                            "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase", "RightToe_End"};
    for (std::size_t j = 0; j < names.size(); ++j)
        EXPECT_EQ(clip.joints[j].name, names[j]) << j;
    EXPECT_EQ(clip.joints[0].parent, -1);
    EXPECT_EQ(clip.joints[static_cast<std::size_t>(clip.find("LeftForeArm"))].parent, clip.find("LeftArm"));
    EXPECT_EQ(clip.joints[static_cast<std::size_t>(clip.find("LeftUpLeg"))].parent, clip.find("Hips"));
    EXPECT_EQ(clip.joints[static_cast<std::size_t>(clip.find("Neck"))].location.line, 22u);
    EXPECT_EQ(clip.channelCount(), 6u + 24u * 3u);
    EXPECT_EQ(clip.joints[0].channels.size(), 6u);
    EXPECT_EQ(clip.joints[1].channels.front(), bvh::Channel::Zrotation);
    EXPECT_DOUBLE_EQ(clip.joints[static_cast<std::size_t>(clip.find("LeftLeg"))].offset[1], -18.4821);

    EXPECT_EQ(clip.motion.frameCount, 125u);
    EXPECT_DOUBLE_EQ(clip.motion.frameTime, 0.033333);
    EXPECT_EQ(clip.motion.keys.size(), 125u * 25u);
    // The root moves: its translation is the first frame's position channels.
    const auto& hips = clip.key(0, 0);
    EXPECT_NEAR(hips.translation[0], -0.383532, 1e-5);
    EXPECT_NEAR(hips.translation[1], 41.570301, 1e-4);
    EXPECT_NEAR(hips.translation[2], -3.076530, 1e-5);
    // A joint without position channels keeps its offset; every rotation is a unit quaternion.
    EXPECT_NEAR(clip.key(60, static_cast<std::size_t>(clip.find("LeftLeg"))).translation[1], -18.4821, 1e-4);
    for (const auto& key : clip.motion.keys) {
        const auto& q = key.rotation;
        EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-5);
    }
    // Spine's first frame: Z 1.849205, X -1.931977, Y 0.311238 degrees, composed Z then X then Y.
    const auto& spine = clip.key(0, 1).rotation;
    const double d = 3.14159265358979323846 / 180;
    const double hz = 1.849205 * d / 2, hx = -1.931977 * d / 2, hy = 0.311238 * d / 2;
    // q = qz * qx * qy
    const double w = std::cos(hz) * std::cos(hx) * std::cos(hy) - std::sin(hz) * std::sin(hx) * std::sin(hy);
    const double z = std::sin(hz) * std::cos(hx) * std::cos(hy) + std::cos(hz) * std::sin(hx) * std::sin(hy);
    EXPECT_NEAR(std::fabs(spine[0]), std::fabs(w), 1e-5);
    EXPECT_NEAR(spine[3] * (spine[0] < 0 ? -1 : 1), z * (w < 0 ? -1 : 1), 1e-5);
}

TEST(BvhReader, ReadsEndSitesAsJointsWithoutChannels)
{
    const std::string text = "HIERARCHY\nROOT a\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Zrotation Xrotation Yrotation "
                             "Xposition Yposition Zposition\n  End Site\n  {\n    OFFSET 0 2 0\n  }\n}\nMOTION\n"
                             "Frames: 2\nFrame Time: 0.1\n90 0 0 1 2 3\n0 0 0 4 5 6\n";
    const auto result = bvh::parse(text, "site.bvh");
    ASSERT_TRUE(result.ok()) << result.diagnostics[0].toString();
    ASSERT_EQ(result.clip->joints.size(), 2u);
    EXPECT_EQ(result.clip->joints[1].name, "EndSite_a");
    EXPECT_TRUE(result.clip->joints[1].endSite);
    EXPECT_EQ(result.clip->joints[1].parent, 0);
    EXPECT_DOUBLE_EQ(result.clip->key(1, 1).translation[1], 2);
    EXPECT_DOUBLE_EQ(result.clip->key(1, 0).translation[2], 6);
    // Channels are read by their kind, not their place: 90 degrees about z at frame 1.
    EXPECT_NEAR(result.clip->key(0, 0).rotation[3], std::sqrt(0.5), 1e-6);
    EXPECT_NEAR(result.clip->key(0, 0).translation[0], 1, 1e-6);
}

// Each broken walk, with the diagnostic it must give.
TEST(BvhReader, RefusesBrokenFilesAtTheirLineAndColumn)
{
    const auto walk = walkText();
    EXPECT_EQ(refused(""), "walk.bvh:1:1: error: the file is empty; a BVH file starts with HIERARCHY");
    EXPECT_EQ(refused("HIERARCHY\n"), "walk.bvh:2:1: error: the file ends; expected 'ROOT' after HIERARCHY");
    // The hierarchy cut in the middle of the left arm.
    EXPECT_EQ(refused(firstLines(walk, 40)),
              "walk.bvh:41:1: error: the file ends; expected '{' after the joint's name 'LeftForeArm'");
    EXPECT_EQ(refused(firstLines(walk, 41)),
              "walk.bvh:42:1: error: the file ends inside joint 'LeftForeArm' (a '}' is missing)");
    // A joint says four channels and lists three.
    EXPECT_EQ(refused(replaced(walk, "OFFSET 0.000000 4.462120 -0.182402\n      CHANNELS 3",
                               "OFFSET 0.000000 4.462120 -0.182402\n      CHANNELS 4")),
              "walk.bvh:14:7: error: CHANNELS in joint 'Spine1' says 4 but lists 3; expected a channel (Xposition, "
              "Yposition, Zposition, Xrotation, Yrotation, Zrotation), found 'JOINT'");
    EXPECT_EQ(refused(replaced(walk, "CHANNELS 3 Zrotation Xrotation Yrotation\n    JOINT Spine1",
                               "CHANNELS 3 Zrotation Xrotation Zrotation\n    JOINT Spine1")),
              "walk.bvh:9:36: error: channel Zrotation appears twice in joint 'Spine'");
    EXPECT_EQ(refused(replaced(walk, "CHANNELS 3 Zrotation Xrotation Yrotation\n    JOINT Spine1",
                               "CHANNELS 3 Zrotation Xrotation Wrotation\n    JOINT Spine1")),
              "walk.bvh:9:36: error: CHANNELS in joint 'Spine' says 3 but lists 2; expected a channel (Xposition, "
              "Yposition, Zposition, Xrotation, Yrotation, Zrotation), found 'Wrotation'");
    // The hierarchy has one channel more than every frame holds.
    EXPECT_EQ(refused(replaced(walk, "CHANNELS 3 Zrotation Xrotation Yrotation\n    JOINT Spine1",
                               "CHANNELS 2 Zrotation Xrotation\n    JOINT Spine1")),
              "walk.bvh:130:1: error: every frame has 78 values but the hierarchy has 77 channels");
    // A bad number in the offsets and in the motion.
    EXPECT_EQ(refused(replaced(walk, "OFFSET 0.000000 4.465170 -0.102243", "OFFSET 0.000000 4.46S170 -0.102243")),
              "walk.bvh:8:21: error: OFFSET in joint 'Spine' must be a number, found '4.46S170'");
    EXPECT_EQ(refused(replaced(walk, "0.311238 0.413434", "0.31x238 0.413434")),
              "walk.bvh:130:79: error: a motion value must be a number, found '0.31x238'");
    EXPECT_EQ(refused(replaced(walk, "Frame Time:\t0.033333", "Frame Time:\tnan")),
              "walk.bvh:129:13: error: Frame Time: must be a number, found 'nan'");
    EXPECT_EQ(refused(replaced(walk, "Frame Time:\t0.033333", "Frame Time:\t0")),
              "walk.bvh:129:13: error: Frame Time: must be above 0 and at most 3600 seconds");
    EXPECT_EQ(refused(replaced(walk, "OFFSET 0.000000 4.465170", "OFFSET 0.000000 4e300")),
              "walk.bvh:8:21: error: OFFSET in joint 'Spine' is out of range: '4e300' (at most 1e9 in size)");
    // An empty motion, a missing one, and one that stops early or runs on.
    EXPECT_EQ(refused(replaced(firstLines(walk, 129), "Frames: 125", "Frames: 0")),
              "walk.bvh:128:9: error: the motion has no frames (Frames: 0); a clip needs at least one");
    EXPECT_EQ(refused(firstLines(walk, 126)), "walk.bvh:127:1: error: the file ends after the hierarchy; expected MOTION");
    EXPECT_EQ(refused(firstLines(walk, 131)),
              "walk.bvh:132:1: error: the motion ends in frame 3 of 125, after 0 of its 78 values");
    EXPECT_EQ(refused(replaced(walk, "Frames: 125", "Frames: 124")),
              "walk.bvh:254:1: error: more motion values than Frames: 124 times 78 channels, starting with '-4.298522'");
    // One frame short of values on its line, one with a value too many.
    EXPECT_EQ(refused(replaced(walk, "\n-0.570095 41.534801 -2.967340 ", "\n-0.570095 41.534801 ")),
              "walk.bvh:131:1: error: frame 2 has 77 values; the hierarchy has 78 channels");
    EXPECT_EQ(refused(replaced(walk, "\n-0.570095 41.534801 ", "\n-0.570095 1 41.534801 ")),
              "walk.bvh:131:747: error: frame 2 has more than 78 values (the hierarchy's channels)");
    // Structure: a brace missing, an unknown word, two roots, a joint twice, a joint without a name.
    EXPECT_EQ(refused(replaced(walk, "JOINT Spine\n  {", "JOINT Spine\n")),
              "walk.bvh:8:5: error: expected '{' after the joint's name 'Spine', found 'OFFSET'");
    EXPECT_EQ(refused(replaced(walk, "JOINT Neck", "JIONT Neck")),
              "walk.bvh:22:11: error: unexpected 'JIONT' in joint 'Spine3'; expected OFFSET, CHANNELS, JOINT, End Site "
              "or '}'");
    EXPECT_EQ(refused(replaced(walk, "JOINT Neck", "JOINT Spine1")),
              "walk.bvh:22:17: error: a second joint named 'Spine1' (the first is on line 10)");
    EXPECT_EQ(refused(replaced(walk, "MOTION", "ROOT Other")),
              "walk.bvh:127:1: error: expected MOTION after the hierarchy, found 'ROOT' (Assimp reads one ROOT only)");
    EXPECT_EQ(refused(replaced(walk, "HIERARCHY", "HIERARCHIE")),
              "walk.bvh:1:1: error: a BVH file starts with HIERARCHY, found 'HIERARCHIE'");
    EXPECT_EQ(refused(replaced(walk, "OFFSET 0.000000 1.696100 0.931451",
                               "OFFSET 0.000000 1.696100 0.931451\n              OFFSET 0 0 0")),
              "walk.bvh:29:15: error: a second OFFSET in joint 'Head'");
    EXPECT_EQ(refused(replaced(walk, "Frames: 125", std::string("Frames: 1\x01") + "25")),
              "walk.bvh:128:10: error: the file holds a control character (byte 0x01); a BVH file is text");
}

// Bounds that keep a hostile file from costing memory or stack.
TEST(BvhReader, RefusesFilesBeyondItsBounds)
{
    std::string deep = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\n";
    for (int i = 1; i <= 200; ++i)
        deep += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\n";
    EXPECT_EQ(refused(deep), "walk.bvh:386:7: error: the hierarchy is nested deeper than 128 joints");
    std::string many = "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Xrotation "
                       "Yrotation Zrotation\n";
    for (int i = 0; i < 3; ++i)
        many += "JOINT b" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 6 Xposition Yposition Zposition "
                "Xrotation Yrotation Zrotation\n}\n";
    EXPECT_EQ(refused(many + "}\nMOTION\nFrames: 1000000\nFrame Time: 0.1\n"),
              "walk.bvh:23:9: error: the motion would hold more than 20000000 values");
    EXPECT_EQ(refused(many + "}\nMOTION\nFrames: 1000001\nFrame Time: 0.1\n"),
              "walk.bvh:23:9: error: Frames: must be a whole number from 1 to 1000000");
    // Position channels Assimp would drop.
    EXPECT_EQ(refused("HIERARCHY\nROOT a\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition Zposition\n}\n"
                      "MOTION\nFrames: 1\nFrame Time: 0.1\n1 2 3\n"),
              "walk.bvh:5:12: error: joint 'a' has position channels among 3; Assimp reads positions only from a "
              "joint with all six channels");
}

}  // namespace
}  // namespace somod
