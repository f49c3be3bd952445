#pragma once

// What bench_starvertex times on our side, written against the travel interface only (as any
// algorithm on the mesh is), and the streaming kernel that gives the memory-bandwidth floor.
#include <Eigen/Core>
#include <cstdint>
#include <cstring>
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

// Reads `in` and writes `out` front to back, 16 bytes at a time: the least time any pass that
// reads and writes as many bytes can take, at whatever level of the memory they live in.
class StreamFloor {
public:
    StreamFloor(std::size_t readBytes, std::size_t writeBytes)
        : in_(readBytes / sizeof(Block) + 1), out_(writeBytes / sizeof(Block) + 1)
    {
        std::memset(static_cast<void*>(in_.data()), 1, in_.size() * sizeof(Block));
    }

    std::uint64_t run()
    {
#if defined(__SSE2__)
        __m128i a = _mm_setzero_si128(), b = a, c = a, d = a;
        const auto* p = reinterpret_cast<const __m128i*>(in_.data());
        const std::size_t n = in_.size() * 2;
        std::size_t i = 0;
        for (; i + 4 <= n; i += 4) {
            a = _mm_add_epi64(a, _mm_load_si128(p + i));
            b = _mm_add_epi64(b, _mm_load_si128(p + i + 1));
            c = _mm_add_epi64(c, _mm_load_si128(p + i + 2));
            d = _mm_add_epi64(d, _mm_load_si128(p + i + 3));
        }
        const __m128i sum = _mm_add_epi64(_mm_add_epi64(a, b), _mm_add_epi64(c, d));
        auto* q = reinterpret_cast<__m128i*>(out_.data());
        for (std::size_t j = 0; j < out_.size() * 2; ++j)
            _mm_store_si128(q + j, sum);
        return static_cast<std::uint64_t>(_mm_cvtsi128_si64(sum));
#else
        std::uint64_t sum = 0;
        for (const auto& block : in_)
            for (const auto word : block.words)
                sum += word;
        for (auto& block : out_)
            for (auto& word : block.words)
                word = sum;
        return sum;
#endif
    }

    std::size_t bytes() const { return (in_.size() + out_.size()) * sizeof(Block); }

private:
    struct alignas(32) Block {
        std::uint64_t words[4];
    };
    std::vector<Block> in_;
    std::vector<Block> out_;
};

}  // namespace somod::bench
