#include "somod/common/mesh/indexedfaceset.h"

namespace somod::mesh {

std::uint32_t IndexedFaceSet::addVertex(const Eigen::Vector3f& position)
{
    positions_.push_back(position);
    return static_cast<std::uint32_t>(positions_.size() - 1);
}

void IndexedFaceSet::addFace(std::span<const std::uint32_t> vertices)
{
    indices_.insert(indices_.end(), vertices.begin(), vertices.end());
    faceStarts_.push_back(static_cast<std::uint32_t>(indices_.size()));
}

void IndexedFaceSet::reserve(std::size_t vertices, std::size_t faces, std::size_t indices)
{
    positions_.reserve(vertices);
    faceStarts_.reserve(faces + 1);
    indices_.reserve(indices);
}

}  // namespace somod::mesh
