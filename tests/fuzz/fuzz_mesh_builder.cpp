// Any face list either becomes a star-vertex mesh whose operators keep the identities of thesis
// 3.4, or is refused with a message; never a crash, a hang, or a mesh that loses a face.
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "somod/common/mesh/baselines.h"
#include "somod/common/mesh/renderbuffers.h"
#include "somod/common/mesh/starvertex.h"

namespace {

using namespace somod::mesh;

// Byte 0 is the vertex count (up to 255); then faces of vertex indices, 0xFF ends a face.
IndexedFaceSet decode(const std::uint8_t* data, std::size_t size)
{
    IndexedFaceSet input;
    if (size == 0)
        return input;
    for (unsigned v = 0; v < data[0]; ++v)
        input.addVertex(Eigen::Vector3f(float(v), float(v % 7), float(v % 3)));
    std::vector<std::uint32_t> face;
    for (std::size_t i = 1; i < size; ++i) {
        if (data[i] == 0xFF) {
            input.addFace(face);
            face.clear();
        } else {
            face.push_back(data[i]);
        }
    }
    if (!face.empty())
        input.addFace(face);
    return input;
}

void require(bool condition)
{
    if (!condition)
        std::abort();
}

template <StarLayout L>
void check(const IndexedFaceSet& input)
{
    auto result = StarVertexMesh<L>::build(input);
    if (!result.ok()) {
        require(!result.errors.empty() && !result.errors.front().message.empty());
        return;
    }
    auto& mesh = *result.mesh;
    for (std::uint32_t v = 0; v < mesh.vertexCount(); ++v)
        for (std::uint32_t r = 0; r < mesh.degree(v); ++r) {
            const StarDart d{v, r};
            require(mesh.sym(mesh.sym(d)) == d);
            require(mesh.rotInv(mesh.rot(d)) == d);
            require(mesh.target(d) == mesh.vertexOf(mesh.nxt(d)));
        }
    const auto buffers = renderBuffers(mesh);
    if constexpr (L == StarLayout::General) {
        // Every face comes out once: the polygons have as many corners as the input's faces.
        require(buffers.polygonCount() == input.faceCount());
        require(buffers.polygonIndices.size() == input.indexCount());
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size > 4096)
        return 0;
    const auto input = decode(data, size);
    check<StarLayout::General>(input);
    check<StarLayout::Uniform>(input);
    check<StarLayout::Compact>(input);
    check<StarLayout::Minimal>(input);
    auto edges = DirectedEdgeMesh::build(input);
    if (!edges.ok())
        require(!edges.errors.empty());
    return 0;
}
