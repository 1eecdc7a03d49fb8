// hamilton/kernels/slerp_chord_double_avx512.hpp — double SLERP eight elements at a time in
// AVX-512 registers: kernels/slerp_chord_double_avx2.hpp's kernel (slerp()'s baseline A/B
// form, its operations in its order and without FMA, so bit for bit slerp() in a baseline
// x86-64 build for t ∈ [0, 1] and attitudes within 90°) in eight lanes, its selects as mask
// operations. It reports the other elements, which the caller (impl/batch_slerp_kernels.hpp)
// computes. Four lanes at a time on AVX-512 had taken 5.7 µs per 1024 elements, 0.18 of
// Eigen's loop; eight, 4.3 µs and 0.14 (bench_slerp, batch_slerp/double/1024). GCC 12's
// unmasked insert, broadcast, extract, cast, min and max read _mm512_undefined_pd and then
// warn about it (bug 105593): the masked forms with every lane set, the same instructions.
//
// Compiled where the build targets AVX-512 (F, VL, DQ, BW), or as a clone for run-time
// dispatch (HAMILTON_AVX512_KERNELS, core/config.hpp). GCC and Clang.
#pragma once

#include <hamilton/core/config.hpp>
#include <hamilton/kernels/slerp_chord_double_avx2.hpp>

#include <cstdint>

#if HAMILTON_AVX512_KERNELS && HAMILTON_AVX2_KERNELS
#include <immintrin.h>

namespace hamilton {
namespace detail {
namespace avx512_slerp {

/// Eight double quaternions (w x y z each, 32 doubles) into w, x, y, z (lane j: element j).
HAMILTON_AVX512_KERNEL __attribute__((always_inline)) void load8d(const double* q, __m512d& w, __m512d& x,
                                                                  __m512d& y, __m512d& z) {
  __m256d w0, x0, y0, z0, w1, x1, y1, z1;
  avx2_slerp::transpose4d(_mm256_loadu_pd(q), _mm256_loadu_pd(q + 4), _mm256_loadu_pd(q + 8),
                          _mm256_loadu_pd(q + 12), w0, x0, y0, z0);
  avx2_slerp::transpose4d(_mm256_loadu_pd(q + 16), _mm256_loadu_pd(q + 20), _mm256_loadu_pd(q + 24),
                          _mm256_loadu_pd(q + 28), w1, x1, y1, z1);
  w = _mm512_maskz_insertf64x4(0xFF, _mm512_maskz_broadcast_f64x4(0xFF, w0), w1, 1);
  x = _mm512_maskz_insertf64x4(0xFF, _mm512_maskz_broadcast_f64x4(0xFF, x0), x1, 1);
  y = _mm512_maskz_insertf64x4(0xFF, _mm512_maskz_broadcast_f64x4(0xFF, y0), y1, 1);
  z = _mm512_maskz_insertf64x4(0xFF, _mm512_maskz_broadcast_f64x4(0xFF, z0), z1, 1);
}

/// P(z) of core/fast_trig.hpp's atan_polynomial for eight z, in its order.
HAMILTON_AVX512_KERNEL __attribute__((always_inline)) __m512d atan_polynomial8(__m512d z) {
  const __m512d z2 = _mm512_mul_pd(z, z);
  const __m512d z4 = _mm512_mul_pd(z2, z2);
  const __m512d z8 = _mm512_mul_pd(z4, z4);
  const __m512d a01 = _mm512_add_pd(_mm512_set1_pd(-0.3333333333333333), _mm512_mul_pd(z, _mm512_set1_pd(0.1999999999999552)));
  const __m512d a23 = _mm512_add_pd(_mm512_set1_pd(-0.14285714284666542), _mm512_mul_pd(z, _mm512_set1_pd(0.11111111015256361)));
  const __m512d a45 = _mm512_add_pd(_mm512_set1_pd(-0.09090904578123903), _mm512_mul_pd(z, _mm512_set1_pd(0.07692183190826087)));
  const __m512d a67 = _mm512_add_pd(_mm512_set1_pd(-0.06664511447381948), _mm512_mul_pd(z, _mm512_set1_pd(0.0585814891280221)));
  const __m512d a89 = _mm512_add_pd(_mm512_set1_pd(-0.0508544973794026), _mm512_mul_pd(z, _mm512_set1_pd(0.03923165829558719)));
  const __m512d a10 = _mm512_set1_pd(-0.01917688711906226);
  return _mm512_add_pd(_mm512_add_pd(_mm512_add_pd(a01, _mm512_mul_pd(z2, a23)),
                                     _mm512_mul_pd(z4, _mm512_add_pd(a45, _mm512_mul_pd(z2, a67)))),
                       _mm512_mul_pd(z8, _mm512_add_pd(a89, _mm512_mul_pd(z2, a10))));
}

/// sin(wθ)/sin θ = wk + (wk x²) P(x²) (kernels/slerp_sse2.hpp's sinc_tail), in its order.
HAMILTON_AVX512_KERNEL __attribute__((always_inline)) __m512d sinc_coefficient8(__m512d wk, __m512d x2) {
  const __m512d x4 = _mm512_mul_pd(x2, x2);
  const __m512d x8 = _mm512_mul_pd(x4, x4);
  const __m512d p01 = _mm512_add_pd(_mm512_set1_pd(-0.16666666666666666), _mm512_mul_pd(x2, _mm512_set1_pd(0.008333333333330948)));
  const __m512d p23 = _mm512_add_pd(_mm512_set1_pd(-0.00019841269836758574), _mm512_mul_pd(x2, _mm512_set1_pd(2.755731610255244e-06)));
  const __m512d p45 = _mm512_add_pd(_mm512_set1_pd(-2.5051131845003624e-08), _mm512_mul_pd(x2, _mm512_set1_pd(1.5918129294866608e-10)));
  const __m512d tail = _mm512_add_pd(_mm512_add_pd(p01, _mm512_mul_pd(x4, p23)), _mm512_mul_pd(x8, p45));
  return _mm512_add_pd(wk, _mm512_mul_pd(_mm512_mul_pd(wk, x2), tail));
}

/// Eight slerps: q1 from a, q2 from b (eight double quaternions each, w x y z), t from t, into
/// out. Returns the mask of the elements outside the kernel's range (bit j: element j), whose
/// outputs the caller computes; where that is all eight, out is not written.
HAMILTON_AVX512_KERNEL __attribute__((always_inline)) std::uint32_t slerp8d(const double* a, const double* b,
                                                                            const double* t, double* out) {
  __m512d aw, ax, ay, az, bw, bx, by, bz;
  load8d(a, aw, ax, ay, az);
  load8d(b, bw, bx, by, bz);
  const __m512d tv = _mm512_loadu_pd(t);
  // |q1 ∓ q2|², summed as avx2_slerp::chords4 sums them.
  const __m512d mw = _mm512_sub_pd(aw, bw), mx = _mm512_sub_pd(ax, bx);
  const __m512d my = _mm512_sub_pd(ay, by), mz = _mm512_sub_pd(az, bz);
  const __m512d sw = _mm512_add_pd(aw, bw), sx = _mm512_add_pd(ax, bx);
  const __m512d sy = _mm512_add_pd(ay, by), sz = _mm512_add_pd(az, bz);
  const __m512d minus = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(mw, mw), _mm512_mul_pd(my, my)),
                                      _mm512_add_pd(_mm512_mul_pd(mx, mx), _mm512_mul_pd(mz, mz)));
  const __m512d plus = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(sw, sw), _mm512_mul_pd(sy, sy)),
                                     _mm512_add_pd(_mm512_mul_pd(sx, sx), _mm512_mul_pd(sz, sz)));
  const __m512d A = _mm512_maskz_min_pd(0xFF, minus, plus);
  const __m512d one = _mm512_set1_pd(1.0);
  const __m512d zero = _mm512_setzero_pd();
  const __mmask8 in_range = static_cast<__mmask8>(
      _mm512_cmp_pd_mask(tv, zero, _CMP_GE_OQ) & _mm512_cmp_pd_mask(tv, one, _CMP_LE_OQ) &
      _mm512_cmp_pd_mask(A, _mm512_set1_pd(0.58578643762690495119831127579030192143), _CMP_LE_OQ));
  if (in_range == 0) return 0xFFu;
  const __m512d z = _mm512_div_pd(A, _mm512_maskz_max_pd(0xFF, minus, plus));
  const __mmask8 flip = _mm512_cmp_pd_mask(minus, plus, _CMP_GT_OQ);
  const __m512d P = atan_polynomial8(z);
  const __m512d g = _mm512_add_pd(one, _mm512_mul_pd(z, P));
  const __m512d g4 = _mm512_mul_pd(_mm512_set1_pd(4.0), _mm512_mul_pd(g, g));
  const __m512d Q = _mm512_add_pd(one, _mm512_mul_pd(P, _mm512_add_pd(one, z)));
  const __m512d w0 = _mm512_sub_pd(one, tv);
  const __mmask8 t_is_one = _mm512_cmp_pd_mask(tv, one, _CMP_EQ_OQ);
  const __mmask8 equal_ends = static_cast<__mmask8>(~t_is_one & _mm512_cmp_pd_mask(A, zero, _CMP_EQ_OQ));
  const __m512d w0e = _mm512_mask_blend_pd(equal_ends, w0, one);
  const __m512d w1e = _mm512_mask_blend_pd(equal_ends, tv, zero);
  const __m512d wz0 =
      _mm512_maskz_mov_pd(static_cast<__mmask8>(~_mm512_cmp_pd_mask(w0, one, _CMP_EQ_OQ)), _mm512_mul_pd(w0e, z));
  const __m512d wz1 = _mm512_maskz_mov_pd(static_cast<__mmask8>(~t_is_one), _mm512_mul_pd(w1e, z));
  const __m512d x20 = _mm512_mul_pd(_mm512_mul_pd(w0e, wz0), g4);
  const __m512d x21 = _mm512_mul_pd(_mm512_mul_pd(w1e, wz1), g4);
  const __m512d k0 = sinc_coefficient8(_mm512_add_pd(w0e, _mm512_mul_pd(wz0, Q)), x20);
  const __m512d k1 = sinc_coefficient8(_mm512_add_pd(w1e, _mm512_mul_pd(wz1, Q)), x21);
  // c1 (−q2) = −(c1 q2) exactly: the sign on the coefficient.
  const __m512d k1s = _mm512_mask_xor_pd(k1, flip, k1, _mm512_set1_pd(-0.0));
  const __m512d rw = _mm512_add_pd(_mm512_mul_pd(k0, aw), _mm512_mul_pd(k1s, bw));
  const __m512d rx = _mm512_add_pd(_mm512_mul_pd(k0, ax), _mm512_mul_pd(k1s, bx));
  const __m512d ry = _mm512_add_pd(_mm512_mul_pd(k0, ay), _mm512_mul_pd(k1s, by));
  const __m512d rz = _mm512_add_pd(_mm512_mul_pd(k0, az), _mm512_mul_pd(k1s, bz));
  __m256d o0, o1, o2, o3;
  avx2_slerp::transpose4d(_mm512_maskz_extractf64x4_pd(0xFF, rw, 0), _mm512_maskz_extractf64x4_pd(0xFF, rx, 0),
                          _mm512_maskz_extractf64x4_pd(0xFF, ry, 0), _mm512_maskz_extractf64x4_pd(0xFF, rz, 0), o0, o1,
                          o2, o3);
  _mm256_storeu_pd(out, o0);
  _mm256_storeu_pd(out + 4, o1);
  _mm256_storeu_pd(out + 8, o2);
  _mm256_storeu_pd(out + 12, o3);
  avx2_slerp::transpose4d(_mm512_maskz_extractf64x4_pd(0xFF, rw, 1), _mm512_maskz_extractf64x4_pd(0xFF, rx, 1),
                          _mm512_maskz_extractf64x4_pd(0xFF, ry, 1), _mm512_maskz_extractf64x4_pd(0xFF, rz, 1), o0, o1,
                          o2, o3);
  _mm256_storeu_pd(out + 16, o0);
  _mm256_storeu_pd(out + 20, o1);
  _mm256_storeu_pd(out + 24, o2);
  _mm256_storeu_pd(out + 28, o3);
  return static_cast<std::uint32_t>(~in_range) & 0xFFu;
}

}  // namespace avx512_slerp
}  // namespace detail
}  // namespace hamilton

#endif  // HAMILTON_AVX512_KERNELS && HAMILTON_AVX2_KERNELS
