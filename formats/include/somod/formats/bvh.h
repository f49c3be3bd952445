#pragma once

// Motion capture in BVH (Biovision hierarchy), read through Assimp's BVH importer: the joint
// hierarchy and the motion as plain data, no Assimp type in sight. The text is checked first
// (structure, channel counts, numbers, frame count), so that every mistake is reported at its
// line and column and Assimp only ever sees a well-formed file (docs/actor.md).

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "somod/common/diagnostic.h"

namespace somod::bvh {

enum class Channel : std::uint8_t { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

std::string_view channelName(Channel channel);

// One joint of the hierarchy, parents before children. An "End Site" is a joint without
// channels named after its parent ("EndSite_LeftHand"), as Assimp names it.
struct Joint {
    std::string name;
    std::int32_t parent = -1;                 // -1 for the root
    std::array<double, 3> offset{0, 0, 0};    // from the parent, in the file's units
    std::vector<Channel> channels;            // in the order the file lists them
    bool endSite = false;
    SourceLocation location;                  // where the joint's name is
};

// A joint's transform at one frame as Assimp's node animation keys give it: the rotation as a
// unit quaternion (w, x, y, z) composed from the rotation channels in the file's order, and
// the translation (the position channels where the joint has them, else its offset).
struct Key {
    std::array<double, 4> rotation{1, 0, 0, 0};
    std::array<double, 3> translation{0, 0, 0};
};

struct Motion {
    double frameTime = 0;        // seconds, as the file writes it
    std::size_t frameCount = 0;  // at least 1
    std::vector<Key> keys;       // frame by frame, each frame joint by joint

    const Key& key(std::size_t frame, std::size_t joint, std::size_t jointCount) const
    {
        return keys[frame * jointCount + joint];
    }
};

struct Clip {
    std::vector<Joint> joints;
    Motion motion;

    std::size_t channelCount() const;
    // The joint's index, or -1.
    std::int32_t find(std::string_view name) const;
    const Key& key(std::size_t frame, std::size_t joint) const { return motion.key(frame, joint, joints.size()); }
};

struct ReadResult {
    std::optional<Clip> clip;
    std::vector<Diagnostic> diagnostics;
    bool ok() const { return clip.has_value(); }
};

// What the checker accepts (bounds that keep bad input from costing memory or stack).
inline constexpr std::size_t maxJoints = 1024;
inline constexpr std::size_t maxDepth = 128;
inline constexpr std::size_t maxFrames = 1'000'000;
inline constexpr std::size_t maxValues = 20'000'000;  // frames times channels

// Reads BVH text; `fileName` is used in diagnostics only. Never throws on bad input.
ReadResult parse(std::string_view bytes, const std::string& fileName);
// Reads a BVH file.
ReadResult read(const std::filesystem::path& path);

}  // namespace somod::bvh
