// hamilton/kernels/slerp_chord_avx2.hpp — float SLERP eight elements at a time in AVX2
// registers: the chord polynomial of kernels/slerp_chord.hpp, as the AVX-512 kernel
// (kernels/slerp_chord_avx512.hpp) evaluates it in sixteen lanes: slerp_by_chord's operations
// in its order and without FMA, so bit for bit the same as slerp_by_chord and as slerp() in
// baseline x86-64 builds (kernels/slerp_sse2.hpp). It reports the elements outside its range;
// the caller (impl/batch_slerp_kernels.hpp) computes those by the general form.
//
// Compiled where the build targets AVX2 and FMA, or, with runtime dispatch
// (hamilton/dispatch.hpp), as a clone for CPUs that have them (HAMILTON_AVX2_KERNELS,
// core/config.hpp). GCC and Clang.
#pragma once

#include <hamilton/core/config.hpp>
#include <hamilton/kernels/slerp_chord.hpp>

#include <cstdint>

#if HAMILTON_AVX2_KERNELS
#include <immintrin.h>

namespace hamilton {
namespace detail {
namespace avx2_slerp {

/// Four registers of two float quaternions each (register k, 128-bit lane l: quaternion
/// 2k + l) into w, x, y, z, and back: lane p = 4l + k of each component register holds
/// element 2k + l (a 4×4 transposition in each 128-bit lane, its own inverse).
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) void transpose4(__m256 r0, __m256 r1, __m256 r2, __m256 r3,
                                                                    __m256& o0, __m256& o1, __m256& o2, __m256& o3) {
  const __m256 t0 = _mm256_unpacklo_ps(r0, r1), t1 = _mm256_unpackhi_ps(r0, r1);
  const __m256 t2 = _mm256_unpacklo_ps(r2, r3), t3 = _mm256_unpackhi_ps(r2, r3);
  o0 = _mm256_castpd_ps(_mm256_unpacklo_pd(_mm256_castps_pd(t0), _mm256_castps_pd(t2)));
  o1 = _mm256_castpd_ps(_mm256_unpackhi_pd(_mm256_castps_pd(t0), _mm256_castps_pd(t2)));
  o2 = _mm256_castpd_ps(_mm256_unpacklo_pd(_mm256_castps_pd(t1), _mm256_castps_pd(t3)));
  o3 = _mm256_castpd_ps(_mm256_unpackhi_pd(_mm256_castps_pd(t1), _mm256_castps_pd(t3)));
}

/// slerp_chord_coefficient for eight A and w (see kernels/slerp_chord.hpp), in its order.
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256 chord_coefficient(__m256 A, __m256 A2, __m256 A4, __m256 w,
                                                                             __m256 w_or_ends) {
  using C = SlerpChordFloat;
  // (No helper lambda: a lambda does not take the kernel's target attribute.)
  const __m256 u = _mm256_mul_ps(w, w);
  const __m256 h1 = _mm256_add_ps(_mm256_set1_ps(C::h1[0]), _mm256_mul_ps(u, _mm256_set1_ps(C::h1[1])));
  const __m256 h2 = _mm256_add_ps(_mm256_set1_ps(C::h2[0]), _mm256_mul_ps(u, _mm256_add_ps(_mm256_set1_ps(C::h2[1]), _mm256_mul_ps(u, _mm256_set1_ps(C::h2[2])))));
  const __m256 h3 = _mm256_add_ps(_mm256_set1_ps(C::h3[0]), _mm256_mul_ps(u, _mm256_add_ps(_mm256_set1_ps(C::h3[1]), _mm256_mul_ps(u, _mm256_set1_ps(C::h3[2])))));
  const __m256 h4 = _mm256_add_ps(_mm256_set1_ps(C::h4[0]), _mm256_mul_ps(u, _mm256_set1_ps(C::h4[1])));
  const __m256 w1u = _mm256_mul_ps(w, _mm256_sub_ps(_mm256_set1_ps(1.0f), u));
  const __m256 p_low = _mm256_add_ps(_mm256_set1_ps(C::h0), _mm256_mul_ps(A, h1));
  const __m256 p_high = _mm256_add_ps(h2, _mm256_mul_ps(A, h3));
  const __m256 H = _mm256_add_ps(_mm256_add_ps(p_low, _mm256_mul_ps(A4, h4)), _mm256_mul_ps(A2, p_high));
  return _mm256_add_ps(w_or_ends, _mm256_mul_ps(_mm256_mul_ps(w1u, A), H));
}

/// Eight slerps: q1 from a, q2 from b (eight quaternions each, w x y z), t from t, into out.
/// Returns the mask of the elements outside the chord polynomial's range (bit j: element j),
/// whose outputs the caller computes; where that is all eight, out is not written.
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) std::uint32_t slerp8(const float* a, const float* b, const float* t,
                                                                         float* out) {
  __m256 aw, ax, ay, az, bw, bx, by, bz;
  transpose4(_mm256_loadu_ps(a), _mm256_loadu_ps(a + 8), _mm256_loadu_ps(a + 16), _mm256_loadu_ps(a + 24), aw, ax,
             ay, az);
  transpose4(_mm256_loadu_ps(b), _mm256_loadu_ps(b + 8), _mm256_loadu_ps(b + 16), _mm256_loadu_ps(b + 24), bw, bx,
             by, bz);
  // t in the same order: lane p = 4l + k takes element 2k + l.
  const __m256 tv = _mm256_permutevar8x32_ps(_mm256_loadu_ps(t), _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7));
  const __m256 mw = _mm256_sub_ps(aw, bw), mx = _mm256_sub_ps(ax, bx);
  const __m256 my = _mm256_sub_ps(ay, by), mz = _mm256_sub_ps(az, bz);
  const __m256 sw = _mm256_add_ps(aw, bw), sx = _mm256_add_ps(ax, bx);
  const __m256 sy = _mm256_add_ps(ay, by), sz = _mm256_add_ps(az, bz);
  const __m256 minus = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(mw, mw), _mm256_mul_ps(my, my)),
                                     _mm256_add_ps(_mm256_mul_ps(mx, mx), _mm256_mul_ps(mz, mz)));
  const __m256 plus = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(sw, sw), _mm256_mul_ps(sy, sy)),
                                    _mm256_add_ps(_mm256_mul_ps(sx, sx), _mm256_mul_ps(sz, sz)));
  // minus < plus ? minus : plus, as slerp_by_chord selects (minps takes the second operand
  // unless the first is less).
  const __m256 A = _mm256_min_ps(minus, plus);
  const __m256 one = _mm256_set1_ps(1.0f);
  const __m256 zero = _mm256_setzero_ps();
  // In range: t ∈ [0, 1] and A ≤ 2 − √2 (false for NaN).
  const __m256 in_range = _mm256_and_ps(
      _mm256_and_ps(_mm256_cmp_ps(tv, zero, _CMP_GE_OQ), _mm256_cmp_ps(tv, one, _CMP_LE_OQ)),
      _mm256_cmp_ps(A, _mm256_set1_ps(SlerpChordFloat::max_chord2), _CMP_LE_OQ));
  const auto lanes_in = static_cast<std::uint32_t>(_mm256_movemask_ps(in_range));
  if (lanes_in == 0) return 0xFFu;  // (nothing stored: the caller computes all eight)
  const __m256 flip = _mm256_cmp_ps(minus, plus, _CMP_GT_OQ);
  const __m256 equal_ends = _mm256_and_ps(_mm256_cmp_ps(tv, one, _CMP_NEQ_UQ), _mm256_cmp_ps(A, zero, _CMP_EQ_OQ));
  const __m256 w0 = _mm256_sub_ps(one, tv);
  const __m256 A2 = _mm256_mul_ps(A, A);
  const __m256 A4 = _mm256_mul_ps(A2, A2);
  const __m256 k0 = chord_coefficient(A, A2, A4, w0, _mm256_blendv_ps(w0, one, equal_ends));
  const __m256 k1 = chord_coefficient(A, A2, A4, tv, _mm256_blendv_ps(tv, zero, equal_ends));
  // k1 · (−q2) = (−k1) · q2 exactly: the shorter arc by the sign of one coefficient.
  const __m256 k1s = _mm256_xor_ps(k1, _mm256_and_ps(flip, _mm256_set1_ps(-0.0f)));
  const __m256 rw = _mm256_add_ps(_mm256_mul_ps(k0, aw), _mm256_mul_ps(k1s, bw));
  const __m256 rx = _mm256_add_ps(_mm256_mul_ps(k0, ax), _mm256_mul_ps(k1s, bx));
  const __m256 ry = _mm256_add_ps(_mm256_mul_ps(k0, ay), _mm256_mul_ps(k1s, by));
  const __m256 rz = _mm256_add_ps(_mm256_mul_ps(k0, az), _mm256_mul_ps(k1s, bz));
  __m256 o0, o1, o2, o3;
  transpose4(rw, rx, ry, rz, o0, o1, o2, o3);
  _mm256_storeu_ps(out, o0);
  _mm256_storeu_ps(out + 8, o1);
  _mm256_storeu_ps(out + 16, o2);
  _mm256_storeu_ps(out + 24, o3);
  // The mask in element order: bit p = 4l + k is element 2k + l.
  const std::uint32_t lanes = ~lanes_in & 0xFFu;
  std::uint32_t elements = 0;
  if (lanes != 0) {
    for (std::uint32_t p = 0; p < 8; ++p) {
      if ((lanes >> p) & 1u) elements |= 1u << (2 * (p % 4) + p / 4);
    }
  }
  return elements;
}

}  // namespace avx2_slerp
}  // namespace detail
}  // namespace hamilton

#endif  // HAMILTON_AVX2_KERNELS
