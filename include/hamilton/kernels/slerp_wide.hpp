// hamilton/kernels/slerp_wide.hpp — float slerp for any angle and t ∈ [−1, 2], computed in double
// from the float components and rounded once: the formula of slerp()'s baseline form outside the
// chord polynomial's range (kernels/slerp_far_sse2.hpp: turns beyond 90°, extrapolation) and of
// batch::slerp's AVX2 kernel for the same elements (kernels/slerp_far_avx2.hpp), written out here
// once in plain C++ with the kernels' operations in the kernels' order, as their reference
// (tests/test_batch.cpp) and the home of their coefficients.
//
// With e = ±q2 on q1's hemisphere (−q2 where q1·q2, summed in float as detail::arc_dot sums it,
// is negative, so that a tie goes as on every other path), A = |q1 − e|² and B = |q1 + e|² (in
// float, as the chord kernel forms them) and z = A/B = tan²(θ/2) ∈ [0, 1],
//     sin(wθ)/sin θ = w · F(z) (1 + z) · S(w²θ²),   θ² = 4z F(z)²,   w ∈ {1 − t, t},
// F(z) = atan(√z)/√z and S(x²) = sin x / x: the double chord kernel's scheme (kernels/slerp_sse2.hpp)
// with F over the whole of [0, 1] and S over [0, π²] (|wθ| ≤ π for t ∈ [−1, 2]). No square root,
// no reduction, one division. z is a ratio, so ends unit only to float's rounding give the angle
// between their directions. The polynomials are Chebyshev fits computed for hamilton by
// tools/fit_slerp_polynomials.py: F of degree 9 (relative error 2.8e-9), S of degree 6 (absolute
// error of sin x 2.3e-9), below a twentieth of float's rounding (degrees 11 and 7 until 2026-12-24:
// four operations more, a loop of slerp() on random ends 2 % slower).
// Exact ends without a select: equal ends give z = 0, and t = 0 or t = 1 one coefficient exactly 0
// (sin 0) and the other 1 to within 4e-9; a float times such a factor rounds back to itself
// (|k − 1| < 2^-25), so the result is q1, or e, exactly.
// Accuracy (tests/test_slerp.cpp, against long double by a different formula): ≤ 2 eps for
// t ∈ [0, 1], ≤ 5 eps beyond (0.87 and 1.23 measured on the adversarial pairs there).
#pragma once

#include <hamilton/core/scalar.hpp>

namespace hamilton {
namespace detail {

/// The coefficients of the wide form (see the top of this file), as fitted.
struct SlerpWideFloat {
  /// F(z) = E(z²) + z O(z²): E's coefficients (of z⁰, z², …, z⁸) and O's (of z¹, z³, …, z⁹).
  static constexpr double F_even[5] = {0.9999999971605454, 0.19998075281148714, 0.10932341501303093,
                                       0.05708955593030619, 0.010487649254949306};
  static constexpr double F_odd[5] = {-0.3333327629198255, -0.14260016082820906, -0.08349724968301601,
                                      -0.030351864785781172, -0.0017011700640685973};
  /// S(y) = Σ S[k] y^k, y = x².
  static constexpr double S[7] = {0.9999999992502202,     -0.166666659218917,      0.008333321235977286,
                                  -0.00019840531555422378, 2.753580048579453e-06,  -2.4728366504509055e-08,
                                  1.3611596264829657e-10};
};

/// F(z) = atan(√z)/√z for z ∈ [0, 1], in the kernels' order (Estrin in y = z², E and O side by side).
HAMILTON_ALWAYS_INLINE double slerp_wide_atan_ratio(double z) {
  using C = SlerpWideFloat;
  const double y = z * z;
  const double y2 = y * y, y4 = y2 * y2;
  const double e = ((C::F_even[0] + y * C::F_even[1]) + y2 * (C::F_even[2] + y * C::F_even[3])) + y4 * C::F_even[4];
  const double o = ((C::F_odd[0] + y * C::F_odd[1]) + y2 * (C::F_odd[2] + y * C::F_odd[3])) + y4 * C::F_odd[4];
  return e + z * o;
}

/// S(x²) = sin x / x for x² ∈ [0, π²], in the kernels' order (Estrin).
HAMILTON_ALWAYS_INLINE double slerp_wide_sinc(double x2) {
  using C = SlerpWideFloat;
  const double x4 = x2 * x2, x8 = x4 * x4;
  return ((C::S[0] + x2 * C::S[1]) + x4 * (C::S[2] + x2 * C::S[3])) + x8 * ((C::S[4] + x2 * C::S[5]) + x4 * C::S[6]);
}

/// The coefficients (sin((1 − t)θ)/sin θ, sin(tθ)/sin θ) from z = tan²(θ/2) and t.
HAMILTON_ALWAYS_INLINE void slerp_wide_coefficients(double z, double t, double& k0, double& k1) {
  const double F = slerp_wide_atan_ratio(z);
  const double theta2 = ((4.0 * z) * F) * F;
  const double g = F * (1.0 + z);  // θ/sin θ
  const double w0 = 1.0 - t;       // (exact for float t)
  k0 = (w0 * g) * slerp_wide_sinc((w0 * w0) * theta2);
  k1 = (t * g) * slerp_wide_sinc((t * t) * theta2);
}

/// slerp(q1, q2, t) into r by the wide form for t ∈ [−1, 2] and finite ends, returning true; false
/// (r untouched) otherwise. The reference of the kernels (above).
/// Precondition: q1 and q2 unit, four floats (w, x, y, z) each; r has room for four.
HAMILTON_ALWAYS_INLINE bool slerp_wide_float(const float* q1, const float* q2, float t, float* r) {
  if (!(t >= -1.0f && t <= 2.0f)) return false;
  const float mw = q1[0] - q2[0], mx = q1[1] - q2[1], my = q1[2] - q2[2], mz = q1[3] - q2[3];
  const float sw = q1[0] + q2[0], sx = q1[1] + q2[1], sy = q1[2] + q2[2], sz = q1[3] + q2[3];
  const float minus = (mw * mw + my * my) + (mx * mx + mz * mz);
  const float plus = (sw * sw + sy * sy) + (sx * sx + sz * sz);
  if (!((minus < plus ? minus : plus) <= 4.0f)) return false;  // NaN and infinities as well
  const float dot = ((q1[0] * q2[0] + q1[1] * q2[1]) + q1[2] * q2[2]) + q1[3] * q2[3];
  const bool flip = dot < 0.0f;
  const double z = flip ? static_cast<double>(plus) / static_cast<double>(minus)
                        : static_cast<double>(minus) / static_cast<double>(plus);
  double k0, k1;
  slerp_wide_coefficients(z, static_cast<double>(t), k0, k1);
  for (int i = 0; i < 4; ++i) {
    const double e = flip ? -static_cast<double>(q2[i]) : static_cast<double>(q2[i]);
    r[i] = static_cast<float>(k0 * static_cast<double>(q1[i]) + k1 * e);
  }
  return true;
}

}  // namespace detail
}  // namespace hamilton
