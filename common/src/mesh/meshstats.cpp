#include "somod/common/mesh/meshstats.h"

#include <algorithm>

#include "somod/common/mesh/baselines.h"
#include "somod/common/mesh/starvertex.h"

namespace somod::mesh {
namespace {

template <StarLayout L>
LayoutCost starCost(const char* name, const StarTopology& topology, const IndexedFaceSet& input, double formula)
{
    LayoutCost cost{.name = name, .formula = formula};
    auto built = StarVertexMesh<L>::fromTopology(topology, input.positions());
    if (built.ok())
        cost.bytes = built.mesh->memoryBytes();
    else
        cost.whyNot = built.errors.front().message;
    return cost;
}

}  // namespace

std::optional<double> MeshStats::bytesPerTriangle(const LayoutCost& layout) const
{
    if (!layout.bytes || triangles == 0)
        return std::nullopt;
    return static_cast<double>(*layout.bytes) / static_cast<double>(triangles);
}

BuildResult<MeshStats> measureMesh(const IndexedFaceSet& input)
{
    BuildResult<MeshStats> result;
    auto topology = buildStarTopology(input);
    if (!topology.ok()) {
        result.errors = std::move(topology.errors);
        result.errorCount = topology.errorCount;
        return result;
    }
    const auto& star = *topology.mesh;
    MeshStats stats;
    stats.vertices = input.vertexCount();
    stats.faces = input.faceCount();
    for (std::size_t f = 0; f < input.faceCount(); ++f)
        stats.triangles += input.face(f).size() - 2;
    stats.edges = star.targets.size() / 2;
    stats.boundaryLoops = star.holes.size();
    for (std::uint32_t v = 0; v < star.vertexCount(); ++v)
        stats.maxDegree = std::max(stats.maxDegree, star.degree(v));
    const double k = stats.vertices == 0 ? 0
                                          : static_cast<double>(star.targets.size()) / static_cast<double>(stats.vertices);
    stats.meanDegree = k;

    const SharedVertexMesh general(input, SharedVertexMesh::Form::General);
    const SharedVertexMesh triangles(input, SharedVertexMesh::Form::Triangles);
    stats.layouts.push_back({.name = "general shared-vertex", .bytes = general.memoryBytes(), .formula = 22});
    stats.layouts.push_back({.name = "triangle shared-vertex", .bytes = triangles.memoryBytes(), .formula = 18});
    LayoutCost directed{.name = "small directed-edge", .formula = 32};
    const auto built = DirectedEdgeMesh::build(input);
    if (built.ok())
        directed.bytes = built.mesh->memoryBytes();
    else
        directed.whyNot = built.errors.front().message;
    stats.layouts.push_back(directed);
    stats.layouts.push_back(starCost<StarLayout::General>("star-vertex", star, input, 10 + 4 * k));
    stats.layouts.push_back(starCost<StarLayout::Uniform>("uniform star-vertex", star, input, 6 + 4 * k));
    stats.layouts.push_back(starCost<StarLayout::Compact>("compact star-vertex", star, input, 10 + 2 * k));
    stats.layouts.push_back(starCost<StarLayout::Minimal>("minimal star-vertex", star, input, 6 + 2 * k));
    result.mesh = std::move(stats);
    return result;
}

}  // namespace somod::mesh
