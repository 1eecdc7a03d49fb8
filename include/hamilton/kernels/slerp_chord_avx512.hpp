// hamilton/kernels/slerp_chord_avx512.hpp — float SLERP sixteen elements at a time in
// AVX-512 registers: the chord polynomial of kernels/slerp_chord.hpp (no square root, no
// division, no inverse trigonometric function), the operations of slerp_by_chord in its order
// and without FMA, so bit for bit the same as slerp_by_chord and as slerp() in baseline x86-64
// builds (kernels/slerp_sse2.hpp). It reports the elements outside its range; the caller
// (impl/batch_slerp_kernels.hpp) computes those by the general form.
//
// Compiled where the build targets AVX-512 (F, VL, DQ, BW), or, with runtime dispatch
// (hamilton/dispatch.hpp), as a clone for CPUs that have it (HAMILTON_AVX512_KERNELS,
// core/config.hpp). GCC and Clang.
#pragma once

#include <hamilton/core/config.hpp>
#include <hamilton/kernels/slerp_chord.hpp>

#include <cstddef>
#include <cstdint>

#if HAMILTON_AVX512_KERNELS
#include <immintrin.h>

namespace hamilton {
namespace detail {
namespace avx512_slerp {

/// (The zero-masked forms below with a full mask compile to the plain instructions; GCC 12's
/// unmasked _mm512_unpack*, _mm512_min_ps and _mm512_permutexvar_ps trip -Wuninitialized in
/// its own header, GCC bug 105593.)
///
/// Four registers of four float quaternions each (register k, 128-bit lane l: quaternion
/// 4k + l) into w, x, y, z, and back: lane p = 4l + k of each component register holds
/// element 4k + l (a 4×4 transposition in every 128-bit lane, its own inverse).
#define HAMILTON_SLERP_TRANSPOSE4(r0, r1, r2, r3, o0, o1, o2, o3)                                          \
  do {                                                                                                   \
    const __m512 t0_ = _mm512_maskz_unpacklo_ps(0xFFFF, r0, r1), t1_ = _mm512_maskz_unpackhi_ps(0xFFFF, r0, r1); \
    const __m512 t2_ = _mm512_maskz_unpacklo_ps(0xFFFF, r2, r3), t3_ = _mm512_maskz_unpackhi_ps(0xFFFF, r2, r3); \
    o0 = _mm512_castpd_ps(_mm512_maskz_unpacklo_pd(0xFF, _mm512_castps_pd(t0_), _mm512_castps_pd(t2_)));   \
    o1 = _mm512_castpd_ps(_mm512_maskz_unpackhi_pd(0xFF, _mm512_castps_pd(t0_), _mm512_castps_pd(t2_)));   \
    o2 = _mm512_castpd_ps(_mm512_maskz_unpacklo_pd(0xFF, _mm512_castps_pd(t1_), _mm512_castps_pd(t3_)));   \
    o3 = _mm512_castpd_ps(_mm512_maskz_unpackhi_pd(0xFF, _mm512_castps_pd(t1_), _mm512_castps_pd(t3_)));   \
  } while (false)

/// slerp_chord_coefficient for sixteen A and w (see kernels/slerp_chord.hpp).
#define HAMILTON_SLERP_CHORD_COEFFICIENT(A, A2, A4, w, w_or_ends, k)                                        \
  do {                                                                                                   \
    using C_ = SlerpChordFloat;                                                                          \
    const __m512 u_ = _mm512_mul_ps(w, w);                                                               \
    const __m512 h1_ = _mm512_add_ps(_mm512_set1_ps(C_::h1[0]), _mm512_mul_ps(u_, _mm512_set1_ps(C_::h1[1]))); \
    const __m512 h2_ = _mm512_add_ps(                                                                    \
        _mm512_set1_ps(C_::h2[0]),                                                                       \
        _mm512_mul_ps(u_, _mm512_add_ps(_mm512_set1_ps(C_::h2[1]), _mm512_mul_ps(u_, _mm512_set1_ps(C_::h2[2]))))); \
    const __m512 h3_ = _mm512_add_ps(                                                                    \
        _mm512_set1_ps(C_::h3[0]),                                                                       \
        _mm512_mul_ps(u_, _mm512_add_ps(_mm512_set1_ps(C_::h3[1]), _mm512_mul_ps(u_, _mm512_set1_ps(C_::h3[2]))))); \
    const __m512 h4_ = _mm512_add_ps(_mm512_set1_ps(C_::h4[0]), _mm512_mul_ps(u_, _mm512_set1_ps(C_::h4[1]))); \
    const __m512 w1u_ = _mm512_mul_ps(w, _mm512_sub_ps(_mm512_set1_ps(1.0f), u_));                       \
    const __m512 p_low_ = _mm512_add_ps(_mm512_set1_ps(C_::h0), _mm512_mul_ps(A, h1_));                  \
    const __m512 p_high_ = _mm512_add_ps(h2_, _mm512_mul_ps(A, h3_));                                    \
    const __m512 H_ = _mm512_add_ps(_mm512_add_ps(p_low_, _mm512_mul_ps(A4, h4_)), _mm512_mul_ps(A2, p_high_)); \
    k = _mm512_add_ps(w_or_ends, _mm512_mul_ps(_mm512_mul_ps(w1u_, A), H_));                             \
  } while (false)

/// Sixteen slerps: q1 from a, q2 from b (sixteen quaternions each, w x y z), t from t, into
/// out. Returns the mask of the elements outside the chord polynomial's range (bit j:
/// element j), whose outputs the caller computes; where that is all sixteen, out is not
/// written.
HAMILTON_AVX512_KERNEL __attribute__((always_inline)) std::uint32_t slerp16(const float* a, const float* b, const float* t, float* out) {
  __m512 aw, ax, ay, az, bw, bx, by, bz;
  HAMILTON_SLERP_TRANSPOSE4(_mm512_loadu_ps(a), _mm512_loadu_ps(a + 16), _mm512_loadu_ps(a + 32),
                            _mm512_loadu_ps(a + 48), aw, ax, ay, az);
  HAMILTON_SLERP_TRANSPOSE4(_mm512_loadu_ps(b), _mm512_loadu_ps(b + 16), _mm512_loadu_ps(b + 32),
                            _mm512_loadu_ps(b + 48), bw, bx, by, bz);
  // t in the same order: lane p = 4l + k takes element 4k + l.
  const __m512i order = _mm512_setr_epi32(0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15);
  const __m512 tv = _mm512_maskz_permutexvar_ps(0xFFFF, order, _mm512_loadu_ps(t));
  const __m512 mw = _mm512_sub_ps(aw, bw), mx = _mm512_sub_ps(ax, bx);
  const __m512 my = _mm512_sub_ps(ay, by), mz = _mm512_sub_ps(az, bz);
  const __m512 sw = _mm512_add_ps(aw, bw), sx = _mm512_add_ps(ax, bx);
  const __m512 sy = _mm512_add_ps(ay, by), sz = _mm512_add_ps(az, bz);
  const __m512 minus = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(mw, mw), _mm512_mul_ps(my, my)),
                                     _mm512_add_ps(_mm512_mul_ps(mx, mx), _mm512_mul_ps(mz, mz)));
  const __m512 plus = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(sw, sw), _mm512_mul_ps(sy, sy)),
                                    _mm512_add_ps(_mm512_mul_ps(sx, sx), _mm512_mul_ps(sz, sz)));
  const __m512 A = _mm512_maskz_min_ps(0xFFFF, minus, plus);  // minus < plus ? minus : plus
  const __m512 one = _mm512_set1_ps(1.0f);
  const __m512 zero = _mm512_setzero_ps();
  // In range: t ∈ [0, 1] and A ≤ 2 − √2 (false for NaN).
  const __mmask16 in_range = _mm512_cmp_ps_mask(tv, zero, _CMP_GE_OQ) & _mm512_cmp_ps_mask(tv, one, _CMP_LE_OQ) &
                             _mm512_cmp_ps_mask(A, _mm512_set1_ps(SlerpChordFloat::max_chord2), _CMP_LE_OQ);
  if (in_range == 0) return 0xFFFFu;  // (nothing stored: the caller computes all sixteen)
  const __mmask16 flip = _mm512_cmp_ps_mask(minus, plus, _CMP_GT_OQ);
  const __mmask16 equal_ends = _mm512_cmp_ps_mask(tv, one, _CMP_NEQ_UQ) & _mm512_cmp_ps_mask(A, zero, _CMP_EQ_OQ);
  const __m512 w0 = _mm512_sub_ps(one, tv);
  const __m512 A2 = _mm512_mul_ps(A, A);
  const __m512 A4 = _mm512_mul_ps(A2, A2);
  __m512 k0, k1;
  HAMILTON_SLERP_CHORD_COEFFICIENT(A, A2, A4, w0, _mm512_mask_blend_ps(equal_ends, w0, one), k0);
  HAMILTON_SLERP_CHORD_COEFFICIENT(A, A2, A4, tv, _mm512_mask_blend_ps(equal_ends, tv, zero), k1);
  // k1 · (−q2) = (−k1) · q2 exactly: the shorter arc by the sign of one coefficient.
  const __m512 k1s = _mm512_mask_xor_ps(k1, flip, k1, _mm512_set1_ps(-0.0f));
  __m512 rw = _mm512_add_ps(_mm512_mul_ps(k0, aw), _mm512_mul_ps(k1s, bw));
  __m512 rx = _mm512_add_ps(_mm512_mul_ps(k0, ax), _mm512_mul_ps(k1s, bx));
  __m512 ry = _mm512_add_ps(_mm512_mul_ps(k0, ay), _mm512_mul_ps(k1s, by));
  __m512 rz = _mm512_add_ps(_mm512_mul_ps(k0, az), _mm512_mul_ps(k1s, bz));
  __m512 o0, o1, o2, o3;
  HAMILTON_SLERP_TRANSPOSE4(rw, rx, ry, rz, o0, o1, o2, o3);
  _mm512_storeu_ps(out, o0);
  _mm512_storeu_ps(out + 16, o1);
  _mm512_storeu_ps(out + 32, o2);
  _mm512_storeu_ps(out + 48, o3);
  // The mask in element order: bit p = 4l + k is element 4k + l.
  const std::uint32_t lanes = static_cast<std::uint32_t>(static_cast<__mmask16>(~in_range));
  std::uint32_t elements = 0;
  if (lanes != 0) {
    for (std::uint32_t p = 0; p < 16; ++p) {
      if ((lanes >> p) & 1u) elements |= 1u << (4 * (p % 4) + p / 4);
    }
  }
  return elements;
}

#undef HAMILTON_SLERP_TRANSPOSE4
#undef HAMILTON_SLERP_CHORD_COEFFICIENT

}  // namespace avx512_slerp
}  // namespace detail
}  // namespace hamilton

#endif  // HAMILTON_AVX512_KERNELS
