// hamilton/kernels/slerp_far_sse2.hpp — the far forms of slerp() for baseline x86-64 builds, where
// the chord polynomials of kernels/slerp_sse2.hpp do not reach.
//
// Double: attitudes more than 90° apart (θ ∈ (π/4, π/2]), and any angle with t outside [0, 1], for
// t ∈ [−1, 2]: the far form of kernels/slerp_far.hpp — the general form's circle from the nearer end,
// θ = π/2 − atan(d/|v|) (or atan(|v|/d) below π/4) by a polynomial in the ratio's square (no square
// root before it), cos and sin of τθ (|τθ| ≤ π/2) by polynomials without a reduction; no libm call,
// the square root and the divisions for 1/|v| and the ratio itself beside the polynomial. The arc's sign is
// the general form's (q1·q2 < 0 summed as detail::arc_dot sums it), so that ends a half turn apart
// take the same arc on every path; t = 0 gives q1 and t = 1 gives ±q2 exactly. Attitudes 90° or more
// apart take its Gram–Schmidt branch (slerp_far_gram_schmidt_sse2: no relative rotation, |v|² = 1 − d²,
// one form of θ), about 40 fewer operations.
// `slerp_far/double` (-O3; independent random ends, t ∈ [−0.25, 1.25]): see benchmarks/README.md.
//
// Float: every angle with t ∈ [−1, 2] outside the chord polynomial's range (turns beyond 90°, and
// extrapolation): the wide form of kernels/slerp_wide.hpp, in double from the float components
// and rounded once — no square root, no reduction, one division, the two sines in two lanes.
// `slerp_far/float` 13.9–14.2 ns per element against 31.8 by the general form and Eigen's 18.1–18.9 (-O3;
// independent random ends, t ∈ [−0.25, 1.25]); 1.19 eps on the accuracy table's pairs.
#pragma once

#include <hamilton/core/config.hpp>
#include <hamilton/core/fast_trig.hpp>
#include <hamilton/kernels/slerp_far.hpp>
#include <hamilton/kernels/slerp_wide.hpp>

#if HAMILTON_SSE_SLERP
#include <emmintrin.h>

namespace hamilton {
namespace detail {

/// mask ? yes : no, lane by lane (each mask lane all ones or all zeros).
HAMILTON_ALWAYS_INLINE __m128d select_pd(__m128d mask, __m128d yes, __m128d no) {
  return _mm_or_pd(_mm_and_pd(mask, yes), _mm_andnot_pd(mask, no));
}

/// mask ? yes : no, lane by lane (float).
HAMILTON_ALWAYS_INLINE __m128 select_ps(__m128 mask, __m128 yes, __m128 no) {
  return _mm_or_ps(_mm_and_ps(mask, yes), _mm_andnot_ps(mask, no));
}

/// The sign bit in both lanes where flip, else zero: e = q2 xor this. (From the integer bits: under
/// -fno-signed-zeros GCC may fold flip ? −0.0 : 0.0 to 0.)
HAMILTON_ALWAYS_INLINE __m128d arc_sign_pd(bool flip) {
  return _mm_castsi128_pd(_mm_set1_epi64x(flip ? static_cast<long long>(0x8000000000000000ull) : 0));
}

/// Two of slerp_far_estrin11 at once: lane 0 the polynomial of c0, lane 1 that of c1, both at u.
HAMILTON_ALWAYS_INLINE __m128d slerp_far_estrin11_pd(const double* c0, const double* c1, double u1) {
  const auto c = [&](int k) { return _mm_set_pd(c1[k], c0[k]); };
  const __m128d u = _mm_set1_pd(u1);
  const __m128d u2 = _mm_mul_pd(u, u), u4 = _mm_mul_pd(u2, u2), u8 = _mm_mul_pd(u4, u4);
  const __m128d q0 = _mm_add_pd(_mm_add_pd(c(0), _mm_mul_pd(u, c(1))), _mm_mul_pd(u2, _mm_add_pd(c(2), _mm_mul_pd(u, c(3)))));
  const __m128d q1 = _mm_add_pd(_mm_add_pd(c(4), _mm_mul_pd(u, c(5))), _mm_mul_pd(u2, _mm_add_pd(c(6), _mm_mul_pd(u, c(7)))));
  const __m128d q2 = _mm_add_pd(_mm_add_pd(c(8), _mm_mul_pd(u, c(9))), _mm_mul_pd(u2, c(10)));
  return _mm_add_pd(_mm_add_pd(q0, _mm_mul_pd(u4, q1)), _mm_mul_pd(u8, q2));
}

/// Two of slerp_far_estrin8 at once (lanes as slerp_far_estrin11_pd).
HAMILTON_ALWAYS_INLINE __m128d slerp_far_estrin8_pd(const double* c0, const double* c1, double u1) {
  const auto c = [&](int k) { return _mm_set_pd(c1[k], c0[k]); };
  const __m128d u = _mm_set1_pd(u1);
  const __m128d u2 = _mm_mul_pd(u, u), u4 = _mm_mul_pd(u2, u2);
  const __m128d low = _mm_add_pd(_mm_add_pd(c(0), _mm_mul_pd(u, c(1))), _mm_mul_pd(u2, _mm_add_pd(c(2), _mm_mul_pd(u, c(3)))));
  const __m128d high = _mm_add_pd(_mm_add_pd(c(4), _mm_mul_pd(u, c(5))), _mm_mul_pd(u2, _mm_add_pd(c(6), _mm_mul_pd(u, c(7)))));
  return _mm_add_pd(low, _mm_mul_pd(u4, high));
}

/// w F(y) = atan w for y = w² ∈ [0, 1] (slerp_far_angle's wF): F's halves in the lanes of one register.
HAMILTON_ALWAYS_INLINE double slerp_far_atan_sse2(double w, double y) {
  using C = SlerpFarDouble;
  const __m128d halves = slerp_far_estrin11_pd(C::atan_ratio_low, C::atan_ratio_high, y);
  const double yy = y * y, y8 = (yy * yy) * (yy * yy), y11 = (y8 * yy) * y;
  return w * (_mm_cvtsd_f64(halves) + y11 * _mm_cvtsd_f64(_mm_unpackhi_pd(halves, halves)));
}

/// r = cos(τθ) start + (sin(τθ)/|v|) toward into (r01, r23), θ as theta + theta_lo: cos and sin by
/// slerp_far_cos_sin's operations, the two tails in the lanes of one register.
HAMILTON_ALWAYS_INLINE void slerp_far_point_sse2(double tau, double theta, double theta_lo, double inv_norm,
                                                 __m128d start01, __m128d start23, __m128d toward01, __m128d toward23,
                                                 __m128d& r01, __m128d& r23) {
  using C = SlerpFarDouble;
  const double x = tau * theta, x_lo = tau * theta_lo;
  const double u = x * x + (2.0 * x) * x_lo;
  const __m128d tails = slerp_far_estrin8_pd(C::cos_tail, C::sin_tail, u);
  const double hu = 0.5 * u, wc = 1.0 - hu;
  const __m128d c = _mm_set1_pd(wc + (((1.0 - wc) - hu) + (u * u) * _mm_cvtsd_f64(tails)));
  const __m128d s =
      _mm_set1_pd((x + (x_lo + (x * u) * _mm_cvtsd_f64(_mm_unpackhi_pd(tails, tails)))) * inv_norm);
  r01 = _mm_add_pd(_mm_mul_pd(c, start01), _mm_mul_pd(s, toward01));
  r23 = _mm_add_pd(_mm_mul_pd(c, start23), _mm_mul_pd(s, toward23));
}

/// The far form (kernels/slerp_far.hpp: slerp_far_double's operations in its order, the two halves
/// of F and the two tails each in the lanes of one register) of q1 and q2 (four doubles each, w x y
/// z, 16-byte aligned; q2 also in registers as (b01, b23)), e = −q2 where dot = q1·q2 (arc_dot's
/// sum) is negative, into (r01, r23). Selects on masks rather than bools for the end it starts from
/// (GCC would branch on those, and t is a coin toss in some loops); the arc's sign as a bool, which
/// GCC turns into a branch whose outcome is known soon after the loads (a mask there measured 4 %
/// slower on random ends).
HAMILTON_ALWAYS_INLINE void slerp_far_sse2(const double* q1, const double* q2, __m128d b01, __m128d b23, double dot,
                                           double t, __m128d& r01, __m128d& r23) {
  const bool flip = dot < 0.0;
  const double d = flip ? -dot : dot;
  const __m128d sign = arc_sign_pd(flip);
  const __m128d e01 = _mm_xor_pd(b01, sign), e23 = _mm_xor_pd(b23, sign);
  const double w1 = q1[0], x1 = q1[1], y1 = q1[2], z1 = q1[3];
  const double w2 = q2[0], x2 = q2[1], y2 = q2[2], z2 = q2[3];
  const double vx0 = (w1 * x2 - w2 * x1) - (y1 * z2 - z1 * y2);
  const double vy0 = (w1 * y2 - w2 * y1) - (z1 * x2 - x1 * z2);
  const double vz0 = (w1 * z2 - w2 * z1) - (x1 * y2 - y1 * x2);
  const double vx = flip ? -vx0 : vx0, vy = flip ? -vy0 : vy0, vz = flip ? -vz0 : vz0;
  const __m128d p01 = _mm_set_pd(w1 * vx + y1 * vz - z1 * vy, -(x1 * vx) - y1 * vy - z1 * vz);
  const __m128d p23 = _mm_set_pd(w1 * vz + x1 * vy - y1 * vx, w1 * vy - x1 * vz + z1 * vx);
  const double vv = (vx * vx + vy * vy) + vz * vz;
  // θ (slerp_far_angle), F's halves in two lanes.
  const double dd2 = d * d;
  const bool near = dd2 > vv;
  const double y = near ? vv / dd2 : dd2 / vv;
  const double norm = std::sqrt(vv);
  // w and 1/|v| in one division.
  const __m128d quotients =
      _mm_div_pd(_mm_set_pd(1.0, near ? norm : d), _mm_set_pd(vv > 0.0 ? norm : 1.0, near ? d : norm));
  const double w = _mm_cvtsd_f64(quotients), inv_norm = _mm_cvtsd_f64(_mm_unpackhi_pd(quotients, quotients));
  const double wF = slerp_far_atan_sse2(w, y);
  constexpr double pio2_hi = 1.5707963267948966, pio2_lo = 6.123233995736766e-17;
  const double theta = near ? wF : pio2_hi - wF;
  const double theta_lo = near ? 0.0 : ((pio2_hi - theta) - wF) + pio2_lo;
  // The nearer end: q1 and p for t ≤ 1/2, else e and p' = |v|² q1 − d p with τ = 1 − t.
  const __m128d second = _mm_cmpgt_pd(_mm_set1_pd(t), _mm_set1_pd(0.5));
  const double tau = _mm_cvtsd_f64(select_pd(second, _mm_set_sd(1.0 - t), _mm_set_sd(t)));
  const __m128d a01 = _mm_load_pd(q1), a23 = _mm_load_pd(q1 + 2);
  const __m128d dd = _mm_set1_pd(d), vv2 = _mm_set1_pd(vv);
  const __m128d toward01 = select_pd(second, _mm_sub_pd(_mm_mul_pd(vv2, a01), _mm_mul_pd(dd, p01)), p01);
  const __m128d toward23 = select_pd(second, _mm_sub_pd(_mm_mul_pd(vv2, a23), _mm_mul_pd(dd, p23)), p23);
  const __m128d start01 = select_pd(second, e01, a01), start23 = select_pd(second, e23, a23);
  slerp_far_point_sse2(tau, theta, theta_lo, inv_norm, start01, start23, toward01, toward23, r01, r23);
}

/// The far form's Gram–Schmidt branch (kernels/slerp_far.hpp: slerp_far_double where
/// slerp_far_gram_schmidt(d²), attitudes at least 90° apart), its operations in its order, from q1
/// (four doubles, 16-byte aligned), q2 in registers (b01, b23), dot = q1·q2 (arc_dot's sum) and t,
/// into (r01, r23): |v|² = 1 − d², no relative rotation, and no choice between the two forms of θ
/// (cot θ = d/|v| ≤ 1 there); the directions along the circle p = e − d q1 and p' = q1 − d e.
HAMILTON_ALWAYS_INLINE void slerp_far_gram_schmidt_sse2(const double* q1, __m128d b01, __m128d b23, double dot, double t,
                                                        __m128d& r01, __m128d& r23) {
  const bool flip = dot < 0.0;
  const double d = flip ? -dot : dot;
  const __m128d sign = arc_sign_pd(flip);
  const __m128d e01 = _mm_xor_pd(b01, sign), e23 = _mm_xor_pd(b23, sign);
  const __m128d a01 = _mm_load_pd(q1), a23 = _mm_load_pd(q1 + 2);
  // θ = π/2 − atan(d/|v|) (slerp_far_angle), w = d/|v| and 1/|v| in one division.
  const double dd = d * d;
  const double vv = 1.0 - dd;
  const double y = dd / vv;
  const double norm = std::sqrt(vv);
  const __m128d quotients = _mm_div_pd(_mm_set_pd(1.0, d), _mm_set1_pd(norm));
  const double w = _mm_cvtsd_f64(quotients), inv_norm = _mm_cvtsd_f64(_mm_unpackhi_pd(quotients, quotients));
  const double wF = slerp_far_atan_sse2(w, y);
  constexpr double pio2_hi = 1.5707963267948966, pio2_lo = 6.123233995736766e-17;
  const double theta = pio2_hi - wF;
  const double theta_lo = ((pio2_hi - theta) - wF) + pio2_lo;
  // The nearer end: from q1 toward e − d q1 for t ≤ 1/2, else from e toward q1 − d e, τ = 1 − t.
  const __m128d second = _mm_cmpgt_pd(_mm_set1_pd(t), _mm_set1_pd(0.5));
  const double tau = _mm_cvtsd_f64(select_pd(second, _mm_set_sd(1.0 - t), _mm_set_sd(t)));
  const __m128d start01 = select_pd(second, e01, a01), start23 = select_pd(second, e23, a23);
  const __m128d other01 = select_pd(second, a01, e01), other23 = select_pd(second, a23, e23);
  const __m128d dv = _mm_set1_pd(d);
  const __m128d toward01 = _mm_sub_pd(other01, _mm_mul_pd(dv, start01));
  const __m128d toward23 = _mm_sub_pd(other23, _mm_mul_pd(dv, start23));
  slerp_far_point_sse2(tau, theta, theta_lo, inv_norm, start01, start23, toward01, toward23, r01, r23);
}

/// S's coefficients each twice, a lane pair per coefficient (16-byte aligned), for slerp_wide_sse2.
struct SlerpWideS2 {
  /// S[0], S[0], S[1], S[1], …, S[6], S[6].
  alignas(16) static constexpr double pairs[14] = {
      SlerpWideFloat::S[0], SlerpWideFloat::S[0], SlerpWideFloat::S[1], SlerpWideFloat::S[1],
      SlerpWideFloat::S[2], SlerpWideFloat::S[2], SlerpWideFloat::S[3], SlerpWideFloat::S[3],
      SlerpWideFloat::S[4], SlerpWideFloat::S[4], SlerpWideFloat::S[5], SlerpWideFloat::S[5],
      SlerpWideFloat::S[6], SlerpWideFloat::S[6]};
};

/// p, with its target's values hidden from the optimiser (an empty asm that may change p): GCC
/// then takes each pair of a table as a memory operand of the multiply or add rather than load
/// one double and broadcast it, as it does with a constant it can see is uniform (seven
/// shuffles fewer in the wide form: about 1 % faster on random ends).
HAMILTON_ALWAYS_INLINE const double* opaque(const double* p) {
  __asm__("" : "+r"(p));
  return p;
}

/// The wide form of float slerp() (kernels/slerp_wide.hpp: t ∈ [−1, 2], any angle, in double from
/// the float components), slerp_wide_float's operations in its order, from the components widened
/// (a01, a23, b01, b23), minus_plus = (|q1 − q2|², |q1 + q2|²) as float forms them, widened, and
/// q1·q2 in lane 0 of dot (arc_dot's sum in float), into r (four floats, 16-byte aligned). Both
/// ratios A/B and B/A in one division, then the one of the arc that dot decides, so that the dot is
/// formed off the chain; the two sines in two lanes; e = −q2 as the second coefficient's sign.
HAMILTON_ALWAYS_INLINE void slerp_wide_sse2(__m128d a01, __m128d a23, __m128d b01, __m128d b23, __m128d minus_plus,
                                            __m128 dot, float t, float* r) {
  using C = SlerpWideFloat;
  const __m128d ratios = _mm_div_pd(minus_plus, _mm_shuffle_pd(minus_plus, minus_plus, 1));
  // The arc as a bool (GCC branches on it; the branch resolves soon after the loads): 5 % faster on
  // random ends than a select on the mask, which put three operations between the division and F.
  const bool negative = _mm_cvtss_f32(dot) < 0.0f;
  const double z = negative ? _mm_cvtsd_f64(_mm_unpackhi_pd(ratios, ratios)) : _mm_cvtsd_f64(ratios);
  // F(z) = E(z²) + z O(z²), E in lane 0 and O in lane 1.
  const auto eo = [](int k) { return _mm_set_pd(C::F_odd[k], C::F_even[k]); };
  const __m128d y = _mm_set1_pd(z * z);
  const __m128d y2 = _mm_mul_pd(y, y), y4 = _mm_mul_pd(y2, y2);
  const __m128d p01 = _mm_add_pd(eo(0), _mm_mul_pd(y, eo(1)));
  const __m128d p23 = _mm_add_pd(eo(2), _mm_mul_pd(y, eo(3)));
  const __m128d even_odd = _mm_add_pd(_mm_add_pd(p01, _mm_mul_pd(y2, p23)), _mm_mul_pd(y4, eo(4)));
  const double F = _mm_cvtsd_f64(even_odd) + z * _mm_cvtsd_f64(_mm_unpackhi_pd(even_odd, even_odd));
  // Lanes w = 1 − t and w = t (both exact): x² = w²θ², w θ/sin θ, S(x²), their product.
  const double td = static_cast<double>(t);
  const __m128d w = _mm_set_pd(td, 1.0 - td);
  const __m128d x2 = _mm_mul_pd(_mm_mul_pd(w, w), _mm_set1_pd(((4.0 * z) * F) * F));
  // k1 e = (−k1) q2 where e = −q2, the same bits: the sign goes on w θ/sin θ's second lane.
  const __m128d e_sign = _mm_castsi128_pd(_mm_set_epi64x(negative ? static_cast<long long>(0x8000000000000000ull) : 0, 0));
  const __m128d wg = _mm_xor_pd(_mm_mul_pd(w, _mm_set1_pd(F * (1.0 + z))), e_sign);
  const double* S2 = opaque(SlerpWideS2::pairs);
  const auto s = [&](int k) { return _mm_load_pd(S2 + 2 * k); };
  const __m128d x4 = _mm_mul_pd(x2, x2), x8 = _mm_mul_pd(x4, x4);
  const __m128d S = _mm_add_pd(
      _mm_add_pd(_mm_add_pd(s(0), _mm_mul_pd(x2, s(1))), _mm_mul_pd(x4, _mm_add_pd(s(2), _mm_mul_pd(x2, s(3))))),
      _mm_mul_pd(x8, _mm_add_pd(_mm_add_pd(s(4), _mm_mul_pd(x2, s(5))), _mm_mul_pd(x4, s(6)))));
  const __m128d k = _mm_mul_pd(wg, S);
  const __m128d k0 = _mm_unpacklo_pd(k, k), k1 = _mm_unpackhi_pd(k, k);
  const __m128d r01 = _mm_add_pd(_mm_mul_pd(k0, a01), _mm_mul_pd(k1, b01));
  const __m128d r23 = _mm_add_pd(_mm_mul_pd(k0, a23), _mm_mul_pd(k1, b23));
  _mm_store_ps(r, _mm_movelh_ps(_mm_cvtpd_ps(r01), _mm_cvtpd_ps(r23)));
}

/// Whether the wide form applies: t ∈ [−1, 2] and finite ends (A = min(|q1 ∓ q2|²) ≤ 4; false for
/// NaN and infinities).
HAMILTON_ALWAYS_INLINE bool slerp_wide_applies(float A, float t) { return t >= -1.0f && t <= 2.0f && A <= 4.0f; }

}  // namespace detail
}  // namespace hamilton

#endif  // HAMILTON_SSE_SLERP
