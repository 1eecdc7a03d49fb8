// hamilton/slerp.hpp — spherical linear interpolation of unit quaternions.
//
// The seed's "Spherical Linear Interpolation" slides, with the erratum corrected
// (../CONVENTIONS.md): for q1·q2 = cos θ,
//     q(t) = sin((1 − t)θ)/sin θ · q1 + sin(tθ)/sin θ · q2,
// along the shorter arc (q2 negated when q1·q2 < 0), so θ ∈ [0, π/2] is half the
// rotation angle between the two attitudes and the rotation turns at constant rate.
#pragma once

#include <hamilton/detail/fast_trig.hpp>
#include <hamilton/detail/scalar.hpp>
#include <hamilton/quaternion.hpp>

#include <limits>
#include <type_traits>

namespace hamilton {

namespace detail {

/// |p| also where |p|² underflows (|p| below 1e-154 in double, 1e-19 in float: SLERP and
/// trajectory segments between attitudes that close): p is then scaled by a power of two
/// first, so that p/|p| is unit to rounding. Written with selects, so that loops vectorise.
template <typename T>
HAMILTON_ALWAYS_INLINE T norm_without_underflow(const Quaternion<T>& p) {
  const T n2 = p.squared_norm();
  if constexpr (std::is_same_v<T, double> || std::is_same_v<T, float>) {
    constexpr T tiny = std::is_same_v<T, double> ? T(0x1p-900) : T(0x1p-100);
    constexpr T up = std::is_same_v<T, double> ? T(0x1p+600) : T(0x1p+60);
    constexpr T down = std::is_same_v<T, double> ? T(0x1p-600) : T(0x1p-60);
    const bool small = n2 < tiny;
    const Quaternion<T> ps = p * (small ? up : T(1));
    return T(square_root(ps.squared_norm()) * (small ? down : T(1)));
  } else {
    return square_root(n2);
  }
}

/// t·θ, except 0 where a finite t makes it overflow to ±∞: there sin_cos would give NaN,
/// while every |t·θ| beyond 2^52·π/2 carries no angle (sin_cos gives sin 0 and cos 0 for
/// those, the point q1), so 0 is the same answer. NaN and infinite t give NaN.
template <typename T>
HAMILTON_ALWAYS_INLINE T angle_at(const T& t, const T& theta) {
  const T x = T(t * theta);
  if constexpr (std::is_floating_point_v<T>) {
    // From the bits, so that it holds under -ffast-math as well.
    return (!is_finite(x) && is_finite(t)) ? T(0) : x;
  } else {
    return x;
  }
}

/// The great circle through unit q1 and the unit q2 on its hemisphere, in the form
/// q(t) = cos(tθ) q1 + sin(tθ) e with e ⊥ q1 unit: what slerp and the trajectory
/// segments evaluate. e is kept unnormalised as p = q2 − (q1·q2) q1, |p| = sin θ.
///
/// p is orthogonalised twice (classical Gram–Schmidt with one reorthogonalisation, each
/// pass projecting with 1/|q1|²): q2 − (q1·q2) q1 alone is orthogonal to q1 only for
/// |q1| = 1, and a q1 off unit by δ (rounding: δ ~ eps) leaves p a component δ·q1 along
/// q1, which for nearly equal ends is as large as p itself: the circle then leaves the
/// unit sphere, slerp(a, a, t) ≈ (1 + tδ) a. After the second pass p ⊥ q1 to rounding of
/// p's own size, and |q(t)| stays within rounding of |q1| for every t.
template <typename T>
struct GreatCircle {
  Quaternion<T> start;  ///< q1
  Quaternion<T> end;    ///< ±q2, on q1's hemisphere
  Quaternion<T> perp;   ///< p ⊥ q1, |p| = sin θ
  T sin_theta;          ///< |p|
  T theta;              ///< atan2(|p|, q1·end) ∈ [0, π/2]

  HAMILTON_ALWAYS_INLINE GreatCircle(const Quaternion<T>& q1, const Quaternion<T>& q2) : start(q1) {
    // Written with selects rather than branches, so that loops over slerp vectorise.
    const T d0 = dot(q1, q2);
    const T sign = d0 < T(0) ? T(-1) : T(1);
    const T d = T(sign * d0);
    end = sign * q2;
    // Both passes project with 1/|q1|², not 1: for q2 parallel to q1 (equal or antipodal
    // ends) p is then pure rounding in no particular direction, which the second pass makes
    // orthogonal to q1; projecting with 1 would only shrink it by (1 − |q1|²) a pass and
    // leave it along q1.
    const T inv_n1 = T(T(1) / dot(q1, q1));
    const Quaternion<T> p1 = end - (d * inv_n1) * q1;
    perp = p1 - (dot(q1, p1) * inv_n1) * q1;
    sin_theta = norm_without_underflow(perp);
    // atan2 of |p| and d, not acos(d): accurate for θ near 0, where acos loses half
    // the digits, and near π/2.
    theta = atan2_first_quadrant(sin_theta, d);
  }

  /// The point at parameter t (t = 0: start, t = 1: end), on the same circle for any
  /// finite t; NaN for NaN or infinite t.
  HAMILTON_ALWAYS_INLINE Quaternion<T> at(const T& t) const {
    T s;
    T c;
    sin_cos(angle_at(t, theta), s, c);
    // sin(tθ)/sin θ. Where |p| underflows to 0 (θ below 1e-154 in double) θ = 0 and
    // sin(tθ) = 0, so dividing by 1 instead keeps k·p = 0, the right answer to rounding.
    const T k = T(s / (sin_theta > T(0) ? sin_theta : T(1)));
    return c * start + k * perp;
  }
};

/// The type SLERP computes in: double for float (more accurate, and a loop over it still
/// vectorises: the conversions stay outside the arithmetic), T itself otherwise.
template <typename T>
using slerp_working_type = std::conditional_t<std::is_same_v<T, float>, double, T>;

/// slerp on a great circle built in slerp_working_type<T>: exactly ±q2 at t = 1 (t = 0
/// needs no select: sin 0 = 0 and cos 0 = 1 exactly, so q = q1 exactly).
template <typename T, typename W>
HAMILTON_ALWAYS_INLINE Quaternion<T> slerp_on(const GreatCircle<W>& arc, const T& t) {
  const Quaternion<T> q = arc.at(static_cast<W>(t)).template cast<T>();
  const Quaternion<T> end = arc.end.template cast<T>();  // ±q2 exactly
  // (With the NaN test from the bits: under -ffinite-math-only t == 1 holds for NaN.)
  const bool at_end = t == T(1) && !is_nan(t);
  Quaternion<T> out;
  for (int i = 0; i < 4; ++i) out[i] = at_end ? end[i] : q[i];
  return out;
}

}  // namespace detail

/// SLERP from q1 (t = 0) to q2 (t = 1) along the shorter arc.
///
/// - q2 is negated when q1·q2 < 0, so the result at t = 1 is exactly ±q2 (whichever is
///   on q1's hemisphere) and at t = 0 exactly q1.
/// - Stable for every angle: θ = atan2(|q2 − (q1·q2) q1|, q1·q2), and the coefficient
///   sin(tθ)/sin θ never divides by a vanishing sin θ computed from cos θ.
/// - For t outside [0, 1] the result continues along the same great circle at the same
///   angular rate (extrapolation).
/// Precondition: q1 and q2 are unit (the result is then unit to rounding).
template <typename T>
HAMILTON_ALWAYS_INLINE Quaternion<T> slerp(const Quaternion<T>& q1, const Quaternion<T>& q2, const detail::type_identity_t<T>& t) {
  using W = detail::slerp_working_type<T>;
  return detail::slerp_on(detail::GreatCircle<W>(q1.template cast<W>(), q2.template cast<W>()), t);
}

}  // namespace hamilton
