#pragma once

// The builders' problems in plain words, and the list that keeps the first of them.
#include <cstdint>
#include <string>
#include <vector>

#include "somod/common/mesh/indexedfaceset.h"
#include "somod/common/mesh/mesherror.h"

namespace somod::mesh {

// Keeps the first BuildResult::maxErrors problems and counts the rest, whose messages (which
// may need a scan of the faces) are not worth building.
class ErrorList {
public:
    template <typename Mesh>
    explicit ErrorList(BuildResult<Mesh>& result)
        : errors_(result.errors), count_(result.errorCount), limit_(BuildResult<Mesh>::maxErrors)
    {
    }
    void add(MeshError error)
    {
        if (errors_.size() < limit_)
            errors_.push_back(std::move(error));
        ++count_;
    }
    void count() { ++count_; }
    bool wantsDetails() const { return errors_.size() < limit_; }
    bool any() const { return count_ > 0; }

private:
    std::vector<MeshError>& errors_;
    std::size_t& count_;
    std::size_t limit_;
};

// "3", "3 and 5", "3, 5 and 8".
std::string listNumbers(const std::vector<std::uint32_t>& numbers);

// The faces that hold edge a -> b, in either direction unless `directed`.
std::vector<std::uint32_t> facesAlongEdge(const IndexedFaceSet& input, std::uint32_t a, std::uint32_t b, bool directed);

MeshError tooLarge(std::size_t vertices, std::size_t corners);
MeshError indexOutOfRange(std::uint32_t face, std::uint32_t vertex, std::size_t vertexCount);
MeshError tooFewVertices(std::uint32_t face, std::size_t size);
MeshError repeatedVertex(std::uint32_t face, std::uint32_t vertex);
MeshError nonManifoldEdge(const IndexedFaceSet& input, std::uint32_t a, std::uint32_t b);
MeshError inconsistentOrientation(const IndexedFaceSet& input, std::uint32_t a, std::uint32_t b);
MeshError nonManifoldVertex(const IndexedFaceSet& input, std::uint32_t vertex, std::uint32_t fans);
MeshError notUniform(std::uint32_t vertex, std::uint32_t degree, std::uint32_t firstVertex, std::uint32_t firstDegree);
MeshError badPair(std::uint32_t v, std::uint32_t r, std::uint32_t w, std::uint32_t s, std::uint32_t vertexCount,
                  std::uint32_t degreeOfW);
MeshError duplicateNeighbor(std::uint32_t v, std::uint32_t first, std::uint32_t second, std::uint32_t w);
MeshError inconsistentPair(std::uint32_t v, std::uint32_t r, std::uint32_t w, std::uint32_t s, std::uint32_t back,
                           std::uint32_t found);
MeshError badHoleTravel(std::uint32_t v, std::uint32_t r);
MeshError openEdge(const IndexedFaceSet& input, std::uint32_t a, std::uint32_t b);
MeshError notATriangle(std::uint32_t face, std::size_t size);
MeshError isolatedVertex(std::uint32_t vertex);

}  // namespace somod::mesh
