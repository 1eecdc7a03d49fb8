// hamilton/quaternion.hpp — the quaternion type and its algebra.
//
// Convention (docs/conventions.md, the seed's slides "Quaternions" and
// "Quaternion Multiplication"): Hamilton's rules i² = j² = k² = ijk = −1,
// ij = k, jk = i, ki = j; q = w + x i + y j + z k with the scalar first in
// construction, in storage and in coeffs() = (w, x, y, z). The seed writes
// q = q0 + qx i + qy j + qz k, so w = q0. Not the JPL convention.
#pragma once

#include <hamilton/core/scalar.hpp>
#include <hamilton/kernels/product_sse2.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>


namespace hamilton {

template <typename T>
class Quaternion;

namespace detail {
template <typename T>
HAMILTON_ALWAYS_INLINE constexpr Quaternion<T> product_by_components(const Quaternion<T>& a, const Quaternion<T>& b);
#if HAMILTON_SSE_PRODUCT
template <typename T>
HAMILTON_ALWAYS_INLINE Quaternion<T> product_sse2(const Quaternion<T>& a, const Quaternion<T>& b);
#endif
}  // namespace detail

namespace detail {
/// float and double quaternions are aligned to their size (16 and 32 bytes), so that one
/// never straddles a cache line and vector loads of arrays of them are aligned; other
/// scalars keep their own alignment.
template <typename T>
constexpr std::size_t quaternion_alignment() {
  return (std::is_same_v<T, float> || std::is_same_v<T, double>) ? 4 * sizeof(T) : alignof(T);
}
}  // namespace detail

/// A quaternion q = w + x i + y j + z k with scalar type T, stored as (w, x, y, z).
///
/// T may be float, double, long double or any type whose math functions are
/// found by argument-dependent lookup (Boost.Multiprecision, autodiff).
/// Everything that needs no square root is constexpr.
/// A default-constructed quaternion is the identity 1 + 0i + 0j + 0k.
/// float and double quaternions are aligned to 16 and 32 bytes.
template <typename T>
class alignas(detail::quaternion_alignment<T>()) Quaternion {
 public:
  using Scalar = T;                          ///< The coefficient type.
  using Vector3 = Eigen::Matrix<T, 3, 1>;  ///< The vector part's type, and of vectors rotated.
  using Vector4 = Eigen::Matrix<T, 4, 1>;  ///< The four coefficients (w, x, y, z) as a column.

  /// The identity, 1 + 0i + 0j + 0k.
  constexpr Quaternion() : c_{T(1), T(0), T(0), T(0)} {}

  /// q = w + x i + y j + z k.
  constexpr Quaternion(const T& w, const T& x, const T& y, const T& z) : c_{w, x, y, z} {}

  /// q = (w; v) in the seed's notation: scalar part w, vector part v.
  Quaternion(const T& w, const Vector3& v) : c_{w, v(0), v(1), v(2)} {}

  /// From four coefficients in hamilton's order (w, x, y, z).
  explicit Quaternion(const Vector4& wxyz) : c_{wxyz(0), wxyz(1), wxyz(2), wxyz(3)} {}

  /// The identity quaternion (1; 0).
  static constexpr Quaternion identity() { return Quaternion(); }

  /// The pure quaternion (0; v): how the seed embeds a vector v.
  static Quaternion pure(const Vector3& v) { return Quaternion(T(0), v(0), v(1), v(2)); }

  /// The coefficients: w (scalar part), x, y, z (the i, j, k parts).
  ///@{
  constexpr const T& w() const { return c_[0]; }
  constexpr const T& x() const { return c_[1]; }
  constexpr const T& y() const { return c_[2]; }
  constexpr const T& z() const { return c_[3]; }
  constexpr T& w() { return c_[0]; }
  constexpr T& x() { return c_[1]; }
  constexpr T& y() { return c_[2]; }
  constexpr T& z() { return c_[3]; }
  ///@}

  /// The real (scalar) part w.
  ///@{
  constexpr const T& scalar() const { return c_[0]; }
  constexpr T& scalar() { return c_[0]; }
  ///@}

  /// The imaginary (vector) part (x, y, z), as a view that can be written through.
  ///@{
  Eigen::Map<const Vector3> vec() const { return Eigen::Map<const Vector3>(c_ + 1); }
  Eigen::Map<Vector3> vec() { return Eigen::Map<Vector3>(c_ + 1); }
  ///@}

  /// The four coefficients (w, x, y, z), scalar first, as a view that can be written through.
  ///@{
  Eigen::Map<const Vector4> coeffs() const { return Eigen::Map<const Vector4>(c_); }
  Eigen::Map<Vector4> coeffs() { return Eigen::Map<Vector4>(c_); }
  ///@}

  /// Pointer to the four contiguous coefficients w, x, y, z.
  ///@{
  constexpr const T* data() const { return c_; }
  constexpr T* data() { return c_; }
  ///@}

  /// Coefficient i in storage order (0 = w, 1 = x, 2 = y, 3 = z).
  ///@{
  constexpr const T& operator[](int i) const { return c_[i]; }
  constexpr T& operator[](int i) { return c_[i]; }
  ///@}

  /// True for a pure quaternion (w = 0 exactly).
  constexpr bool is_pure() const { return c_[0] == T(0); }

  /// The conjugate q* = (w; −v).
  constexpr Quaternion conjugate() const { return Quaternion(c_[0], -c_[1], -c_[2], -c_[3]); }

  /// |q|² = w² + x² + y² + z² = the scalar part of q q*.
  constexpr T squared_norm() const {
    return T(c_[0] * c_[0] + c_[1] * c_[1] + c_[2] * c_[2] + c_[3] * c_[3]);
  }

  /// |q|, the Euclidean norm of the four coefficients.
  HAMILTON_ALWAYS_INLINE T norm() const { return detail::square_root(squared_norm()); }

  /// q / |q|.
  /// Precondition: q ≠ 0 (checked by assert; without asserts a zero q gives NaN
  /// coefficients). Use checked_normalized() for data that may be zero.
  Quaternion normalized() const {
    const T n = norm();
    HAMILTON_ASSERT(n > T(0), "hamilton::Quaternion::normalized: the zero quaternion has no direction");
    return *this / n;
  }

  /// q / |q|, or std::invalid_argument if q is zero or not finite. Scales by the largest
  /// coefficient first, so a q whose |q|² underflows or overflows still normalises.
  Quaternion checked_normalized() const {
    const T m = largest_coefficient_or_throw(
        "hamilton::Quaternion::checked_normalized: cannot normalise a zero or non-finite quaternion");
    const detail::PowerOfTwoScale<T> k(m);
    const Quaternion s(k.down(c_[0]), k.down(c_[1]), k.down(c_[2]), k.down(c_[3]));
    return s / s.norm();
  }

  /// q⁻¹ = q* / |q|², so that q q⁻¹ = q⁻¹ q = 1.
  /// Precondition: q ≠ 0 (checked by assert; without asserts a zero q gives
  /// NaN or infinite coefficients). Use checked_inverse() for data that may be zero.
  /// For a unit quaternion prefer conjugate(): it is exact and cheaper.
  Quaternion inverse() const {
    const T n2 = squared_norm();
    HAMILTON_ASSERT(n2 > T(0), "hamilton::Quaternion::inverse: the zero quaternion has no inverse");
    return conjugate() / n2;
  }

  /// q⁻¹, or std::invalid_argument if q is zero or not finite, or if 1/|q| overflows
  /// (|q| below about 1/max()). Scales by the largest coefficient m first,
  /// q⁻¹ = ((q/m)* / |q/m|²) / m, so that a q whose |q|² under- or overflows (denormal or
  /// beyond √max()) is inverted to rounding; for |q| above 1/min() the result is itself
  /// denormal and keeps fewer digits.
  Quaternion checked_inverse() const {
    const T m = largest_coefficient_or_throw(
        "hamilton::Quaternion::checked_inverse: the zero (or non-finite) quaternion has no inverse");
    const detail::PowerOfTwoScale<T> k(m);
    const Quaternion s(k.down(c_[0]), k.down(c_[1]), k.down(c_[2]), k.down(c_[3]));
    const Quaternion si = s.conjugate() / s.squared_norm();
    const Quaternion r(k.down(si.c_[0]), k.down(si.c_[1]), k.down(si.c_[2]), k.down(si.c_[3]));
    for (int i = 0; i < 4; ++i) {
      if (!detail::is_finite(r.c_[i])) {
        throw std::invalid_argument(
            "hamilton::Quaternion::checked_inverse: 1/|q| overflows (the quaternion is too close to zero)");
      }
    }
    return r;
  }

  /// The same quaternion in another scalar type.
  template <typename U>
  HAMILTON_ALWAYS_INLINE Quaternion<U> cast() const {
    return Quaternion<U>(static_cast<U>(c_[0]), static_cast<U>(c_[1]), static_cast<U>(c_[2]),
                         static_cast<U>(c_[3]));
  }

  // Component by component, written out rather than as loops over four: GCC's -O2 does not
  // unroll such loops, and a loop over elements that contains them does not vectorise.
  /// Coefficient-wise sum, in place.
  HAMILTON_ALWAYS_INLINE constexpr Quaternion& operator+=(const Quaternion& b) {
    c_[0] += b.c_[0];
    c_[1] += b.c_[1];
    c_[2] += b.c_[2];
    c_[3] += b.c_[3];
    return *this;
  }
  /// Coefficient-wise difference, in place.
  HAMILTON_ALWAYS_INLINE constexpr Quaternion& operator-=(const Quaternion& b) {
    c_[0] -= b.c_[0];
    c_[1] -= b.c_[1];
    c_[2] -= b.c_[2];
    c_[3] -= b.c_[3];
    return *this;
  }
  /// *this = *this * b, the Hamilton product with b on the right.
  HAMILTON_ALWAYS_INLINE constexpr Quaternion& operator*=(const Quaternion& b) { return *this = *this * b; }
  /// Every coefficient times s, in place.
  HAMILTON_ALWAYS_INLINE constexpr Quaternion& operator*=(const T& s) {
    c_[0] *= s;
    c_[1] *= s;
    c_[2] *= s;
    c_[3] *= s;
    return *this;
  }
  /// Every coefficient divided by s, in place (no check of s: s = 0 gives ±∞ or NaN).
  HAMILTON_ALWAYS_INLINE constexpr Quaternion& operator/=(const T& s) {
    c_[0] /= s;
    c_[1] /= s;
    c_[2] /= s;
    c_[3] /= s;
    return *this;
  }

  /// The Hamilton product a b = (a0 b0 − a·b; a0 b + b0 a + a × b), the seed's
  /// "Quaternion Multiplication" slide. Not commutative. In baseline x86-64 builds (SSE2,
  /// no AVX) computed in SSE registers, its products summed in pairs (detail::product_sse2);
  /// elsewhere, and in constant expressions, as written in detail::product_by_components.
  HAMILTON_ALWAYS_INLINE friend constexpr Quaternion operator*(const Quaternion& a, const Quaternion& b) {
#if HAMILTON_SSE_PRODUCT
    if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
      if (!__builtin_is_constant_evaluated()) return detail::product_sse2(a, b);
    }
#endif
    return detail::product_by_components(a, b);
  }
  /// Coefficient-wise sum a + b.
  HAMILTON_ALWAYS_INLINE friend constexpr Quaternion operator+(const Quaternion& a, const Quaternion& b) { Quaternion r = a; return r += b; }
  /// Coefficient-wise difference a − b.
  HAMILTON_ALWAYS_INLINE friend constexpr Quaternion operator-(const Quaternion& a, const Quaternion& b) { Quaternion r = a; return r -= b; }
  /// −a: every coefficient negated (the same rotation as a, for unit a).
  HAMILTON_ALWAYS_INLINE friend constexpr Quaternion operator-(const Quaternion& a) {
    return Quaternion(-a.c_[0], -a.c_[1], -a.c_[2], -a.c_[3]);
  }
  // Operands by const reference: a 32-byte-aligned double quaternion passed by value makes
  // GCC print an ABI note in every translation unit that uses these operators.
  /// Every coefficient times the real s (which commutes with every quaternion).
  ///@{
  HAMILTON_ALWAYS_INLINE friend constexpr Quaternion operator*(const Quaternion& a, const T& s) { Quaternion r = a; return r *= s; }
  HAMILTON_ALWAYS_INLINE friend constexpr Quaternion operator*(const T& s, const Quaternion& a) { Quaternion r = a; return r *= s; }
  ///@}
  /// Every coefficient divided by the real s.
  HAMILTON_ALWAYS_INLINE friend constexpr Quaternion operator/(const Quaternion& a, const T& s) { Quaternion r = a; return r /= s; }

  /// Exact, coefficient-wise equality. q and −q compare unequal here although
  /// they are the same rotation: use is_same_rotation() to compare orientations.
  friend constexpr bool operator==(const Quaternion& a, const Quaternion& b) {
    return a.c_[0] == b.c_[0] && a.c_[1] == b.c_[1] && a.c_[2] == b.c_[2] && a.c_[3] == b.c_[3];
  }
  /// !(a == b).
  friend constexpr bool operator!=(const Quaternion& a, const Quaternion& b) { return !(a == b); }

  /// Prints (w; x, y, z), the seed's (q0; q) notation.
  friend std::ostream& operator<<(std::ostream& os, const Quaternion& q) {
    return os << '(' << q.c_[0] << "; " << q.c_[1] << ", " << q.c_[2] << ", " << q.c_[3] << ')';
  }

 private:
  /// max |coefficient|, or std::invalid_argument(message) when it is 0 or a coefficient is not finite.
  T largest_coefficient_or_throw(const char* message) const {
    T m = T(0);
    bool finite = true;
    for (int i = 0; i < 4; ++i) {
      const T a = detail::abs_value(c_[i]);
      finite = finite && detail::is_finite(a);
      if (a > m) m = a;
    }
    if (!finite || !(m > T(0))) throw std::invalid_argument(message);
    return m;
  }

  T c_[4];
};

using Quaternionf = Quaternion<float>;         ///< Single precision.
using Quaterniond = Quaternion<double>;        ///< Double precision.
using Quaternionld = Quaternion<long double>;  ///< Extended precision (x87's 64-bit significand on x86-64).

namespace detail {
/// 2^e as a constant expression (|e| within T's exponent range).
template <typename T>
constexpr T power_of_two(int e) {
  T r = T(1);
  for (; e > 0; --e) r *= T(2);
  for (; e < 0; ++e) r /= T(2);
  return r;
}

/// The Hamilton product a b written out component by component: operator*'s formula, and
/// the form that hamilton's own batch and trajectory loops use, since compilers vectorise it
/// across elements (they do not widen a product already in SSE registers).
template <typename T>
HAMILTON_ALWAYS_INLINE constexpr Quaternion<T> product_by_components(const Quaternion<T>& a, const Quaternion<T>& b) {
  return Quaternion<T>(T(a.w() * b.w() - a.x() * b.x() - a.y() * b.y() - a.z() * b.z()),
                       T(a.w() * b.x() + a.x() * b.w() + a.y() * b.z() - a.z() * b.y()),
                       T(a.w() * b.y() - a.x() * b.z() + a.y() * b.w() + a.z() * b.x()),
                       T(a.w() * b.z() + a.x() * b.y() - a.y() * b.x() + a.z() * b.w()));
}


#if HAMILTON_SSE_PRODUCT
/// operator* in SSE2 registers (kernels/product_sse2.hpp): the same products as
/// product_by_components, rounded in a different order (within 2 ulp of each other).
template <typename T>
HAMILTON_ALWAYS_INLINE Quaternion<T> product_sse2(const Quaternion<T>& a, const Quaternion<T>& b) {
  Quaternion<T> r;
  product_sse2(a.data(), b.data(), r.data());
  return r;
}
#endif

/// q times a power of two (exact) that brings its largest coefficient into
/// [2^(min_exponent/8), 2^(max_exponent/8)] (double: 2^±127), so that products of up to four
/// coefficients neither overflow nor underflow: for the functions whose result does not
/// depend on |q| (to_euler, to_axis_angle, to_rotation_vector). q itself when it is already
/// there, when it is zero or not finite, and for scalars other than float, double and long
/// double.
/// Whether scaled_into_safe_range would change q: its largest coefficient outside
/// [2^(min_exponent/8), 2^(max_exponent/8)] (non-zero; infinite included). Plain comparisons with
/// constants, for the fast path of the functions that call it. False for other scalars.
template <typename T>
HAMILTON_ALWAYS_INLINE bool needs_scaling(const Quaternion<T>& q) {
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double> || std::is_same_v<T, long double>) {
    constexpr T hi = power_of_two<T>(std::numeric_limits<T>::max_exponent / 8);
    constexpr T lo = power_of_two<T>(std::numeric_limits<T>::min_exponent / 8);
    const T a = std::abs(q.w()), b = std::abs(q.x()), c = std::abs(q.y()), d = std::abs(q.z());
    const T m = std::max(std::max(a, b), std::max(c, d));
    return m > hi || (m < lo && m > T(0));  // ∞ too: scaled_into_safe_range makes it NaN
  } else {
    return false;
  }
}

template <typename T>
Quaternion<T> scaled_into_safe_range(const Quaternion<T>& q) {
  if constexpr (std::is_floating_point_v<T>) {
    T m = T(0);
    for (int i = 0; i < 4; ++i) m = std::max(m, std::abs(q[i]));
    const T hi = std::ldexp(T(1), std::numeric_limits<T>::max_exponent / 8);
    const T lo = std::ldexp(T(1), std::numeric_limits<T>::min_exponent / 8);
    if (!is_finite(m)) {  // (m is never NaN: std::max keeps m against a NaN)
      // An infinite coefficient: q has no direction, and the scale-invariant functions that
      // call this (to_euler, to_axis_angle, to_rotation_vector) answer NaN.
      const T nan = std::numeric_limits<T>::quiet_NaN();
      return Quaternion<T>(nan, nan, nan, nan);
    }
    if (m > hi || (m < lo && m > T(0))) {
      const PowerOfTwoScale<T> k(m);
      return Quaternion<T>(k.down(q[0]), k.down(q[1]), k.down(q[2]), k.down(q[3]));
    }
  }
  return q;
}

}  // namespace detail

/// The 4-D dot product a·b = a0 b0 + ax bx + ay by + az bz (the seed's "." operator).
/// For unit quaternions a·b = cos(φ/2), φ the angle of the rotation a* b.
template <typename T>
constexpr T dot(const Quaternion<T>& a, const Quaternion<T>& b) {
  return T(a.w() * b.w() + a.x() * b.x() + a.y() * b.y() + a.z() * b.z());
}

namespace detail {

/// q1·q2 for the arc: its sign is the one decision of the arc (q2 is negated when it is
/// negative), made alike on every path (docs/conventions.md): slerp, its batch forms and the
/// trajectories' hemisphere choice between consecutive attitudes, and its magnitude is cos θ.
/// Ends a half turn apart (q1·q2 = 0 exactly, both arcs equally short) leave a rounding
/// residue whose sign decides, so the sum is formed here in one order and without
/// contracting its multiplies and adds into FMA, whatever the path's target: Clang's
/// dispatched clones contract by default where the baseline code cannot (`#pragma clang fp
/// contract(off)`); GCC compiles the clones without contraction (core/dispatch.hpp). Under
/// -ffast-math the order is the compiler's.
template <typename T>
HAMILTON_ALWAYS_INLINE T arc_dot(const Quaternion<T>& q1, const Quaternion<T>& q2) {
  T d;
  {
#if defined(__clang__)
#pragma clang fp contract(off)
#endif
    // (Left to right, as product_by_components sums the scalar part of q1* q2: the same bits
    // as that where nothing contracts.)
    d = T(T(T(q1.w() * q2.w() + q1.x() * q2.x()) + q1.y() * q2.y()) + q1.z() * q2.z());
  }
  return d;
}

}  // namespace detail

/// The angle in [0, π] of the rotation that takes unit quaternion a to unit quaternion b,
/// i.e. of a* b, with q and −q treated as the same rotation.
/// Computed as 4·atan2(|a − b'|, |a + b'|) with b' = ±b on a's hemisphere, which stays
/// accurate near 0 and near π where acos(|a·b|) loses half the digits.
/// Precondition: a and b are unit (assert, |‖q‖² − 1| ≤ √eps; the formula assumes it:
/// angular_distance(2q, q) would be 1.9 rad).
template <typename T>
T angular_distance(const Quaternion<T>& a, const Quaternion<T>& b) {
  HAMILTON_ASSERT(detail::is_unit_squared_norm(a.squared_norm()) && detail::is_unit_squared_norm(b.squared_norm()),
                  "hamilton::angular_distance: a and b must be unit quaternions");
  const Quaternion<T> bb = dot(a, b) < T(0) ? -b : b;
  const T d = (a - bb).norm();
  const T s = (a + bb).norm();
  return T(T(4) * detail::arc_tangent2(d, s));
}

/// True when unit quaternions a and b are the same rotation to within `tolerance`
/// radians of rotation angle; q and −q count as equal. Precondition as angular_distance.
template <typename T>
bool is_same_rotation(const Quaternion<T>& a, const Quaternion<T>& b,
                      const type_identity_t<T>& tolerance) {
  return angular_distance(a, b) <= tolerance;
}

/// True when a and b agree coefficient-wise to within `tolerance` in the ∞-norm
/// (no sign freedom: this compares quaternions, not rotations). False when a coefficient
/// or the tolerance is NaN.
template <typename T>
bool is_approx(const Quaternion<T>& a, const Quaternion<T>& b, const type_identity_t<T>& tolerance) {
  if (detail::is_nan(tolerance)) return false;  // NaN from the bits: -ffast-math too
  for (int i = 0; i < 4; ++i) {
    const T d = detail::abs_value(T(a[i] - b[i]));
    if (detail::is_nan(d) || !(d <= tolerance)) return false;
  }
  return true;
}

}  // namespace hamilton
