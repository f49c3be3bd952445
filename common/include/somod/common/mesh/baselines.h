#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "somod/common/mesh/indexedfaceset.h"
#include "somod/common/mesh/mesherror.h"

namespace somod::mesh {

// The shared-vertex baseline of thesis 3.3: positions and face indices with no adjacency, either
// "general" (a -1 after each face, 22 bytes per triangle) or "triangle" (three indices per
// triangle, 18 bytes; polygons are split into fans).
class SharedVertexMesh {
public:
    enum class Form { General, Triangles };

    SharedVertexMesh(const IndexedFaceSet& input, Form form);

    Form form() const { return form_; }
    std::size_t faceCount() const { return faceCount_; }
    const std::vector<std::int32_t>& faceIndices() const { return faces_; }
    // The bytes of its arrays as allocated.
    std::size_t memoryBytes() const;

private:
    Form form_;
    std::vector<Eigen::Vector3f> positions_;
    std::vector<std::int32_t> faces_;
    std::size_t faceCount_ = 0;
};

// The small directed-edge structure of Campagna et al. 1999, the thesis' point of comparison
// (32 bytes per triangle): triangle f owns the half-edges 3f, 3f + 1, 3f + 2, each storing its
// start vertex and its opposite; each vertex stores one outgoing half-edge. Closed triangle
// meshes only. It speaks the operators of Travel, with the same orientation as the star-vertex.
class DirectedEdgeMesh {
public:
    using Dart = std::uint32_t;

    static BuildResult<DirectedEdgeMesh> build(const IndexedFaceSet& input);

    std::uint32_t vertexCount() const { return static_cast<std::uint32_t>(positions_.size()); }
    std::size_t travelCount() const { return vertices_.size(); }
    std::uint32_t faceCount() const { return static_cast<std::uint32_t>(vertices_.size() / 3); }
    const Eigen::Vector3f& position(std::uint32_t v) const { return positions_[v]; }
    std::size_t memoryBytes() const;
    // O(degree): the structure stores no degree.
    std::uint32_t degree(std::uint32_t v) const;

    Dart dartAt(std::uint32_t v) const { return outgoing_[v]; }
    std::uint32_t vertexOf(Dart h) const { return vertices_[h]; }
    std::uint32_t target(Dart h) const { return vertices_[nxt(h)]; }
    Dart nxt(Dart h) const { return h % 3 == 2 ? h - 2 : h + 1; }
    Dart nxtInv(Dart h) const { return h % 3 == 0 ? h + 2 : h - 1; }
    Dart sym(Dart h) const { return opposite_[h]; }
    // Counterclockwise around the start vertex: the opposite of the face's previous half-edge.
    Dart rot(Dart h) const { return opposite_[nxtInv(h)]; }
    Dart rotInv(Dart h) const { return nxt(opposite_[h]); }
    bool onBoundary(Dart) const { return false; }

private:
    std::vector<Eigen::Vector3f> positions_;
    std::vector<std::uint32_t> outgoing_;  // one half-edge leaving each vertex
    std::vector<std::uint32_t> vertices_;  // the start vertex of each half-edge: the triangles' indices
    std::vector<std::uint32_t> opposite_;  // the half-edge running the other way along the same edge
};

}  // namespace somod::mesh
