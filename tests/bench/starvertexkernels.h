#pragma once

// What bench_starvertex times on our side, written against the travel interface only (as any
// algorithm on the mesh is), and the random-gather floor of a shuffled mesh; the bandwidth
// floor is in floors.h.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "somod/common/mesh/starvertex.h"
#include "somod/common/mesh/travel.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace somod::bench {

// One Laplacian smoothing step: each vertex moves to the mean of its neighbors, found by
// rotating a travel around it. The plain way any algorithm would write it.
template <typename Mesh>
void smoothByTravel(const Mesh& mesh, std::vector<Eigen::Vector3f>& out)
{
    const auto n = mesh.vertexCount();
    for (std::uint32_t v = 0; v < n; ++v) {
        const auto degree = mesh.degree(v);
        if (degree == 0) {
            out[v] = mesh.position(v);
            continue;
        }
        auto t = mesh::travelAt(mesh, v);
        Eigen::Vector3f sum = Eigen::Vector3f::Zero();
        for (std::uint32_t i = 0; i < degree; ++i, t = t.rot())
            sum += mesh.position(t.target());
        out[v] = sum / static_cast<float>(degree);
    }
}

// A sum of positions: x and y in one SSE2 register and z in another, so that each 12-byte
// position is read exactly (no load runs past it).
class PositionSum {
public:
    explicit PositionSum(const Eigen::Vector3f& p)
#if defined(__SSE2__)
        : xy_(_mm_castpd_ps(_mm_load_sd(reinterpret_cast<const double*>(p.data())))), z_(_mm_load_ss(p.data() + 2))
#else
        : sum_(p)
#endif
    {
    }
    void add(const Eigen::Vector3f& p)
    {
#if defined(__SSE2__)
        xy_ = _mm_add_ps(xy_, _mm_castpd_ps(_mm_load_sd(reinterpret_cast<const double*>(p.data()))));
        z_ = _mm_add_ss(z_, _mm_load_ss(p.data() + 2));
#else
        sum_ += p;
#endif
    }
    void add(const PositionSum& other)
    {
#if defined(__SSE2__)
        xy_ = _mm_add_ps(xy_, other.xy_);
        z_ = _mm_add_ss(z_, other.z_);
#else
        sum_ += other.sum_;
#endif
    }
    void storeScaled(Eigen::Vector3f& out, float scale) const
    {
#if defined(__SSE2__)
        const __m128 s = _mm_set1_ps(scale);
        _mm_store_sd(reinterpret_cast<double*>(out.data()), _mm_castps_pd(_mm_mul_ps(xy_, s)));
        _mm_store_ss(out.data() + 2, _mm_mul_ss(z_, s));
#else
        out = sum_ * scale;
#endif
    }

private:
#if defined(__SSE2__)
    __m128 xy_, z_;
#else
    Eigen::Vector3f sum_;
#endif
};

// The mean of a star of D neighbors, unrolled, in two sums so that the additions overlap.
template <std::uint32_t D, typename Mesh>
inline void meanOfStar(const Mesh& mesh, const mesh::StarRange& star, Eigen::Vector3f& out)
{
    static_assert(D >= 2);
    PositionSum even(mesh.position(star[0]));
    PositionSum odd(mesh.position(star[1]));
#pragma GCC unroll 16
    for (std::uint32_t i = 2; i + 1 < D; i += 2) {
        even.add(mesh.position(star[i]));
        odd.add(mesh.position(star[i + 1]));
    }
    if constexpr (D % 2 == 1)
        even.add(mesh.position(star[D - 1]));
    even.add(odd);
    even.storeScaled(out, 1.0f / static_cast<float>(D));
}

template <typename Mesh>
inline void meanOfAnyStar(const Mesh& mesh, std::uint32_t v, const mesh::StarRange& star, Eigen::Vector3f& out)
{
    if (star.size() == 0) {
        out = mesh.position(v);
        return;
    }
    PositionSum sum(mesh.position(star[0]));
    for (std::uint32_t i = 1; i < star.size(); ++i)
        sum.add(mesh.position(star[i]));
    sum.storeScaled(out, 1.0f / static_cast<float>(star.size()));
}

template <std::uint32_t D, typename Mesh>
void smoothUniform(const Mesh& mesh, std::vector<Eigen::Vector3f>& out)
{
    for (std::uint32_t v = 0; v < mesh.vertexCount(); ++v)
        meanOfStar<D>(mesh, mesh.star(v), out[v]);
}

// The same step written for speed over the mesh's stars (StarRange): stars of the usual degrees
// unrolled, sums in SSE2. A uniform layout knows its one degree, so it picks the unrolled loop
// once for the whole mesh; the others pick it per vertex.
template <typename Mesh>
void smooth(const Mesh& mesh, std::vector<Eigen::Vector3f>& out)
{
    const auto n = mesh.vertexCount();
    if constexpr (Mesh::uniform) {
        switch (n == 0 ? 0 : mesh.degree(0)) {
        case 3: return smoothUniform<3>(mesh, out);
        case 4: return smoothUniform<4>(mesh, out);
        case 5: return smoothUniform<5>(mesh, out);
        case 6: return smoothUniform<6>(mesh, out);
        default: break;
        }
    }
    for (std::uint32_t v = 0; v < n; ++v) {
        const auto star = mesh.star(v);
        switch (star.size()) {
        case 3: meanOfStar<3>(mesh, star, out[v]); break;
        case 4: meanOfStar<4>(mesh, star, out[v]); break;
        case 5: meanOfStar<5>(mesh, star, out[v]); break;
        case 6: meanOfStar<6>(mesh, star, out[v]); break;
        case 7: meanOfStar<7>(mesh, star, out[v]); break;
        case 8: meanOfStar<8>(mesh, star, out[v]); break;
        default: meanOfAnyStar(mesh, v, star, out[v]); break;
        }
    }
}

template <typename Mesh>
std::uint32_t rotChain(const Mesh& mesh, std::uint32_t vertex, std::size_t steps)
{
    auto t = mesh::travelAt(mesh, vertex);
    for (std::size_t i = 0; i < steps; ++i)
        t = t.rot();
    return t.vertex() + t.dart().rank;
}

template <typename Mesh>
std::uint32_t nxtChain(const Mesh& mesh, std::uint32_t vertex, std::size_t steps)
{
    auto t = mesh::travelAt(mesh, vertex);
    for (std::size_t i = 0; i < steps; ++i)
        t = t.nxt();
    return t.vertex() + t.dart().rank;
}

template <typename Mesh>
std::uint32_t symChain(const Mesh& mesh, std::uint32_t vertex, std::size_t steps)
{
    auto t = mesh::travelAt(mesh, vertex);
    for (std::size_t i = 0; i < steps; ++i)
        t = t.sym();
    return t.vertex() + t.dart().rank;
}

// A random walk over the mesh: sym, then turns[i] rots, for each i.
template <typename Mesh>
std::uint32_t walk(const Mesh& mesh, std::uint32_t vertex, const std::vector<std::uint8_t>& turns)
{
    auto t = mesh::travelAt(mesh, vertex);
    for (const auto count : turns) {
        t = t.sym();
        for (std::uint8_t i = 0; i < count; ++i)
            t = t.rot();
    }
    return t.vertex() + t.dart().rank;
}

// Reads `indices` front to back and sums the positions they name, as the pass sums them
// (PositionSum), four sums at a time: the gathers any pass over the same neighbours must make,
// in the same order, with nothing else around them. On a shuffled mesh they land anywhere, and
// their cost, not the bandwidth, is the floor.
class GatherFloor {
public:
    GatherFloor(std::vector<std::uint32_t> indices, std::vector<Eigen::Vector3f> positions)
        : indices_(std::move(indices)), positions_(std::move(positions))
    {
    }

    Eigen::Vector3f run() const
    {
        const Eigen::Vector3f zero = Eigen::Vector3f::Zero();
        PositionSum a(zero), b(zero), c(zero), d(zero);
        const std::size_t n = indices_.size();
        std::size_t i = 0;
        for (; i + 4 <= n; i += 4) {
            a.add(positions_[indices_[i]]);
            b.add(positions_[indices_[i + 1]]);
            c.add(positions_[indices_[i + 2]]);
            d.add(positions_[indices_[i + 3]]);
        }
        for (; i < n; ++i)
            a.add(positions_[indices_[i]]);
        a.add(b);
        c.add(d);
        a.add(c);
        Eigen::Vector3f sum;
        a.storeScaled(sum, 1.0f);
        return sum;
    }

    std::size_t gathers() const { return indices_.size(); }

private:
    std::vector<std::uint32_t> indices_;
    std::vector<Eigen::Vector3f> positions_;
};

}  // namespace somod::bench
