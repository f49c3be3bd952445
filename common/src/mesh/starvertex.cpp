#include "somod/common/mesh/starvertex.h"

#include "meshdiagnostics.h"

namespace somod::mesh {

const char* layoutName(StarLayout layout)
{
    switch (layout) {
    case StarLayout::General: return "general";
    case StarLayout::Uniform: return "uniform";
    case StarLayout::Compact: return "compact";
    case StarLayout::Minimal: return "minimal";
    }
    return "?";
}

template <StarLayout L>
BuildResult<StarVertexMesh<L>> StarVertexMesh<L>::build(const IndexedFaceSet& input)
{
    auto topology = buildStarTopology(input);
    if (!topology.ok()) {
        BuildResult<StarVertexMesh> failed;
        failed.errors = std::move(topology.errors);
        failed.errorCount = topology.errorCount;
        return failed;
    }
    return fromTopology(std::move(*topology.mesh), input.positions());
}

template <StarLayout L>
BuildResult<StarVertexMesh<L>> StarVertexMesh<L>::fromTopology(StarTopology topology,
                                                              std::vector<Eigen::Vector3f> positions)
{
    BuildResult<StarVertexMesh> result;
    const auto n = topology.vertexCount();
    if constexpr (uniform) {
        ErrorList errors(result);
        for (std::uint32_t v = 1; v < n; ++v)
            if (topology.degree(v) != topology.degree(0))
                errors.add(notUniform(v, topology.degree(v), 0, topology.degree(0)));
        if (errors.any())
            return result;
    }
    StarVertexMesh mesh;
    positions.resize(n, Eigen::Vector3f::Zero());
    positions.shrink_to_fit();
    mesh.positions_ = std::move(positions);
    if constexpr (uniform)
        mesh.degree_ = n == 0 ? 0 : topology.degree(0);
    else
        mesh.offsets_ = std::move(topology.offsets);
    mesh.targets_ = std::move(topology.targets);
    if constexpr (storesNext)
        mesh.next_ = std::move(topology.next);
    auto& flags = storesNext ? mesh.next_ : mesh.targets_;
    for (std::size_t s = 0; s < topology.hole.size(); ++s)
        if (topology.hole[s])
            flags[s] |= holeBit;
    mesh.holes_ = std::move(topology.holes);
    // Arrays built by push_back may hold spare room; the mesh keeps only what it uses.
    for (auto* array : {&mesh.offsets_, &mesh.targets_, &mesh.next_})
        array->shrink_to_fit();
    mesh.holes_.shrink_to_fit();
    result.mesh = std::move(mesh);
    return result;
}

template <StarLayout L>
void StarVertexMesh<L>::endMarking()
{
    assert(marking_);
    marking_ = false;
    if (markedCount_ == travelCount()) {
        markValue_ ^= 1;  // every bit now holds the old value, which from here on means "unmarked"
        return;
    }
    auto& words = storesNext ? next_ : targets_;
    const std::uint32_t unmarked = (markValue_ ^ 1) << 31;
    for (auto& word : words)
        word = (word & ~markBit) | unmarked;
}

template <StarLayout L>
std::size_t StarVertexMesh<L>::memoryBytes() const
{
    return positions_.capacity() * sizeof(Eigen::Vector3f) + offsets_.capacity() * sizeof(std::uint32_t) +
           targets_.capacity() * sizeof(std::uint32_t) + next_.capacity() * sizeof(std::uint32_t) +
           holes_.capacity() * sizeof(Dart);
}

template class StarVertexMesh<StarLayout::General>;
template class StarVertexMesh<StarLayout::Uniform>;
template class StarVertexMesh<StarLayout::Compact>;
template class StarVertexMesh<StarLayout::Minimal>;

}  // namespace somod::mesh
