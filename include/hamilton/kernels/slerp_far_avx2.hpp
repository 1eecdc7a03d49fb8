// hamilton/kernels/slerp_far_avx2.hpp — the far forms of slerp() (kernels/slerp_far_sse2.hpp)
// four elements at a time in AVX2 registers, their operations in their order and without FMA:
// bit for bit slerp() in a baseline x86-64 build. Double: attitudes more than 90° apart with
// t ∈ [−1, 2] (slerp_far4); float: the wide form (kernels/slerp_wide.hpp, slerp_wide4), every
// angle with t ∈ [−1, 2]. batch::slerp takes them on AVX2 for the elements the chord kernels
// leave. Each reports the elements outside its range; the caller computes those by slerp().
//
// Compiled where the build targets AVX2 and FMA, or as a clone for run-time dispatch
// (HAMILTON_AVX2_KERNELS, core/config.hpp). GCC and Clang.
#pragma once

#include <hamilton/core/config.hpp>
#include <hamilton/kernels/slerp_chord_double_avx2.hpp>
#include <hamilton/kernels/slerp_wide.hpp>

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

/// ((k0 + y k1) + y2 (k2 + y k3)) + y4 (k4 + y k5): half of the wide form's F (slerp_wide_atan_ratio).
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d wide_half4(__m256d y, __m256d y2, __m256d y4,
                                                                       const double* k) {
  return _mm256_add_pd(
      _mm256_add_pd(_mm256_add_pd(_mm256_set1_pd(k[0]), _mm256_mul_pd(y, _mm256_set1_pd(k[1]))),
                    _mm256_mul_pd(y2, _mm256_add_pd(_mm256_set1_pd(k[2]), _mm256_mul_pd(y, _mm256_set1_pd(k[3]))))),
      _mm256_mul_pd(y4, _mm256_add_pd(_mm256_set1_pd(k[4]), _mm256_mul_pd(y, _mm256_set1_pd(k[5])))));
}

/// S(x²) = sin x / x, four lanes (slerp_wide_sinc).
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d wide_sinc4(__m256d x2) {
  const double* S = SlerpWideFloat::S;
  const __m256d x4 = _mm256_mul_pd(x2, x2), x8 = _mm256_mul_pd(x4, x4);
  const __m256d low = _mm256_add_pd(_mm256_add_pd(_mm256_set1_pd(S[0]), _mm256_mul_pd(x2, _mm256_set1_pd(S[1]))),
                                    _mm256_mul_pd(x4, _mm256_add_pd(_mm256_set1_pd(S[2]), _mm256_mul_pd(x2, _mm256_set1_pd(S[3])))));
  const __m256d high = _mm256_add_pd(_mm256_add_pd(_mm256_set1_pd(S[4]), _mm256_mul_pd(x2, _mm256_set1_pd(S[5]))),
                                     _mm256_mul_pd(x4, _mm256_add_pd(_mm256_set1_pd(S[6]), _mm256_mul_pd(x2, _mm256_set1_pd(S[7])))));
  return _mm256_add_pd(low, _mm256_mul_pd(x8, high));
}

/// k0 a + k1 b of one component (float lanes widened), rounded to float once.
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m128 wide_component4(__m256d k0, __m256d k1, __m128 a, __m128 b) {
  return _mm256_cvtpd_ps(_mm256_add_pd(_mm256_mul_pd(k0, _mm256_cvtps_pd(a)), _mm256_mul_pd(k1, _mm256_cvtps_pd(b))));
}

/// Four float slerps by the wide form (kernels/slerp_wide.hpp: t ∈ [−1, 2], any angle, in double
/// from the float components), slerp_wide_float's operations in its order and without FMA: bit for
/// bit slerp() in a baseline x86-64 build, which takes the same form there (kernels/slerp_far_sse2.hpp).
/// From the four quaternions at a and b (sixteen floats each, w x y z) and the four t, into out
/// (sixteen floats). Returns the mask of the elements outside its range (t ∉ [−1, 2], non-finite
/// input), whose results are not meaningful.
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) std::uint32_t slerp_wide4(const float* a, const float* b,
                                                                              const float* t, float* out) {
  using C = SlerpWideFloat;
  __m128 aw = _mm_loadu_ps(a), ax = _mm_loadu_ps(a + 4), ay = _mm_loadu_ps(a + 8), az = _mm_loadu_ps(a + 12);
  __m128 bw = _mm_loadu_ps(b), bx = _mm_loadu_ps(b + 4), by = _mm_loadu_ps(b + 8), bz = _mm_loadu_ps(b + 12);
  _MM_TRANSPOSE4_PS(aw, ax, ay, az);  // lane j: element j
  _MM_TRANSPOSE4_PS(bw, bx, by, bz);
  // |q1 ∓ q2|² and q1·q2 in float, as slerp_wide_float forms them.
  const __m128 mw = _mm_sub_ps(aw, bw), mx = _mm_sub_ps(ax, bx), my = _mm_sub_ps(ay, by), mz = _mm_sub_ps(az, bz);
  const __m128 sw = _mm_add_ps(aw, bw), sx = _mm_add_ps(ax, bx), sy = _mm_add_ps(ay, by), sz = _mm_add_ps(az, bz);
  const __m128 minus = _mm_add_ps(_mm_add_ps(_mm_mul_ps(mw, mw), _mm_mul_ps(my, my)),
                                  _mm_add_ps(_mm_mul_ps(mx, mx), _mm_mul_ps(mz, mz)));
  const __m128 plus = _mm_add_ps(_mm_add_ps(_mm_mul_ps(sw, sw), _mm_mul_ps(sy, sy)),
                                 _mm_add_ps(_mm_mul_ps(sx, sx), _mm_mul_ps(sz, sz)));
  const __m128 dot =
      _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(aw, bw), _mm_mul_ps(ax, bx)), _mm_mul_ps(ay, by)), _mm_mul_ps(az, bz));
  const __m128 tf = _mm_loadu_ps(t);
  // slerp_wide_applies: t ∈ [−1, 2] and min(minus, plus) ≤ 4 (min as the ternary: false for NaN).
  const __m128 in_range = _mm_and_ps(
      _mm_and_ps(_mm_cmp_ps(tf, _mm_set1_ps(-1.0f), _CMP_GE_OQ), _mm_cmp_ps(tf, _mm_set1_ps(2.0f), _CMP_LE_OQ)),
      _mm_cmp_ps(_mm_min_ps(minus, plus), _mm_set1_ps(4.0f), _CMP_LE_OQ));
  const auto lanes_in = static_cast<std::uint32_t>(_mm_movemask_ps(in_range));
  if (lanes_in == 0) return 0xFu;
  // z = A/B of the arc that the float dot decides (the mask widened to 64 bits a lane).
  const __m256d flip =
      _mm256_castsi256_pd(_mm256_cvtepi32_epi64(_mm_castps_si128(_mm_cmp_ps(dot, _mm_setzero_ps(), _CMP_LT_OQ))));
  const __m256d minus_d = _mm256_cvtps_pd(minus), plus_d = _mm256_cvtps_pd(plus);
  const __m256d z = _mm256_div_pd(select4(flip, plus_d, minus_d), select4(flip, minus_d, plus_d));
  // slerp_wide_coefficients.
  const __m256d one = _mm256_set1_pd(1.0);
  const __m256d y = _mm256_mul_pd(z, z);
  const __m256d y2 = _mm256_mul_pd(y, y), y4 = _mm256_mul_pd(y2, y2);
  const __m256d F = _mm256_add_pd(wide_half4(y, y2, y4, C::F_even), _mm256_mul_pd(z, wide_half4(y, y2, y4, C::F_odd)));
  const __m256d theta2 = _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(_mm256_set1_pd(4.0), z), F), F);
  const __m256d g = _mm256_mul_pd(F, _mm256_add_pd(one, z));
  const __m256d t1 = _mm256_cvtps_pd(tf);
  const __m256d t0 = _mm256_sub_pd(one, t1);
  const __m256d k0 = _mm256_mul_pd(_mm256_mul_pd(t0, g), wide_sinc4(_mm256_mul_pd(_mm256_mul_pd(t0, t0), theta2)));
  const __m256d k1 = _mm256_mul_pd(_mm256_mul_pd(t1, g), wide_sinc4(_mm256_mul_pd(_mm256_mul_pd(t1, t1), theta2)));
  // r = k0 q1 + k1 e, e = ±q2: k1 (−q2) as (−k1) q2, the same products.
  const __m256d k1e = _mm256_xor_pd(k1, _mm256_and_pd(flip, _mm256_set1_pd(-0.0)));
  __m128 rw = wide_component4(k0, k1e, aw, bw), rx = wide_component4(k0, k1e, ax, bx);
  __m128 ry = wide_component4(k0, k1e, ay, by), rz = wide_component4(k0, k1e, az, bz);
  _MM_TRANSPOSE4_PS(rw, rx, ry, rz);  // back to one quaternion a register
  _mm_storeu_ps(out, rw);
  _mm_storeu_ps(out + 4, rx);
  _mm_storeu_ps(out + 8, ry);
  _mm_storeu_ps(out + 12, rz);
  return ~lanes_in & 0xFu;
}

}  // namespace avx2_slerp
}  // namespace detail
}  // namespace hamilton

#endif  // HAMILTON_AVX2_KERNELS
