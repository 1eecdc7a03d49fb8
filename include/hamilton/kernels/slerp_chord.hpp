// hamilton/kernels/slerp_chord.hpp — float slerp as a polynomial in the chord A = |q1 − q2|²:
// the formula of the SSE2 kernel of slerp() (kernels/slerp_sse2.hpp) and of batch::slerp's
// AVX-512 kernel (kernels/slerp_chord_avx512.hpp), written out here once in plain C++ with the
// kernels' operations in the kernels' order, as their reference (tests/test_batch.cpp).
//
// With q2 on q1's hemisphere (A ≤ B = |q1 + q2|²) and unit ends, A = 4 sin²(θ/2), and for
// w ∈ {1 − t, t} and u = w²
//     sin(wθ)/sin θ = w + w (1 − u) A H(A, u),   H(A, u) = Σ_{k=0}^{4} A^k h_k(u),
// because sin(wθ)/(w sin θ) − 1 is a series in A whose every term vanishes at u = 1 and whose
// A^k term is a polynomial of degree k in u. h_0 … h_4, of degrees 0, 1, 2, 2, 1 in u, are a
// fit of the coefficient's relative error on exactly A ∈ [0, 2 − √2], u ∈ [0, 1] (0.05 eps
// after rounding to float), computed for hamilton by tools/fit_slerp_polynomials.py.
// Exact ends by construction: w = 1 makes 1 − u exactly 0 and the coefficient exactly 1,
// w = 0 makes it 0; equal ends (A = 0, t < 1) take w = (1, 0).
// Taken for t ∈ [0, 1] and attitudes within 90° (A ≤ 2 − √2); elsewhere the callers take
// the general form (slerp.hpp). Accuracy (tests/test_slerp.cpp, tests/test_batch.cpp): ≤ 2 eps,
// 1.3 eps measured.
#pragma once

#include <hamilton/core/scalar.hpp>

namespace hamilton {
namespace detail {

/// The coefficients of h_k(u) = Σ_j h[k][j] u^j (float), as fitted (see the top of this file).
struct SlerpChordFloat {
  static constexpr float h0 = 0.16666696965694427f;
  static constexpr float h1[2] = {0.033326733857393265f, -0.00833500362932682f};
  static constexpr float h2[3] = {0.0071901436895132065f, -0.0025686484295874834f, 0.00019133566820528358f};
  static constexpr float h3[3] = {0.0014402150409296155f, -0.000681285688187927f, 0.00010498315532458946f};
  static constexpr float h4[2] = {0.0005607422208413482f, -0.0002012787153944373f};
  /// The largest chord A taken: 2 − √2, ends θ = π/4 apart (attitudes 90° apart).
  static constexpr float max_chord2 = 0.58578643762690495119831127579030192143f;
};

/// sin(wθ)/sin θ from A and w (u = w², w_or_ends = w, or 1 and 0 for equal ends), in the
/// kernels' order of operations.
HAMILTON_ALWAYS_INLINE float slerp_chord_coefficient(float A, float w, float w_or_ends) {
  using C = SlerpChordFloat;
  const float u = w * w;
  const float h1 = C::h1[0] + u * C::h1[1];
  const float h2 = C::h2[0] + u * (C::h2[1] + u * C::h2[2]);
  const float h3 = C::h3[0] + u * (C::h3[1] + u * C::h3[2]);
  const float h4 = C::h4[0] + u * C::h4[1];
  const float w1u = w * (1.0f - u);
  const float A2 = A * A;
  const float p_low = C::h0 + A * h1;
  const float p_high = h2 + A * h3;
  const float H = (p_low + (A2 * A2) * h4) + A2 * p_high;
  return w_or_ends + (w1u * A) * H;
}

/// slerp(q1, q2, t) into r by the chord polynomial for t ∈ [0, 1] and attitudes within 90°,
/// returning true; false (r untouched) otherwise. The reference of the kernels (above).
/// Precondition: q1 and q2 unit, four floats (w, x, y, z) each; r has room for four.
HAMILTON_ALWAYS_INLINE bool slerp_by_chord(const float* q1, const float* q2, float t, float* r) {
  if (!(t >= 0.0f && t <= 1.0f)) return false;
  const float mw = q1[0] - q2[0], mx = q1[1] - q2[1], my = q1[2] - q2[2], mz = q1[3] - q2[3];
  const float sw = q1[0] + q2[0], sx = q1[1] + q2[1], sy = q1[2] + q2[2], sz = q1[3] + q2[3];
  const float minus = (mw * mw + my * my) + (mx * mx + mz * mz);
  const float plus = (sw * sw + sy * sy) + (sx * sx + sz * sz);
  const float A = minus < plus ? minus : plus;
  if (!(A <= SlerpChordFloat::max_chord2)) return false;  // NaN as well
  const bool flip = minus > plus;
  const bool equal_ends = t != 1.0f && A == 0.0f;
  const float w0 = 1.0f - t;
  const float k0 = slerp_chord_coefficient(A, w0, equal_ends ? 1.0f : w0);
  const float k1 = slerp_chord_coefficient(A, t, equal_ends ? 0.0f : t);
  const float k1s = flip ? -k1 : k1;
  for (int i = 0; i < 4; ++i) r[i] = k0 * q1[i] + k1s * q2[i];
  return true;
}

}  // namespace detail
}  // namespace hamilton
