#pragma once

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "somod/common/mesh/indexedfaceset.h"
#include "somod/common/mesh/mesherror.h"

namespace somod::mesh {

// Where a travel stands in a star-vertex mesh: a vertex and the rank of one of its neighbors
// (thesis 3.4: Travel(v, r)); it names one vertex, one edge and one face.
struct StarDart {
    std::uint32_t vertex = 0;
    std::uint32_t rank = 0;
    friend bool operator==(StarDart, StarDart) = default;
};

// The connectivity that the four star-vertex layouts are packed from: every vertex's neighbors
// counterclockwise and, per (vertex, neighbor) slot, the thesis' nxt index. A boundary loop is
// stored as a face (the thesis' "back face") whose slots are flagged as a hole.
struct StarTopology {
    std::vector<std::uint32_t> offsets;  // vertex v's slots are offsets[v] .. offsets[v + 1]
    std::vector<std::uint32_t> targets;  // the neighbor each slot points to
    std::vector<std::uint32_t> next;     // per slot: the rank, at the neighbor, of the face's next edge
    std::vector<std::uint8_t> hole;      // per slot: 1 when the slot's face is a boundary loop
    std::vector<StarDart> holes;         // one slot per boundary loop

    std::uint32_t vertexCount() const { return static_cast<std::uint32_t>(offsets.size() - 1); }
    std::uint32_t degree(std::uint32_t v) const { return offsets[v + 1] - offsets[v]; }
};

// Builds the neighbor lists of a shared-vertex mesh, or says which faces, edges and vertices
// make it something other than an oriented 2-manifold (with or without boundary).
BuildResult<StarTopology> buildStarTopology(const IndexedFaceSet& input);

// Neighbor lists given as pairs (neighbor, nxt), as thesis table 3.1 prints them, and the travels
// whose faces are boundary loops; checked so that every nxt leads back along the same edge.
using NeighborLists = std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>>;
BuildResult<StarTopology> starTopologyFromLists(const NeighborLists& lists, std::span<const StarDart> holeTravels);

// Indices are 30 bits wide: the two high bits of a slot hold its mark and its hole flag.
inline constexpr std::uint32_t starIndexLimit = 1u << 30;

}  // namespace somod::mesh
