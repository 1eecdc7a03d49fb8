// hamilton/kernels/georeference_avx512.hpp — georeference.hpp's fused loop (sorted double
// times, float or double points and outputs, segments within its series) sixteen points at
// a time in AVX-512 registers, in double. The plain loop's formula (fused_forward_run) with
// its products and sums contracted into FMA where one feeds the other: 68 operations per
// point where the plain loop has 103, and results within 2 eps of |R r + a| + |r_ins − o|
// of it (float outputs: that and their own rounding, narrowed as narrow_to does), the same
// 4 eps bound against long double (tests/test_georeference.cpp). What else it does that
// GCC's vectorisation of the plain loop did not (docs/georeferencing.md has the figures):
//  - the segment's 36 constants read as broadcast operands of the arithmetic, where GCC
//    kept them in registers and spilled most of them to the stack;
//  - two groups of eight points interleaved, each operation applied to both before the
//    next, so that the out-of-order window holds independent work;
//  - the points' and outputs' cache lines requested 256 points ahead (6 KiB of doubles):
//    without it, a loop whose arithmetic is the time left the processor's prefetchers to
//    bring them late, and the 10⁶-point time moved by 30% with where the arrays lay;
//  - the points' finiteness by vfpclasspd into a mask.
//
// Compiled where the build targets AVX-512 (F, VL, DQ, BW), or, with runtime dispatch
// (hamilton/dispatch.hpp), as a clone for CPUs that have it (HAMILTON_AVX512_KERNELS,
// core/config.hpp). GCC and Clang.
#pragma once

#include <hamilton/core/config.hpp>
#include <hamilton/kernels/fused_segment.hpp>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#if HAMILTON_AVX512_KERNELS
#include <immintrin.h>

namespace hamilton {
namespace detail {
namespace avx512_georeference {

/// Lanes<G> of __m512d (G groups of eight points), their operations (kernels/fused_segment.hpp)
/// and the fused loop's formula on them.
HAMILTON_DEFINE_FUSED_LANES(HAMILTON_AVX512_KERNEL, __m512d, _mm512_set1_pd, _mm512_mul_pd, _mm512_add_pd, _mm512_sub_pd,
                            _mm512_fmadd_pd, _mm512_fmsub_pd)
HAMILTON_DEFINE_FUSED_POINTS(HAMILTON_AVX512_KERNEL)

/// Eight doubles from p: loaded, or eight floats widened (exactly).
template <typename S>
HAMILTON_AVX512_KERNEL __attribute__((always_inline)) __m512d load8(const S* p) {
  if constexpr (std::is_same_v<S, double>) {
    return _mm512_loadu_pd(p);
  } else {
    return _mm512_maskz_cvtps_pd(0xFF, _mm256_loadu_ps(p));  // (GCC bug 105593: the unmasked form warns)
  }
}

/// Eight doubles into o: stored, or narrowed to float as narrow_to does (rounded to nearest;
/// beyond ±FLT_MAX, ±∞).
template <typename Q>
HAMILTON_AVX512_KERNEL __attribute__((always_inline)) void store8(Q* o, __m512d x) {
  if constexpr (std::is_same_v<Q, double>) {
    _mm512_storeu_pd(o, x);
  } else {
    const __m512d big = _mm512_set1_pd(double(std::numeric_limits<float>::max()));
    __m256 f = _mm512_maskz_cvtpd_ps(0xFF, x);
    f = _mm256_mask_mov_ps(f, _mm512_cmp_pd_mask(x, big, _CMP_GT_OQ),
                           _mm256_set1_ps(std::numeric_limits<float>::infinity()));
    f = _mm256_mask_mov_ps(f, _mm512_cmp_pd_mask(x, _mm512_sub_pd(_mm512_setzero_pd(), big), _CMP_LT_OQ),
                           _mm256_set1_ps(-std::numeric_limits<float>::infinity()));
    _mm256_storeu_ps(o, f);
  }
}

/// 8G points: times t, points p and outputs o as 24G scalars each (x y z interleaved; S and
/// Q float or double, the arithmetic in double). Non-finite point components set their lanes
/// in `bad`. The segment's constants are read through k inside the loop (the outputs may
/// alias them as far as the compiler knows), so that they are broadcast operands rather than
/// registers spilled to the stack.
template <bool tiny, std::size_t G, typename S, typename Q>
HAMILTON_AVX512_KERNEL __attribute__((always_inline)) void points8(const FusedSegment& k, const double* t,
                                                                                 const S* p, Q* o, __mmask8& bad) {
  Lanes<G> tv, px, py, pz;
  for (std::size_t i = 0; i < G; ++i) {
    tv.v[i] = _mm512_loadu_pd(t + 8 * i);
    const S* q = p + 24 * i;
    const __m512d a0 = load8(q), a1 = load8(q + 8), a2 = load8(q + 16);
    // a0 = x0 y0 z0 x1 y1 z1 x2 y2, a1 = z2 x3 y3 z3 x4 y4 z4 x5, a2 = y5 z5 x6 y6 z6 x7 y7 z7.
    px.v[i] = _mm512_permutex2var_pd(_mm512_permutex2var_pd(a0, _mm512_setr_epi64(0, 3, 6, 9, 12, 15, 0, 0), a1),
                                     _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 10, 13), a2);
    py.v[i] = _mm512_permutex2var_pd(_mm512_permutex2var_pd(a0, _mm512_setr_epi64(1, 4, 7, 10, 13, 0, 0, 0), a1),
                                     _mm512_setr_epi64(0, 1, 2, 3, 4, 8, 11, 14), a2);
    pz.v[i] = _mm512_permutex2var_pd(_mm512_permutex2var_pd(a0, _mm512_setr_epi64(2, 5, 8, 11, 14, 0, 0, 0), a1),
                                     _mm512_setr_epi64(0, 1, 2, 3, 4, 9, 12, 15), a2);
    // NaN (quiet 0x01, signalling 0x80) or ±Inf (0x08, 0x10).
    bad = static_cast<__mmask8>(bad | _mm512_fpclass_pd_mask(px.v[i], 0x99) | _mm512_fpclass_pd_mask(py.v[i], 0x99) |
                                _mm512_fpclass_pd_mask(pz.v[i], 0x99));
  }
  Lanes<G> X, Y, Z;
  fused_points<tiny>(k, tv, px, py, pz, X, Y, Z);
  for (std::size_t i = 0; i < G; ++i) {
    // o0 = x0 y0 z0 x1 y1 z1 x2 y2, o1 = z2 x3 y3 z3 x4 y4 z4 x5, o2 = y5 z5 x6 y6 z6 x7 y7 z7.
    const __m512d xy0 = _mm512_permutex2var_pd(X.v[i], _mm512_setr_epi64(0, 8, 0, 1, 9, 1, 2, 10), Y.v[i]);
    const __m512d xy1 = _mm512_permutex2var_pd(X.v[i], _mm512_setr_epi64(0, 3, 11, 0, 4, 12, 0, 5), Y.v[i]);
    const __m512d xy2 = _mm512_permutex2var_pd(X.v[i], _mm512_setr_epi64(13, 0, 6, 14, 0, 7, 15, 0), Y.v[i]);
    Q* q = o + 24 * i;
    store8(q, _mm512_mask_permutexvar_pd(xy0, 0x24, _mm512_setr_epi64(0, 0, 0, 0, 0, 1, 0, 0), Z.v[i]));
    store8(q + 8, _mm512_mask_permutexvar_pd(xy1, 0x49, _mm512_setr_epi64(2, 0, 0, 3, 0, 0, 4, 0), Z.v[i]));
    store8(q + 16, _mm512_mask_permutexvar_pd(xy2, 0x92, _mm512_setr_epi64(0, 5, 0, 0, 6, 0, 0, 7), Z.v[i]));
  }
}

/// How far ahead of the loop the points' and outputs' cache lines are requested, in points.
inline constexpr std::size_t prefetch_distance = 256;

/// The fused loop on the first m − m mod 8 of m points of one segment (times t, points p and
/// outputs o as 3m scalars, float or double); whether some point among them had a non-finite
/// component. `ahead`: how many points the arrays hold from p and o on (≥ m), the bound of
/// the prefetches.
template <bool tiny, typename S, typename Q>
HAMILTON_AVX512_KERNEL __attribute__((noinline)) bool run(const FusedSegment& k, const double* t,
                                                                        const S* p, Q* o, std::size_t m,
                                                                        std::size_t ahead) {
  __mmask8 bad = 0;
  std::size_t j = 0;
  for (; j + 16 <= m; j += 16) {
    if (j + prefetch_distance + 16 <= ahead) {  // 16 points: 48 scalars, 3 or 6 cache lines
      const char* pp = reinterpret_cast<const char*>(p + 3 * (j + prefetch_distance));
      const char* po = reinterpret_cast<const char*>(o + 3 * (j + prefetch_distance));
      for (std::size_t l = 0; l < 48 * sizeof(S); l += 64) _mm_prefetch(pp + l, _MM_HINT_T0);
      for (std::size_t l = 0; l < 48 * sizeof(Q); l += 64) _mm_prefetch(po + l, _MM_HINT_T0);
    }
    points8<tiny, 2>(k, t + j, p + 3 * j, o + 3 * j, bad);
  }
  if (j + 8 <= m) points8<tiny, 1>(k, t + j, p + 3 * j, o + 3 * j, bad);
  return bad != 0;
}

}  // namespace avx512_georeference
}  // namespace detail
}  // namespace hamilton

#endif  // HAMILTON_AVX512_KERNELS
