// hamilton/kernels/slerp_far_avx2.hpp — the far forms of slerp() (kernels/slerp_far_sse2.hpp)
// four elements at a time in AVX2 registers, their operations in their order and without FMA:
// bit for bit slerp() in a baseline x86-64 build. Double: the far form of kernels/slerp_far.hpp,
// attitudes more than 90° apart and t outside [0, 1], t ∈ [−1, 2] (slerp_far4); float: the wide form (kernels/slerp_wide.hpp, slerp_wide4), every
// angle with t ∈ [−1, 2]. batch::slerp takes them on AVX2 for the elements the chord kernels
// leave. Each reports the elements outside its range; the caller computes those by slerp().
//
// Compiled where the build targets AVX2 and FMA, or as a clone for run-time dispatch
// (HAMILTON_AVX2_KERNELS, core/config.hpp). GCC and Clang.
#pragma once

#include <hamilton/core/config.hpp>
#include <hamilton/kernels/slerp_chord_double_avx2.hpp>
#include <hamilton/kernels/slerp_far.hpp>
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

/// q1·q2 of four double quaternions' components, summed as detail::arc_dot sums it.
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d arc_dot4(__m256d aw, __m256d ax, __m256d ay, __m256d az,
                                                                     __m256d bw, __m256d bx, __m256d by, __m256d bz) {
  return _mm256_add_pd(
      _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(aw, bw), _mm256_mul_pd(ax, bx)), _mm256_mul_pd(ay, by)),
      _mm256_mul_pd(az, bz));
}

/// c[i] + u c[i + 1] in four lanes (a step of Estrin's scheme).
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d far_pair4(const double* c, int i, __m256d u) {
  return _mm256_add_pd(_mm256_set1_pd(c[i]), _mm256_mul_pd(u, _mm256_set1_pd(c[i + 1])));
}

/// c[0] + … + c[10] u¹⁰ in four lanes, slerp_far_estrin11's operations in its order.
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d far_estrin11_4(const double* c, __m256d u) {
  const __m256d u2 = _mm256_mul_pd(u, u), u4 = _mm256_mul_pd(u2, u2), u8 = _mm256_mul_pd(u4, u4);
  const __m256d q0 = _mm256_add_pd(far_pair4(c, 0, u), _mm256_mul_pd(u2, far_pair4(c, 2, u)));
  const __m256d q1 = _mm256_add_pd(far_pair4(c, 4, u), _mm256_mul_pd(u2, far_pair4(c, 6, u)));
  const __m256d q2 = _mm256_add_pd(far_pair4(c, 8, u), _mm256_mul_pd(u2, _mm256_set1_pd(c[10])));
  return _mm256_add_pd(_mm256_add_pd(q0, _mm256_mul_pd(u4, q1)), _mm256_mul_pd(u8, q2));
}

/// c[0] + … + c[7] u⁷ in four lanes, slerp_far_estrin8's operations in its order.
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d far_estrin8_4(const double* c, __m256d u) {
  const __m256d u2 = _mm256_mul_pd(u, u), u4 = _mm256_mul_pd(u2, u2);
  return _mm256_add_pd(_mm256_add_pd(far_pair4(c, 0, u), _mm256_mul_pd(u2, far_pair4(c, 2, u))),
                       _mm256_mul_pd(u4, _mm256_add_pd(far_pair4(c, 4, u), _mm256_mul_pd(u2, far_pair4(c, 6, u)))));
}

/// One component of the far form's result, c start + s toward: start q1 where `second` is clear,
/// e = ±q2 (by `negate`) where it is set; toward p and |v|² q1 − d p in the v-form lanes, e − d q1
/// and q1 − d e in the Gram–Schmidt lanes (`gram_schmidt` set).
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d far_component4(__m256d a, __m256d b, __m256d p,
                                                                           __m256d negate, __m256d second,
                                                                           __m256d gram_schmidt, __m256d vv, __m256d d,
                                                                           __m256d c, __m256d s) {
  const __m256d e = _mm256_xor_pd(b, negate);
  const __m256d start = select4(second, e, a);
  const __m256d other = select4(second, a, e);
  const __m256d toward_v = select4(second, _mm256_sub_pd(_mm256_mul_pd(vv, a), _mm256_mul_pd(d, p)), p);
  const __m256d toward = select4(gram_schmidt, _mm256_sub_pd(other, _mm256_mul_pd(d, start)), toward_v);
  return _mm256_add_pd(_mm256_mul_pd(c, start), _mm256_mul_pd(s, toward));
}

/// Four far-form slerps (kernels/slerp_far.hpp: slerp_far_double's operations in its order) from
/// the components of q1 (aw … az) and q2 (bw … bz), lane j element j, t and the arc's dot (its sign
/// decides the arc: arc_dot4, as slerp() has it), into the components of the result (rw … rz).
/// Returns the mask of the lanes outside the far form's range (slerp_far_double_applies: t ∉ [−1, 2],
/// ends closer than A = 2^-600, non-finite input), whose results are not meaningful.
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) std::uint32_t slerp_far4(
    __m256d aw, __m256d ax, __m256d ay, __m256d az, __m256d bw, __m256d bx, __m256d by, __m256d bz, __m256d tv,
    __m256d dot, __m256d& rw, __m256d& rx, __m256d& ry, __m256d& rz) {
  using C = SlerpFarDouble;
  const __m256d one = _mm256_set1_pd(1.0);
  __m256d minus, plus;
  chords4(aw, ax, ay, az, bw, bx, by, bz, minus, plus);
  const __m256d A = _mm256_min_pd(minus, plus);
  const __m256d in_range = _mm256_and_pd(
      _mm256_and_pd(_mm256_cmp_pd(tv, _mm256_set1_pd(-1.0), _CMP_GE_OQ), _mm256_cmp_pd(tv, _mm256_set1_pd(2.0), _CMP_LE_OQ)),
      _mm256_and_pd(_mm256_cmp_pd(A, _mm256_set1_pd(0x1p-600), _CMP_GE_OQ), _mm256_cmp_pd(A, _mm256_set1_pd(4.0), _CMP_LE_OQ)));
  const auto lanes_in = static_cast<std::uint32_t>(_mm256_movemask_pd(in_range));
  if (lanes_in == 0) return 0xFu;
  const __m256d negate = _mm256_and_pd(_mm256_cmp_pd(dot, _mm256_setzero_pd(), _CMP_LT_OQ), _mm256_set1_pd(-0.0));
  const __m256d d = _mm256_xor_pd(dot, negate);
  // v of q1* e and p = q1 (0; v).
  const __m256d vx = _mm256_xor_pd(_mm256_sub_pd(_mm256_sub_pd(_mm256_mul_pd(aw, bx), _mm256_mul_pd(bw, ax)),
                                                 _mm256_sub_pd(_mm256_mul_pd(ay, bz), _mm256_mul_pd(az, by))), negate);
  const __m256d vy = _mm256_xor_pd(_mm256_sub_pd(_mm256_sub_pd(_mm256_mul_pd(aw, by), _mm256_mul_pd(bw, ay)),
                                                 _mm256_sub_pd(_mm256_mul_pd(az, bx), _mm256_mul_pd(ax, bz))), negate);
  const __m256d vz = _mm256_xor_pd(_mm256_sub_pd(_mm256_sub_pd(_mm256_mul_pd(aw, bz), _mm256_mul_pd(bw, az)),
                                                 _mm256_sub_pd(_mm256_mul_pd(ax, by), _mm256_mul_pd(ay, bx))), negate);
  const __m256d pw = _mm256_sub_pd(_mm256_sub_pd(_mm256_xor_pd(_mm256_mul_pd(ax, vx), _mm256_set1_pd(-0.0)),
                                                 _mm256_mul_pd(ay, vy)),
                                   _mm256_mul_pd(az, vz));
  const __m256d px = _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(aw, vx), _mm256_mul_pd(ay, vz)), _mm256_mul_pd(az, vy));
  const __m256d py = _mm256_add_pd(_mm256_sub_pd(_mm256_mul_pd(aw, vy), _mm256_mul_pd(ax, vz)), _mm256_mul_pd(az, vx));
  const __m256d pz = _mm256_sub_pd(_mm256_add_pd(_mm256_mul_pd(aw, vz), _mm256_mul_pd(ax, vy)), _mm256_mul_pd(ay, vx));
  const __m256d vv_v = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(vx, vx), _mm256_mul_pd(vy, vy)), _mm256_mul_pd(vz, vz));
  // |v|² = 1 − d² in the Gram–Schmidt lanes (slerp_far_gram_schmidt: d² ≤ 1/2), then θ (slerp_far_angle).
  const __m256d dd = _mm256_mul_pd(d, d);
  const __m256d gram_schmidt = _mm256_cmp_pd(dd, _mm256_set1_pd(0.5), _CMP_LE_OQ);
  const __m256d vv = select4(gram_schmidt, _mm256_sub_pd(one, dd), vv_v);
  const __m256d near = _mm256_cmp_pd(dd, vv, _CMP_GT_OQ);
  const __m256d y = _mm256_div_pd(select4(near, vv, dd), select4(near, dd, vv));
  const __m256d norm = _mm256_sqrt_pd(vv);
  const __m256d inv_norm = _mm256_div_pd(one, select4(_mm256_cmp_pd(vv, _mm256_setzero_pd(), _CMP_GT_OQ), norm, one));
  const __m256d w = _mm256_div_pd(select4(near, norm, d), select4(near, d, norm));
  const __m256d yy = _mm256_mul_pd(y, y);
  const __m256d y8 = _mm256_mul_pd(_mm256_mul_pd(yy, yy), _mm256_mul_pd(yy, yy));
  const __m256d y11 = _mm256_mul_pd(_mm256_mul_pd(y8, yy), y);
  const __m256d wF = _mm256_mul_pd(w, _mm256_add_pd(far_estrin11_4(C::atan_ratio_low, y),
                                                    _mm256_mul_pd(y11, far_estrin11_4(C::atan_ratio_high, y))));
  const __m256d pio2_hi = _mm256_set1_pd(1.5707963267948966);
  const __m256d theta_far = _mm256_sub_pd(pio2_hi, wF);
  const __m256d theta_lo_far = _mm256_add_pd(_mm256_sub_pd(_mm256_sub_pd(pio2_hi, theta_far), wF),
                                             _mm256_set1_pd(6.123233995736766e-17));
  const __m256d theta = select4(near, wF, theta_far);
  const __m256d theta_lo = select4(near, _mm256_setzero_pd(), theta_lo_far);
  // The nearer end, and cos τθ, sin τθ / |v| (slerp_far_cos_sin).
  const __m256d second = _mm256_cmp_pd(tv, _mm256_set1_pd(0.5), _CMP_GT_OQ);
  const __m256d tau = select4(second, _mm256_sub_pd(one, tv), tv);
  const __m256d x = _mm256_mul_pd(tau, theta), x_lo = _mm256_mul_pd(tau, theta_lo);
  const __m256d u = _mm256_add_pd(_mm256_mul_pd(x, x), _mm256_mul_pd(_mm256_mul_pd(_mm256_set1_pd(2.0), x), x_lo));
  const __m256d hu = _mm256_mul_pd(_mm256_set1_pd(0.5), u);
  const __m256d wc = _mm256_sub_pd(one, hu);
  const __m256d c = _mm256_add_pd(
      wc, _mm256_add_pd(_mm256_sub_pd(_mm256_sub_pd(one, wc), hu),
                        _mm256_mul_pd(_mm256_mul_pd(u, u), far_estrin8_4(C::cos_tail, u))));
  const __m256d s = _mm256_mul_pd(
      _mm256_add_pd(x, _mm256_add_pd(x_lo, _mm256_mul_pd(_mm256_mul_pd(x, u), far_estrin8_4(C::sin_tail, u)))), inv_norm);
  // r = c start + s toward (far_component4).
  rw = far_component4(aw, bw, pw, negate, second, gram_schmidt, vv, d, c, s);
  rx = far_component4(ax, bx, px, negate, second, gram_schmidt, vv, d, c, s);
  ry = far_component4(ay, by, py, negate, second, gram_schmidt, vv, d, c, s);
  rz = far_component4(az, bz, pz, negate, second, gram_schmidt, vv, d, c, s);
  return ~lanes_in & 0xFu;
}

/// ((k0 + y k1) + y2 (k2 + y k3)) + y4 k4: half of the wide form's F (slerp_wide_atan_ratio).
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d wide_half4(__m256d y, __m256d y2, __m256d y4,
                                                                       const double* k) {
  return _mm256_add_pd(
      _mm256_add_pd(_mm256_add_pd(_mm256_set1_pd(k[0]), _mm256_mul_pd(y, _mm256_set1_pd(k[1]))),
                    _mm256_mul_pd(y2, _mm256_add_pd(_mm256_set1_pd(k[2]), _mm256_mul_pd(y, _mm256_set1_pd(k[3]))))),
      _mm256_mul_pd(y4, _mm256_set1_pd(k[4])));
}

/// S(x²) = sin x / x, four lanes (slerp_wide_sinc).
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d wide_sinc4(__m256d x2) {
  const double* S = SlerpWideFloat::S;
  const __m256d x4 = _mm256_mul_pd(x2, x2), x8 = _mm256_mul_pd(x4, x4);
  const __m256d low = _mm256_add_pd(_mm256_add_pd(_mm256_set1_pd(S[0]), _mm256_mul_pd(x2, _mm256_set1_pd(S[1]))),
                                    _mm256_mul_pd(x4, _mm256_add_pd(_mm256_set1_pd(S[2]), _mm256_mul_pd(x2, _mm256_set1_pd(S[3])))));
  const __m256d high = _mm256_add_pd(_mm256_add_pd(_mm256_set1_pd(S[4]), _mm256_mul_pd(x2, _mm256_set1_pd(S[5]))),
                                     _mm256_mul_pd(x4, _mm256_set1_pd(S[6])));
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
