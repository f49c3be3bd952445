#pragma once

// The peer of bench_starvertex: OpenMesh 9.0 (Debian's libopenmesh-dev), a half-edge PolyMesh
// built from the same faces. Its headers stay in openmeshpeer.cpp.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "somod/common/mesh/indexedfaceset.h"

namespace somod::bench {

class OpenMeshPeer {
public:
    static const char* name() { return "OpenMesh 9.0"; }

    // Builds the mesh as an OpenMesh user would: reserve, add the vertices, add the faces.
    explicit OpenMeshPeer(const mesh::IndexedFaceSet& input);
    ~OpenMeshPeer();
    OpenMeshPeer(const OpenMeshPeer&) = delete;
    OpenMeshPeer& operator=(const OpenMeshPeer&) = delete;

    // The heap bytes that building it added (measured around the construction).
    std::size_t heapBytes() const { return heapBytes_; }

    // One Laplacian smoothing step: each vertex moves to the mean of its neighbors (vv_range).
    void smooth(std::vector<Eigen::Vector3f>& out) const;
    // Dependent chains of `steps` operations from the outgoing half-edge of `vertex`; each returns
    // the index where it ended. rot = ccw_rotated_halfedge_handle, nxt = next_halfedge_handle,
    // sym = opposite_halfedge_handle.
    std::uint32_t rotChain(std::uint32_t vertex, std::size_t steps) const;
    std::uint32_t nxtChain(std::uint32_t vertex, std::size_t steps) const;
    std::uint32_t symChain(std::uint32_t vertex, std::size_t steps) const;
    // A random walk: sym, then turns[i] rots, for each i; returns where it ended.
    std::uint32_t walk(std::uint32_t vertex, const std::vector<std::uint8_t>& turns) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::size_t heapBytes_ = 0;
};

}  // namespace somod::bench
