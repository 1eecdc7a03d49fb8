// hamilton/kernels/slerp_chord_double_avx2.hpp — double SLERP four elements at a time in AVX2
// registers: the double form of slerp()'s baseline kernel (kernels/slerp_sse2.hpp: z = A/B =
// tan²(θ/2), θ/2 = √z g(z) by the atan polynomial of core/fast_trig.hpp, the coefficients
// w (θ/sin θ) S(w²θ²) by the sinc polynomial), across elements instead of across the two
// coefficients, its operations in its order and without FMA: bit for bit slerp() in a
// baseline x86-64 build, for t ∈ [0, 1] and attitudes within 90°. It reports the other
// elements; the caller (impl/batch_slerp_kernels.hpp) computes those: on AVX2 by the far form
// (kernels/slerp_far_avx2.hpp) or slerp(), on AVX-512 by the general form, vectorised.
//
// Compiled where the build targets AVX2 and FMA, or as a clone for run-time dispatch
// (HAMILTON_AVX2_KERNELS, core/config.hpp); also called from the AVX-512 clone, two blocks at a
// time. GCC and Clang.
#pragma once

#include <hamilton/core/config.hpp>

#include <cstdint>

#if HAMILTON_AVX2_KERNELS
#include <immintrin.h>

namespace hamilton {
namespace detail {
namespace avx2_slerp {

/// Four registers of one double quaternion each into w, x, y, z (lane j: element j), and back
/// (a 4×4 transposition, its own inverse).
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) void transpose4d(__m256d r0, __m256d r1, __m256d r2, __m256d r3,
                                                                     __m256d& o0, __m256d& o1, __m256d& o2,
                                                                     __m256d& o3) {
  const __m256d t0 = _mm256_unpacklo_pd(r0, r1), t1 = _mm256_unpackhi_pd(r0, r1);  // (w0 w1 y0 y1), (x0 x1 z0 z1)
  const __m256d t2 = _mm256_unpacklo_pd(r2, r3), t3 = _mm256_unpackhi_pd(r2, r3);  // (w2 w3 y2 y3), (x2 x3 z2 z3)
  o0 = _mm256_permute2f128_pd(t0, t2, 0x20);
  o1 = _mm256_permute2f128_pd(t1, t3, 0x20);
  o2 = _mm256_permute2f128_pd(t0, t2, 0x31);
  o3 = _mm256_permute2f128_pd(t1, t3, 0x31);
}

/// |q1 − q2|² and |q1 + q2|² of four pairs from their components, as the SSE2 kernels sum them:
/// (w² + y²) + (x² + z²). Shared by the chord and far kernels.
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) void chords4(__m256d aw, __m256d ax, __m256d ay, __m256d az,
                                                                 __m256d bw, __m256d bx, __m256d by, __m256d bz,
                                                                 __m256d& minus, __m256d& plus) {
  const __m256d mw = _mm256_sub_pd(aw, bw), mx = _mm256_sub_pd(ax, bx);
  const __m256d my = _mm256_sub_pd(ay, by), mz = _mm256_sub_pd(az, bz);
  const __m256d sw = _mm256_add_pd(aw, bw), sx = _mm256_add_pd(ax, bx);
  const __m256d sy = _mm256_add_pd(ay, by), sz = _mm256_add_pd(az, bz);
  minus = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(mw, mw), _mm256_mul_pd(my, my)),
                        _mm256_add_pd(_mm256_mul_pd(mx, mx), _mm256_mul_pd(mz, mz)));
  plus = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(sw, sw), _mm256_mul_pd(sy, sy)),
                       _mm256_add_pd(_mm256_mul_pd(sx, sx), _mm256_mul_pd(sz, sz)));
}

/// P(z) of core/fast_trig.hpp's atan_polynomial for four z, in its order.
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d atan_polynomial4(__m256d z) {
  const __m256d z2 = _mm256_mul_pd(z, z);
  const __m256d z4 = _mm256_mul_pd(z2, z2);
  const __m256d z8 = _mm256_mul_pd(z4, z4);
  const __m256d a01 = _mm256_add_pd(_mm256_set1_pd(-0.3333333333333333), _mm256_mul_pd(z, _mm256_set1_pd(0.1999999999999552)));
  const __m256d a23 = _mm256_add_pd(_mm256_set1_pd(-0.14285714284666542), _mm256_mul_pd(z, _mm256_set1_pd(0.11111111015256361)));
  const __m256d a45 = _mm256_add_pd(_mm256_set1_pd(-0.09090904578123903), _mm256_mul_pd(z, _mm256_set1_pd(0.07692183190826087)));
  const __m256d a67 = _mm256_add_pd(_mm256_set1_pd(-0.06664511447381948), _mm256_mul_pd(z, _mm256_set1_pd(0.0585814891280221)));
  const __m256d a89 = _mm256_add_pd(_mm256_set1_pd(-0.0508544973794026), _mm256_mul_pd(z, _mm256_set1_pd(0.03923165829558719)));
  const __m256d a10 = _mm256_set1_pd(-0.01917688711906226);
  return _mm256_add_pd(_mm256_add_pd(_mm256_add_pd(a01, _mm256_mul_pd(z2, a23)),
                                     _mm256_mul_pd(z4, _mm256_add_pd(a45, _mm256_mul_pd(z2, a67)))),
                       _mm256_mul_pd(z8, _mm256_add_pd(a89, _mm256_mul_pd(z2, a10))));
}

/// sin(wθ)/sin θ = wk + (wk x²) P(x²) (kernels/slerp_sse2.hpp's sinc_tail), in its order.
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d sinc_coefficient4(__m256d wk, __m256d x2) {
  const __m256d x4 = _mm256_mul_pd(x2, x2);
  const __m256d x8 = _mm256_mul_pd(x4, x4);
  const __m256d p01 = _mm256_add_pd(_mm256_set1_pd(-0.16666666666666666), _mm256_mul_pd(x2, _mm256_set1_pd(0.008333333333330948)));
  const __m256d p23 = _mm256_add_pd(_mm256_set1_pd(-0.00019841269836758574), _mm256_mul_pd(x2, _mm256_set1_pd(2.755731610255244e-06)));
  const __m256d p45 = _mm256_add_pd(_mm256_set1_pd(-2.5051131845003624e-08), _mm256_mul_pd(x2, _mm256_set1_pd(1.5918129294866608e-10)));
  const __m256d tail = _mm256_add_pd(_mm256_add_pd(p01, _mm256_mul_pd(x4, p23)), _mm256_mul_pd(x8, p45));
  return _mm256_add_pd(wk, _mm256_mul_pd(_mm256_mul_pd(wk, x2), tail));
}

/// Four slerps: q1 from a, q2 from b (four double quaternions each, w x y z), t from t, into
/// out. Returns the mask of the elements outside the kernel's range (bit j: element j), whose
/// outputs the caller computes; where that is all four, out is not written.
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) std::uint32_t slerp4(const double* a, const double* b,
                                                                         const double* t, double* out) {
  __m256d aw, ax, ay, az, bw, bx, by, bz;
  transpose4d(_mm256_loadu_pd(a), _mm256_loadu_pd(a + 4), _mm256_loadu_pd(a + 8), _mm256_loadu_pd(a + 12), aw, ax,
              ay, az);
  transpose4d(_mm256_loadu_pd(b), _mm256_loadu_pd(b + 4), _mm256_loadu_pd(b + 8), _mm256_loadu_pd(b + 12), bw, bx,
              by, bz);
  const __m256d tv = _mm256_loadu_pd(t);
  __m256d minus, plus;
  chords4(aw, ax, ay, az, bw, bx, by, bz, minus, plus);
  const __m256d A = _mm256_min_pd(minus, plus);  // minus < plus ? minus : plus, as minsd
  const __m256d one = _mm256_set1_pd(1.0);
  const __m256d zero = _mm256_setzero_pd();
  const __m256d in_range = _mm256_and_pd(
      _mm256_and_pd(_mm256_cmp_pd(tv, zero, _CMP_GE_OQ), _mm256_cmp_pd(tv, one, _CMP_LE_OQ)),
      _mm256_cmp_pd(A, _mm256_set1_pd(0.58578643762690495119831127579030192143), _CMP_LE_OQ));
  const auto lanes_in = static_cast<std::uint32_t>(_mm256_movemask_pd(in_range));
  if (lanes_in == 0) return 0xFu;
  const __m256d z = _mm256_div_pd(A, _mm256_max_pd(minus, plus));  // maxsd: minus > plus ? minus : plus
  const __m256d flip = _mm256_cmp_pd(minus, plus, _CMP_GT_OQ);
  const __m256d P = atan_polynomial4(z);
  const __m256d g = _mm256_add_pd(one, _mm256_mul_pd(z, P));
  const __m256d g4 = _mm256_mul_pd(_mm256_set1_pd(4.0), _mm256_mul_pd(g, g));
  const __m256d Q = _mm256_add_pd(one, _mm256_mul_pd(P, _mm256_add_pd(one, z)));
  const __m256d w0 = _mm256_sub_pd(one, tv);
  const __m256d equal_ends = _mm256_andnot_pd(_mm256_cmp_pd(tv, one, _CMP_EQ_OQ), _mm256_cmp_pd(A, zero, _CMP_EQ_OQ));
  const __m256d w0e = _mm256_blendv_pd(w0, one, equal_ends);
  const __m256d w1e = _mm256_blendv_pd(tv, zero, equal_ends);
  const __m256d wz0 = _mm256_andnot_pd(_mm256_cmp_pd(w0, one, _CMP_EQ_OQ), _mm256_mul_pd(w0e, z));
  const __m256d wz1 = _mm256_andnot_pd(_mm256_cmp_pd(tv, one, _CMP_EQ_OQ), _mm256_mul_pd(w1e, z));
  const __m256d x20 = _mm256_mul_pd(_mm256_mul_pd(w0e, wz0), g4);
  const __m256d x21 = _mm256_mul_pd(_mm256_mul_pd(w1e, wz1), g4);
  const __m256d k0 = sinc_coefficient4(_mm256_add_pd(w0e, _mm256_mul_pd(wz0, Q)), x20);
  const __m256d k1 = sinc_coefficient4(_mm256_add_pd(w1e, _mm256_mul_pd(wz1, Q)), x21);
  // c1 (−q2) = −(c1 q2) exactly: the sign on the coefficient.
  const __m256d k1s = _mm256_xor_pd(k1, _mm256_and_pd(flip, _mm256_set1_pd(-0.0)));
  __m256d o0, o1, o2, o3;
  transpose4d(_mm256_add_pd(_mm256_mul_pd(k0, aw), _mm256_mul_pd(k1s, bw)),
              _mm256_add_pd(_mm256_mul_pd(k0, ax), _mm256_mul_pd(k1s, bx)),
              _mm256_add_pd(_mm256_mul_pd(k0, ay), _mm256_mul_pd(k1s, by)),
              _mm256_add_pd(_mm256_mul_pd(k0, az), _mm256_mul_pd(k1s, bz)), o0, o1, o2, o3);
  _mm256_storeu_pd(out, o0);
  _mm256_storeu_pd(out + 4, o1);
  _mm256_storeu_pd(out + 8, o2);
  _mm256_storeu_pd(out + 12, o3);
  return ~lanes_in & 0xFu;
}

}  // namespace avx2_slerp
}  // namespace detail
}  // namespace hamilton

#endif  // HAMILTON_AVX2_KERNELS
