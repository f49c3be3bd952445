#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <vector>

namespace somod::mesh {

// A mesh as files and renderers hold it (the shared-vertex form of thesis 3.3): positions and,
// for each face, its vertex indices counterclockwise. The input of every mesh builder.
class IndexedFaceSet {
public:
    std::uint32_t addVertex(const Eigen::Vector3f& position);
    void addFace(std::span<const std::uint32_t> vertices);
    void addFace(std::initializer_list<std::uint32_t> vertices) { addFace(std::span(vertices.begin(), vertices.size())); }
    void reserve(std::size_t vertices, std::size_t faces, std::size_t indices);

    std::size_t vertexCount() const { return positions_.size(); }
    std::size_t faceCount() const { return faceStarts_.size() - 1; }
    std::size_t indexCount() const { return indices_.size(); }
    std::span<const std::uint32_t> face(std::size_t f) const
    {
        return {indices_.data() + faceStarts_[f], faceStarts_[f + 1] - faceStarts_[f]};
    }

    const std::vector<Eigen::Vector3f>& positions() const { return positions_; }
    std::vector<Eigen::Vector3f>& positions() { return positions_; }
    // Every face's indices one after the other; face f starts at faceStarts()[f].
    const std::vector<std::uint32_t>& indices() const { return indices_; }
    // One entry per face and a last one, indexCount(), so that face f ends where f + 1 starts.
    const std::vector<std::uint32_t>& faceStarts() const { return faceStarts_; }

private:
    std::vector<Eigen::Vector3f> positions_;
    std::vector<std::uint32_t> indices_;
    std::vector<std::uint32_t> faceStarts_{0};
};

}  // namespace somod::mesh
