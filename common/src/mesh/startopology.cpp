// From faces to star-vertex neighbor lists: each corner of a face is a wedge at its vertex (the
// face lies between two neighbors), and a vertex is manifold when its wedges chain into one fan.
#include "somod/common/mesh/startopology.h"

#include <algorithm>
#include <string>

#include "meshdiagnostics.h"

namespace somod::mesh {
namespace {

constexpr std::uint32_t none = MeshError::none;

std::uint32_t u32(std::size_t value) { return static_cast<std::uint32_t>(value); }

// A face's corner at a vertex: the face lies between neighbor `from` (the face's next vertex) and
// neighbor `to` (its previous one), so counterclockwise around the vertex `to` follows `from`.
struct Wedge {
    std::uint32_t from;
    std::uint32_t to;
};

// The wedges at one vertex, searchable by their ends: linear for the usual few, sorted for hubs.
class WedgeIndex {
public:
    void reset(std::span<const Wedge> wedges)
    {
        wedges_ = wedges;
        sorted_ = wedges.size() > linearLimit;
        if (!sorted_)
            return;
        byFrom_.clear();
        byTo_.clear();
        for (std::uint32_t i = 0; i < wedges.size(); ++i) {
            byFrom_.push_back({wedges[i].from, i});
            byTo_.push_back({wedges[i].to, i});
        }
        std::sort(byFrom_.begin(), byFrom_.end());
        std::sort(byTo_.begin(), byTo_.end());
    }

    std::uint32_t countFrom(std::uint32_t w) const { return count(w, &Wedge::from, byFrom_); }
    std::uint32_t countTo(std::uint32_t w) const { return count(w, &Wedge::to, byTo_); }
    // The wedge that leaves from neighbor w, if any (there is at most one once edges are checked).
    std::uint32_t findFrom(std::uint32_t w) const { return find(w, &Wedge::from, byFrom_); }
    bool hasTo(std::uint32_t w) const { return find(w, &Wedge::to, byTo_) != none; }

private:
    static constexpr std::size_t linearLimit = 16;
    using Key = std::pair<std::uint32_t, std::uint32_t>;

    std::uint32_t count(std::uint32_t w, std::uint32_t Wedge::*end, const std::vector<Key>& sorted) const
    {
        if (sorted_) {
            const auto range = std::equal_range(sorted.begin(), sorted.end(), Key{w, 0},
                                                [](const Key& a, const Key& b) { return a.first < b.first; });
            return u32(static_cast<std::size_t>(range.second - range.first));
        }
        std::uint32_t n = 0;
        for (const auto& wedge : wedges_)
            n += wedge.*end == w ? 1 : 0;
        return n;
    }

    std::uint32_t find(std::uint32_t w, std::uint32_t Wedge::*end, const std::vector<Key>& sorted) const
    {
        if (sorted_) {
            const auto it = std::lower_bound(sorted.begin(), sorted.end(), Key{w, 0});
            return it != sorted.end() && it->first == w ? it->second : none;
        }
        for (std::uint32_t i = 0; i < wedges_.size(); ++i)
            if (wedges_[i].*end == w)
                return i;
        return none;
    }

    std::span<const Wedge> wedges_;
    bool sorted_ = false;
    std::vector<Key> byFrom_;
    std::vector<Key> byTo_;
};

// Faces must have three or more distinct vertices that exist.
void checkFaces(const IndexedFaceSet& input, ErrorList& errors)
{
    const auto n = input.vertexCount();
    std::vector<std::uint32_t> sorted;
    for (std::uint32_t f = 0; f < input.faceCount(); ++f) {
        const auto face = input.face(f);
        if (face.size() < 3) {
            errors.add(tooFewVertices(f, face.size()));
            continue;
        }
        bool inRange = true;
        for (const auto v : face)
            if (v >= n) {
                errors.add(indexOutOfRange(f, v, n));
                inRange = false;
                break;
            }
        if (!inRange)
            continue;
        sorted.assign(face.begin(), face.end());
        std::sort(sorted.begin(), sorted.end());
        const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
        if (twice != sorted.end())
            errors.add(repeatedVertex(f, *twice));
    }
}

// Every edge at v borders at most two faces, which run along it in opposite directions.
bool checkEdges(const IndexedFaceSet& input, std::uint32_t v, std::span<const Wedge> wedges, const WedgeIndex& index,
                ErrorList& errors)
{
    bool ok = true;
    std::vector<std::uint32_t> seen;
    for (const auto& wedge : wedges)
        for (const auto w : {wedge.from, wedge.to}) {
            const auto out = index.countFrom(w);  // faces running v -> w
            const auto in = index.countTo(w);     // faces running w -> v
            if (out + in <= 2 && out <= 1 && in <= 1)
                continue;
            ok = false;
            // Both ends see the problem; the lower one reports it, once.
            if (v > w || std::find(seen.begin(), seen.end(), w) != seen.end())
                continue;
            seen.push_back(w);
            if (!errors.wantsDetails())
                errors.count();
            else if (out + in > 2)
                errors.add(nonManifoldEdge(input, v, w));
            else
                errors.add(inconsistentOrientation(input, out > 1 ? v : w, out > 1 ? w : v));
        }
    return ok;
}

// Orders the neighbors of v counterclockwise into `ordered`; false when its faces are not one fan.
// A boundary vertex gets one neighbor more than it has wedges: the hole closes its fan.
bool orderStar(std::span<const Wedge> wedges, const WedgeIndex& index, std::uint32_t* ordered, bool& boundary,
               std::uint32_t& fans)
{
    const auto c = u32(wedges.size());
    std::uint32_t start = none;
    std::uint32_t starts = 0;
    for (std::uint32_t i = 0; i < c; ++i)
        if (!index.hasTo(wedges[i].from)) {
            start = start == none ? i : start;
            ++starts;
        }
    boundary = starts > 0;
    std::uint32_t length = 0;
    std::uint32_t i = boundary ? start : 0;
    ordered[0] = wedges[i].from;
    do {
        ordered[++length] = wedges[i].to;
        i = index.findFrom(wedges[i].to);
    } while (i != none && i != (boundary ? none : 0u) && length < c);
    if (starts <= 1 && length == c)
        return true;
    // Count the fans for the diagnostic: chains from every start, then the cycles left over.
    std::vector<char> visited(c, 0);
    fans = 0;
    const auto walk = [&](std::uint32_t first) {
        ++fans;
        for (auto j = first; j != none && !visited[j]; j = index.findFrom(wedges[j].to))
            visited[j] = 1;
    };
    for (std::uint32_t first = 0; first < c; ++first)
        if (!visited[first] && !index.hasTo(wedges[first].from))
            walk(first);
    for (std::uint32_t first = 0; first < c; ++first)
        if (!visited[first])
            walk(first);
    return false;
}

// The rank of neighbor v in w's list, by scanning small stars and searching sorted copies of hubs.
class RankFinder {
public:
    explicit RankFinder(const StarTopology& topology) : topology_(topology)
    {
        const auto n = topology.vertexCount();
        for (std::uint32_t w = 0; w < n; ++w)
            if (topology.degree(w) > linearLimit) {
                if (sorted_.empty())
                    sorted_.resize(topology.targets.size());
                const auto begin = topology.offsets[w];
                for (std::uint32_t r = 0; r < topology.degree(w); ++r)
                    sorted_[begin + r] = {topology.targets[begin + r], r};
                std::sort(sorted_.begin() + begin, sorted_.begin() + topology.offsets[w + 1]);
            }
    }

    std::uint32_t rankOf(std::uint32_t w, std::uint32_t v) const
    {
        const auto begin = topology_.offsets[w];
        const auto end = topology_.offsets[w + 1];
        if (end - begin > linearLimit) {
            const auto it = std::lower_bound(sorted_.begin() + begin, sorted_.begin() + end, std::pair{v, 0u});
            return it != sorted_.begin() + end && it->first == v ? it->second : none;
        }
        for (auto slot = begin; slot < end; ++slot)
            if (topology_.targets[slot] == v)
                return slot - begin;
        return none;
    }

private:
    static constexpr std::uint32_t linearLimit = 32;
    const StarTopology& topology_;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> sorted_;
};

// The thesis' nxt: the face left of v -> w continues at w with the neighbor before v.
void computeNext(StarTopology& topology)
{
    const RankFinder ranks(topology);
    topology.next.resize(topology.targets.size());
    for (std::uint32_t v = 0; v < topology.vertexCount(); ++v)
        for (auto slot = topology.offsets[v]; slot < topology.offsets[v + 1]; ++slot) {
            const auto w = topology.targets[slot];
            const auto rank = ranks.rankOf(w, v);
            topology.next[slot] = (rank == 0 ? topology.degree(w) : rank) - 1;
        }
}

// One travel per boundary loop, found from the hole slots in vertex order.
void collectHoles(StarTopology& topology)
{
    std::vector<char> walked(topology.targets.size(), 0);
    for (std::uint32_t v = 0; v < topology.vertexCount(); ++v)
        for (auto slot = topology.offsets[v]; slot < topology.offsets[v + 1]; ++slot) {
            if (!topology.hole[slot] || walked[slot])
                continue;
            topology.holes.push_back({v, slot - topology.offsets[v]});
            StarDart d{v, slot - topology.offsets[v]};
            do {
                walked[topology.offsets[d.vertex] + d.rank] = 1;
                const auto at = topology.offsets[d.vertex] + d.rank;
                d = {topology.targets[at], topology.next[at]};
            } while (!walked[topology.offsets[d.vertex] + d.rank]);
        }
    topology.holes.shrink_to_fit();
}

}  // namespace

BuildResult<StarTopology> buildStarTopology(const IndexedFaceSet& input)
{
    BuildResult<StarTopology> result;
    ErrorList errors(result);
    const auto n = input.vertexCount();
    if (n >= starIndexLimit || input.indexCount() + n >= (std::size_t{1} << 32)) {
        errors.add(tooLarge(n, input.indexCount()));
        return result;
    }
    checkFaces(input, errors);
    if (errors.any())
        return result;

    // The wedges of every vertex, grouped by vertex.
    std::vector<std::uint32_t> wedgeStart(n + 1, 0);
    for (const auto v : input.indices())
        ++wedgeStart[v + 1];
    for (std::size_t v = 0; v < n; ++v)
        wedgeStart[v + 1] += wedgeStart[v];
    std::vector<Wedge> wedges(input.indexCount());
    {
        std::vector<std::uint32_t> fill(wedgeStart.begin(), wedgeStart.end() - 1);
        for (std::uint32_t f = 0; f < input.faceCount(); ++f) {
            const auto face = input.face(f);
            const auto size = face.size();
            for (std::size_t i = 0; i < size; ++i)
                wedges[fill[face[i]]++] = {face[i + 1 == size ? 0 : i + 1], face[i == 0 ? size - 1 : i - 1]};
        }
    }

    // Each vertex's neighbors in order, with room for the hole's extra neighbor at boundaries.
    std::vector<std::uint32_t> ordered(input.indexCount() + n);
    std::vector<std::uint32_t> degree(n, 0);
    std::vector<char> boundary(n, 0);
    WedgeIndex index;
    for (std::uint32_t v = 0; v < n; ++v) {
        const std::span<const Wedge> star(wedges.data() + wedgeStart[v], wedgeStart[v + 1] - wedgeStart[v]);
        if (star.empty())
            continue;
        index.reset(star);
        if (!checkEdges(input, v, star, index, errors))
            continue;
        bool open = false;
        std::uint32_t fans = 0;
        if (!orderStar(star, index, ordered.data() + wedgeStart[v] + v, open, fans)) {
            if (errors.wantsDetails())
                errors.add(nonManifoldVertex(input, v, fans));
            else
                errors.count();
            continue;
        }
        boundary[v] = open ? 1 : 0;
        degree[v] = u32(star.size()) + (open ? 1 : 0);
    }
    if (errors.any())
        return result;

    StarTopology topology;
    topology.offsets.resize(n + 1);
    topology.offsets[0] = 0;
    for (std::size_t v = 0; v < n; ++v)
        topology.offsets[v + 1] = topology.offsets[v] + degree[v];
    topology.targets.resize(topology.offsets[n]);
    topology.hole.assign(topology.offsets[n], 0);
    for (std::uint32_t v = 0; v < n; ++v) {
        std::copy_n(ordered.data() + wedgeStart[v] + v, degree[v], topology.targets.data() + topology.offsets[v]);
        if (boundary[v])
            topology.hole[topology.offsets[v + 1] - 1] = 1;
    }
    computeNext(topology);
    collectHoles(topology);
    result.mesh = std::move(topology);
    return result;
}

BuildResult<StarTopology> starTopologyFromLists(const NeighborLists& lists, std::span<const StarDart> holeTravels)
{
    BuildResult<StarTopology> result;
    ErrorList errors(result);
    const auto n = u32(lists.size());
    StarTopology topology;
    topology.offsets.assign(n + 1, 0);
    for (std::uint32_t v = 0; v < n; ++v)
        topology.offsets[v + 1] = topology.offsets[v] + u32(lists[v].size());
    if (n >= starIndexLimit || topology.offsets[n] >= starIndexLimit) {
        errors.add(tooLarge(n, topology.offsets[n]));
        return result;
    }
    for (std::uint32_t v = 0; v < n; ++v)
        for (std::uint32_t r = 0; r < lists[v].size(); ++r) {
            const auto [w, s] = lists[v][r];
            if (w >= n || w == v || s >= lists[w].size())
                errors.add(badPair(v, r, w, s, n, w < n ? u32(lists[w].size()) : 0));
            for (std::uint32_t q = 0; q < r; ++q)
                if (lists[v][q].first == w)
                    errors.add(duplicateNeighbor(v, q, r, w));
        }
    if (errors.any())
        return result;
    for (std::uint32_t v = 0; v < n; ++v)
        for (const auto& [w, s] : lists[v]) {
            topology.targets.push_back(w);
            topology.next.push_back(s);
        }
    // sym (nxt, then rot) must come back along the same edge: sym(v, r) = (w, s + 1) points to v,
    // and sym of that is (v, r) again.
    for (std::uint32_t v = 0; v < n; ++v)
        for (std::uint32_t r = 0; r < lists[v].size(); ++r) {
            const auto [w, s] = lists[v][r];
            const auto back = (s + 1) % u32(lists[w].size());
            const auto [x, t] = lists[w][back];
            if (x != v || (t + 1) % u32(lists[v].size()) != r)
                errors.add(inconsistentPair(v, r, w, s, back, x));
        }
    topology.hole.assign(topology.targets.size(), 0);
    for (const auto& travel : holeTravels) {
        if (travel.vertex >= n || travel.rank >= lists[travel.vertex].size()) {
            errors.add(badHoleTravel(travel.vertex, travel.rank));
            continue;
        }
        if (errors.any())
            continue;
        StarDart d = travel;
        do {
            const auto at = topology.offsets[d.vertex] + d.rank;
            topology.hole[at] = 1;
            d = {topology.targets[at], topology.next[at]};
        } while (!topology.hole[topology.offsets[d.vertex] + d.rank]);
    }
    if (errors.any())
        return result;
    collectHoles(topology);
    result.mesh = std::move(topology);
    return result;
}

}  // namespace somod::mesh
