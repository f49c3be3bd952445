#include "somod/formats/bvh.h"

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <cmath>
#include <cstdlib>

#include "bvhcheck.h"
#include "somod/formats/fileio.h"

namespace somod::bvh {
namespace {

// Assimp keeps its values as ai_real (float in the Debian build).
double widen(ai_real value)
{
    return static_cast<double>(value);
}

// Assimp names the text it reads from memory after a file of its own; its messages start
// "NAME.bvh:LINE - ". The line goes into the diagnostic, the rest is the message.
Diagnostic fromAssimp(const std::string& fileName, std::string message)
{
    Diagnostic d;
    d.file = fileName;
    const auto dash = message.find(" - ");
    const auto colon = message.rfind(':', dash);
    if (dash != std::string::npos && colon != std::string::npos && colon < dash) {
        const auto line = std::strtoul(message.c_str() + colon + 1, nullptr, 10);
        if (line > 0 && line < 0xFFFFFFFFul)
            d.location = {static_cast<std::uint32_t>(line), 1};
        message = message.substr(dash + 3);
    }
    d.message = "Assimp's BVH importer: " + message;
    return d;
}

const aiNode* findNode(const aiNode* node, std::string_view name, std::size_t depth = 0)
{
    if (!node || depth > maxDepth + 2)
        return nullptr;
    if (std::string_view(node->mName.C_Str()) == name)
        return node;
    for (unsigned i = 0; i < node->mNumChildren; ++i)
        if (const auto* found = findNode(node->mChildren[i], name, depth + 1))
            return found;
    return nullptr;
}

}  // namespace

std::string_view channelName(Channel channel)
{
    switch (channel) {
    case Channel::Xposition: return "Xposition";
    case Channel::Yposition: return "Yposition";
    case Channel::Zposition: return "Zposition";
    case Channel::Xrotation: return "Xrotation";
    case Channel::Yrotation: return "Yrotation";
    case Channel::Zrotation: return "Zrotation";
    }
    return "?";
}

std::size_t Clip::channelCount() const
{
    std::size_t count = 0;
    for (const auto& joint : joints)
        count += joint.channels.size();
    return count;
}

std::int32_t Clip::find(std::string_view name) const
{
    for (std::size_t j = 0; j < joints.size(); ++j)
        if (joints[j].name == name)
            return static_cast<std::int32_t>(j);
    return -1;
}

ReadResult parse(std::string_view bytes, const std::string& fileName)
{
    ReadResult result;
    DiagnosticSink sink(fileName);
    detail::Checked checked;
    if (!detail::check(bytes, sink, checked)) {
        result.diagnostics = sink.take();
        return result;
    }

    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), 0, "bvh");
    if (!scene || !scene->mRootNode) {
        result.diagnostics.push_back(fromAssimp(fileName, importer.GetErrorString()));
        return result;
    }
    const aiAnimation* animation = scene->mNumAnimations > 0 ? scene->mAnimations[0] : nullptr;
    const auto fail = [&](std::string message) {
        result.diagnostics.push_back({Severity::Error, fileName, {1, 1}, "Assimp's BVH importer: " + message});
        return result;
    };
    if (!animation)
        return fail("it gave no animation");

    Clip clip;
    clip.joints = std::move(checked.joints);
    clip.motion.frameTime = checked.frameTime;
    clip.motion.frameCount = checked.frameCount;
    const auto jointCount = clip.joints.size();
    clip.motion.keys.resize(checked.frameCount * jointCount);
    for (std::size_t j = 0; j < jointCount; ++j) {
        const auto& joint = clip.joints[j];
        const aiNode* node = findNode(scene->mRootNode, joint.name);
        if (!node)
            return fail("it has no node for joint '" + joint.name + "'");
        const aiNodeAnim* channel = nullptr;
        for (unsigned c = 0; c < animation->mNumChannels; ++c)
            if (std::string_view(animation->mChannels[c]->mNodeName.C_Str()) == joint.name)
                channel = animation->mChannels[c];
        // Joints Assimp does not animate (End Sites) keep their rest transform.
        const auto& t = node->mTransformation;
        const Key rest{{1, 0, 0, 0}, {widen(t.a4), widen(t.b4), widen(t.c4)}};
        const auto rotations = channel ? channel->mNumRotationKeys : 0u;
        const auto positions = channel ? channel->mNumPositionKeys : 0u;
        for (const auto count : {rotations, positions})
            if (count != 0 && count != 1 && count != checked.frameCount)
                return fail("joint '" + joint.name + "' has " + std::to_string(count) + " keys for " +
                            std::to_string(checked.frameCount) + " frames");
        for (std::size_t f = 0; f < checked.frameCount; ++f) {
            Key key = rest;
            if (rotations > 0) {
                const auto& q = channel->mRotationKeys[rotations == 1 ? 0 : f].mValue;
                key.rotation = {widen(q.w), widen(q.x), widen(q.y), widen(q.z)};
            }
            if (positions > 0) {
                const auto& p = channel->mPositionKeys[positions == 1 ? 0 : f].mValue;
                key.translation = {widen(p.x), widen(p.y), widen(p.z)};
            }
            for (const double v : key.rotation)
                if (!std::isfinite(v))
                    return fail("joint '" + joint.name + "' has a rotation that is not finite at frame " +
                                std::to_string(f + 1));
            clip.motion.keys[f * jointCount + j] = key;
        }
    }
    result.clip = std::move(clip);
    return result;
}

ReadResult read(const std::filesystem::path& path)
{
    std::string bytes, error;
    if (!readFile(path, bytes, error)) {
        ReadResult result;
        result.diagnostics.push_back({Severity::Error, path.string(), {}, error});
        return result;
    }
    return parse(bytes, path.string());
}

}  // namespace somod::bvh
