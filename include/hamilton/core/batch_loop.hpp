// hamilton/core/batch_loop.hpp — the loop under every function of hamilton/batch.hpp.
//
// batch_loop<Streaming>(out, n, fill) has fill(dst, first, count) write the results of
// elements [first, first + count) to dst[0 .. count), in three parts:
//  1. the few elements before out's first 64-byte boundary, straight into out, so that
//     the vectorised stores of the rest (and the loads of inputs laid out alike, the usual
//     case) do not straddle cache lines: with 512-bit vectors on 16-byte-aligned arrays,
//     as malloc returns them, every other access would, costing up to 1.6x from memory;
//  2. when Streaming is set, the output is larger than HAMILTON_BATCH_STREAMING_BYTES
//     (default 8 MiB, far beyond the L2 cache, so it would not stay cached anyway) and the
//     target has non-temporal stores: blocks of 128 elements computed into a buffer in
//     L1, then written to out with non-temporal (streaming) stores, which skip reading
//     each output cache line from memory before overwriting it — a quarter to a third of
//     the memory traffic of a batch. Set for the product and both rotations (1.2x faster
//     from memory, measured A/B); not for the matrix conversions, whose loops are bound by
//     their stores already and lose 1.2-1.6x to the extra pass through the buffer;
//  3. otherwise, and for the tail, straight into out.
// HAMILTON_BATCH_STREAMING_BYTES (core/config.hpp) moves the threshold (a very large value
// turns streaming off).
#pragma once

#include <hamilton/core/scalar.hpp>

#include <cstddef>
#include <cstdint>

#if HAMILTON_HAVE_STREAMING_STORES
#include <immintrin.h>
#endif

namespace hamilton {
namespace detail {

/// The number of leading elements of the array at p to handle one by one so that the rest
/// starts on a 64-byte boundary; 0 when no count below min(n, 64) reaches one.
template <typename E>
inline std::size_t elements_before_cache_line(const E* p, std::size_t n) {
  const auto address = reinterpret_cast<std::uintptr_t>(p);
  for (std::size_t k = 0; k < n && k < 64; ++k) {
    if ((address + k * sizeof(E)) % 64 == 0) return k;
  }
  return 0;
}

#if HAMILTON_HAVE_STREAMING_STORES
/// Copies `bytes` (a multiple of 64) from src to dst, both 64-byte aligned, with
/// non-temporal stores. The caller fences once after the last block.
inline void stream_copy(void* dst, const void* src, std::size_t bytes) {
  auto* d = static_cast<char*>(dst);
  const auto* s = static_cast<const char*>(src);
  for (std::size_t i = 0; i < bytes; i += 64) {
#if defined(__AVX512F__)
    _mm512_stream_si512(reinterpret_cast<__m512i*>(d + i), _mm512_load_si512(reinterpret_cast<const void*>(s + i)));
#elif defined(__AVX__)
    _mm256_stream_si256(reinterpret_cast<__m256i*>(d + i), _mm256_load_si256(reinterpret_cast<const __m256i*>(s + i)));
    _mm256_stream_si256(reinterpret_cast<__m256i*>(d + i + 32),
                        _mm256_load_si256(reinterpret_cast<const __m256i*>(s + i + 32)));
#else
    for (std::size_t k = 0; k < 64; k += 16) {
      _mm_stream_si128(reinterpret_cast<__m128i*>(d + i + k),
                       _mm_load_si128(reinterpret_cast<const __m128i*>(s + i + k)));
    }
#endif
  }
}
#endif

/// batch_loop's Streaming argument: write large outputs with non-temporal stores, or not.
inline constexpr bool stream_large_outputs = true;
inline constexpr bool keep_outputs_cached = false;

/// See the file comment. Out is an array of scalars in memory (a quaternion, an Eigen
/// vector or matrix), so writing its bytes is writing its scalars.
template <bool Streaming, typename Out, typename Fill>
HAMILTON_ALWAYS_INLINE void batch_loop(Out* out, std::size_t n, Fill&& fill) {
  const std::size_t head = elements_before_cache_line(out, n);
  fill(out, 0, head);
  std::size_t i = head;
#if HAMILTON_HAVE_STREAMING_STORES
  if constexpr (Streaming) {
    constexpr std::size_t block = 128;  // 128 elements: a whole number of cache lines
    static_assert(block * sizeof(Out) % 64 == 0, "hamilton: a block must fill whole cache lines");
    const bool aligned = reinterpret_cast<std::uintptr_t>(out + head) % 64 == 0;
    if (aligned && n * sizeof(Out) > HAMILTON_BATCH_STREAMING_BYTES) {
      alignas(64) Out buffer[block];
      for (; i + block <= n; i += block) {
        fill(buffer, i, block);
        stream_copy(out + i, buffer, sizeof(buffer));
      }
      _mm_sfence();  // the streaming stores are ordered before whatever the caller does next
    }
  }
#endif
  fill(out + i, i, n - i);
}

}  // namespace detail
}  // namespace hamilton
