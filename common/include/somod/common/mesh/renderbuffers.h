#pragma once

#include <cstdint>
#include <vector>

#include "somod/common/mesh/faces.h"

namespace somod::mesh {

// What a renderer takes from a mesh: the positions, the faces as triangles (each polygon as a fan
// from its first vertex, so polygons must be convex, as for OpenGL), and the polygons themselves.
struct RenderBuffers {
    std::vector<float> positions;               // x, y, z per vertex, in the mesh's vertex order
    std::vector<std::uint32_t> triangles;       // three vertex indices per triangle
    std::vector<std::uint32_t> polygonIndices;  // every face's vertices, counterclockwise
    std::vector<std::uint32_t> polygonStarts{0};  // face f is polygonIndices[starts[f] .. starts[f + 1]]

    std::size_t polygonCount() const { return polygonStarts.size() - 1; }
};

// The faces found by the render procedure of thesis 3.4 (FaceWalk), in its order.
template <typename Mesh>
RenderBuffers renderBuffers(Mesh& mesh)
{
    RenderBuffers buffers;
    buffers.positions.reserve(std::size_t{mesh.vertexCount()} * 3);
    for (std::uint32_t v = 0; v < mesh.vertexCount(); ++v)
        for (int axis = 0; axis < 3; ++axis)
            buffers.positions.push_back(mesh.position(v)[axis]);
    buffers.polygonIndices.reserve(mesh.travelCount());
    buffers.triangles.reserve(mesh.travelCount() * 3);
    for (auto face : faces(mesh)) {
        const auto first = static_cast<std::uint32_t>(buffers.polygonIndices.size());
        auto t = face;
        do {
            buffers.polygonIndices.push_back(t.vertex());
            t = t.nxt();
        } while (!(t == face));
        const auto end = static_cast<std::uint32_t>(buffers.polygonIndices.size());
        for (auto i = first + 1; i + 1 < end; ++i)
            buffers.triangles.insert(buffers.triangles.end(), {buffers.polygonIndices[first],
                                                               buffers.polygonIndices[i],
                                                               buffers.polygonIndices[i + 1]});
        buffers.polygonStarts.push_back(end);
    }
    buffers.triangles.shrink_to_fit();
    return buffers;
}

}  // namespace somod::mesh
