#include "somod/common/mesh/baselines.h"

#include "meshdiagnostics.h"
#include "somod/common/mesh/startopology.h"

namespace somod::mesh {

SharedVertexMesh::SharedVertexMesh(const IndexedFaceSet& input, Form form)
    : form_(form), positions_(input.positions())
{
    std::size_t size = 0;
    for (std::size_t f = 0; f < input.faceCount(); ++f)
        size += form == Form::General ? input.face(f).size() + 1 : 3 * (input.face(f).size() - 2);
    faces_.reserve(size);
    for (std::size_t f = 0; f < input.faceCount(); ++f) {
        const auto face = input.face(f);
        if (form == Form::General) {
            for (const auto v : face)
                faces_.push_back(static_cast<std::int32_t>(v));
            faces_.push_back(-1);
            ++faceCount_;
        } else {
            for (std::size_t i = 1; i + 1 < face.size(); ++i) {
                for (const auto v : {face[0], face[i], face[i + 1]})
                    faces_.push_back(static_cast<std::int32_t>(v));
                ++faceCount_;
            }
        }
    }
}

std::size_t SharedVertexMesh::memoryBytes() const
{
    return positions_.capacity() * sizeof(Eigen::Vector3f) + faces_.capacity() * sizeof(std::int32_t);
}

BuildResult<DirectedEdgeMesh> DirectedEdgeMesh::build(const IndexedFaceSet& input)
{
    BuildResult<DirectedEdgeMesh> result;
    // The star-vertex builder knows every way a mesh can fail to be a manifold; ask it first.
    auto topology = buildStarTopology(input);
    if (!topology.ok()) {
        result.errors = std::move(topology.errors);
        result.errorCount = topology.errorCount;
        return result;
    }
    ErrorList errors(result);
    for (std::uint32_t f = 0; f < input.faceCount(); ++f)
        if (input.face(f).size() != 3)
            errors.add(notATriangle(f, input.face(f).size()));
    for (const auto& hole : topology.mesh->holes) {
        const auto slot = topology.mesh->offsets[hole.vertex] + hole.rank;
        errors.add(openEdge(input, hole.vertex, topology.mesh->targets[slot]));
    }
    for (std::uint32_t v = 0; v < topology.mesh->vertexCount(); ++v)
        if (topology.mesh->degree(v) == 0)
            errors.add(isolatedVertex(v));
    if (errors.any())
        return result;

    DirectedEdgeMesh mesh;
    const auto n = static_cast<std::uint32_t>(input.vertexCount());
    mesh.positions_ = input.positions();
    mesh.vertices_ = input.indices();
    mesh.outgoing_.assign(n, 0);
    mesh.opposite_.assign(input.indexCount(), 0);
    // Half-edges grouped by start vertex, so that the opposite of a -> b is found among b's.
    const auto& offsets = topology.mesh->offsets;
    std::vector<std::uint32_t> byStart(input.indexCount());
    std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::uint32_t h = 0; h < mesh.vertices_.size(); ++h) {
        byStart[fill[mesh.vertices_[h]]++] = h;
        mesh.outgoing_[mesh.vertices_[h]] = h;
    }
    for (std::uint32_t h = 0; h < mesh.vertices_.size(); ++h) {
        const auto a = mesh.vertices_[h];
        const auto b = mesh.target(h);
        for (auto i = offsets[b]; i < offsets[b + 1]; ++i)
            if (mesh.target(byStart[i]) == a) {
                mesh.opposite_[h] = byStart[i];
                break;
            }
    }
    result.mesh = std::move(mesh);
    return result;
}

std::uint32_t DirectedEdgeMesh::degree(std::uint32_t v) const
{
    std::uint32_t d = 0;
    auto h = outgoing_[v];
    do {
        ++d;
        h = rot(h);
    } while (h != outgoing_[v]);
    return d;
}

std::size_t DirectedEdgeMesh::memoryBytes() const
{
    return positions_.capacity() * sizeof(Eigen::Vector3f) +
           (outgoing_.capacity() + vertices_.capacity() + opposite_.capacity()) * sizeof(std::uint32_t);
}

}  // namespace somod::mesh
