// From the readers' triangles to render buffers through the star-vertex mesh of thesis chapter 3.
#include <algorithm>
#include <string>

#include "rawmesh.h"
#include "somod/common/mesh/starvertex.h"

namespace somod::geometry {
namespace {

mesh::IndexedFaceSet faceSetOf(const RawMesh& raw)
{
    mesh::IndexedFaceSet faces;
    const std::size_t vertices = raw.positions.size() / 3;
    faces.reserve(vertices, raw.triangles.size() / 3, raw.triangles.size());
    for (std::size_t v = 0; v < vertices; ++v)
        faces.addVertex({raw.positions[3 * v], raw.positions[3 * v + 1], raw.positions[3 * v + 2]});
    for (std::size_t t = 0; t + 2 < raw.triangles.size(); t += 3)
        faces.addFace({raw.triangles[t], raw.triangles[t + 1], raw.triangles[t + 2]});
    return faces;
}

// The file's triangles as they are: what a renderer draws when there is no adjacency.
mesh::RenderBuffers sharedVertexBuffers(RawMesh& raw)
{
    mesh::RenderBuffers buffers;
    buffers.positions = std::move(raw.positions);
    buffers.triangles = std::move(raw.triangles);
    buffers.polygonIndices = buffers.triangles;
    buffers.polygonStarts.resize(buffers.triangles.size() / 3 + 1);
    for (std::size_t f = 0; f < buffers.polygonStarts.size(); ++f)
        buffers.polygonStarts[f] = static_cast<std::uint32_t>(3 * f);
    return buffers;
}

std::string meshLabel(const RawMesh& raw, std::size_t index)
{
    return raw.name.empty() ? "mesh " + std::to_string(index) : "mesh " + std::to_string(index) + " ('" + raw.name + "')";
}

// Area-weighted face normals summed at the vertices, for files that give none.
std::vector<float> computedNormals(const RawMesh& raw)
{
    std::vector<float> normals(raw.positions.size(), 0.0f);
    const auto at = [&](std::uint32_t v) {
        return Eigen::Vector3f(raw.positions[3 * v], raw.positions[3 * v + 1], raw.positions[3 * v + 2]);
    };
    for (std::size_t t = 0; t + 2 < raw.triangles.size(); t += 3) {
        const auto a = raw.triangles[t], b = raw.triangles[t + 1], c = raw.triangles[t + 2];
        const Eigen::Vector3f n = (at(b) - at(a)).cross(at(c) - at(a));
        for (const auto v : {a, b, c})
            for (std::size_t axis = 0; axis < 3; ++axis)
                normals[3 * v + axis] += n[static_cast<Eigen::Index>(axis)];
    }
    for (std::size_t v = 0; v + 2 < normals.size(); v += 3) {
        Eigen::Map<Eigen::Vector3f> n(normals.data() + v);
        const float length = n.norm();
        if (length > 0.0f)
            n /= length;
        else
            n = Eigen::Vector3f::UnitY();
    }
    return normals;
}

bool sameMaterial(const GeometryMaterial& a, const GeometryMaterial& b)
{
    return a.diffuse == b.diffuse && a.ambient == b.ambient && a.specular == b.specular && a.shininess == b.shininess &&
           a.opacity == b.opacity && a.name == b.name;
}

// Appends `piece` to `into` (same material): one draw call per material, however many shapes.
void append(GeometryMesh& into, GeometryMesh&& piece)
{
    const auto offset = static_cast<std::uint32_t>(into.vertexCount());
    const auto polygonOffset = static_cast<std::uint32_t>(into.buffers.polygonIndices.size());
    auto& to = into.buffers;
    auto& from = piece.buffers;
    to.positions.insert(to.positions.end(), from.positions.begin(), from.positions.end());
    into.normals.insert(into.normals.end(), piece.normals.begin(), piece.normals.end());
    to.triangles.reserve(to.triangles.size() + from.triangles.size());
    for (const auto v : from.triangles)
        to.triangles.push_back(v + offset);
    to.polygonIndices.reserve(to.polygonIndices.size() + from.polygonIndices.size());
    for (const auto v : from.polygonIndices)
        to.polygonIndices.push_back(v + offset);
    for (std::size_t f = 1; f < from.polygonStarts.size(); ++f)
        to.polygonStarts.push_back(from.polygonStarts[f] + polygonOffset);
    into.starVertex = into.starVertex && piece.starVertex;
}

}  // namespace

Geometry toGeometry(RawGeometry raw)
{
    Geometry geometry;
    geometry.reader = raw.reader;
    geometry.notes = std::move(raw.notes);
    geometry.meshes.reserve(raw.meshes.size());
    for (std::size_t index = 0; index < raw.meshes.size(); ++index) {
        auto& source = raw.meshes[index];
        if (source.triangles.empty())
            continue;
        if (source.normals.size() != source.positions.size())
            source.normals = computedNormals(source);
        GeometryMesh out;
        out.material = std::move(source.material);
        out.name = source.name;
        auto built = mesh::GeneralStarMesh::build(faceSetOf(source));
        if (built.ok()) {
            // renderBuffers keeps the vertex order, so the file's normals still line up.
            out.buffers = mesh::renderBuffers(*built.mesh);
            out.normals = std::move(source.normals);
        } else {
            out.starVertex = false;
            geometry.notes.push_back(meshLabel(source, index) +
                                     " is drawn from its shared-vertex triangles: it is not an oriented manifold (" +
                                     built.errors.front().message +
                                     (built.errorCount > 1 ? ", and " + std::to_string(built.errorCount - 1) + " more problems" : "") +
                                     ")");
            out.normals = std::move(source.normals);
            out.buffers = sharedVertexBuffers(source);
        }
        const auto& p = out.buffers.positions;
        for (std::size_t v = 0; v + 2 < p.size(); v += 3)
            geometry.bounds.extend(Eigen::Vector3f(p[v], p[v + 1], p[v + 2]));
        const auto same = std::find_if(geometry.meshes.begin(), geometry.meshes.end(),
                                       [&](const GeometryMesh& mesh) { return sameMaterial(mesh.material, out.material); });
        if (same != geometry.meshes.end())
            append(*same, std::move(out));
        else
            geometry.meshes.push_back(std::move(out));
    }
    return geometry;
}

}  // namespace somod::geometry
