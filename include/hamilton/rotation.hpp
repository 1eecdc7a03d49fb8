// hamilton/rotation.hpp — unit quaternions as rotations: axis-angle, rotation
// vectors and rotating a vector.
//
// Convention: active rotations, v' = q v q* (the seed's "Quaternions & Rotation
// Matrices" slides); the rotation by angle θ about the unit axis u is
// q = cos(θ/2) + sin(θ/2) u; q and −q are the same rotation; q1 q2 rotates by q2 first.
#pragma once

#include <hamilton/core/fast_trig.hpp>
#include <hamilton/quaternion.hpp>

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <type_traits>

namespace hamilton {

/// A rotation by `angle` radians about the unit vector `axis` (right-hand rule).
template <typename T>
struct AxisAngle {
  Eigen::Matrix<T, 3, 1> axis;  ///< unit rotation axis
  T angle;                      ///< radians, right-handed about axis
};

/// q = cos(θ/2) + sin(θ/2) u, the rotation by θ = `angle` about the direction of `axis`.
/// The axis is normalised here (after scaling by its largest component, so any finite
/// non-zero axis works, denormal or huge). Precondition: axis ≠ 0 (assert).
template <typename Derived>
Quaternion<typename Derived::Scalar> from_axis_angle(const Eigen::MatrixBase<Derived>& axis,
                                                     const typename Derived::Scalar& angle) {
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 3)
  using T = typename Derived::Scalar;
  const T m = axis.cwiseAbs().maxCoeff();
  HAMILTON_ASSERT(m > T(0), "hamilton::from_axis_angle: the axis must not be the zero vector");
  Eigen::Matrix<T, 3, 1> u = axis;
  if constexpr (std::is_floating_point_v<T>) {
    // Where the squares would over- or underflow: the axis scaled by its largest component.
    const T hi = std::ldexp(T(1), std::numeric_limits<T>::max_exponent / 4);
    if (detail::is_finite(m) && (m > hi || m < T(1) / hi)) {
      const detail::PowerOfTwoScale<T> k(m);
      u = Eigen::Matrix<T, 3, 1>(k.down(T(axis(0))), k.down(T(axis(1))), k.down(T(axis(2))));
    }
  }
  const T n = u.norm();
  T s;
  T c;
  detail::sine_cosine(T(angle / T(2)), s, c);
  const T k = T(s / n);
  return Quaternion<T>(c, T(k * u(0)), T(k * u(1)), T(k * u(2)));
}

/// The same, from an AxisAngle.
template <typename T>
Quaternion<T> from_axis_angle(const AxisAngle<T>& aa) {
  return from_axis_angle(aa.axis, aa.angle);
}

/// The axis and angle of the rotation q, with the angle in [0, π] and the axis unit.
/// θ = 2·atan2(|v|, |w|) after putting q on the w ≥ 0 hemisphere: accurate near 0
/// and near π, where 2·acos(w) is not. For the identity the axis is (1, 0, 0).
/// q need not be unit (the angle is scale invariant; any finite scale, scaled by a power of
/// two first where |q|² would over- or underflow); precondition: q ≠ 0.
template <typename T>
AxisAngle<T> to_axis_angle(const Quaternion<T>& q) {
  const Quaternion<T> s0 = detail::scaled_into_safe_range(q);  // any finite scale
  const Quaternion<T> p = s0.w() < T(0) ? -s0 : s0;
  const Eigen::Matrix<T, 3, 1> v = p.vec();
  const T s = v.norm();
  AxisAngle<T> out;
  out.angle = T(T(2) * detail::arc_tangent2(s, p.w()));
  // The axis from v scaled by its largest component first: unit to rounding even where
  // |v|² underflows (angles below 1e-154 rad in double).
  const T m = v.cwiseAbs().maxCoeff();
  if (m > T(0)) {
    const detail::PowerOfTwoScale<T> k(m);
    const Eigen::Matrix<T, 3, 1> vs(k.down(v.x()), k.down(v.y()), k.down(v.z()));
    out.axis = vs / vs.norm();
  } else {
    out.axis = Eigen::Matrix<T, 3, 1>::UnitX();
  }
  return out;
}

namespace detail {

/// The body of to_rotation_vector for q whose squares neither over- nor underflow (NaN and ∞
/// give NaN), s2 = |v|².
template <typename T>
HAMILTON_ALWAYS_INLINE Eigen::Matrix<T, 3, 1> rotation_vector_of_safe(const Quaternion<T>& q, const T& s2) {
  const T x = q.x(), y = q.y(), z = q.z();
  const T s = square_root(s2);
  const T w = abs_value(q.w());
  if constexpr (std::is_floating_point_v<T>) {
    // θ = 2 atan2(|v|, w) times the axis v/|v|, whose divisions do not wait for atan2 (θ/|v|
    // did: 1.02-1.07x Eigen's time with libm's atan2). atan2 by the accurate inline kernel
    // (0.78 ulp; the plain kernel of the SLERP loops, 2.4 ulp, took Log from 1.4 to 1.9 eps).
    // For |v| ≤ 2^-(p/2+4) w (p the significand's bits) θ/|v| is 2/w to rounding: θ = 2 and
    // the axis v/w then, which keeps relative accuracy where |v| is denormal.
    constexpr T tiny = power_of_two<T>(-(std::numeric_limits<T>::digits / 2 + 4));
    const bool tiny_angle = !(s > T(tiny * w));
    const T a0 = tiny_angle ? T(2) : T(T(2) * atan2_first_quadrant_accurate(s, w));
    const T a = q.w() < T(0) ? T(-a0) : a0;
    const T d = tiny_angle ? w : s;
    return Eigen::Matrix<T, 3, 1>(T(a * T(x / d)), T(a * T(y / d)), T(a * T(z / d)));
  } else {
    const T k = s > T(0) ? T(T(2) * arc_tangent2(s, w) / s) : T(T(2) / w);
    const T ks = q.w() < T(0) ? T(-k) : k;
    return Eigen::Matrix<T, 3, 1>(T(ks * x), T(ks * y), T(ks * z));
  }
}

/// The rare path of to_rotation_vector: q scaled into the safe range first (any finite scale).
template <typename T>
Eigen::Matrix<T, 3, 1> rotation_vector_of_scaled(const Quaternion<T>& q) {
  const Quaternion<T> s0 = needs_scaling(q) ? scaled_into_safe_range(q) : q;
  return rotation_vector_of_safe(s0, T(s0.x() * s0.x() + s0.y() * s0.y() + s0.z() * s0.z()));
}

}  // namespace detail

/// The rotation vector θu of q (θ in [0, π]): the logarithm map, twice the
/// vector part of log q. Stable down to the zero rotation: θ/|v| = 2·atan2(|v|, w)/|v|
/// keeps full relative accuracy for tiny |v|, and is 2/w at |v| = 0.
/// q need not be unit (any finite scale, as to_axis_angle); precondition: q ≠ 0.
template <typename T>
Eigen::Matrix<T, 3, 1> to_rotation_vector(const Quaternion<T>& q) {
  // Component by component, in registers: a copy of q read back through its vector part
  // had stalled on store forwarding (1.9x Eigen's AngleAxis(q)). Whether q's squares are
  // safe is read from |q|² (one product more than the sum |v|² needed anyway, instead of
  // comparing each coefficient); the rare q whose squares would over- or underflow, and NaN,
  // take the scaled path. On the hemisphere w < 0 the factor changes sign (q and −q have the
  // same rotation vector), not the four coefficients.
  const T x = q.x(), y = q.y(), z = q.z();
  const T s2 = T(x * x + y * y + z * z);
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double> || std::is_same_v<T, long double>) {
    constexpr T lo = detail::power_of_two<T>(std::numeric_limits<T>::min_exponent / 4);
    constexpr T hi = detail::power_of_two<T>(std::numeric_limits<T>::max_exponent / 4);
    const T n2 = T(q.w() * q.w() + s2);
    if (!(n2 >= lo && n2 <= hi)) return detail::rotation_vector_of_scaled(q);
  }
  return detail::rotation_vector_of_safe(q, s2);
}

/// The unit quaternion of the rotation vector θu: (cos(θ/2); sin(θ/2)/θ · θu), the
/// exponential map. At θ = 0 the factor is its limit ½, which is also what a
/// rotation vector so small that |θu|² underflows needs.
template <typename Derived>
HAMILTON_ALWAYS_INLINE Quaternion<typename Derived::Scalar> from_rotation_vector(const Eigen::MatrixBase<Derived>& rv) {
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(Derived, 3)
  using T = typename Derived::Scalar;
  // Components in registers (as to_rotation_vector).
  const T x = rv(0), y = rv(1), z = rv(2);
  const T n2 = T(x * x + y * y + z * z);
  if constexpr (!std::is_floating_point_v<T>) {
    // At the origin without the square root, whose derivative there is infinite: an
    // autodiff scalar (Ceres' Jet) then carries cos' = 0 and the factor ½'s derivative
    // through the series cos(θ/2) = 1 − θ²/8 + …, sin(θ/2)/θ = ½ − θ²/48 + … (the values are
    // those of the closed form, 1 and ½).
    if (n2 == T(0)) {
      const T k0 = T(T(1) / T(2) - n2 / T(48));
      return Quaternion<T>(T(T(1) - n2 / T(8)), T(k0 * x), T(k0 * y), T(k0 * z));
    }
  }
  T theta = detail::square_root(n2);
  // The axis θu/θ before the sine and cosine, so that its divisions run while they are
  // computed (after them, one division's latency stood between sin and every output: 1.1x
  // Eigen's time). At θ = 0 the vector is ±0 and sin(0)·(±0) keeps its signs.
  const bool nonzero = theta > T(0);
  T ux = nonzero ? T(x / theta) : x, uy = nonzero ? T(y / theta) : y, uz = nonzero ? T(z / theta) : z;
  if constexpr (std::is_floating_point_v<T>) {
    // Where the squares would over- or underflow (|rv| beyond 2^±(max_exponent/4), which the
    // sum of squares shows without looking at each component): |rv| from rv scaled by its
    // largest component.
    using std::abs;
    constexpr T hi = detail::power_of_two<T>(std::numeric_limits<T>::max_exponent / 4);
    constexpr T hi2 = T(hi * hi);
    const T m = n2 >= T(1) / hi2 && n2 <= hi2 ? T(1) : std::max(std::max(T(abs(x)), T(abs(y))), T(abs(z)));
    if (m > T(0) && detail::is_finite(m) && (m > hi || m < T(1) / hi)) {
      const detail::PowerOfTwoScale<T> k(m);
      const T xs = k.down(x), ys = k.down(y), zs = k.down(z);
      const T ns = detail::square_root(T(xs * xs + ys * ys + zs * zs));
      theta = k.up(ns);
      // (The axis from the scaled vector: x/θ for θ beyond 2^1022 is x·(1/θ) under
      // -ffast-math, a denormal factor flushed to 0.)
      ux = T(xs / ns);
      uy = T(ys / ns);
      uz = T(zs / ns);
    }
  }
  // sin and cos of θ/2 ∈ [0, π/2] (|θ| ≤ π, the principal rotation vectors) by the
  // polynomial kernel without a range reduction (≤ 1 ulp, inline instead of libm's sincos
  // call); libm beyond, and for NaN.
  const T half = T(theta / T(2));
  T s;
  T c;
  if constexpr (std::is_same_v<T, double> || std::is_same_v<T, float>) {
    if (half <= T(1.57079632679489661923)) {
      detail::sin_cos_quarter_turn(half, s, c);
    } else {
      detail::sine_cosine(half, s, c);
    }
  } else {
    detail::sine_cosine(half, s, c);
  }
  return Quaternion<T>(c, T(s * ux), T(s * uy), T(s * uz));
}

/// The vector v rotated by the unit quaternion q: the seed's q v q* with v the pure
/// quaternion (0; v), computed without the two full products as
///   t = 2 (u × v),  v' = v + w t + u × t,   where q = (w; u)
/// (15 multiplications and 15 additions instead of 28 and 24).
/// Precondition: q is unit (assert, |‖q‖² − 1| ≤ √eps). For many vectors and one
/// quaternion, to_rotation_matrix(q) once and R·v is cheaper (9 mul, 6 add each).
template <typename T>
HAMILTON_ALWAYS_INLINE Eigen::Matrix<T, 3, 1> rotate(const Quaternion<T>& q,
                                                     const type_identity_t<Eigen::Matrix<T, 3, 1>>& v) {
  HAMILTON_ASSERT(detail::is_unit_squared_norm(q.squared_norm()), "hamilton::rotate: q must be a unit quaternion");
  const T& w = q.w();
  const T& ux = q.x();
  const T& uy = q.y();
  const T& uz = q.z();
  const T tx = T(T(2) * (uy * v(2) - uz * v(1)));
  const T ty = T(T(2) * (uz * v(0) - ux * v(2)));
  const T tz = T(T(2) * (ux * v(1) - uy * v(0)));
  return Eigen::Matrix<T, 3, 1>(T(v(0) + w * tx + (uy * tz - uz * ty)),
                                T(v(1) + w * ty + (uz * tx - ux * tz)),
                                T(v(2) + w * tz + (ux * ty - uy * tx)));
}

}  // namespace hamilton
