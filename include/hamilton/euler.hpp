// hamilton/euler.hpp — Euler angles in all twelve sequences, and gimbal lock.
//
// Convention (docs/conventions.md): EulerSequence::XYZ means intrinsic rotations,
//     R = R_X(a) · R_Y(b) · R_Z(c),
// R_X(a) the active rotation by a about x (scipy's upper-case "XYZ"). The extrinsic
// reading of the same letters is the reverse product (see from_euler_extrinsic).
// Photogrammetry's omega-phi-kappa is XYZ: R = R_X(ω) R_Y(φ) R_Z(κ). Angles in radians.
//
// Extracted angles are canonical: the first and third in [−π, π]; the middle one in
// [−π/2, π/2] for the six Tait–Bryan sequences (three different axes) and in [0, π] for
// the six proper Euler sequences (first axis = third axis).
#pragma once

#include <hamilton/core/scalar.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/rotation_matrix.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

namespace hamilton {

/// The twelve intrinsic rotation sequences. XYZ: R = R_X(a) R_Y(b) R_Z(c).
enum class EulerSequence {
  XYZ,
  XZY,
  YXZ,
  YZX,
  ZXY,
  ZYX,
  XYX,
  XZX,
  YXY,
  YZY,
  ZXZ,
  ZYZ,
  /// Photogrammetry's (ω, φ, κ): R = R_X(ω) R_Y(φ) R_Z(κ), the same sequence as XYZ.
  omega_phi_kappa = XYZ,
};

/// Degrees to radians, π/180 · deg, for writing angles in degrees:
/// from_euler(seq, deg_to_rad(90.0), …).
template <typename T>
T deg_to_rad(const T& deg) {
  return T(deg * detail::pi<T>() / T(180));
}
/// Degrees given as an integer: deg_to_rad(90) is π/2 as a double.
inline double deg_to_rad(int deg) { return deg_to_rad(static_cast<double>(deg)); }

/// Radians to degrees, 180/π · rad.
template <typename T>
T rad_to_deg(const T& rad) {
  return T(rad * T(180) / detail::pi<T>());
}

/// Deprecated, and the opposite of glm::degrees and numpy.degrees: converts degrees to
/// radians. Use deg_to_rad.
template <typename T>
[[deprecated("hamilton::degrees converts degrees to radians; use deg_to_rad")]] T degrees(const T& deg) {
  return deg_to_rad(deg);
}
/// Deprecated: use deg_to_rad.
[[deprecated("hamilton::degrees converts degrees to radians; use deg_to_rad")]] inline double degrees(int deg) {
  return deg_to_rad(deg);
}
/// Deprecated: use rad_to_deg.
template <typename T>
[[deprecated("use rad_to_deg")]] T to_degrees(const T& rad) {
  return rad_to_deg(rad);
}

/// Three Euler angles in sequence order, with what extraction found about gimbal lock.
template <typename T>
struct EulerAngles {
  /// The angles in sequence order: for XYZ, (a, b, c) with R = R_X(a) R_Y(b) R_Z(c).
  std::array<T, 3> angles;
  /// True when the rotation is at gimbal lock to within rounding: its middle angle is within
  /// 4 eps of a lock value (±π/2 Tait–Bryan, 0 or π proper Euler), where the first and
  /// third axes coincide in space and only their sum (or difference) is determined. 4 eps
  /// covers what rounding leaves of an exact lock: from_euler at exactly ±90° gives up to
  /// 2 eps, and the rotation-matrix round trip up to 3 eps (measured over a 5° grid of all 12
  /// sequences, intrinsic and extrinsic, double and float, with and without FMA). Within
  /// 2 eps of the lock (what from_euler leaves) the split rule was applied: the middle angle
  /// is returned exactly at the lock value, the third angle is 0 and the first carries the
  /// whole turn, which moves the rotation by at most lock_distance (≤ 2 eps). Between 2 and
  /// 4 eps the angles are the general ones, which keep the rotation (the round trip within
  /// 2.5 eps) but whose first and third angles are individually ill-determined.
  bool gimbal_lock = false;
  /// How far (radians) the rotation's middle angle is from the nearest lock value (measured
  /// before the split rule, if applied, moves it onto the lock value). Small values mean the first and
  /// third angles are individually ill-conditioned (the rotation is still reproduced);
  /// compare with your own threshold (scipy warns below about 1e-7).
  T lock_distance = T(0);

  /// angles[i]: the angle about the sequence's i-th axis (0, 1, 2), radians.
  ///@{
  const T& operator[](std::size_t i) const { return angles[i]; }
  T& operator[](std::size_t i) { return angles[i]; }
  ///@}
};

namespace detail {

/// Axes of a sequence: quaternion indices 1 = x, 2 = y, 3 = z of the first, second and
/// third rotation, whether it is proper Euler (first = third), and the sign ε of the
/// permutation (i, j, k) of the three different axes (e_i e_j = ε e_k).
struct EulerAxes {
  int i, j, k;
  bool proper;
  int parity;
};

constexpr EulerAxes euler_axes(EulerSequence s) {
  switch (s) {
    case EulerSequence::XYZ: return {1, 2, 3, false, 1};
    case EulerSequence::XZY: return {1, 3, 2, false, -1};
    case EulerSequence::YXZ: return {2, 1, 3, false, -1};
    case EulerSequence::YZX: return {2, 3, 1, false, 1};
    case EulerSequence::ZXY: return {3, 1, 2, false, 1};
    case EulerSequence::ZYX: return {3, 2, 1, false, -1};
    case EulerSequence::XYX: return {1, 2, 3, true, 1};
    case EulerSequence::XZX: return {1, 3, 2, true, -1};
    case EulerSequence::YXY: return {2, 1, 3, true, -1};
    case EulerSequence::YZY: return {2, 3, 1, true, 1};
    case EulerSequence::ZXZ: return {3, 1, 2, true, 1};
    case EulerSequence::ZYZ: return {3, 2, 1, true, -1};
  }
  return {1, 2, 3, false, 1};
}

/// The same letters read in reverse: the extrinsic sequence of an intrinsic one.
constexpr EulerSequence reversed(EulerSequence s) {
  switch (s) {
    case EulerSequence::XYZ: return EulerSequence::ZYX;
    case EulerSequence::XZY: return EulerSequence::YZX;
    case EulerSequence::YXZ: return EulerSequence::ZXY;
    case EulerSequence::YZX: return EulerSequence::XZY;
    case EulerSequence::ZXY: return EulerSequence::YXZ;
    case EulerSequence::ZYX: return EulerSequence::XYZ;
    default: return s;  // proper Euler sequences read the same both ways
  }
}

/// The elementary rotation by `angle` about coordinate axis `axis` (1 = x, 2 = y, 3 = z).
template <typename T>
Quaternion<T> axis_rotation(int axis, const T& angle) {
  T s;
  T c;
  sine_cosine(T(angle / T(2)), s, c);
  Quaternion<T> q(c, T(0), T(0), T(0));
  q[axis] = s;
  return q;
}

/// The (sine, cosine) pairs of the angles s + d and s − d of the two points
/// (x+, y+) = (xp, yp) and (x−, y−) = (xm, ym) of to_euler, scaled alike (by r+ r−):
/// (y+ x− + x+ y−, x+ x− − y+ y−) and (y+ x− − x+ y−, x+ x− + y+ y−). `accurate` (double
/// only): each pair formed to within a rounding of its own value, from the points'
/// coordinates (Tait–Bryan: w ± q_j, q_i ± ε q_k) with their rounding errors, the products
/// with theirs (Dekker's product, or an FMA), the sums with theirs, so that what reaches
/// atan2 is its argument correctly rounded but for second-order terms. Near gimbal lock that
/// takes the q → angles → q round trip from 2.55 to 2.3 eps (the angles' own roundings
/// alone leave 2.04–2.12; tests/test_euler.cpp), for 4 products and 8 sums more: a quarter
/// of to_euler's time without an FMA, which is why it is not done everywhere (on random
/// rotations it would give 2.33 eps for 2.69). Otherwise: the pairs as written.
template <typename T>
void euler_sum_difference(bool accurate, bool proper, const T& w, const T& qi, const T& qj, const T& qk,
                          const T& xp, const T& yp, const T& xm, const T& ym, T& sum_y, T& sum_x, T& diff_y,
                          T& diff_x) {
  if constexpr (std::is_same_v<T, double>) {
    if (!accurate) {
      sum_y = yp * xm + xp * ym;
      sum_x = xp * xm - yp * ym;
      diff_y = yp * xm - xp * ym;
      diff_x = xp * xm + yp * ym;
      return;
    }
    // The points' rounding errors (proper sequences: the coefficients themselves, exact).
    const double xpe = proper ? 0.0 : sum_error(w, qj, xp), ype = proper ? 0.0 : sum_error(qi, qk, yp);
    const double xme = proper ? 0.0 : sum_error(w, -qj, xm), yme = proper ? 0.0 : sum_error(qi, -qk, ym);
    const double a = yp * xm, b = xp * ym, c = xp * xm, d = yp * ym;
    // Each product's error: its rounding, and its factors' to first order.
    const double ae = product_error(yp, xm, a) + (yp * xme + ype * xm);
    const double be = product_error(xp, ym, b) + (xp * yme + xpe * ym);
    const double ce = product_error(xp, xm, c) + (xp * xme + xpe * xm);
    const double de = product_error(yp, ym, d) + (yp * yme + ype * ym);
    const double sy = a + b, sx = c - d, dy = a - b, dx = c + d;
    sum_y = sy + (sum_error(a, b, sy) + (ae + be));
    sum_x = sx + (sum_error(c, -d, sx) + (ce - de));
    diff_y = dy + (sum_error(a, -b, dy) + (ae - be));
    diff_x = dx + (sum_error(c, d, dx) + (ce + de));
  } else {
    (void)accurate, (void)proper, (void)w, (void)qi, (void)qj, (void)qk;
    sum_y = T(yp * xm + xp * ym);
    sum_x = T(xp * xm - yp * ym);
    diff_y = T(yp * xm - xp * ym);
    diff_x = T(xp * xm + yp * ym);
  }
}

}  // namespace detail

/// The unit quaternion of the intrinsic rotation sequence: for XYZ, q = q_X(a) q_Y(b) q_Z(c),
/// so that R(q) = R_X(a) R_Y(b) R_Z(c). Any angles (radians).
template <typename T>
Quaternion<T> from_euler(EulerSequence seq, const T& a, const type_identity_t<T>& b,
                         const type_identity_t<T>& c) {
  const detail::EulerAxes ax = detail::euler_axes(seq);
  const int third = ax.proper ? ax.i : ax.k;
  return detail::axis_rotation(ax.i, a) * detail::axis_rotation(ax.j, T(b)) * detail::axis_rotation(third, T(c));
}

/// The rotation matrix of the intrinsic sequence: R_X(a) R_Y(b) R_Z(c) for XYZ.
template <typename T>
Eigen::Matrix<T, 3, 3> euler_to_rotation_matrix(EulerSequence seq, const T& a, const type_identity_t<T>& b,
                                                const type_identity_t<T>& c) {
  return to_rotation_matrix(from_euler(seq, a, b, c));
}

/// The Euler angles of q in sequence `seq`, in the canonical ranges, with gimbal lock
/// reported (see EulerAngles).
///
/// Method: directly from the quaternion, by half angles. For a proper sequence (i, j, i)
///   (w, q_i, q_j, ε q_k) = (cos B cos(A+C), cos B sin(A+C), sin B cos(A−C), sin B sin(A−C)),
/// for a Tait–Bryan sequence (i, j, k)
///   (w ± q_j, q_i ± ε q_k) = (cos B ± sin B)·(cos(A ± εC), sin(A ± εC)),
/// with A, B, C half the angles. Every angle is then a single atan2 of products of these
/// pairs (angle-sum formulas), so: accurate everywhere (no asin or acos, no 2π added after
/// rounding), never NaN for finite non-zero q, and q need not be unit (one far from unit is
/// first scaled by a power of two, so any finite non-zero q works). At gimbal lock (one pair
/// within 2 eps of |q| of vanishing: see EulerAngles::gimbal_lock) the flag is set, and
/// where the pair is within 1 eps (a lock distance of 2 eps) the middle angle is set to its
/// lock value, the third to 0, and the first takes the determined combination.
/// Precondition: q ≠ 0 (for q = 0 the angles are finite but meaningless).
template <typename T>
EulerAngles<T> to_euler(EulerSequence seq, const Quaternion<T>& q_in) {
  const detail::EulerAxes ax = detail::euler_axes(seq);
  const T p = detail::pi<T>();
  const T half_pi = T(p / T(2));
  const T eps = detail::epsilon<T>();
  const T e = T(ax.parity);
  // The angles are scale invariant, but the products below are of degree four in q: a q far
  // from unit is first scaled by a power of two (exactly) so that none over- or underflows.
  const Quaternion<T> q = detail::scaled_into_safe_range(q_in);
  const T w = q.w(), qi = q[ax.i], qj = q[ax.j], qk = T(e * q[ax.k]);

  // Two points on circles: (x+, y+) = r+ (cos s, sin s) and (x−, y−) = r− (cos d, sin d).
  T xp, yp, xm, ym;
  if (ax.proper) {
    xp = w, yp = qi;   // r+ = cos B, s = A + C
    xm = qj, ym = qk;  // r− = sin B, d = A − C
  } else {
    xp = T(w + qj), yp = T(qi + qk);  // r+ = cos B + sin B, s = A + εC
    xm = T(w - qj), ym = T(qi - qk);  // r− = cos B − sin B, d = A − εC
  }
  const T rp2 = T(xp * xp + yp * yp);
  const T rm2 = T(xm * xm + ym * ym);

  // Each angle is one atan2 of a (sine, cosine) pair scaled alike, so nothing is doubled
  // after rounding and no 2π is added or subtracted: the first and third angles come from
  // the angle sum and difference formulas applied to the two points, the middle one from
  //   Tait–Bryan: sin b ∝ r+² − r−² = 4(w q_j + ε q_i q_k), cos b ∝ 2 r+ r−;
  //   proper:     sin b ∝ 2 r+ r−,  cos b ∝ r+² − r−² = w² + q_i² − q_j² − q_k².
  const T two_r = T(T(2) * detail::square_root(T(rp2 * rm2)));
  EulerAngles<T> out;
  if (ax.proper) {
    const T cos_b = T((w * w + qi * qi) - (qj * qj + qk * qk));
    out.angles[1] = detail::arc_tangent2(two_r, cos_b);  // [0, π]
    out.lock_distance = out.angles[1] < half_pi ? out.angles[1] : T(p - out.angles[1]);
  } else {
    const T sin_b = T(T(4) * (w * qj + qi * qk));
    out.angles[1] = detail::arc_tangent2(sin_b, two_r);  // [−π/2, π/2]
    out.lock_distance = T(half_pi - detail::abs_value(out.angles[1]));
  }

  // At lock one point has shrunk to rounding and its angle is noise. The split rule drops
  // it: the middle angle goes onto the lock value (the point's radius to 0), the third
  // angle is 0 and the first is the determined one, which changes the rotation by the
  // point's size. The point's radius relative to |q| is half the lock distance (Tait–Bryan:
  // r−/√(r+² + r−²) = sin(ld/2), proper: sin(ld/2)), so a radius below 2 eps is a lock
  // distance below 4 eps.
  const T tol = T(T(2) * eps);
  const T tol2 = T(tol * tol * (rp2 + rm2));
  out.gimbal_lock = rm2 <= tol2 || rp2 <= tol2;
  // The split rule moves the rotation by the dropped point's radius, so it is applied only
  // where that is at most 1 eps (lock distance ≤ 2 eps: what from_euler at exactly ±90°
  // leaves); in the rest of the band the general formula below keeps the rotation (the round
  // trip within 2.5 eps, tests/test_euler.cpp) and gimbal_lock still says that the first and
  // third angles are individually ill-determined.
  const T snap = eps;
  const T snap2 = T(snap * snap * (rp2 + rm2));
  if (rm2 <= snap2) {
    out.angles[0] = detail::arc_tangent2(T(T(2) * xp * yp), T(xp * xp - yp * yp));  // 2s
    out.angles[1] = ax.proper ? T(0) : half_pi;
    out.angles[2] = T(0);
  } else if (rp2 <= snap2) {
    out.angles[0] = detail::arc_tangent2(T(T(2) * xm * ym), T(xm * xm - ym * ym));  // 2d
    out.angles[1] = ax.proper ? p : T(-half_pi);
    out.angles[2] = T(0);
  } else {
    // Within 0.25 rad of the lock (r−/r+ or r+/r− ≤ 1/8) the pairs carry their roundings.
    const bool near_lock = T(64) * rm2 <= rp2 || T(64) * rp2 <= rm2;
    T sum_y, sum_x, diff_y, diff_x;
    detail::euler_sum_difference(near_lock, ax.proper, w, qi, qj, qk, xp, yp, xm, ym, sum_y, sum_x, diff_y, diff_x);
    out.angles[0] = detail::arc_tangent2(sum_y, sum_x);  // s + d
    const T diff = detail::arc_tangent2(diff_y, diff_x);  // s − d
    out.angles[2] = ax.proper ? diff : T(e * diff);
  }
  return out;
}

/// The Euler angles of the rotation matrix R: to_euler(seq, from_rotation_matrix(R)).
/// Precondition as for from_rotation_matrix (a rotation to rounding).
template <typename Derived>
EulerAngles<typename Derived::Scalar> to_euler(EulerSequence seq, const Eigen::MatrixBase<Derived>& R) {
  return to_euler(seq, from_rotation_matrix(R));
}

/// The extrinsic reading of the same letters: rotate about the fixed axis of the first
/// letter by a, then the second by b, then the third by c. For "XYZ" this is
/// R = R_Z(c) R_Y(b) R_X(a), i.e. intrinsic ZYX with the angles reversed.
template <typename T>
Quaternion<T> from_euler_extrinsic(EulerSequence seq, const T& a, const type_identity_t<T>& b,
                                   const type_identity_t<T>& c) {
  return from_euler(detail::reversed(seq), T(c), T(b), a);
}

/// Extrinsic angles (a, b, c) in letter order, the inverse of from_euler_extrinsic. Ranges
/// as for to_euler; at gimbal lock the *first* extrinsic angle is 0 (it is the third of
/// the equivalent intrinsic sequence).
template <typename T>
EulerAngles<T> to_euler_extrinsic(EulerSequence seq, const Quaternion<T>& q) {
  EulerAngles<T> r = to_euler(detail::reversed(seq), q);
  const T first = r.angles[0];
  r.angles[0] = r.angles[2];
  r.angles[2] = first;
  return r;
}

/// Photogrammetry's omega-phi-kappa: R = R_X(ω) R_Y(φ) R_Z(κ).
template <typename T>
Quaternion<T> from_omega_phi_kappa(const T& omega, const type_identity_t<T>& phi,
                                   const type_identity_t<T>& kappa) {
  return from_euler(EulerSequence::omega_phi_kappa, omega, phi, kappa);
}

/// (ω, φ, κ) of q, φ ∈ [−π/2, π/2]; gimbal lock at φ = ±90°, where κ is set to 0.
template <typename T>
EulerAngles<T> to_omega_phi_kappa(const Quaternion<T>& q) {
  return to_euler(EulerSequence::omega_phi_kappa, q);
}

}  // namespace hamilton
