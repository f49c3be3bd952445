#pragma once

// A physical floor the benchmarks measure against on the machine they run on: the time to
// stream bytes through memory (the bandwidth floor); and the heap bytes a structure holds.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace somod::bench {

// Heap bytes in use (glibc's mallinfo2): what a structure really holds, allocator slack included.
std::size_t heapBytesInUse();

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
