// hamilton/slerp.hpp — spherical linear interpolation of unit quaternions.
//
// The seed's "Spherical Linear Interpolation" slides, with the erratum corrected
// (../CONVENTIONS.md): for q1·q2 = cos θ,
//     q(t) = sin((1 − t)θ)/sin θ · q1 + sin(tθ)/sin θ · q2,
// along the shorter arc (q2 negated when q1·q2 < 0), so θ ∈ [0, π/2] is half the
// rotation angle between the two attitudes and the rotation turns at constant rate.
#pragma once

#include <hamilton/detail/scalar.hpp>
#include <hamilton/quaternion.hpp>

namespace hamilton {

namespace detail {

/// The great circle through unit q1 and the unit q2 on its hemisphere, in the form
/// q(t) = cos(tθ) q1 + sin(tθ) e with e ⊥ q1 unit: what slerp and the trajectory
/// segments evaluate. e is kept unnormalised as p = q2 − (q1·q2) q1, |p| = sin θ.
template <typename T>
struct GreatCircle {
  Quaternion<T> start;  ///< q1
  Quaternion<T> end;    ///< ±q2, on q1's hemisphere
  Quaternion<T> perp;   ///< p = end − (q1·end) q1
  T sin_theta;          ///< |p|
  T theta;              ///< atan2(|p|, q1·end) ∈ [0, π/2]

  GreatCircle(const Quaternion<T>& q1, const Quaternion<T>& q2) : start(q1), end(q2) {
    T d = dot(q1, q2);
    if (d < T(0)) {
      end = -q2;
      d = -d;
    }
    perp = end - d * q1;
    sin_theta = perp.norm();
    // atan2 of |p| and d, not acos(d): accurate for θ near 0, where acos loses half
    // the digits, and near π/2.
    theta = arc_tangent2(sin_theta, d);
  }

  /// The point at parameter t (t = 0: start, t = 1: end), on the same circle for any t.
  Quaternion<T> at(const T& t) const {
    T s;
    T c;
    sine_cosine(T(t * theta), s, c);
    // sin(tθ)/sin θ; where |p| underflows to 0 (θ below 1e-154 in double) its limit t.
    const T k = sin_theta > T(0) ? T(s / sin_theta) : t;
    return c * start + k * perp;
  }
};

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
Quaternion<T> slerp(const Quaternion<T>& q1, const Quaternion<T>& q2, const detail::type_identity_t<T>& t) {
  if (t == T(0)) return q1;
  const detail::GreatCircle<T> arc(q1, q2);
  if (t == T(1)) return arc.end;
  return arc.at(t);
}

}  // namespace hamilton
