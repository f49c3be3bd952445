// The BVH reader (formats/bvh.h) on any bytes: it never crashes, and what it accepts is
// consistent (every joint's parent comes before it, one key per joint and frame, unit
// quaternions).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "somod/formats/bvh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    const auto result = somod::bvh::parse(bytes, "fuzz.bvh");
    if (result.ok() && somod::hasErrors(result.diagnostics))
        std::abort();  // an accepted file has no error
    if (!result.ok()) {
        if (result.diagnostics.empty())
            std::abort();  // a refused file says why
        return 0;
    }
    const auto& clip = *result.clip;
    if (clip.joints.empty() || clip.motion.frameCount == 0 ||
        clip.motion.keys.size() != clip.motion.frameCount * clip.joints.size())
        std::abort();
    for (std::size_t j = 0; j < clip.joints.size(); ++j)
        if (clip.joints[j].parent >= static_cast<std::int32_t>(j) || (j > 0 && clip.joints[j].parent < 0))
            std::abort();
    for (const auto& key : clip.motion.keys) {
        const auto& q = key.rotation;
        if (!(std::fabs(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] - 1) < 1e-3))
            std::abort();
    }
    return 0;
}
