#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "somod/common/mesh/indexedfaceset.h"
#include "somod/common/mesh/mesherror.h"

namespace somod::mesh {

// One representation of a mesh and what it costs: thesis table 3.2 with measured bytes.
struct LayoutCost {
    std::string name;                  // "star-vertex", "uniform star-vertex", "small directed-edge", ...
    std::optional<std::size_t> bytes;  // the arrays as allocated; none when it cannot hold the mesh
    std::string whyNot;                // why not, in plain words
    double formula = 0;                // the thesis' bytes per triangle for this mesh's k
};

// The counts of a manifold mesh and the cost of each representation of it.
struct MeshStats {
    std::size_t vertices = 0;
    std::size_t faces = 0;
    std::size_t triangles = 0;  // once every polygon is split into a fan
    std::size_t edges = 0;
    std::size_t boundaryLoops = 0;
    std::uint32_t maxDegree = 0;
    double meanDegree = 0;  // the thesis' k: the sum of the vertex degrees over the vertex count
    std::vector<LayoutCost> layouts;

    // Bytes per triangle of a representation, or none when it cannot hold the mesh (or has no triangles).
    std::optional<double> bytesPerTriangle(const LayoutCost& layout) const;
};

// Builds every representation of the mesh to measure it; fails with the builder's diagnostics
// when the mesh is not an oriented manifold.
BuildResult<MeshStats> measureMesh(const IndexedFaceSet& input);

}  // namespace somod::mesh
