// hamilton/kernels/georeference_avx2.hpp — georeference.hpp's fused loop (sorted double
// times, float or double points and outputs, segments within its series) eight points at a
// time in AVX2 registers, in double: the AVX-512 kernel's formula (fused_points,
// kernels/fused_segment.hpp) four lanes at a time, for CPUs without AVX-512. Results
// within 2 eps of |R r + a| + |r_ins − o| of the plain loop (float outputs: that and their own
// rounding, narrowed as narrow_to does), as the AVX-512 kernel's (tests/test_georeference.cpp).
// Why a kernel: GCC's vectorisation of the plain loop at AVX2 left float points and outputs
// scalar: 12.4 ms per 10⁶ float points (3.6 with the kernel; the AVX-512 kernel 2.1), and
// 3.75 ms for double (3.1).
//  - points read as three registers of four and transposed into x, y, z by 128-bit lane
//    permutes and in-lane shuffles (six operations per four points), and back for the outputs;
//  - the points' finiteness from their exponent fields by integer compares (immune to
//    -ffinite-math-only);
//  - the cache lines of points and outputs requested 256 points ahead, as the AVX-512 kernel.
//
// Compiled where the build targets AVX2 and FMA, or, with runtime dispatch
// (hamilton/dispatch.hpp), as a clone for CPUs that have them (HAMILTON_AVX2_KERNELS,
// core/config.hpp). GCC and Clang.
#pragma once

#include <hamilton/core/config.hpp>
#include <hamilton/kernels/fused_segment.hpp>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#if HAMILTON_AVX2_KERNELS
#include <immintrin.h>

namespace hamilton {
namespace detail {
namespace avx2_georeference {

/// Lanes<G> of __m256d (G groups of four points), their operations (kernels/fused_segment.hpp)
/// and the fused loop's formula on them.
HAMILTON_DEFINE_FUSED_LANES(HAMILTON_AVX2_KERNEL, __m256d, _mm256_set1_pd, _mm256_mul_pd, _mm256_add_pd, _mm256_sub_pd,
                            _mm256_fmadd_pd, _mm256_fmsub_pd)
HAMILTON_DEFINE_FUSED_POINTS(HAMILTON_AVX2_KERNEL)

/// Four doubles from p: loaded, or four floats widened (exactly).
template <typename S>
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d load4(const S* p) {
  if constexpr (std::is_same_v<S, double>) {
    return _mm256_loadu_pd(p);
  } else {
    return _mm256_cvtps_pd(_mm_loadu_ps(p));
  }
}

/// Four doubles into o: stored, or narrowed to float as narrow_to does (rounded to nearest;
/// beyond ±FLT_MAX, ±∞).
template <typename Q>
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) void store4(Q* o, __m256d x) {
  if constexpr (std::is_same_v<Q, double>) {
    _mm256_storeu_pd(o, x);
  } else {
    const __m256d big = _mm256_set1_pd(double(std::numeric_limits<float>::max()));
    const __m256d inf = _mm256_set1_pd(std::numeric_limits<double>::infinity());
    x = _mm256_blendv_pd(x, inf, _mm256_cmp_pd(x, big, _CMP_GT_OQ));
    x = _mm256_blendv_pd(x, _mm256_sub_pd(_mm256_setzero_pd(), inf),
                         _mm256_cmp_pd(x, _mm256_sub_pd(_mm256_setzero_pd(), big), _CMP_LT_OQ));
    _mm_storeu_ps(o, _mm256_cvtpd_ps(x));
  }
}

/// All ones in the 64-bit lanes of x that are infinite or NaN (the exponent field all ones).
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256i non_finite(__m256d x) {
  const __m256i e = _mm256_set1_epi64x(0x7FF0000000000000ll);
  return _mm256_cmpeq_epi64(_mm256_and_si256(_mm256_castpd_si256(x), e), e);
}

/// 4G points: times t, points p and outputs o as 12G scalars each (x y z interleaved; S and
/// Q float or double, the arithmetic in double). Non-finite point components set lanes of
/// `bad`. The segment's constants are read through k (broadcast operands).
template <bool tiny, std::size_t G, typename S, typename Q>
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) void points4(const FusedSegment& k, const double* t, const S* p,
                                                                 Q* o, __m256i& bad) {
  Lanes<G> tv, px, py, pz;
  for (std::size_t i = 0; i < G; ++i) {
    tv.v[i] = _mm256_loadu_pd(t + 4 * i);
    const S* q = p + 12 * i;
    const __m256d a0 = load4(q), a1 = load4(q + 4), a2 = load4(q + 8);
    // a0 = x0 y0 | z0 x1, a1 = y1 z1 | x2 y2, a2 = z2 x3 | y3 z3.
    const __m256d b0 = _mm256_permute2f128_pd(a0, a1, 0x30);  // x0 y0 | x2 y2
    const __m256d b1 = _mm256_permute2f128_pd(a0, a2, 0x21);  // z0 x1 | z2 x3
    const __m256d b2 = _mm256_permute2f128_pd(a1, a2, 0x30);  // y1 z1 | y3 z3
    px.v[i] = _mm256_shuffle_pd(b0, b1, 0xA);
    py.v[i] = _mm256_shuffle_pd(b0, b2, 0x5);
    pz.v[i] = _mm256_shuffle_pd(b1, b2, 0xA);
    bad = _mm256_or_si256(bad, _mm256_or_si256(non_finite(px.v[i]), _mm256_or_si256(non_finite(py.v[i]),
                                                                                     non_finite(pz.v[i]))));
  }
  Lanes<G> X, Y, Z;
  fused_points<tiny>(k, tv, px, py, pz, X, Y, Z);
  for (std::size_t i = 0; i < G; ++i) {
    const __m256d b0 = _mm256_shuffle_pd(X.v[i], Y.v[i], 0x0);  // x0 y0 | x2 y2
    const __m256d b1 = _mm256_shuffle_pd(Z.v[i], X.v[i], 0xA);  // z0 x1 | z2 x3
    const __m256d b2 = _mm256_shuffle_pd(Y.v[i], Z.v[i], 0xF);  // y1 z1 | y3 z3
    Q* q = o + 12 * i;
    store4(q, _mm256_permute2f128_pd(b0, b1, 0x20));
    store4(q + 4, _mm256_permute2f128_pd(b2, b0, 0x30));
    store4(q + 8, _mm256_permute2f128_pd(b1, b2, 0x31));
  }
}

/// How far ahead of the loop the points' and outputs' cache lines are requested, in points.
inline constexpr std::size_t prefetch_distance = 256;

/// The fused loop on the first m − m mod 4 of m points of one segment (times t, points p and
/// outputs o as 3m scalars, float or double); whether some point among them had a non-finite
/// component. `ahead`: how many points the arrays hold from p and o on (≥ m), the bound of
/// the prefetches.
template <bool tiny, typename S, typename Q>
HAMILTON_AVX2_KERNEL __attribute__((noinline)) bool run(const FusedSegment& k, const double* t, const S* p, Q* o,
                                                        std::size_t m, std::size_t ahead) {
  __m256i bad = _mm256_setzero_si256();
  std::size_t j = 0;
  for (; j + 8 <= m; j += 8) {
    if (j + prefetch_distance + 8 <= ahead) {  // 8 points: 24 scalars, 1.5 or 3 cache lines
      const char* pp = reinterpret_cast<const char*>(p + 3 * (j + prefetch_distance));
      const char* po = reinterpret_cast<const char*>(o + 3 * (j + prefetch_distance));
      for (std::size_t l = 0; l < 24 * sizeof(S); l += 64) _mm_prefetch(pp + l, _MM_HINT_T0);
      for (std::size_t l = 0; l < 24 * sizeof(Q); l += 64) _mm_prefetch(po + l, _MM_HINT_T0);
    }
    // (One group of four at a time: two interleaved, as on AVX-512, spill in sixteen
    // registers; 3.22 against 3.10 ms per 10⁶ double points, bench_georeference.)
    points4<tiny, 1>(k, t + j, p + 3 * j, o + 3 * j, bad);
    points4<tiny, 1>(k, t + j + 4, p + 3 * j + 12, o + 3 * j + 12, bad);
  }
  if (j + 4 <= m) points4<tiny, 1>(k, t + j, p + 3 * j, o + 3 * j, bad);
  return _mm256_testz_si256(bad, bad) == 0;
}

}  // namespace avx2_georeference
}  // namespace detail
}  // namespace hamilton

#endif  // HAMILTON_AVX2_KERNELS
