#include "openmeshpeer.h"

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include "floors.h"

namespace somod::bench {

using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<>;

struct OpenMeshPeer::Impl {
    PolyMesh mesh;
};

OpenMeshPeer::OpenMeshPeer(const mesh::IndexedFaceSet& input)
{
    const auto before = heapBytesInUse();
    impl_ = std::make_unique<Impl>();
    auto& mesh = impl_->mesh;
    // Every benchmark mesh is closed: each edge is in two faces.
    mesh.reserve(input.vertexCount(), input.indexCount() / 2, input.faceCount());
    for (const auto& p : input.positions())
        mesh.add_vertex(PolyMesh::Point(p.x(), p.y(), p.z()));
    std::vector<PolyMesh::VertexHandle> face;
    for (std::size_t f = 0; f < input.faceCount(); ++f) {
        face.clear();
        for (const auto v : input.face(f))
            face.emplace_back(static_cast<int>(v));
        mesh.add_face(face);
    }
    face = {};
    heapBytes_ = heapBytesInUse() - before;
}

OpenMeshPeer::~OpenMeshPeer() = default;

void OpenMeshPeer::smooth(std::vector<Eigen::Vector3f>& out) const
{
    const auto& mesh = impl_->mesh;
    for (const auto vh : mesh.vertices()) {
        PolyMesh::Point sum(0, 0, 0);
        int count = 0;
        for (const auto neighbor : mesh.vv_range(vh)) {
            sum += mesh.point(neighbor);
            ++count;
        }
        if (count > 0)
            sum /= static_cast<float>(count);
        else
            sum = mesh.point(vh);
        out[static_cast<std::size_t>(vh.idx())] = Eigen::Vector3f(sum[0], sum[1], sum[2]);
    }
}

std::uint32_t OpenMeshPeer::rotChain(std::uint32_t vertex, std::size_t steps) const
{
    const auto& mesh = impl_->mesh;
    auto h = mesh.halfedge_handle(PolyMesh::VertexHandle(static_cast<int>(vertex)));
    for (std::size_t i = 0; i < steps; ++i)
        h = mesh.ccw_rotated_halfedge_handle(h);
    return static_cast<std::uint32_t>(h.idx());
}

std::uint32_t OpenMeshPeer::nxtChain(std::uint32_t vertex, std::size_t steps) const
{
    const auto& mesh = impl_->mesh;
    auto h = mesh.halfedge_handle(PolyMesh::VertexHandle(static_cast<int>(vertex)));
    for (std::size_t i = 0; i < steps; ++i)
        h = mesh.next_halfedge_handle(h);
    return static_cast<std::uint32_t>(h.idx());
}

std::uint32_t OpenMeshPeer::symChain(std::uint32_t vertex, std::size_t steps) const
{
    const auto& mesh = impl_->mesh;
    auto h = mesh.halfedge_handle(PolyMesh::VertexHandle(static_cast<int>(vertex)));
    for (std::size_t i = 0; i < steps; ++i)
        h = mesh.opposite_halfedge_handle(h);
    return static_cast<std::uint32_t>(h.idx());
}

std::uint32_t OpenMeshPeer::walk(std::uint32_t vertex, const std::vector<std::uint8_t>& turns) const
{
    const auto& mesh = impl_->mesh;
    auto h = mesh.halfedge_handle(PolyMesh::VertexHandle(static_cast<int>(vertex)));
    for (const auto count : turns) {
        h = mesh.opposite_halfedge_handle(h);
        for (std::uint8_t i = 0; i < count; ++i)
            h = mesh.ccw_rotated_halfedge_handle(h);
    }
    return static_cast<std::uint32_t>(h.idx());
}

}  // namespace somod::bench
