// hamilton/kernels/slerp_far.hpp — double slerp for attitudes more than 90° apart and t ∈ [−1, 2]:
// the formula of slerp()'s baseline form beyond the chord kernel's range (kernels/slerp_far_sse2.hpp)
// and of batch::slerp's AVX2 kernel for the same elements (kernels/slerp_far_avx2.hpp), written out
// here once in plain C++ with the kernels' operations in the kernels' order, as their reference
// (tests/test_slerp.cpp, tests/test_batch.cpp) and the home of their coefficients.
//
// The general form's circle (slerp.hpp), q(t) = cos(tθ) q1 + sin(tθ) p/|v| with e = ±q2 on q1's
// hemisphere (−q2 where q1·q2, summed as detail::arc_dot sums it, is negative), (d; v) = q1* e and
// p = q1 (0; v), evaluated from the nearer end:
//     t ≤ 1/2:  q(t) = cos(τθ) q1 + sin(τθ) p/|v|,   τ = t,
//     t > 1/2:  q(t) = cos(τθ) e + sin(τθ) p'/|v|,   τ = 1 − t (exact),   p' = e (0; −v) = |v|² q1 − d p,
// the second the same circle run backwards from e (e* q1 = (d; −v)). For attitudes 90° or more apart
// (d² ≤ 1/2: slerp_far_gram_schmidt) the directions come without the relative rotation, by
// Gram–Schmidt: p = e − d q1 and p' = q1 − d e, with |v|² = 1 − d² ≥ 1/2, so no cancellation (the
// general form forms v because ends nearly equal or antipodal make e − d q1 a difference of nearly
// equal quaternions; here |p| ≥ √½); nearer ends, which the far form takes for t outside [0, 1], keep
// v. So |τθ| ≤ π/4 for t ∈ [0, 1]
// (θ ≤ π/2) and ≤ π/2 for t ∈ [−1, 2]; the rounding of θ moves the point by at most |τ| of it, half
// of what it moves the one-sided form by at t = 1; and t = 0 gives q1, t = 1 gives e exactly (τ = 0:
// cos 0 = 1, sin 0 = 0), without a select.
// θ = π/2 − atan w with w = d/|v| = cot θ ∈ [0, 1] for θ ≥ π/4, θ = atan w with w = |v|/d = tan θ
// below (the far form also takes near ends with t outside [0, 1]); atan w = w F(w²),
// F(y) = atan(√y)/√y: a division of squares that needs no square root on the way to F (w and 1/|v|
// are formed beside it), where the form it replaces (atan of (√A − √B)/(√A + √B)) had a square root
// and a division one after the other.
// cos x = 1 − x²/2 + x⁴ Q(x²) and sin x = x + x³ P(x²) for |x| ≤ π/2, no argument reduction.
// The polynomials are Chebyshev fits computed for hamilton by tools/fit_slerp_polynomials.py:
// F of degree 21 on [0, 1] (0.08 eps relative, coefficients rounded), Q and P of degree 7 on
// [0, (π/2)²] (0.07 and 0.16 eps of cos x and sin x at |x| = π/2; far less for t ∈ [0, 1]).
// Accuracy (tests/test_slerp.cpp, against long double by a different formula): ≤ 2 eps for
// t ∈ [0, 1], ≤ 5 eps for t ∈ [−1, 2] (1.30 and 2.54 measured there; with p from v throughout, 1.41
// and 2.18; the form before this one, θ from |q1 ∓ q2|² and run from q1 only, 1.84 and 3.36 on 4·10⁵
// random pairs).
#pragma once

#include <hamilton/core/scalar.hpp>

namespace hamilton {
namespace detail {

/// The coefficients of the double far form (see the top of this file), as fitted, low degree first.
struct SlerpFarDouble {
  /// F(y) = low(y) + y¹¹ high(y): the coefficients of y⁰ … y¹⁰ and of y¹¹ … y²¹.
  static constexpr double atan_ratio_low[11] = {
      1.0,                  -0.3333333333333325,  0.19999999999986157, -0.14285714284820428,
      0.11111111080383854,  -0.09090908440338843, 0.07692298432985685, -0.06666572806289763,
      0.05881647236717415,  -0.05259103789485882, 0.0474370596643217};
  static constexpr double atan_ratio_high[11] = {
      -0.042828645702794474, 0.038129809754225044, -0.03264116292977077,  0.0259471057039563,
      -0.018386836817918875, 0.011122014669752633, -0.005484778971809356, 0.002090633535263676,
      -0.0005727925781292097, 9.978410811953032e-05, -8.26799581733715e-06};
  /// Q(u), cos x = 1 − u/2 + u² Q(u), u = x².
  static constexpr double cos_tail[8] = {0.041666666666666664,   -0.001388888888888888,  2.480158730157985e-05,
                                         -2.7557319221569563e-07, 2.0876756602875463e-09, -1.1470712272749466e-11,
                                         4.7778779252458453e-14,  -1.5218638369243573e-16};
  /// P(u), sin x = x + x u P(u).
  static constexpr double sin_tail[8] = {-0.16666666666666666,  0.008333333333333316,   -0.00019841269841254974,
                                         2.7557319219163234e-06, -2.5052107616996182e-08, 1.6058977312464087e-10,
                                         -7.643970296798572e-13, 2.7314447669863995e-15};
  /// The largest A = min(|q1 ∓ q2|²) left to the chord kernels: 2 − √2, attitudes 90° apart.
  static constexpr double max_chord2 = 0.58578643762690495119831127579030192143;
};

/// c[0] + … + c[10] u¹⁰ in the kernels' order (Estrin: pairs, then by u², u⁴, u⁸).
HAMILTON_ALWAYS_INLINE double slerp_far_estrin11(const double* c, double u) {
  const double u2 = u * u, u4 = u2 * u2, u8 = u4 * u4;
  const double q0 = (c[0] + u * c[1]) + u2 * (c[2] + u * c[3]);
  const double q1 = (c[4] + u * c[5]) + u2 * (c[6] + u * c[7]);
  const double q2 = (c[8] + u * c[9]) + u2 * c[10];
  return (q0 + u4 * q1) + u8 * q2;
}

/// c[0] + … + c[7] u⁷ in the kernels' order (Estrin).
HAMILTON_ALWAYS_INLINE double slerp_far_estrin8(const double* c, double u) {
  const double u2 = u * u, u4 = u2 * u2;
  return ((c[0] + u * c[1]) + u2 * (c[2] + u * c[3])) + u4 * ((c[4] + u * c[5]) + u2 * (c[6] + u * c[7]));
}

/// θ as hi + lo from d = q1·e ≥ 0 and |v|² (not both 0), with 1/|v| (1 where v = 0): π/2 − w F(w²), w = d/|v| = cot θ,
/// for θ ≥ π/4 (d ≤ |v|), else w F(w²) with w = |v|/d = tan θ.
HAMILTON_ALWAYS_INLINE void slerp_far_angle(double d, double vv, double& theta, double& theta_lo, double& inv_norm) {
  using C = SlerpFarDouble;
  const double dd = d * d;
  const bool near = dd > vv;  // θ < π/4
  const double y = near ? vv / dd : dd / vv;
  const double norm = std::sqrt(vv);
  inv_norm = 1.0 / (vv > 0.0 ? norm : 1.0);  // (v = 0 and p = 0 for ends equal to rounding: s p = 0)
  const double w = near ? norm / d : d / norm;
  const double y2 = y * y, y8 = (y2 * y2) * (y2 * y2), y11 = (y8 * y2) * y;
  const double F = slerp_far_estrin11(C::atan_ratio_low, y) + y11 * slerp_far_estrin11(C::atan_ratio_high, y);
  const double wF = w * F;
  constexpr double pio2_hi = 1.5707963267948966, pio2_lo = 6.123233995736766e-17;
  theta = near ? wF : pio2_hi - wF;
  theta_lo = near ? 0.0 : ((pio2_hi - theta) - wF) + pio2_lo;  // (Fast2Sum: wF ≤ π/4 < π/2)
}

/// cos x and sin x / |v| for x + x_lo, |x| ≤ π/2 (a little beyond is fine), by the tails Q and P.
HAMILTON_ALWAYS_INLINE void slerp_far_cos_sin(double x, double x_lo, double inv_norm, double& c, double& s) {
  using C = SlerpFarDouble;
  const double u = x * x + (2.0 * x) * x_lo;
  const double Q = slerp_far_estrin8(C::cos_tail, u), P = slerp_far_estrin8(C::sin_tail, u);
  const double hu = 0.5 * u, w = 1.0 - hu;
  c = w + (((1.0 - w) - hu) + (u * u) * Q);  // (sin_cos_kernel's compensated form)
  s = (x + (x_lo + (x * u) * P)) * inv_norm;
}

/// A = min(|q1 − q2|², |q1 + q2|²) as the double kernels form it (kernels/slerp_sse2.hpp): what decides
/// between the chord kernel (A ≤ 2 − √2 and t ∈ [0, 1]) and the far form.
HAMILTON_ALWAYS_INLINE double slerp_chord2(const double* q1, const double* q2) {
  const double mw = q1[0] - q2[0], mx = q1[1] - q2[1], my = q1[2] - q2[2], mz = q1[3] - q2[3];
  const double sw = q1[0] + q2[0], sx = q1[1] + q2[1], sy = q1[2] + q2[2], sz = q1[3] + q2[3];
  const double minus = (mw * mw + my * my) + (mx * mx + mz * mz);
  const double plus = (sw * sw + sy * sy) + (sx * sx + sz * sz);
  return minus < plus ? minus : plus;
}

/// Whether the far form applies, from t and A = min(|q1 ∓ q2|²): t ∈ [−1, 2] and A ∈ [2^-600, 4] (the
/// lower limit keeps |v|² normal; false for NaN). slerp() takes it where the chord kernel does not:
/// attitudes more than 90° apart, and t outside [0, 1].
HAMILTON_ALWAYS_INLINE bool slerp_far_double_applies(double A, double t) {
  return t >= -1.0 && t <= 2.0 && A >= 0x1p-600 && A <= 4.0;
}

/// Whether the far form takes its Gram–Schmidt branch, from d = |q1·q2|: d² ≤ 1/2 (θ ≥ π/4 to rounding:
/// attitudes at least 90° apart), where p = e − d q1 has |p| = sin θ ≥ √½ and no cancellation.
HAMILTON_ALWAYS_INLINE bool slerp_far_gram_schmidt(double dd) { return dd <= 0.5; }

/// slerp(q1, q2, t) into r by the far form where slerp_far_double_applies (A as the SSE2 kernel forms
/// it), returning true; false (r untouched) otherwise, NaN included. The reference of the kernels (above).
/// Precondition: q1 and q2 unit, four doubles (w, x, y, z) each; r has room for four.
HAMILTON_ALWAYS_INLINE bool slerp_far_double(const double* q1, const double* q2, double t, double* r) {
  if (!slerp_far_double_applies(slerp_chord2(q1, q2), t)) return false;
  const double dot = ((q1[0] * q2[0] + q1[1] * q2[1]) + q1[2] * q2[2]) + q1[3] * q2[3];
  const bool flip = dot < 0.0;
  const double d = flip ? -dot : dot;
  double e[4];
  for (int i = 0; i < 4; ++i) e[i] = flip ? -q2[i] : q2[i];
  const bool second = t > 0.5;
  const double tau = second ? 1.0 - t : t;
  double theta, theta_lo, inv_norm, c, s;
  if (slerp_far_gram_schmidt(d * d)) {
    // Attitudes 90° or more apart: |v|² = 1 − d², and the directions along the circle are
    // p = e − d q1 at q1 and p' = q1 − d e at e.
    slerp_far_angle(d, 1.0 - d * d, theta, theta_lo, inv_norm);
    slerp_far_cos_sin(tau * theta, tau * theta_lo, inv_norm, c, s);
    for (int i = 0; i < 4; ++i) {
      const double start = second ? e[i] : q1[i];
      const double other = second ? q1[i] : e[i];
      r[i] = c * start + s * (other - d * start);
    }
    return true;
  }
  // Nearer ends (t outside [0, 1]): v from the relative rotation (see GreatCircle, slerp.hpp).
  const double w1 = q1[0], x1 = q1[1], y1 = q1[2], z1 = q1[3];
  const double w2 = q2[0], x2 = q2[1], y2 = q2[2], z2 = q2[3];
  const double vx0 = (w1 * x2 - w2 * x1) - (y1 * z2 - z1 * y2);
  const double vy0 = (w1 * y2 - w2 * y1) - (z1 * x2 - x1 * z2);
  const double vz0 = (w1 * z2 - w2 * z1) - (x1 * y2 - y1 * x2);
  const double vx = flip ? -vx0 : vx0, vy = flip ? -vy0 : vy0, vz = flip ? -vz0 : vz0;
  const double p[4] = {-(x1 * vx) - y1 * vy - z1 * vz, w1 * vx + y1 * vz - z1 * vy, w1 * vy - x1 * vz + z1 * vx,
                       w1 * vz + x1 * vy - y1 * vx};
  const double vv = (vx * vx + vy * vy) + vz * vz;
  slerp_far_angle(d, vv, theta, theta_lo, inv_norm);
  slerp_far_cos_sin(tau * theta, tau * theta_lo, inv_norm, c, s);
  for (int i = 0; i < 4; ++i) {
    const double start = second ? e[i] : q1[i];
    const double toward = second ? vv * q1[i] - d * p[i] : p[i];  // p' = |v|² q1 − d p
    r[i] = c * start + s * toward;
  }
  return true;
}

}  // namespace detail
}  // namespace hamilton
