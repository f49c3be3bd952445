#pragma once

#include <Eigen/Core>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "somod/common/mesh/indexedfaceset.h"
#include "somod/common/mesh/mesherror.h"
#include "somod/common/mesh/startopology.h"

namespace somod::mesh {

// The neighbors of one vertex, counterclockwise (the vertex's star); indices without the flags
// that share their words in the compact layouts.
class StarRange {
public:
    StarRange(const std::uint32_t* slots, std::uint32_t size, std::uint32_t mask)
        : slots_(slots), size_(size), mask_(mask)
    {
    }
    std::uint32_t size() const { return size_; }
    std::uint32_t operator[](std::uint32_t rank) const { return slots_[rank] & mask_; }

    class iterator {
    public:
        using value_type = std::uint32_t;
        using difference_type = std::ptrdiff_t;
        iterator() = default;
        iterator(const std::uint32_t* slot, std::uint32_t mask) : slot_(slot), mask_(mask) {}
        std::uint32_t operator*() const { return *slot_ & mask_; }
        iterator& operator++()
        {
            ++slot_;
            return *this;
        }
        iterator operator++(int)
        {
            auto before = *this;
            ++slot_;
            return before;
        }
        friend bool operator==(const iterator& a, const iterator& b) { return a.slot_ == b.slot_; }

    private:
        const std::uint32_t* slot_ = nullptr;
        std::uint32_t mask_ = 0;
    };
    iterator begin() const { return {slots_, mask_}; }
    iterator end() const { return {slots_ + size_, mask_}; }

private:
    const std::uint32_t* slots_;
    std::uint32_t size_;
    std::uint32_t mask_;
};

// The simplifications of thesis 3.5 (table 3.2). Uniform drops each vertex's degree (every
// vertex has the same one); compact drops the stored nxt index, so nxt searches the neighbor's
// star and takes O(d_max). Minimal is both.
enum class StarLayout { General, Uniform, Compact, Minimal };

const char* layoutName(StarLayout layout);

// The star-vertex mesh of thesis 3.3 in flat arrays with 32-bit indices: per vertex its position
// and (unless uniform) where its neighbors start; per (vertex, neighbor) slot the neighbor and
// (unless compact) the nxt index. Faces are not stored: travels (travel.h) walk around them.
// The slots' two high bits hold a travel's mark (thesis 3.4) and whether its face is a hole.
template <StarLayout L>
class StarVertexMesh {
public:
    using Dart = StarDart;
    static constexpr StarLayout layout = L;
    static constexpr bool uniform = L == StarLayout::Uniform || L == StarLayout::Minimal;
    static constexpr bool storesNext = L == StarLayout::General || L == StarLayout::Uniform;

    // From faces (counterclockwise vertex lists), with diagnostics for what is not a manifold.
    static BuildResult<StarVertexMesh> build(const IndexedFaceSet& input);
    // From neighbor lists already built (taken over when moved in); fails only where a uniform
    // layout meets varying degrees.
    static BuildResult<StarVertexMesh> fromTopology(StarTopology topology, std::vector<Eigen::Vector3f> positions);

    std::uint32_t vertexCount() const { return static_cast<std::uint32_t>(positions_.size()); }
    // Two per edge, one per (vertex, neighbor) slot: the travels of the mesh.
    std::size_t travelCount() const { return targets_.size(); }
    std::uint32_t degree(std::uint32_t v) const
    {
        if constexpr (uniform)
            return degree_;
        else
            return offsets_[v + 1] - offsets_[v];
    }
    const Eigen::Vector3f& position(std::uint32_t v) const { return positions_[v]; }
    void setPosition(std::uint32_t v, const Eigen::Vector3f& position) { positions_[v] = position; }
    const std::vector<Eigen::Vector3f>& positions() const { return positions_; }
    // One travel per boundary loop (the hole is the travel's face).
    const std::vector<Dart>& holes() const { return holes_; }
    // The bytes of every array the mesh holds, as allocated (capacity, not size).
    std::size_t memoryBytes() const;

    // The primitive operators that Travel is made of (thesis 3.4).
    Dart dartAt(std::uint32_t v) const { return {v, 0}; }
    std::uint32_t vertexOf(Dart d) const { return d.vertex; }
    std::uint32_t target(Dart d) const { return targets_[slot(d)] & targetMask; }
    Dart rot(Dart d) const
    {
        const auto r = d.rank + 1;
        return {d.vertex, r == degree(d.vertex) ? 0 : r};
    }
    Dart rotInv(Dart d) const { return {d.vertex, (d.rank == 0 ? degree(d.vertex) : d.rank) - 1}; }
    Dart nxt(Dart d) const
    {
        const auto s = slot(d);
        const auto w = targets_[s] & targetMask;
        if constexpr (storesNext) {
            return {w, next_[s] & indexMask};
        } else {
            const auto r = rankOf(w, d.vertex);
            return {w, (r == 0 ? degree(w) : r) - 1};
        }
    }
    Dart sym(Dart d) const
    {
        if constexpr (storesNext) {
            return rot(nxt(d));
        } else {  // nxt searched for v's rank at w only to step back from it
            const auto w = target(d);
            return {w, rankOf(w, d.vertex)};
        }
    }
    bool onBoundary(Dart d) const { return (flagWord(slot(d)) & holeBit) != 0; }

    // Marks (thesis 3.4) live only inside a marking session, which leaves every travel unmarked
    // when it ends: when the session marked all travels, by flipping what the mark bit means
    // (the thesis' alternating marks, no pass); otherwise by one pass clearing them.
    bool marked(Dart d) const { return (flagWord(slot(d)) >> 31) == markValue_; }
    void mark(Dart d)
    {
        assert(marking_);
        auto& word = flagWord(slot(d));
        if ((word >> 31) != markValue_) {
            word ^= markBit;
            ++markedCount_;
        }
    }
    void beginMarking()
    {
        assert(!marking_);
        marking_ = true;
        markedCount_ = 0;
    }
    void endMarking();
    // Whether the last session flipped the meaning instead of clearing (for tests).
    std::uint32_t markPhase() const { return markValue_; }

    // The neighbors of v counterclockwise from rank 0: a one-ring without travels.
    StarRange star(std::uint32_t v) const
    {
        return {targets_.data() + (uniform ? std::size_t{v} * degree_ : offsets_[v]), degree(v), targetMask};
    }

private:
    static constexpr std::uint32_t markBit = 1u << 31;
    static constexpr std::uint32_t holeBit = 1u << 30;
    static constexpr std::uint32_t indexMask = holeBit - 1;
    // The flags share the nxt word when there is one, so neighbor indices stay plain.
    static constexpr std::uint32_t targetMask = storesNext ? ~0u : indexMask;

    std::size_t slot(Dart d) const
    {
        if constexpr (uniform)
            return std::size_t{d.vertex} * degree_ + d.rank;
        else
            return offsets_[d.vertex] + d.rank;
    }
    std::uint32_t& flagWord(std::size_t s)
    {
        if constexpr (storesNext)
            return next_[s];
        else
            return targets_[s];
    }
    std::uint32_t flagWord(std::size_t s) const
    {
        if constexpr (storesNext)
            return next_[s];
        else
            return targets_[s];
    }
    // The rank of neighbor v in w's star: the search that replaces the stored nxt index.
    std::uint32_t rankOf(std::uint32_t w, std::uint32_t v) const
    {
        const std::size_t begin = uniform ? std::size_t{w} * degree_ : offsets_[w];
        const auto d = degree(w);
        std::uint32_t r = 0;
        while (r + 1 < d && (targets_[begin + r] & targetMask) != v)
            ++r;
        return r;
    }

    std::vector<Eigen::Vector3f> positions_;
    std::vector<std::uint32_t> offsets_;  // vertex count + 1 entries; empty when uniform
    std::uint32_t degree_ = 0;            // every vertex's degree when uniform
    std::vector<std::uint32_t> targets_;
    std::vector<std::uint32_t> next_;     // empty when compact
    std::vector<Dart> holes_;
    std::uint32_t markValue_ = 1;         // a travel is marked when its mark bit equals this
    std::size_t markedCount_ = 0;
    bool marking_ = false;
};

using GeneralStarMesh = StarVertexMesh<StarLayout::General>;
using UniformStarMesh = StarVertexMesh<StarLayout::Uniform>;
using CompactStarMesh = StarVertexMesh<StarLayout::Compact>;
using MinimalStarMesh = StarVertexMesh<StarLayout::Minimal>;

extern template class StarVertexMesh<StarLayout::General>;
extern template class StarVertexMesh<StarLayout::Uniform>;
extern template class StarVertexMesh<StarLayout::Compact>;
extern template class StarVertexMesh<StarLayout::Minimal>;

}  // namespace somod::mesh
