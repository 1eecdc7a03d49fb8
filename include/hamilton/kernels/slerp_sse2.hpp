// hamilton/kernels/slerp_sse2.hpp — slerp() for baseline x86-64 builds (SSE2, no AVX: what
// distributions and CMake's Release build target), where a loop of slerp() calls does not
// vectorise across elements and the time is the length of one element's dependency chain.
//
// The classic form q(t) = sin((1 − t)θ)/sin θ · q1 + sin(tθ)/sin θ · q2, written so that no
// square root, no inverse trigonometric call and at most one division lies on that chain:
// with A = |q1 − q2|² and B = |q1 + q2|² (q2 on q1's hemisphere: A ≤ B), unit ends give
// A = 4 sin²(θ/2), B = 4 cos²(θ/2), so θ and θ/sin θ are smooth functions of A alone, and
//     sin(wθ)/sin θ = w · S(w²θ²) · θ/sin θ,   S(x²) = sin x / x,   w ∈ {1 − t, t}
// (double), or one polynomial in A whose coefficients are polynomials in w² (float).
// A is a sum of squares of differences, which are exact for nearly equal ends (Sterbenz: no
// 1 − cos θ cancellation), and both coefficients tend to (1 − t, t) as A → 0 whatever
// rounding does to A, so ends so close that A underflows need no scaling.
//
// Taken for t ∈ [0, 1] and ends at most π/4 apart on the unit sphere (θ ≤ π/4: attitudes within
// 90°, A ≤ 2 − √2), which covers interpolation between samples of any real trajectory. The other
// elements with t ∈ [−1, 2] (larger turns, extrapolation) take the forms of kernels/slerp_far_sse2.hpp:
// double's far form (kernels/slerp_far.hpp), float's wide form (kernels/slerp_wide.hpp); other t
// and non-finite input return false and slerp() takes the general form (slerp.hpp). The polynomials are fits on exactly those ranges, computed for hamilton by
// tools/fit_slerp_polynomials.py (mpmath, numpy), each below 0.1 eps before the kernel's rounding.
//
// Accuracy (tests/test_slerp.cpp, against long double by a different formula): ≤ 2 eps in
// double and float, unit to 2 eps, the same bounds as the general form; exactly q1 at t = 0
// and for equal ends, exactly ±q2 at t = 1.
#pragma once

#include <hamilton/core/config.hpp>
#include <hamilton/core/fast_trig.hpp>
#include <hamilton/kernels/product_sse2.hpp>
#include <hamilton/kernels/slerp_chord.hpp>
#include <hamilton/kernels/slerp_far_sse2.hpp>

#if HAMILTON_SSE_SLERP
#include <emmintrin.h>

namespace hamilton {
namespace detail {

/// The largest A = |q1 − q2|² that the SSE2 kernels take: 2 − √2, ends θ = π/4 apart (90°).
template <typename T>
inline constexpr T slerp_sse2_max_chord2 = T(0.58578643762690495119831127579030192143);

/// slerp_arc_dot of the float quaternions in a and b, in lane 0: the same products and sums.
HAMILTON_ALWAYS_INLINE __m128 slerp_arc_dot_ps(__m128 a, __m128 b) {
  const __m128 p = _mm_mul_ps(a, b);
  const __m128 wx = _mm_add_ss(p, _mm_shuffle_ps(p, p, _MM_SHUFFLE(1, 1, 1, 1)));
  const __m128 wxy = _mm_add_ss(wx, _mm_shuffle_ps(p, p, _MM_SHUFFLE(2, 2, 2, 2)));
  return _mm_add_ss(wxy, _mm_shuffle_ps(p, p, _MM_SHUFFLE(3, 3, 3, 3)));
}

/// q1·q2 as detail::arc_dot forms it (slerp.hpp: left to right; nothing contracts in a baseline
/// x86-64 build): its sign decides the arc, so that ends a half turn apart take the same arc in
/// every form.
template <typename T>
HAMILTON_ALWAYS_INLINE T slerp_arc_dot(const T* q1, const T* q2) {
  return T(T(T(q1[0] * q2[0] + q1[1] * q2[1]) + q1[2] * q2[2]) + q1[3] * q2[3]);
}

/// P(x²) of sin x / x = 1 + x² P(x²) for both lanes, x ∈ [0, π/4]: degree 5 (Estrin).
HAMILTON_ALWAYS_INLINE __m128d sinc_tail(__m128d x2) {
  const auto c = [](double v) { return _mm_set1_pd(v); };
  const __m128d x4 = _mm_mul_pd(x2, x2);
  const __m128d x8 = _mm_mul_pd(x4, x4);
  const __m128d p01 = _mm_add_pd(c(-0.16666666666666666), _mm_mul_pd(x2, c(0.008333333333330948)));
  const __m128d p23 = _mm_add_pd(c(-0.00019841269836758574), _mm_mul_pd(x2, c(2.755731610255244e-06)));
  const __m128d p45 = _mm_add_pd(c(-2.5051131845003624e-08), _mm_mul_pd(x2, c(1.5918129294866608e-10)));
  return _mm_add_pd(_mm_add_pd(p01, _mm_mul_pd(x4, p23)), _mm_mul_pd(x8, p45));
}

/// slerp_sse2's chord kernel (t ∈ [0, 1], attitudes within 90°) into r, from q1 = (a01, a23),
/// q2 = (b01, b23), (|q1 − q2|², |q1 + q2|²) in minus_plus, the same swapped, and A in chord2:
/// z = A/B = tan²(θ/2), θ/2 = √z g(z) with g from the atan polynomial of fast_trig.hpp (so
/// θ² = 4z g²), and θ/sin θ = g (1 + z) since sin θ = 2√z/(1 + z).
HAMILTON_ALWAYS_INLINE void slerp_chord_sse2(__m128d a01, __m128d a23, __m128d b01, __m128d b23, __m128d minus_plus,
                                             __m128d plus_minus, __m128d chord2, double t, double* r) {
  const double A = _mm_cvtsd_f64(chord2);
  const double z = _mm_cvtsd_f64(_mm_div_sd(chord2, _mm_max_sd(minus_plus, plus_minus)));
  // q2 negated where |q1 − q2| > |q1 + q2| (q1·q2 < 0): the shorter arc.
  const __m128d flip = _mm_cmpgt_pd(_mm_unpacklo_pd(minus_plus, minus_plus), _mm_unpackhi_pd(minus_plus, minus_plus));
  const __m128d sign = _mm_and_pd(flip, _mm_set1_pd(-0.0));
  const __m128d e01 = _mm_xor_pd(b01, sign), e23 = _mm_xor_pd(b23, sign);
  const double P = atan_polynomial(z);  // atan u = u (1 + zP), u = tan(θ/2)
  const double g = 1.0 + z * P;
  // x² = w²θ² = (4w²z) g² and w θ/sin θ = w g (1 + z) = w + (wz)(1 + P (1 + z)), their factors
  // formed while P is evaluated; so are the exact ends: where w = 1 (t = 0, or 1 − t rounding
  // to 1; t = 1) w² and wz become 0, so that the coefficient is exactly 1 (the other is 0:
  // its w is 0); equal ends (A = 0, z = 0), where the formula would give q1 only to rounding,
  // get w = (1, 0) — except at t = 1, which must give ±q2 exactly also where A underflows to
  // 0 for ends that differ (by a denormal: found by fuzz_slerp).
  const __m128d one = _mm_set1_pd(1.0);
  const __m128d t_lanes = _mm_set_pd(t, 1.0 - t);  // lanes 1 − t, t
  const __m128d at_end = _mm_cmpeq_pd(t_lanes, one);
  const __m128d equal_ends =
      _mm_andnot_pd(_mm_cmpeq_pd(_mm_set1_pd(t), one), _mm_cmpeq_pd(_mm_set1_pd(A), _mm_setzero_pd()));
  const __m128d w = select_pd(equal_ends, _mm_set_sd(1.0), t_lanes);
  const __m128d wz = _mm_andnot_pd(at_end, _mm_mul_pd(w, _mm_set1_pd(z)));
  const __m128d x2 = _mm_mul_pd(_mm_mul_pd(w, wz), _mm_set1_pd(4.0 * (g * g)));  // (×4 exact)
  const __m128d wk = _mm_add_pd(w, _mm_mul_pd(wz, _mm_set1_pd(1.0 + P * (1.0 + z))));
  // sin(wθ)/sin θ = w (θ/sin θ) S(w²θ²) = wk + (wk x²) P(x²)
  const __m128d c = _mm_add_pd(wk, _mm_mul_pd(_mm_mul_pd(wk, x2), sinc_tail(x2)));
  const __m128d c0 = _mm_unpacklo_pd(c, c), c1 = _mm_unpackhi_pd(c, c);
  _mm_store_pd(r, _mm_add_pd(_mm_mul_pd(c0, a01), _mm_mul_pd(c1, e01)));
  _mm_store_pd(r + 2, _mm_add_pd(_mm_mul_pd(c0, a23), _mm_mul_pd(c1, e23)));
}


/// slerp(q1, q2, t) into r for t ∈ [0, 1] and attitudes within 90° (see the top of this
/// file), or by the far form for larger turns and for t ∈ [−1, 0) ∪ (1, 2] (kernels/slerp_far.hpp),
/// returning true; false (r untouched) otherwise (slerp_chord_sse2 within 90°).
/// Precondition: q1 and q2 unit, each four doubles (w, x, y, z) 16-byte aligned, as is r.
HAMILTON_ALWAYS_INLINE bool slerp_sse2(const double* q1, const double* q2, double t, double* r) {
  const __m128d a01 = _mm_load_pd(q1), a23 = _mm_load_pd(q1 + 2);
  const __m128d b01 = _mm_load_pd(q2), b23 = _mm_load_pd(q2 + 2);
  // Attitudes more than 91° apart (|q1·q2| ≤ 0.7) with t ∈ [−1, 2] go straight to the far form's
  // Gram–Schmidt branch: unit ends have A ≥ 0.6 there, beyond the chord kernel and within the far
  // form's range, so the decision below (and batch::slerp's kernels') would be the same. That test
  // takes q1·q2 from the loaded registers (rounded otherwise than arc_dot, which is for the arc's sign:
  // 0.01 is room enough); with arc_dot's eight scalar loads first, a loop of slerp() on ends within
  // 90° took 18.7 ns per element instead of 15.9 (15.3 without the test). One call of that branch for
  // both ways in: two made GCC spill the chord kernel's registers.
  const __m128d products = _mm_add_pd(_mm_mul_pd(a01, b01), _mm_mul_pd(a23, b23));
  const double dot_lanes = _mm_cvtsd_f64(_mm_add_sd(products, _mm_unpackhi_pd(products, products)));
  __m128d r01, r23;
  if (!(dot_lanes * dot_lanes <= 0.49 && t >= -1.0 && t <= 2.0)) {
    // |q1 ∓ q2|² side by side rather than the sign of q1·q2 first: one step shorter.
    const __m128d m01 = _mm_sub_pd(a01, b01), m23 = _mm_sub_pd(a23, b23);
    const __m128d s01 = _mm_add_pd(a01, b01), s23 = _mm_add_pd(a23, b23);
    const __m128d mm = _mm_add_pd(_mm_mul_pd(m01, m01), _mm_mul_pd(m23, m23));
    const __m128d ss = _mm_add_pd(_mm_mul_pd(s01, s01), _mm_mul_pd(s23, s23));
    const __m128d minus_plus = _mm_add_pd(_mm_unpacklo_pd(mm, ss), _mm_unpackhi_pd(mm, ss));
    const __m128d plus_minus = _mm_shuffle_pd(minus_plus, minus_plus, 1);
    const __m128d chord2 = _mm_min_sd(minus_plus, plus_minus);  // A (lane 0)
    const double A = _mm_cvtsd_f64(chord2);
    if (t >= 0.0 && t <= 1.0 && A <= slerp_sse2_max_chord2<double>) {
      slerp_chord_sse2(a01, a23, b01, b23, minus_plus, plus_minus, chord2, t, r);
      return true;
    }
    // Attitudes more than 90° apart, or t ∈ [−1, 0) ∪ (1, 2]: the far form (kernels/slerp_far.hpp),
    // or else the general one (NaN as well).
    if (!slerp_far_double_applies(A, t)) return false;
    const double dot = slerp_arc_dot(q1, q2);
    if (!slerp_far_gram_schmidt(dot * dot)) {
      slerp_far_sse2(q1, q2, b01, b23, dot, t, r01, r23);
      _mm_store_pd(r, r01);
      _mm_store_pd(r + 2, r23);
      return true;
    }
  }
  slerp_far_gram_schmidt_sse2(q1, b01, b23, slerp_arc_dot(q1, q2), t, r01, r23);
  _mm_store_pd(r, r01);
  _mm_store_pd(r + 2, r23);
  return true;
}

/// The float kernel: the chord polynomial of kernels/slerp_chord.hpp (no division, and after A a
/// single short polynomial), slerp_by_chord's operations in its order, both coefficients in
/// two lanes. The h_k depend on t alone, so they are formed while A is computed; after A only
/// H's Estrin form and one multiply-add remain (a chain of θ²(A) into sin x / x at x² = w²θ²
/// is twice as long: 0.64× Eigen's time against 0.51×).
/// Precondition: q1 and q2 unit, each four floats (w, x, y, z) 16-byte aligned, as is r.
HAMILTON_ALWAYS_INLINE bool slerp_sse2(const float* q1, const float* q2, float t, float* r) {
  using C = SlerpChordFloat;
  // A = min(|q1 − q2|², |q1 + q2|²), in all four lanes.
  const __m128 a = _mm_load_ps(q1);
  const __m128 b = _mm_load_ps(q2);
  const __m128 m = _mm_sub_ps(a, b), s = _mm_add_ps(a, b);
  const __m128 mm = _mm_mul_ps(m, m), ss = _mm_mul_ps(s, s);
  const __m128 h = _mm_add_ps(_mm_unpacklo_ps(mm, ss), _mm_unpackhi_ps(mm, ss));
  const __m128 minus_plus = _mm_add_ps(h, _mm_movehl_ps(h, h));  // lanes |q1 − q2|², |q1 + q2|²
  const __m128 Av = _mm_min_ps(float_lanes<_MM_SHUFFLE(1, 0, 1, 0)>(minus_plus),
                               float_lanes<_MM_SHUFFLE(0, 1, 0, 1)>(minus_plus));
  if (!(t >= 0.0f && t <= 1.0f && _mm_cvtss_f32(Av) <= C::max_chord2)) {  // NaN as well
    // Attitudes more than 90° apart, or t ∈ [−1, 0) ∪ (1, 2]: the wide form
    // (kernels/slerp_far_sse2.hpp); else the general one.
    if (!slerp_wide_applies(_mm_cvtss_f32(Av), t)) return false;
    const __m128d a01 = _mm_cvtps_pd(a), a23 = _mm_cvtps_pd(_mm_movehl_ps(a, a));
    const __m128d b01 = _mm_cvtps_pd(b), b23 = _mm_cvtps_pd(_mm_movehl_ps(b, b));
    slerp_wide_sse2(a01, a23, b01, b23, _mm_cvtps_pd(minus_plus), slerp_arc_dot_ps(a, b), t, r);
    return true;
  }
  // The constants in lanes (w = 1 − t, w = t, w = 1 − t, w = t): lanes 0 and 1 carry h_0, h_1
  // and h_4, lanes 2 and 3 h_2 and h_3, so that one multiply-add by A gives both h_0 + A h_1
  // and h_2 + A h_3. (Not _mm_set1_ps: GCC loads a uniform constant as a scalar and broadcasts.)
  const auto c = [](float lo, float hi) { return _mm_setr_ps(lo, lo, hi, hi); };
  const __m128 tv = _mm_set1_ps(t);
  const __m128 w = _mm_add_ps(_mm_setr_ps(1.0f, 0.0f, 1.0f, 0.0f), _mm_mul_ps(_mm_setr_ps(-1.0f, 1.0f, -1.0f, 1.0f), tv));
  const __m128 u = _mm_mul_ps(w, w);
  // h_0 (lanes 0, 1), h_2 (lanes 2, 3); h_1, h_3; h_4; w (1 − u) (lanes 0, 1).
  const __m128 h02 = _mm_add_ps(c(C::h0, C::h2[0]),
                                _mm_mul_ps(u, _mm_add_ps(c(0.0f, C::h2[1]),
                                                         _mm_mul_ps(u, c(0.0f, C::h2[2])))));
  const __m128 h13 = _mm_add_ps(c(C::h1[0], C::h3[0]),
                                _mm_mul_ps(u, _mm_add_ps(c(C::h1[1], C::h3[1]),
                                                         _mm_mul_ps(u, c(0.0f, C::h3[2])))));
  const __m128 h4 = _mm_add_ps(c(C::h4[0], 0.0f), _mm_mul_ps(u, c(C::h4[1], 0.0f)));
  const __m128 one = c(1.0f, 0.0f);  // (lanes 0 and 1 are the ones used below)
  const __m128 w1u = _mm_mul_ps(w, _mm_sub_ps(one, u));
  const __m128 flip = _mm_cmpgt_ps(float_lanes<0x00>(minus_plus), float_lanes<0x55>(minus_plus));
  // (The sign bits as the mask shifted, one instruction: GCC broadcasts _mm_set1_ps(-0.0f).)
  const __m128 e = _mm_xor_ps(b, _mm_castsi128_ps(_mm_slli_epi32(_mm_castps_si128(flip), 31)));
  const __m128 equal_ends =
      _mm_andnot_ps(_mm_cmpeq_ps(tv, one), _mm_cmpeq_ps(Av, _mm_setzero_ps()));
  const __m128 w_or_ends = select_ps(equal_ends, _mm_setr_ps(1.0f, 0.0f, 1.0f, 0.0f), w);
  const __m128 A2 = _mm_mul_ps(Av, Av);
  const __m128 p = _mm_add_ps(h02, _mm_mul_ps(Av, h13));  // h_0 + A h_1, h_2 + A h_3
  const __m128 H = _mm_add_ps(_mm_add_ps(p, _mm_mul_ps(_mm_mul_ps(A2, A2), h4)), _mm_mul_ps(A2, _mm_movehl_ps(p, p)));
  const __m128 k = _mm_add_ps(w_or_ends, _mm_mul_ps(_mm_mul_ps(w1u, Av), H));
  _mm_store_ps(r, _mm_add_ps(_mm_mul_ps(float_lanes<0x00>(k), a), _mm_mul_ps(float_lanes<0x55>(k), e)));
  return true;
}

}  // namespace detail
}  // namespace hamilton

#endif  // HAMILTON_SSE_SLERP
