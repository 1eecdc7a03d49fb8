// hamilton/kernels/slerp_far_avx2.hpp — the far form of slerp() (kernels/slerp_far_sse2.hpp:
// attitudes more than 90° apart, t ∈ [−1, 2]) four double elements at a time in AVX2 registers,
// its operations in its order and without FMA: bit for bit slerp() in a baseline x86-64 build.
// batch::slerp takes it on AVX2 for the elements the chord kernels leave (float widened to
// double, rounded once: within the batch bound of slerp()'s general float form). It reports the
// elements outside its range; the caller computes those by slerp().
//
// Compiled where the build targets AVX2 and FMA, or as a clone for run-time dispatch
// (HAMILTON_AVX2_KERNELS, core/config.hpp). GCC and Clang.
#pragma once

#include <hamilton/core/config.hpp>
#include <hamilton/kernels/slerp_chord_double_avx2.hpp>

#include <cstdint>

#if HAMILTON_AVX2_KERNELS
#include <immintrin.h>

namespace hamilton {
namespace detail {
namespace avx2_slerp {

/// a ? yes : no, lane by lane (a a mask).
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d select4(__m256d a, __m256d yes, __m256d no) {
  return _mm256_blendv_pd(no, yes, a);
}

/// sin x (odd = the cosine polynomial's value, sign from bit 1 of the quadrant) for the four
/// quadrants k (as 64-bit integers), from sin y and cos y.
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d by_quadrant4(__m256i k, __m256d s_y, __m256d c_y) {
  const __m256i one = _mm256_set1_epi64x(1);
  const __m256d odd = _mm256_castsi256_pd(_mm256_cmpeq_epi64(_mm256_and_si256(k, one), one));
  const __m256d sign = _mm256_castsi256_pd(_mm256_slli_epi64(_mm256_and_si256(k, _mm256_set1_epi64x(2)), 62));
  return _mm256_xor_pd(select4(odd, c_y, s_y), sign);
}

/// q1·q2 of four double quaternions' components, summed as detail::arc_dot sums it.
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d arc_dot4(__m256d aw, __m256d ax, __m256d ay, __m256d az,
                                                                     __m256d bw, __m256d bx, __m256d by, __m256d bz) {
  return _mm256_add_pd(
      _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(aw, bw), _mm256_mul_pd(ax, bx)), _mm256_mul_pd(ay, by)),
      _mm256_mul_pd(az, bz));
}

/// Four far-form slerps (kernels/slerp_far_sse2.hpp) from the components of q1 (aw … az) and
/// q2 (bw … bz), lane j element j, t and the arc's dot (its sign decides the arc: arc_dot4 for
/// double, the float sum widened for float, so that a tie goes as slerp() has it), into the
/// components of the result (rw … rz).
/// Returns the mask of the lanes outside the far form's range (t ∉ [−1, 2], attitudes within
/// 90°, non-finite input), whose results are not meaningful.
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) std::uint32_t slerp_far4(
    __m256d aw, __m256d ax, __m256d ay, __m256d az, __m256d bw, __m256d bx, __m256d by, __m256d bz, __m256d tv,
    __m256d dot, __m256d& rw, __m256d& rx, __m256d& ry, __m256d& rz) {
  const __m256d one = _mm256_set1_pd(1.0);
  const __m256d zero = _mm256_setzero_pd();
  __m256d minus, plus;
  chords4(aw, ax, ay, az, bw, bx, by, bz, minus, plus);
  const __m256d A = _mm256_min_pd(minus, plus);
  // slerp_far_applies: t ∈ [−1, 2], A ∈ (2 − √2, 4] (false for NaN).
  const __m256d in_range = _mm256_and_pd(
      _mm256_and_pd(_mm256_cmp_pd(tv, _mm256_set1_pd(-1.0), _CMP_GE_OQ), _mm256_cmp_pd(tv, _mm256_set1_pd(2.0), _CMP_LE_OQ)),
      _mm256_and_pd(_mm256_cmp_pd(A, _mm256_set1_pd(0.58578643762690495119831127579030192143), _CMP_GT_OQ),
                    _mm256_cmp_pd(A, _mm256_set1_pd(4.0), _CMP_LE_OQ)));
  const auto lanes_in = static_cast<std::uint32_t>(_mm256_movemask_pd(in_range));
  if (lanes_in == 0) return 0xFu;
  const __m256d flip = _mm256_cmp_pd(dot, zero, _CMP_LT_OQ);
  const __m256d negate = _mm256_and_pd(flip, _mm256_set1_pd(-0.0));
  // θ (slerp_far_cos_sin).
  const __m256d sa = _mm256_sqrt_pd(select4(flip, plus, minus)), sb = _mm256_sqrt_pd(select4(flip, minus, plus));
  const __m256d v = _mm256_div_pd(_mm256_sub_pd(sa, sb), _mm256_add_pd(sa, sb));
  const __m256d zv = _mm256_mul_pd(v, v);
  const __m256d P = atan_polynomial4(zv);
  const __m256d pio2_hi = _mm256_set1_pd(1.5707963267948966);
  const __m256d v2 = _mm256_mul_pd(_mm256_set1_pd(2.0), v);
  const __m256d theta = _mm256_add_pd(pio2_hi, v2);
  const __m256d theta_lo = _mm256_add_pd(_mm256_add_pd(_mm256_sub_pd(pio2_hi, theta), v2),
                                         _mm256_add_pd(_mm256_mul_pd(_mm256_mul_pd(v2, zv), P),
                                                       _mm256_set1_pd(6.123233995736766e-17)));
  // (cos tθ, sin tθ) (cos_sin_half_turn_pd): one Cody–Waite step, k the nearest integer.
  const __m256d x = _mm256_mul_pd(tv, theta), x_lo = _mm256_mul_pd(tv, theta_lo);
  const __m128i k32 = _mm256_cvtpd_epi32(_mm256_mul_pd(x, _mm256_set1_pd(0.6366197723675814)));
  const __m256d kd = _mm256_cvtepi32_pd(k32);
  const __m256d y = _mm256_add_pd(
      _mm256_sub_pd(_mm256_sub_pd(x, _mm256_mul_pd(kd, _mm256_set1_pd(1.5707963267341256))),
                    _mm256_mul_pd(kd, _mm256_set1_pd(6.077100506303966e-11))),
      _mm256_sub_pd(x_lo, _mm256_mul_pd(kd, _mm256_set1_pd(2.0222662487959506e-21))));
  const __m256d z = _mm256_mul_pd(y, y);
  const __m256d z2 = _mm256_mul_pd(z, z);
  const __m256d z4 = _mm256_mul_pd(z2, z2);
  const __m256d ps = _mm256_add_pd(
      _mm256_add_pd(_mm256_add_pd(_mm256_set1_pd(-1.0 / 6.0), _mm256_mul_pd(z, _mm256_set1_pd(1.0 / 120.0))),
                    _mm256_mul_pd(z2, _mm256_add_pd(_mm256_set1_pd(-1.0 / 5040.0), _mm256_mul_pd(z, _mm256_set1_pd(1.0 / 362880.0))))),
      _mm256_mul_pd(z4, _mm256_add_pd(
                            _mm256_add_pd(_mm256_set1_pd(-1.0 / 39916800.0), _mm256_mul_pd(z, _mm256_set1_pd(1.0 / 6227020800.0))),
                            _mm256_mul_pd(z2, _mm256_add_pd(_mm256_set1_pd(-1.0 / 1307674368000.0),
                                                            _mm256_mul_pd(z, _mm256_set1_pd(1.0 / 355687428096000.0)))))));
  const __m256d qc = _mm256_add_pd(
      _mm256_add_pd(_mm256_add_pd(_mm256_set1_pd(1.0 / 24.0), _mm256_mul_pd(z, _mm256_set1_pd(-1.0 / 720.0))),
                    _mm256_mul_pd(z2, _mm256_add_pd(_mm256_set1_pd(1.0 / 40320.0), _mm256_mul_pd(z, _mm256_set1_pd(-1.0 / 3628800.0))))),
      _mm256_mul_pd(z4, _mm256_add_pd(
                            _mm256_add_pd(_mm256_set1_pd(1.0 / 479001600.0), _mm256_mul_pd(z, _mm256_set1_pd(-1.0 / 87178291200.0))),
                            _mm256_mul_pd(z2, _mm256_add_pd(_mm256_set1_pd(1.0 / 20922789888000.0),
                                                            _mm256_mul_pd(z, _mm256_setzero_pd()))))));
  const __m256d hz = _mm256_mul_pd(_mm256_set1_pd(0.5), z);
  const __m256d w = _mm256_sub_pd(one, hz);
  const __m256d s_y = _mm256_add_pd(y, _mm256_mul_pd(_mm256_mul_pd(y, z), ps));
  const __m256d c_y = _mm256_add_pd(w, _mm256_add_pd(_mm256_sub_pd(_mm256_sub_pd(one, w), hz), _mm256_mul_pd(z2, qc)));
  const __m256i k = _mm256_cvtepi32_epi64(k32);
  const __m256d sin_x = by_quadrant4(k, s_y, c_y);
  const __m256d cos_x = by_quadrant4(_mm256_add_epi64(k, _mm256_set1_epi64x(1)), s_y, c_y);
  // v of q1* e and p = q1 (0; v), 1/|v| (slerp_far_sse2).
  const __m256d vx0 = _mm256_sub_pd(_mm256_sub_pd(_mm256_mul_pd(aw, bx), _mm256_mul_pd(bw, ax)),
                                    _mm256_sub_pd(_mm256_mul_pd(ay, bz), _mm256_mul_pd(az, by)));
  const __m256d vy0 = _mm256_sub_pd(_mm256_sub_pd(_mm256_mul_pd(aw, by), _mm256_mul_pd(bw, ay)),
                                    _mm256_sub_pd(_mm256_mul_pd(az, bx), _mm256_mul_pd(ax, bz)));
  const __m256d vz0 = _mm256_sub_pd(_mm256_sub_pd(_mm256_mul_pd(aw, bz), _mm256_mul_pd(bw, az)),
                                    _mm256_sub_pd(_mm256_mul_pd(ax, by), _mm256_mul_pd(ay, bx)));
  const __m256d vx = _mm256_xor_pd(vx0, negate), vy = _mm256_xor_pd(vy0, negate), vz = _mm256_xor_pd(vz0, negate);
  const __m256d pw = _mm256_sub_pd(_mm256_sub_pd(_mm256_xor_pd(_mm256_mul_pd(ax, vx), _mm256_set1_pd(-0.0)),
                                                 _mm256_mul_pd(ay, vy)),
                                   _mm256_mul_pd(az, vz));
  const __m256d px = _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(aw, vx), _mm256_mul_pd(ay, vz)), _mm256_mul_pd(az, vy));
  const __m256d py = _mm256_add_pd(_mm256_sub_pd(_mm256_mul_pd(aw, vy), _mm256_mul_pd(ax, vz)), _mm256_mul_pd(az, vx));
  const __m256d pz = _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(aw, vz), _mm256_mul_pd(ax, vy)), _mm256_mul_pd(ay, vx));
  const __m256d vv = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(vx, vx), _mm256_mul_pd(vy, vy)), _mm256_mul_pd(vz, vz));
  const __m256d s = _mm256_mul_pd(sin_x, _mm256_div_pd(one, _mm256_sqrt_pd(vv)));
  // r = cos(tθ) q1 + (sin(tθ)/|v|) p, exactly e = ±q2 at t = 1.
  const __m256d at_end = _mm256_cmp_pd(tv, one, _CMP_EQ_OQ);
  rw = select4(at_end, _mm256_xor_pd(bw, negate), _mm256_add_pd(_mm256_mul_pd(cos_x, aw), _mm256_mul_pd(s, pw)));
  rx = select4(at_end, _mm256_xor_pd(bx, negate), _mm256_add_pd(_mm256_mul_pd(cos_x, ax), _mm256_mul_pd(s, px)));
  ry = select4(at_end, _mm256_xor_pd(by, negate), _mm256_add_pd(_mm256_mul_pd(cos_x, ay), _mm256_mul_pd(s, py)));
  rz = select4(at_end, _mm256_xor_pd(bz, negate), _mm256_add_pd(_mm256_mul_pd(cos_x, az), _mm256_mul_pd(s, pz)));
  return ~lanes_in & 0xFu;
}

}  // namespace avx2_slerp
}  // namespace detail
}  // namespace hamilton

#endif  // HAMILTON_AVX2_KERNELS
