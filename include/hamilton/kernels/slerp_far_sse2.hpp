// hamilton/kernels/slerp_far_sse2.hpp — the far forms of slerp() for baseline x86-64 builds, where
// the chord polynomials of kernels/slerp_sse2.hpp do not reach.
//
// Double: attitudes more than 90° apart (θ ∈ (π/4, π/2]) with t ∈ [−1, 2]. The general form's circle,
//     q(t) = cos(tθ) q1 + sin(tθ) p/|v|,   p = q1 (0; v),   (q1·e; v) = q1* e,   e = ±q2,
// with a shorter dependency chain than the general form's (slerp.hpp): no libm call, no
// branch, one Cody–Waite step instead of the general reduction, and 1/|v| formed beside θ
// rather than a division after sin(tθ). From A = |q1 − e|² and B = |q1 + e|², √A and √B in
// one square root, then
//     θ = π/2 + 2 atan v,   v = (√A − √B)/(√A + √B) ∈ [−tan(π/8), 0]   (tan(θ/2) = √A/√B),
// atan v by the polynomial of core/fast_trig.hpp, and (cos tθ, sin tθ) (|tθ| ≤ π) from
// tθ = kπ/2 + y, |y| ≤ π/4, by the polynomials of sin_cos_kernel in two lanes.
// The arc's sign is the general form's, q1·q2 < 0 summed as detail::arc_dot sums it, so that
// ends a half turn apart take the same arc on every path; t = 0 gives q1 and t = 1 gives ±q2
// exactly. Here 32.5 ns per element against the general form's 45 and Eigen's 31
// (`slerp_far/double`, -O3). Accuracy (tests/test_slerp.cpp, against long double by a different
// formula): ≤ 2 eps for t ∈ [0, 1] (1.73 measured: θ from A and B carries one rounding more than
// atan2(|v|, q1·e), which would put the square root and a division back on the chain) and ≤ 5 eps
// for |t| ≤ 2.
//
// Float: every angle with t ∈ [−1, 2] outside the chord polynomial's range (turns beyond 90°, and
// extrapolation): the wide form of kernels/slerp_wide.hpp, in double from the float components
// and rounded once — no square root, no reduction, one division, the two sines in two lanes.
// `slerp_far/float` 15.2 ns per element against 31.8 by the general form and Eigen's 17.4 (-O3;
// independent random ends, t ∈ [−0.25, 1.25]); 1.19 eps on the accuracy table's pairs.
#pragma once

#include <hamilton/core/config.hpp>
#include <hamilton/core/fast_trig.hpp>
#include <hamilton/kernels/slerp_wide.hpp>

#if HAMILTON_SSE_SLERP
#include <emmintrin.h>

namespace hamilton {
namespace detail {

/// (cos x, sin x) in the two lanes for x + x_lo, |x| ≤ π (a little beyond is fine), |x_lo| ≤ ulp(x): x = kπ/2 + y with
/// k ∈ {−2, …, 2} in one Cody–Waite step (k π/2's first part exact, the first difference exact
/// by Sterbenz's lemma), the Taylor polynomials of sin_cos_kernel for sin y and cos y in both
/// lanes, then the quadrant: k for the sine, k + 1 for the cosine (cos x = sin(x + π/2)).
HAMILTON_ALWAYS_INLINE __m128d cos_sin_half_turn_pd(double x, double x_lo) {
  const int k = _mm_cvtsd_si32(_mm_set_sd(x * 0.6366197723675814));  // nearest (MXCSR)
  const double kd = static_cast<double>(k);
  const double y1 =
      ((x - kd * 1.5707963267341256) - kd * 6.077100506303966e-11) + (x_lo - kd * 2.0222662487959506e-21);
  const __m128d y = _mm_set1_pd(y1);
  const __m128d z = _mm_mul_pd(y, y);
  const __m128d z2 = _mm_mul_pd(z, z);
  const __m128d z4 = _mm_mul_pd(z2, z2);
  // Lane 0 the sine polynomial's coefficients, lane 1 the cosine's: one register each step.
  const auto sc = [](double sv, double cv) { return _mm_set_pd(cv, sv); };
  const __m128d p01 = _mm_add_pd(sc(-1.0 / 6.0, 1.0 / 24.0), _mm_mul_pd(z, sc(1.0 / 120.0, -1.0 / 720.0)));
  const __m128d p23 = _mm_add_pd(sc(-1.0 / 5040.0, 1.0 / 40320.0), _mm_mul_pd(z, sc(1.0 / 362880.0, -1.0 / 3628800.0)));
  const __m128d p45 =
      _mm_add_pd(sc(-1.0 / 39916800.0, 1.0 / 479001600.0), _mm_mul_pd(z, sc(1.0 / 6227020800.0, -1.0 / 87178291200.0)));
  const __m128d p67 = _mm_add_pd(sc(-1.0 / 1307674368000.0, 1.0 / 20922789888000.0),
                                 _mm_mul_pd(z, sc(1.0 / 355687428096000.0, 0.0)));
  const __m128d p = _mm_add_pd(_mm_add_pd(p01, _mm_mul_pd(z2, p23)), _mm_mul_pd(z4, _mm_add_pd(p45, _mm_mul_pd(z2, p67))));
  // sin y = y + (y z) P, cos y = w + (((1 − w) − z/2) + z² Q) with w = 1 − z/2 (sin_cos_kernel).
  const double zs = y1 * y1;
  const double hz = 0.5 * zs;
  const double w = 1.0 - hz;
  const double s_y = y1 + (y1 * zs) * _mm_cvtsd_f64(p);
  const double c_y = w + (((1.0 - w) - hz) + (zs * zs) * _mm_cvtsd_f64(_mm_unpackhi_pd(p, p)));
  // Quadrant: the sine from k, the cosine from k + 1; odd takes the other polynomial, k & 2 negates.
  const __m128d even_value = _mm_set1_pd(s_y), odd_value = _mm_set1_pd(c_y);
  const __m128i kk = _mm_set_epi32(k + 1, k + 1, k, k);
  const __m128i one = _mm_set1_epi32(1);
  const __m128d odd = _mm_castsi128_pd(_mm_cmpeq_epi32(_mm_and_si128(kk, one), one));
  const __m128d sign = _mm_castsi128_pd(_mm_slli_epi64(_mm_and_si128(kk, _mm_set_epi32(2, 0, 2, 0)), 30));
  const __m128d r = _mm_or_pd(_mm_and_pd(odd, odd_value), _mm_andnot_pd(odd, even_value));  // lanes sin x, cos x
  const __m128d signed_r = _mm_xor_pd(r, sign);
  return _mm_shuffle_pd(signed_r, signed_r, 1);  // lanes cos x, sin x
}

/// (cos tθ, sin tθ) for the far form's θ (see the top of this file), from AB = (A, B) for the
/// end on q1's hemisphere.
HAMILTON_ALWAYS_INLINE __m128d slerp_far_cos_sin(__m128d AB, double t) {
  const __m128d roots = _mm_sqrt_pd(AB);  // √A, √B
  const double sa = _mm_cvtsd_f64(roots), sb = _mm_cvtsd_f64(_mm_unpackhi_pd(roots, roots));
  const double v = (sa - sb) / (sa + sb);
  const double z = v * v;
  const double P = atan_polynomial(z);
  // θ = π/2 + 2 atan v = π/2 + 2v + 2vzP, π/2 in two parts, the small terms first.
  constexpr double pio2_hi = 1.5707963267948966, pio2_lo = 6.123233995736766e-17;
  // θ as hi + lo (Fast2Sum: |2v| < π/2), lo carried into the reduced argument, where it is not
  // lost to the rounding of θ (t θ's own rounding stays).
  const double v2 = 2.0 * v;
  const double theta = pio2_hi + v2;
  const double theta_lo = ((pio2_hi - theta) + v2) + ((v2 * z) * P + pio2_lo);
  return cos_sin_half_turn_pd(t * theta, t * theta_lo);
}

/// The far form (see the top of this file) of q1 and q2 (four doubles each, w x y z, 16-byte
/// aligned; q2 also in registers as (b01, b23)), e = −q2 where dot = q1·q2 (arc_dot's sum) is
/// negative, from minus_plus = (|q1 − q2|², |q1 + q2|²), into (r01, r23):
///     r = cos(tθ) q1 + sin(tθ) p/|v|,   p = q1 (0; v),   (·; v) = q1* e,   e = ±q2,
/// the general form's perpendicular (slerp.hpp: no cancellation for any θ, and |p| = |v| to
/// rounding whatever q1's rounding), exactly e at t = 1 (and q1 at t = 0: sin 0 = 0, cos 0 = 1).
HAMILTON_ALWAYS_INLINE void slerp_far_sse2(const double* q1, const double* q2, __m128d b01, __m128d b23,
                                           __m128d minus_plus, double dot, double t, __m128d& r01,
                                           __m128d& r23) {
  const bool flip = dot < 0.0;
  const __m128d sign = _mm_set1_pd(flip ? -0.0 : 0.0);
  const __m128d e01 = _mm_xor_pd(b01, sign), e23 = _mm_xor_pd(b23, sign);
  // v, p and 1/|v| beside θ.
  const double w1 = q1[0], x1 = q1[1], y1 = q1[2], z1 = q1[3];
  const double w2 = q2[0], x2 = q2[1], y2 = q2[2], z2 = q2[3];
  const double vx0 = (w1 * x2 - w2 * x1) - (y1 * z2 - z1 * y2);
  const double vy0 = (w1 * y2 - w2 * y1) - (z1 * x2 - x1 * z2);
  const double vz0 = (w1 * z2 - w2 * z1) - (x1 * y2 - y1 * x2);
  const double vx = flip ? -vx0 : vx0, vy = flip ? -vy0 : vy0, vz = flip ? -vz0 : vz0;
  const __m128d p01 = _mm_set_pd(w1 * vx + y1 * vz - z1 * vy, -(x1 * vx) - y1 * vy - z1 * vz);
  const __m128d p23 = _mm_set_pd(w1 * vz + x1 * vy - y1 * vx, w1 * vy - x1 * vz + z1 * vx);
  const __m128d norm_v = _mm_sqrt_pd(_mm_set1_pd((vx * vx + vy * vy) + vz * vz));
  const __m128d inv_norm = _mm_div_pd(_mm_set1_pd(1.0), norm_v);
  const __m128d a01 = _mm_load_pd(q1), a23 = _mm_load_pd(q1 + 2);
  const __m128d cs = slerp_far_cos_sin(flip ? _mm_shuffle_pd(minus_plus, minus_plus, 1) : minus_plus, t);
  const __m128d c = _mm_unpacklo_pd(cs, cs), s = _mm_mul_pd(_mm_unpackhi_pd(cs, cs), inv_norm);
  const __m128d at_end = _mm_castsi128_pd(_mm_set1_epi64x(t == 1.0 ? -1 : 0));
  const __m128d q01 = _mm_add_pd(_mm_mul_pd(c, a01), _mm_mul_pd(s, p01));
  const __m128d q23 = _mm_add_pd(_mm_mul_pd(c, a23), _mm_mul_pd(s, p23));
  r01 = _mm_or_pd(_mm_and_pd(at_end, e01), _mm_andnot_pd(at_end, q01));
  r23 = _mm_or_pd(_mm_and_pd(at_end, e23), _mm_andnot_pd(at_end, q23));
}

/// The wide form of float slerp() (kernels/slerp_wide.hpp: t ∈ [−1, 2], any angle, in double from
/// the float components), slerp_wide_float's operations in its order, from the components widened
/// (a01, a23, b01, b23), minus_plus = (|q1 − q2|², |q1 + q2|²) as float forms them, widened, and
/// q1·q2 in lane 0 of dot (arc_dot's sum in float), into r (four floats, 16-byte aligned). Both
/// ratios A/B and B/A in one division, then the one of the arc that dot decides, so that the dot and
/// its mask are formed off the chain; the two sines in two lanes.
HAMILTON_ALWAYS_INLINE void slerp_wide_sse2(__m128d a01, __m128d a23, __m128d b01, __m128d b23, __m128d minus_plus,
                                            __m128 dot, float t, float* r) {
  using C = SlerpWideFloat;
  const __m128d ratios = _mm_div_pd(minus_plus, _mm_shuffle_pd(minus_plus, minus_plus, 1));
  const __m128 negative = _mm_cmplt_ss(dot, _mm_setzero_ps());
  const __m128d flip = _mm_castsi128_pd(_mm_shuffle_epi32(_mm_castps_si128(negative), 0));
  const double z =
      _mm_cvtsd_f64(_mm_or_pd(_mm_and_pd(flip, _mm_unpackhi_pd(ratios, ratios)), _mm_andnot_pd(flip, ratios)));
  // F(z) = E(z²) + z O(z²), E in lane 0 and O in lane 1.
  const auto eo = [](int k) { return _mm_set_pd(C::F_odd[k], C::F_even[k]); };
  const __m128d y = _mm_set1_pd(z * z);
  const __m128d y2 = _mm_mul_pd(y, y), y4 = _mm_mul_pd(y2, y2);
  const __m128d p01 = _mm_add_pd(eo(0), _mm_mul_pd(y, eo(1)));
  const __m128d p23 = _mm_add_pd(eo(2), _mm_mul_pd(y, eo(3)));
  const __m128d p45 = _mm_add_pd(eo(4), _mm_mul_pd(y, eo(5)));
  const __m128d even_odd = _mm_add_pd(_mm_add_pd(p01, _mm_mul_pd(y2, p23)), _mm_mul_pd(y4, p45));
  const double F = _mm_cvtsd_f64(even_odd) + z * _mm_cvtsd_f64(_mm_unpackhi_pd(even_odd, even_odd));
  // Lanes w = 1 − t and w = t (both exact): x² = w²θ², w θ/sin θ, S(x²), their product.
  const double td = static_cast<double>(t);
  const __m128d w = _mm_set_pd(td, 1.0 - td);
  const __m128d x2 = _mm_mul_pd(_mm_mul_pd(w, w), _mm_set1_pd(((4.0 * z) * F) * F));
  const __m128d wg = _mm_mul_pd(w, _mm_set1_pd(F * (1.0 + z)));
  const auto s = [](int k) { return _mm_set1_pd(C::S[k]); };
  const __m128d x4 = _mm_mul_pd(x2, x2), x8 = _mm_mul_pd(x4, x4);
  const __m128d S = _mm_add_pd(
      _mm_add_pd(_mm_add_pd(s(0), _mm_mul_pd(x2, s(1))), _mm_mul_pd(x4, _mm_add_pd(s(2), _mm_mul_pd(x2, s(3))))),
      _mm_mul_pd(x8, _mm_add_pd(_mm_add_pd(s(4), _mm_mul_pd(x2, s(5))), _mm_mul_pd(x4, _mm_add_pd(s(6), _mm_mul_pd(x2, s(7)))))));
  const __m128d k = _mm_mul_pd(wg, S);
  const __m128d k0 = _mm_unpacklo_pd(k, k), k1 = _mm_unpackhi_pd(k, k);
  const __m128d sign = _mm_and_pd(flip, _mm_set1_pd(-0.0));
  const __m128d r01 = _mm_add_pd(_mm_mul_pd(k0, a01), _mm_mul_pd(k1, _mm_xor_pd(b01, sign)));
  const __m128d r23 = _mm_add_pd(_mm_mul_pd(k0, a23), _mm_mul_pd(k1, _mm_xor_pd(b23, sign)));
  _mm_store_ps(r, _mm_movelh_ps(_mm_cvtpd_ps(r01), _mm_cvtpd_ps(r23)));
}

/// Whether slerp()'s far form applies: t ∈ [−1, 2] and the chord A of the shorter arc
/// beyond the chord polynomial's range (and finite: false for NaN).
HAMILTON_ALWAYS_INLINE bool slerp_far_applies(double A, double max_chord2, double t) {
  return t >= -1.0 && t <= 2.0 && A > max_chord2 && A <= 4.0;
}

/// Whether the wide form applies: t ∈ [−1, 2] and finite ends (A = min(|q1 ∓ q2|²) ≤ 4; false for
/// NaN and infinities).
HAMILTON_ALWAYS_INLINE bool slerp_wide_applies(float A, float t) { return t >= -1.0f && t <= 2.0f && A <= 4.0f; }

}  // namespace detail
}  // namespace hamilton

#endif  // HAMILTON_SSE_SLERP
