// Open Inventor (.iv) geometry through Coin3D: the scene's shapes as triangles (Coin tessellates
// cubes, cylinders, face sets, ...), grouped by material, with the model matrices applied.
#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/SoPath.h>
#include <Inventor/SoPrimitiveVertex.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/nodes/SoUnits.h>
#include <Inventor/errors/SoReadError.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoShape.h>

#include <Eigen/Geometry>
#include <array>
#include <bit>
#include <deque>
#include <memory>
#include <cmath>
#include <mutex>
#include <regex>

#include "rawmesh.h"

namespace somod::geometry {
namespace {

// Coin keeps its type system and error handlers in globals.
std::mutex& coinMutex()
{
    static std::mutex mutex;
    return mutex;
}

struct ReadErrors {
    std::string first;
    std::uint32_t line = 0;
};

void onReadError(const SoError* error, void* data)
{
    auto& errors = *static_cast<ReadErrors*>(data);
    if (!errors.first.empty() || error == nullptr)
        return;
    std::string text = error->getDebugString().getString();
    // Coin says "Coin read error: MESSAGE\n  Occurred at line N in 'FILE'"; keep the message
    // and the line apart.
    static const std::regex occurred(R"(\s*Occurred at line\s+(\d+)[^\n]*)");
    std::smatch match;
    if (std::regex_search(text, match, occurred)) {
        errors.line = static_cast<std::uint32_t>(std::stoul(match[1].str()));
        text = match.prefix().str() + match.suffix().str();
    }
    static const std::regex prefix(R"(^\s*Coin read error:\s*)");
    text = std::regex_replace(text, prefix, "");
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
        text.pop_back();
    // Coin quotes ``like this''.
    for (const char* quote : {"``", "''"})
        for (auto at = text.find(quote); at != std::string::npos; at = text.find(quote))
            text.replace(at, 2, "'");
    errors.first = text;
}

// Welds the corners of Coin's triangles (each comes on its own) by exact position and normal,
// so that a surface is one mesh again; open addressing over flat arrays.
class Welder {
public:
    explicit Welder(RawMesh& mesh) : mesh_(mesh) { slots_.assign(64, empty); }

    std::uint32_t add(const Eigen::Vector3f& p, const Eigen::Vector3f& n)
    {
        if ((count_ + 1) * 2 > slots_.size())
            grow();
        const std::uint64_t hash = hashOf(p, n);
        for (std::size_t s = hash & (slots_.size() - 1);; s = (s + 1) & (slots_.size() - 1)) {
            const std::uint32_t v = slots_[s];
            if (v == empty) {
                const auto index = static_cast<std::uint32_t>(mesh_.positions.size() / 3);
                mesh_.positions.insert(mesh_.positions.end(), {p.x(), p.y(), p.z()});
                mesh_.normals.insert(mesh_.normals.end(), {n.x(), n.y(), n.z()});
                slots_[s] = index;
                ++count_;
                return index;
            }
            if (same(v, p, n))
                return v;
        }
    }

private:
    static constexpr std::uint32_t empty = UINT32_MAX;

    static std::uint64_t bits(float value) { return std::bit_cast<std::uint32_t>(value == 0.0f ? 0.0f : value); }
    static std::uint64_t hashOf(const Eigen::Vector3f& p, const Eigen::Vector3f& n)
    {
        std::uint64_t h = 0xcbf29ce484222325ull;
        for (const float value : {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()})
            h = (h ^ bits(value)) * 0x100000001b3ull;
        return h ^ (h >> 29);
    }
    bool same(std::uint32_t v, const Eigen::Vector3f& p, const Eigen::Vector3f& n) const
    {
        const float* q = mesh_.positions.data() + 3 * std::size_t{v};
        const float* m = mesh_.normals.data() + 3 * std::size_t{v};
        return q[0] == p.x() && q[1] == p.y() && q[2] == p.z() && m[0] == n.x() && m[1] == n.y() && m[2] == n.z();
    }
    void grow()
    {
        std::vector<std::uint32_t> old(slots_.size() * 2, empty);
        old.swap(slots_);
        for (const std::uint32_t v : old) {
            if (v == empty)
                continue;
            const Eigen::Vector3f p = Eigen::Map<const Eigen::Vector3f>(mesh_.positions.data() + 3 * std::size_t{v});
            const Eigen::Vector3f n = Eigen::Map<const Eigen::Vector3f>(mesh_.normals.data() + 3 * std::size_t{v});
            std::size_t s = hashOf(p, n) & (slots_.size() - 1);
            while (slots_[s] != empty)
                s = (s + 1) & (slots_.size() - 1);
            slots_[s] = v;
        }
    }

    RawMesh& mesh_;
    std::vector<std::uint32_t> slots_;
    std::size_t count_ = 0;
};

struct MaterialKey {
    std::array<float, 11> values{};
    bool operator==(const MaterialKey&) const = default;
};

struct Collector {
    std::deque<RawMesh> meshes;  // a deque, so that the welders' references stay put
    std::vector<MaterialKey> keys;
    // Each shape (and each placement of it) is a mesh of its own, so that one shape the
    // star-vertex builder refuses does not take the others with it; toGeometry merges them by
    // material afterwards.
    const SoNode* shape = nullptr;
    std::size_t firstOfShape = 0;
    std::vector<std::unique_ptr<Welder>> welders;
    SbMatrix lastModel;
    Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
    Eigen::Matrix3f normalMatrix = Eigen::Matrix3f::Identity();
    bool haveModel = false;
    float millimetresPerUnit = 1.0f;
};

std::size_t meshFor(Collector& collector, SoCallbackAction* action, int materialIndex)
{
    SbColor ambient, diffuse, specular, emission;
    float shininess = 0, transparency = 0;
    action->getMaterial(ambient, diffuse, specular, emission, shininess, transparency, materialIndex);
    MaterialKey key{{diffuse[0], diffuse[1], diffuse[2], ambient[0], ambient[1], ambient[2], specular[0], specular[1],
                     specular[2], shininess, transparency}};
    for (std::size_t i = collector.firstOfShape; i < collector.keys.size(); ++i)
        if (collector.keys[i] == key)
            return i;
    RawMesh mesh;
    mesh.material.diffuse = {diffuse[0], diffuse[1], diffuse[2]};
    mesh.material.ambient = {ambient[0], ambient[1], ambient[2]};
    mesh.material.specular = {specular[0], specular[1], specular[2]};
    mesh.material.shininess = std::clamp(shininess, 0.0f, 1.0f) * 128.0f;  // Inventor's shininess is 0..1
    mesh.material.opacity = std::clamp(1.0f - transparency, 0.0f, 1.0f);
    if (collector.shape != nullptr) {
        const SbName name = collector.shape->getName();
        mesh.name = name.getLength() > 0 ? name.getString() : collector.shape->getTypeId().getName().getString();
    }
    collector.meshes.push_back(std::move(mesh));
    collector.keys.push_back(key);
    collector.welders.push_back(std::make_unique<Welder>(collector.meshes.back()));
    return collector.keys.size() - 1;
}

void onTriangle(void* data, SoCallbackAction* action, const SoPrimitiveVertex* v1, const SoPrimitiveVertex* v2,
                const SoPrimitiveVertex* v3)
{
    auto& collector = *static_cast<Collector*>(data);
    const SbMatrix& model = action->getModelMatrix();
    const SoPath* path = action->getCurPath();
    const SoNode* shape = path != nullptr ? path->getTail() : nullptr;
    if (shape != collector.shape || !collector.haveModel || !(model == collector.lastModel)) {
        collector.shape = shape;
        collector.firstOfShape = collector.keys.size();
    }
    if (!collector.haveModel || !(model == collector.lastModel)) {
        collector.lastModel = model;
        collector.haveModel = true;
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c)
                collector.model(c, r) = model[r][c];  // Inventor's matrices are row-vector: transpose
        collector.model.topRows<3>() *= collector.millimetresPerUnit;
        collector.normalMatrix = collector.model.topLeftCorner<3, 3>().inverse().transpose();
    }
    const SoPrimitiveVertex* corners[3] = {v1, v2, v3};
    Eigen::Vector3f p[3], n[3];
    for (int i = 0; i < 3; ++i) {
        const SbVec3f& point = corners[i]->getPoint();
        const SbVec3f& normal = corners[i]->getNormal();
        p[i] = (collector.model * Eigen::Vector4f(point[0], point[1], point[2], 1.0f)).head<3>();
        n[i] = collector.normalMatrix * Eigen::Vector3f(normal[0], normal[1], normal[2]);
        const float length = n[i].norm();
        if (!(length > 0.0f) || !p[i].allFinite() || !std::isfinite(length))
            n[i] = Eigen::Vector3f::Zero();
        else
            n[i] /= length;
    }
    if (!(p[0].allFinite() && p[1].allFinite() && p[2].allFinite()))
        return;
    const Eigen::Vector3f face = (p[1] - p[0]).cross(p[2] - p[0]);
    if (!(face.squaredNorm() > 0.0f))
        return;  // degenerate: no surface, and the star-vertex builder would refuse it
    if (n[0].isZero() && n[1].isZero() && n[2].isZero())
        n[0] = n[1] = n[2] = face.normalized();
    // Face sets may list their vertices clockwise (ShapeHints); Coin's normals point out either
    // way, so the winding follows them.
    const bool flip = face.dot(n[0] + n[1] + n[2]) < 0.0f;
    const std::size_t m = meshFor(collector, action, v1->getMaterialIndex());
    auto& welder = *collector.welders[m];
    const std::uint32_t a = welder.add(p[0], n[0]);
    const std::uint32_t b = welder.add(p[1], n[1]);
    const std::uint32_t c = welder.add(p[2], n[2]);
    if (a == b || b == c || a == c)
        return;
    auto& triangles = collector.meshes[m].triangles;
    if (flip)
        triangles.insert(triangles.end(), {a, c, b});
    else
        triangles.insert(triangles.end(), {a, b, c});
}

}  // namespace

bool coinReads(std::string_view extension)
{
    return extension == ".iv" || extension == ".wrl" || extension == ".vrml";
}

RawGeometry readWithCoin(std::string_view bytes, const std::string& directory)
{
    RawGeometry out;
    out.reader = "coin";
    out.notes.push_back("units: Open Inventor, taken as millimetres, y up (as the original somod's part files)");
    if (bytes.empty()) {
        out.problem = "the file is empty";
        return out;
    }
    if (!(bytes.starts_with("#Inventor") || bytes.starts_with("#VRML"))) {
        out.problem = "not an Open Inventor file: the first line must be a header such as '#Inventor V2.1 ascii'";
        out.line = 1;
        return out;
    }
    const std::lock_guard lock(coinMutex());
    static std::once_flag initialised;
    std::call_once(initialised, [] { SoDB::init(); });

    ReadErrors errors;
    SoErrorCB* previous = SoReadError::getHandlerCallback();
    void* previousData = SoReadError::getHandlerData();
    SoReadError::setHandlerCallback(onReadError, &errors);
    SoInput input;
    if (!directory.empty())
        input.addDirectoryFirst(directory.c_str());
    input.setBuffer(bytes.data(), bytes.size());
    SoSeparator* root = nullptr;
    if (!input.isValidBuffer())
        errors.first = errors.first.empty() ? "Coin does not recognise its header" : errors.first;
    else
        root = SoDB::readAll(&input);
    SoReadError::setHandlerCallback(previous, previousData);
    if (root == nullptr) {
        out.problem = "Coin: " + (errors.first.empty() ? std::string("cannot read it") : errors.first);
        out.line = errors.line;
        return out;
    }
    root->ref();
    Collector collector;
    // A file without Units nodes is in millimetres (the original somod's part files); Coin takes
    // Units nodes relative to Inventor's default, metres, so a file with them comes out in metres.
    SoSearchAction search;
    search.setType(SoUnits::getClassTypeId());
    search.setInterest(SoSearchAction::FIRST);
    search.apply(root);
    if (search.getPath() != nullptr) {
        collector.millimetresPerUnit = 1000.0f;
        out.notes[0] = "units: Open Inventor with Units nodes, relative to metres";
    }
    {
        SoCallbackAction action;
        action.addTriangleCallback(SoShape::getClassTypeId(), onTriangle, &collector);
        action.apply(root);
    }
    root->unref();
    for (auto& mesh : collector.meshes)
        out.meshes.push_back(std::move(mesh));
    std::size_t triangles = 0;
    for (const auto& mesh : out.meshes)
        triangles += mesh.triangles.size();
    if (triangles == 0)
        out.problem = "it holds no surface (no shape with faces)";
    return out;
}

}  // namespace somod::geometry
