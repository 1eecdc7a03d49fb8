// hamilton/core/fast_trig.hpp — branch-free sin/cos and atan2 (first quadrant; every quadrant,
// double) for float and double, written so that loops over them vectorise (no calls, no branches:
// only arithmetic, division, float-to-int32 conversions and selects). Other scalars
// use their own functions. No step relies on the order of floating-point operations, so
// -ffast-math's reassociation changes roundings, not results beyond them.
//
// Vectorising under the default -ftrapping-math (GCC 12, SSE2 and AVX2 alike; AVX-512 can
// mask its way around it) takes one rule: a select never has an arm that folds whatever
// is computed from it. GCC evaluates such an expression once per arm (`s * (c ? 1.0 : -1.0)`
// becomes `c ? s : -s` with the product under a branch; `sin_cos(c ? x : 0.0)` a constant
// on one arm), and a multiplication, division or conversion under a branch may trap, so the
// loop is not if-converted and runs scalar. Hence negations instead of factors ±1,
// den + (c ? 0 : 1) instead of c ? den : 1, and copysign(0, x) instead of 0.
//
// Accuracy (measured by tests/test_fast_trig.cpp against long double): ≤ 1 ulp for sin and
// cos up to |x| = 2^20·π/2 and for atan2; beyond, see fast_sin_cos.
// Coefficients: sin and cos use their Taylor coefficients 1/n! on |y| ≤ π/4, where the
// first neglected term is below 2^-60; atan uses a degree-10 polynomial in u² on
// |u| ≤ tan(π/8), a Chebyshev fit computed for hamilton with mpmath (error < 6e-18).
// float arguments are evaluated in double and rounded once.
#pragma once

#include <hamilton/core/scalar.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

namespace hamilton {
namespace detail {

/// sin y and cos y for |y| ≤ π/4 (a little beyond is fine), double.
HAMILTON_ALWAYS_INLINE void sin_cos_kernel(double y, double& s, double& c) {
  const double z = y * y;
  // sin y = y + y z P(z), cos y = 1 − z/2 + z² Q(z); P and Q by Estrin's scheme (pairs,
  // then pairs of pairs in z², z⁴), which shortens the dependency chain of Horner's rule
  // from seven multiply-adds to three: scalar code is latency-bound here.
  const double z2 = z * z;
  const double z4 = z2 * z2;
  const double p01 = -1.0 / 6.0 + z * (1.0 / 120.0);
  const double p23 = -1.0 / 5040.0 + z * (1.0 / 362880.0);
  const double p45 = -1.0 / 39916800.0 + z * (1.0 / 6227020800.0);
  const double p67 = -1.0 / 1307674368000.0 + z * (1.0 / 355687428096000.0);
  const double p = (p01 + z2 * p23) + z4 * (p45 + z2 * p67);
  s = y + (y * z) * p;
  const double q01 = 1.0 / 24.0 - z * (1.0 / 720.0);
  const double q23 = 1.0 / 40320.0 - z * (1.0 / 3628800.0);
  const double q45 = 1.0 / 479001600.0 - z * (1.0 / 87178291200.0);
  const double q6 = 1.0 / 20922789888000.0;
  const double q = (q01 + z2 * q23) + z4 * (q45 + z2 * q6);
  const double hz = 0.5 * z;
  const double w = 1.0 - hz;
  c = w + (((1.0 - w) - hz) + z2 * q);
}

/// The integer nearest to v for |v| ≤ 2^30 (halves may round either way), by a conversion
/// that no compiler flag can reassociate away (unlike adding and subtracting 1.5·2^52,
/// which -ffast-math folds).
HAMILTON_ALWAYS_INLINE std::int32_t nearest_int32(double v) {
  // copysign rather than a select: GCC would duplicate the conversion into both arms of a
  // select, where -ftrapping-math (the default) forbids if-converting it and the loop
  // stops vectorising.
  return static_cast<std::int32_t>(v + std::copysign(0.5, v));
}

/// The reduction of fast_sin_cos: x = k·π/2 + y, returning y (|y| ≤ 0.9, NaN for NaN and
/// ±∞, 0 for finite x beyond 2^52·π/2) and k mod 4.
HAMILTON_ALWAYS_INLINE double reduce_quarter_turns(double x, std::uint32_t& quadrant) {
  constexpr double two_over_pi = 0.6366197723675814;
  constexpr double pio2_1 = 1.5707963267341256;      // π/2, first 33 bits
  constexpr double pio2_2 = 6.077100506303966e-11;   // next 33 bits
  constexpr double pio2_3 = 2.0222662487959506e-21;  // the rest
  constexpr double two_26 = 67108864.0, two_m26 = 1.0 / 67108864.0;
  constexpr double x_limit = 7074237752028440.0;     // 2^52·π/2 rounded down
  // One select on x, whose other arm is ±0 from x's sign bit rather than the constant 0:
  // with a constant there GCC evaluates the rest of the function for each arm apart, which
  // puts the float-to-int conversions under a branch that -ftrapping-math (the default)
  // forbids it to if-convert, and the loop stops vectorising. NaN fails the test too.
  const double xc = (x < 0.0 ? -x : x) <= x_limit ? x : std::copysign(0.0, x);
  const double vc = xc * two_over_pi;  // |vc| ≤ 2^52 (1 + 2^-52)
  // k = kh·2^26 + kl: both conversions in range (|kh| ≤ 2^26 + 1, |kl| ≤ 2^25 + 2), and
  // vc − kh·2^26 is exact (the two are within a factor of two, or kh = 0).
  const std::int32_t kh = nearest_int32(vc * two_m26);
  const double khf = static_cast<double>(kh) * two_26;
  const std::int32_t kl = nearest_int32(vc - khf);
  const double kf = khf + static_cast<double>(kl);
  const double y1 = ((xc - kf * pio2_1) - kf * pio2_2) - kf * pio2_3;
  // Beyond 2^20·π/2 the product kf·pio2_1 rounds, by up to 2^-53 |x|, which can take y past
  // π/4 by as much: clamping it to ±0.9 (where the kernel is still exact) moves it by no
  // more than that error, so the result stays the sine and cosine of an x' that close to x,
  // and stays on the unit circle.
  constexpr double y_limit = 0.9;
  const double y0 = (y1 < 0.0 ? -y1 : y1) > y_limit ? std::copysign(y_limit, y1) : y1;
  // Out of range: y = 0 for finite x (xc = 0); NaN for NaN or ±∞: x − x is NaN exactly then
  // and 0 otherwise, except under -ffinite-math-only, which folds it, so there the bits.
  // Quadrant k mod 4 = kl mod 4 (kh·2^26 is a multiple of 4).
  quadrant = static_cast<std::uint32_t>(kl);
#if HAMILTON_FINITE_MATH_ONLY
  return ieee_exponent_all_ones(x) ? std::numeric_limits<double>::quiet_NaN() : y0;
#else
  return y0 + (x - x);
#endif
}


/// P(z) of atan u = u + u z P(z) on |u| ≤ tan(π/8), z = u²: the degree-10 polynomial of the
/// first-quadrant atan2 kernels, by Estrin's scheme (see sin_cos_kernel).
HAMILTON_ALWAYS_INLINE double atan_polynomial(double z) {
  const double z2 = z * z;
  const double z4 = z2 * z2;
  const double z8 = z4 * z4;
  const double a01 = -0.3333333333333333 + z * 0.1999999999999552;
  const double a23 = -0.14285714284666542 + z * 0.11111111015256361;
  const double a45 = -0.09090904578123903 + z * 0.07692183190826087;
  const double a67 = -0.06664511447381948 + z * 0.0585814891280221;
  const double a89 = -0.0508544973794026 + z * 0.03923165829558719;
  const double a10 = -0.01917688711906226;
  const double p = ((a01 + z2 * a23) + z4 * (a45 + z2 * a67)) + z8 * (a89 + z2 * a10);
  return p;
}

/// The offset (hi + lo) that the first-quadrant atan2 kernels add to ±atan u: 0 (r = y/x ≤
/// tan(π/8)), π/4 (the shift r → (r − 1)/(r + 1)), π/2 (the swap y > x, without the shift).
HAMILTON_ALWAYS_INLINE void atan2_offset(bool swap, bool shift, double& hi, double& lo) {
  constexpr double pio4_hi = 0.7853981633974483, pio4_lo = 3.061616997868383e-17;
  constexpr double pio2_hi = 1.5707963267948966, pio2_lo = 6.123233995736766e-17;
  hi = swap ? (shift ? pio4_hi : pio2_hi) : (shift ? pio4_hi : 0.0);
  lo = swap ? (shift ? pio4_lo : pio2_lo) : (shift ? pio4_lo : 0.0);
}

/// atan2(y, x) for y ≥ 0, x ≥ 0 (the first quadrant, result in [0, π/2]), double,
/// branch-free. atan2(0, 0) = 0.
HAMILTON_ALWAYS_INLINE double fast_atan2_first_quadrant(double y, double x) {
  constexpr double tan_pi_8 = 0.41421356237309503;
  const bool swap = y > x;  // then atan2(y, x) = π/2 − atan(x/y)
  const double mn = swap ? x : y;
  const double mx = swap ? y : x;
  // r = mn/mx ∈ [0, 1]; above tan(π/8) use atan r = π/4 + atan((r − 1)/(r + 1)).
  const bool shift = mn > tan_pi_8 * mx;
  // (±0 from the other operand's sign rather than the constant 0, which would leave the sum
  // under a branch: a misprediction in scalar code, see the top of this file on vector code.)
  const double num = mn - (shift ? mx : std::copysign(0.0, mx));
  const double den = mx + (shift ? mn : std::copysign(0.0, mn));
  const double u = num / (den + (den > 0.0 ? 0.0 : 1.0));  // den = 0 only when num = 0
  const double z = u * u;
  const double p = atan_polynomial(z);
  const double tail = (u * z) * p;  // atan u = u + tail
  // The four cases, each an offset (hi + lo) ± (u + tail), summed small parts first.
  double off_hi, off_lo;
  atan2_offset(swap, shift, off_hi, off_lo);
  const double r = u + tail;
  return off_hi + (off_lo + (swap ? -r : r));
}

/// fast_atan2_first_quadrant with the roundings that dominate its error carried exactly: the
/// reduced argument's numerator and denominator (sums whose rounding errors Fast2Sum
/// recovers, the larger operand known), the quotient's rounding (Dekker's product), and the
/// offset's sum π/4 ± u; what is left is the polynomial's error and the final rounding
/// (tests/test_fast_trig.cpp bounds both kernels). Scalar code (to_rotation_vector), where
/// its ~30 more operations cost less than libm's atan2 call. Under -ffast-math reassociation
/// may fold the recovered errors to 0: then it is fast_atan2_first_quadrant's result.
/// Precondition: x, y ≤ 2^995 (the splitting by 2^27 + 1 must not overflow).
HAMILTON_ALWAYS_INLINE double fast_atan2_first_quadrant_accurate(double y, double x) {
  constexpr double tan_pi_8 = 0.41421356237309503;
  const bool swap = y > x;  // then atan2(y, x) = π/2 − atan(x/y)
  const double mn = swap ? x : y;
  const double mx = swap ? y : x;
  const bool shift = mn > tan_pi_8 * mx;  // then atan r = π/4 + atan((r − 1)/(r + 1))
  const double a = shift ? mx : std::copysign(0.0, mx);
  const double b = shift ? mn : std::copysign(0.0, mn);
  const double num = mn - a;
  const double num_err = mn - (num + a);  // exact: |a| ≥ |mn| where a ≠ 0
  const double den = mx + b;
  const double den_err = b - (den - mx);  // exact: mx ≥ b
  const double den1 = den + (den > 0.0 ? 0.0 : 1.0);  // den = 0 only when num = 0
  const double u = num / den1;
  // The quotient's rounding num − u·den1, exact: u·den1 by Dekker's product (the splitting by
  // 2^27 + 1; an FMA where the target has one), num − u·den1 by Sterbenz's lemma.
  const double prod = u * den1;
  const double prod_err = product_error(u, den1, prod);
  const double residual = (num - prod) - prod_err;
  // (num + num_err)/(den + den_err) = u + (residual + num_err − u·den_err)/den to first order.
  const double u_err = ((residual + num_err) - u * den_err) / den1;
  const double z = u * u;
  const double p = atan_polynomial(z);
  // atan(u + u_err) = u + u z p + u_err/(1 + z): small parts, summed apart from u.
  const double small = (u * z) * p + u_err * (1.0 - z);
  double off_hi, off_lo;
  atan2_offset(swap, shift, off_hi, off_lo);
  const double su = swap ? -u : u;
  const double ss = swap ? -small : small;
  const double h = off_hi + su;
  const double h_err = su - (h - off_hi);  // exact (Fast2Sum): |off_hi| ≥ |u| where off_hi ≠ 0
  return h + ((off_lo + h_err) + ss);
}

/// a where d's sign bit is set (d < 0 or d = −0), b otherwise, by masks on the bits rather than
/// a select. GCC threads jumps through chains of selects on the same conditions and leaves the
/// arithmetic between them on one path only, which the default -ftrapping-math forbids it to
/// if-convert (the loop then runs scalar; the top of this file); and for SSE2 it vectorises
/// no mask made from a comparison. A sign bit shifted into a mask gives it neither problem. The
/// sign of a rounded difference is that of the exact one, so x < y is tested as x − y.
HAMILTON_ALWAYS_INLINE double select_if_negative(double d, double a, double b) {
  std::uint64_t ud, ua, ub;
  std::memcpy(&ud, &d, sizeof ud);
  std::memcpy(&ua, &a, sizeof ua);
  std::memcpy(&ub, &b, sizeof ub);
  const std::uint64_t m = std::uint64_t(0) - (ud >> 63);
  const std::uint64_t r = (ua & m) | (ub & ~m);
  double out;
  std::memcpy(&out, &r, sizeof out);
  return out;
}

/// atan2(y, x) in every quadrant, branch-free: core/fast_trig.hpp's first-quadrant method
/// (r = min/max of |y|, |x|; above tan(π/8) the shift to (r − 1)/(r + 1); its polynomial), then
/// π/2 − a where |y| > |x|, π − a where x < 0 (or x = −0, as atan2 has it), the sign of y;
/// every choice by select_if_negative. Precondition: finite x, y with |x| + |y| finite (below
/// 2^1023 each, say: the reduction's denominator is their sum); denormals are fine.
HAMILTON_ALWAYS_INLINE double fast_atan2(double y, double x) {
  constexpr double tan_pi_8 = 0.41421356237309503;
  constexpr double pio4_hi = 0.7853981633974483, pio4_lo = 3.061616997868383e-17;
  constexpr double pio2_hi = 1.5707963267948966, pio2_lo = 6.123233995736766e-17;
  constexpr double pi_hi = 3.141592653589793, pi_lo = 1.2246467991473532e-16;
  const double ay = std::fabs(y), ax = std::fabs(x);
  const double swap = ax - ay;  // negative: |y| > |x|
  // Both below 2^-900 (denormals included): scaled by 2^900, exactly, so that the test of the
  // denominator below tells a zero from a tiny value.
  const double larger = select_if_negative(swap, ay, ax);
  const double scale = select_if_negative(larger - 0x1p-900, 0x1p900, 1.0);
  const double mn = select_if_negative(swap, ax, ay) * scale;
  const double mx = larger * scale;
  const double shift = tan_pi_8 * mx - mn;  // negative: mn/mx > tan(π/8)
  const double num = mn - select_if_negative(shift, mx, 0.0);
  const double den = mx + select_if_negative(shift, mn, 0.0);
  // den = 0 only when num = 0: then 0/1. (den − 2^-1022 rather than −den, whose zero -ffast-math
  // may give either sign.)
  const double u = num / (den + select_if_negative(den - 0x1p-1022, 1.0, 0.0));
  const double z = u * u;
  const double a = u + (u * z) * atan_polynomial(z);  // atan u
  // The first quadrant: off + (±a) with off 0, π/4 (shift) or π/2 (swap without shift); under
  // swap π/2 − (π/4 + a) = π/4 − a.
  const double off_hi = select_if_negative(shift, pio4_hi, select_if_negative(swap, pio2_hi, 0.0));
  const double off_lo = select_if_negative(shift, pio4_lo, select_if_negative(swap, pio2_lo, 0.0));
  const double q = off_hi + (off_lo + select_if_negative(swap, -a, a));
  // The second quadrant: π − q.
  const double r =
      select_if_negative(x, pi_hi, 0.0) + (select_if_negative(x, pi_lo, 0.0) + select_if_negative(x, -q, q));
  return std::copysign(r, y);
}

/// sin y and cos y for |y| ≤ 0.9, float: Taylor to y^9 and y^10 (first neglected terms
/// below 2^-26 relative there).
HAMILTON_ALWAYS_INLINE void sin_cos_kernel(float y, float& s, float& c) {
  const float z = y * y;
  float p = 1.0f / 362880.0f;
  p = p * z - 1.0f / 5040.0f;
  p = p * z + 1.0f / 120.0f;
  p = p * z - 1.0f / 6.0f;
  s = y + (y * z) * p;
  float q = -1.0f / 3628800.0f;
  q = q * z + 1.0f / 40320.0f;
  q = q * z - 1.0f / 720.0f;
  q = q * z + 1.0f / 24.0f;
  const float hz = 0.5f * z;
  const float w = 1.0f - hz;
  c = w + (((1.0f - w) - hz) + (z * z) * q);
}

/// The float reduction x = k·π/2 + y, |y| ≤ 0.9, in float arithmetic: π/2 in three parts
/// of 8, 11 and 24 bits (Cody–Waite), so that k·P1 and k·P2 are exact for |k| < 2^13: y is
/// then within an ulp of its own size (|x| up to 1.2·10^4; absolute error of sin and cos
/// ≤ 1.5 eps); beyond, up to |x| = 2^23·π/2, backward stable (an x' within an ulp of x);
/// larger finite |x| (ulp(x) ≥ 1 rad: no angle) y = 0; NaN and ±∞ NaN.
HAMILTON_ALWAYS_INLINE float reduce_quarter_turns(float x, std::uint32_t& quadrant) {
  constexpr float two_over_pi = 0.636619747f;
  constexpr float p1 = 1.5703125f, p2 = 4.83751297e-4f, p3 = 7.54979013e-8f;
  constexpr float x_limit = 13176794.0f;  // 2^23·π/2 rounded down
  const float xc = (x < 0.0f ? -x : x) <= x_limit ? x : std::copysign(0.0f, x);  // see fast_sin_cos
  const float v = xc * two_over_pi;
  const auto k = static_cast<std::int32_t>(v + std::copysign(0.5f, v));  // |k| ≤ 2^23 + 1
  const float kf = static_cast<float>(k);
  const float y1 = ((xc - kf * p1) - kf * p2) - kf * p3;
  constexpr float y_limit = 0.9f;
  const float y0 = (y1 < 0.0f ? -y1 : y1) > y_limit ? std::copysign(y_limit, y1) : y1;
  quadrant = static_cast<std::uint32_t>(k);
#if HAMILTON_FINITE_MATH_ONLY
  return ieee_exponent_all_ones(x) ? std::numeric_limits<float>::quiet_NaN() : y0;
#else
  return y0 + (x - x);
#endif
}

/// The body of fast_sin_cos and fast_sin_cos_float: x = k·π/2 + y by the type's reduction,
/// sin y and cos y by its kernel, then sin x = (sy, cy, −sy, −cy)[k] and
/// cos x = (cy, −sy, −cy, sy)[k] by selects and negations, not branches.
template <typename F>
HAMILTON_ALWAYS_INLINE void sin_cos_by_quadrant(F x, F& s, F& c) {
  std::uint32_t k;
  const F y = reduce_quarter_turns(x, k);
  F sy, cy;
  sin_cos_kernel(y, sy, cy);
  const bool odd = (k & 1u) != 0;
  const F s0 = odd ? cy : sy;
  const F c0 = odd ? sy : cy;
  s = (k & 2u) != 0 ? -s0 : s0;
  c = ((k + 1u) & 2u) != 0 ? -c0 : c0;
}

/// sin x and cos x for x ∈ [0, π/2] (SLERP's angles for t ∈ [0, 1]), bit-identical to
/// sin_cos_by_quadrant there but without its reduction, whose float-to-int conversions are
/// the longest latency in scalar code: above π/4 (where the general reduction picks
/// quadrant 1, tested the same way) the kernel takes π/2 − x by the same Cody–Waite steps
/// negated (the first exact, the others rounding symmetrically), and sine and cosine swap.
HAMILTON_ALWAYS_INLINE void sin_cos_quarter_turn(double x, double& s, double& c) {
  constexpr double two_over_pi = 0.6366197723675814;
  constexpr double pio2_1 = 1.5707963267341256, pio2_2 = 6.077100506303966e-11, pio2_3 = 2.0222662487959506e-21;
  const bool fold = x * two_over_pi + 0.5 >= 1.0;
  const double folded = ((pio2_1 - x) + pio2_2) + pio2_3;
  double sy, cy;
  sin_cos_kernel(fold ? folded : x, sy, cy);
  s = fold ? cy : sy;
  c = fold ? sy : cy;
}

/// sin_cos_quarter_turn for float, bit-identical to fast_sin_cos_float on [0, π/2].
HAMILTON_ALWAYS_INLINE void sin_cos_quarter_turn(float x, float& s, float& c) {
  constexpr float two_over_pi = 0.636619747f;
  constexpr float p1 = 1.5703125f, p2 = 4.83751297e-4f, p3 = 7.54979013e-8f;
  const bool fold = x * two_over_pi + 0.5f >= 1.0f;
  const float folded = ((p1 - x) + p2) + p3;
  float sy, cy;
  sin_cos_kernel(fold ? folded : x, sy, cy);
  s = fold ? cy : sy;
  c = fold ? sy : cy;
}

/// sin x and cos x for x ∈ [0, π] (angles of rotations, |θ| ≤ π), without the general
/// reduction either: above π/2, sin x = sin(π − x) and cos x = −cos(π − x), with π − x by
/// Cody–Waite steps (π in the three parts of sin_cos_quarter_turn's π/2, doubled: the first
/// difference is exact by Sterbenz's lemma for x ∈ [π/2, π]), so that near π the sine keeps
/// its relative accuracy. Absolute error ≤ 1 eps as fast_sin_cos (tests/test_fast_trig.cpp).
HAMILTON_ALWAYS_INLINE void sin_cos_half_turn(double x, double& s, double& c) {
  constexpr double two_over_pi = 0.6366197723675814;
  constexpr double pi_1 = 2 * 1.5707963267341256, pi_2 = 2 * 6.077100506303966e-11, pi_3 = 2 * 2.0222662487959506e-21;
  const bool upper = x * two_over_pi >= 1.0;
  const double reflected = ((pi_1 - x) + pi_2) + pi_3;
  double c0;
  sin_cos_quarter_turn(upper ? reflected : x, s, c0);
  c = upper ? -c0 : c0;
}

/// sin_cos_half_turn for float.
HAMILTON_ALWAYS_INLINE void sin_cos_half_turn(float x, float& s, float& c) {
  constexpr float two_over_pi = 0.636619747f;
  constexpr float pi_1 = 2 * 1.5703125f, pi_2 = 2 * 4.83751297e-4f, pi_3 = 2 * 7.54979013e-8f;
  const bool upper = x * two_over_pi >= 1.0f;
  const float reflected = ((pi_1 - x) + pi_2) + pi_3;
  float c0;
  sin_cos_quarter_turn(upper ? reflected : x, s, c0);
  c = upper ? -c0 : c0;
}

/// sin x and cos x for every double x, branch-free. x = k·π/2 + y with π/2 in three parts
/// (Cody–Waite), k the integer nearest to x·2/π, then the quadrant k mod 4 selects signs
/// and roles. Accuracy:
///  - |x| ≤ 2^20·π/2 (1.6·10^6): absolute error ≤ 1 ulp (k·π/2 is exact there);
///  - up to |x| = 2^52·π/2: backward stable, the sine and cosine of an x' with
///    |x' − x| ≤ 2^-52 |x|, i.e. no worse than the rounding of x itself (the
///    product t·θ that SLERP forms is already rounded by 2^-53 |x|);
///  - larger finite |x| (ulp(x) ≥ 1 rad: x carries no angle): sin 0 and cos 0;
///  - NaN and ±∞: NaN (under -ffinite-math-only told from the bits).
/// Always |s|, |c| ≤ 1 with s² + c² = 1 to rounding. k is found by two float-to-int32
/// conversions (high and low parts), which -ffast-math cannot reassociate and which are
/// defined for every input (NaN and huge values are replaced by 0 before converting).
HAMILTON_ALWAYS_INLINE void fast_sin_cos(double x, double& s, double& c) { sin_cos_by_quadrant(x, s, c); }

/// sin x and cos x of a float x in float arithmetic (SLERP's float path, where the twice
/// wider float vectors pay): reduce_quarter_turns(float) and float polynomials; bounds there
/// and in tests/test_fast_trig.cpp. detail::sin_cos<float> stays the rounded-once double
/// evaluation.
HAMILTON_ALWAYS_INLINE void fast_sin_cos_float(float x, float& s, float& c) { sin_cos_by_quadrant(x, s, c); }

/// atan2(y, x) for y, x ≥ 0 in float arithmetic (the same reduction as the double kernel;
/// atan on |u| ≤ tan(π/8) by a degree-4 polynomial in u², fitted for hamilton at Chebyshev
/// nodes, relative error 2.5e-9 before rounding: tests/test_fast_trig.cpp bounds the result).
HAMILTON_ALWAYS_INLINE float fast_atan2_first_quadrant_float(float y, float x) {
  constexpr float pio4_hi = 0.785398185f, pio4_lo = -2.18556941e-08f;
  constexpr float pio2_hi = 1.57079637f, pio2_lo = -4.37113883e-08f;
  constexpr float tan_pi_8 = 0.414213568f;
  const bool swap = y > x;
  const float mn = swap ? x : y;
  const float mx = swap ? y : x;
  const bool shift = mn > tan_pi_8 * mx;
  const float num = mn - (shift ? mx : std::copysign(0.0f, mx));
  const float den = mx + (shift ? mn : std::copysign(0.0f, mn));
  const float u = num / (den + (den > 0.0f ? 0.0f : 1.0f));
  const float z = u * u;
  float p = -0.0645192816f;
  p = p * z + 0.107437315f;
  p = p * z - 0.142639556f;
  p = p * z + 0.199995405f;
  p = p * z - 0.333333318f;
  const float r = u + (u * z) * p;
  const float off_hi = swap ? (shift ? pio4_hi : pio2_hi) : (shift ? pio4_hi : 0.0f);
  const float off_lo = swap ? (shift ? pio4_lo : pio2_lo) : (shift ? pio4_lo : 0.0f);
  return off_hi + (off_lo + (swap ? -r : r));
}

/// atan2(y, x) for y, x ≥ 0: the accurate fast kernel for double (≤ 0.8 ulp), the fast
/// kernel through double for float (rounded once to float), ADL atan2 otherwise. Under
/// -ffast-math (__FAST_MATH__) double takes libm's atan2: the kernel's recovered roundings
/// need the order of operations that the flag gives up (2.9 ulp measured there, 2.5 eps on
/// to_rotation_vector against its 2-eps bound).
template <typename T>
HAMILTON_ALWAYS_INLINE T atan2_first_quadrant_accurate(const T& y, const T& x) {
  if constexpr (std::is_same_v<T, double>) {
#if defined(__FAST_MATH__)
    return arc_tangent2(y, x);
#else
    return fast_atan2_first_quadrant_accurate(y, x);
#endif
  } else if constexpr (std::is_same_v<T, float>) {
    return static_cast<float>(fast_atan2_first_quadrant(static_cast<double>(y), static_cast<double>(x)));
  } else {
    return arc_tangent2(y, x);
  }
}

/// sin and cos through the fast kernels for float and double, ADL math otherwise.
template <typename T>
HAMILTON_ALWAYS_INLINE void sin_cos(const T& x, T& s, T& c) {
  if constexpr (std::is_same_v<T, double>) {
    fast_sin_cos(x, s, c);
  } else if constexpr (std::is_same_v<T, float>) {
    double sd, cd;
    fast_sin_cos(static_cast<double>(x), sd, cd);
    s = static_cast<float>(sd);
    c = static_cast<float>(cd);
  } else {
    sine_cosine(x, s, c);
  }
}

/// atan2(y, x) for y, x ≥ 0 through the fast kernel for float and double.
template <typename T>
HAMILTON_ALWAYS_INLINE T atan2_first_quadrant(const T& y, const T& x) {
  if constexpr (std::is_same_v<T, double>) {
    return fast_atan2_first_quadrant(y, x);
  } else if constexpr (std::is_same_v<T, float>) {
    return static_cast<float>(fast_atan2_first_quadrant(static_cast<double>(y), static_cast<double>(x)));
  } else {
    return arc_tangent2(y, x);
  }
}

}  // namespace detail
}  // namespace hamilton
