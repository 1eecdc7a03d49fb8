// hamilton/random.hpp — uniformly distributed rotations.
//
// "Uniform" is the Haar measure of SO(3), the one invariant under composition on either side:
// a uniform unit quaternion on S³ (q and −q alike). Its rotation angle θ has the density
// (1 − cos θ)/π on [0, π] (not uniform: small rotations are rare) and its axis is uniform on
// the sphere. Normalising points of a cube or Euler angles drawn uniformly are not uniform.
//
// random_rotation: Shoemake's method ("Uniform random rotations", Graphics Gems III, 1992),
// three uniform numbers u₁, u₂, u₃ ∈ [0, 1):
//     q = (√u₁ cos 2πu₃;  √(1 − u₁) sin 2πu₂,  √(1 − u₁) cos 2πu₂,  √u₁ sin 2πu₃).
// random_rotation_near: uniform (Haar) on the ball of rotations within an angle α of q₀.
//
// The uniform numbers are formed from the generator's bits here (not by the standard
// library's distributions, whose algorithms differ between implementations), so a seed gives
// the same rotations with libstdc++, libc++ and MSVC for a generator of 32 or 64 random bits
// per call (std::mt19937, std::mt19937_64, …); other generators go through
// std::generate_canonical.
#pragma once

#include <hamilton/quaternion.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/core/scalar.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <type_traits>

namespace hamilton {

namespace detail {

/// A uniform number in [0, 1) with min(digits of T, 64) random bits (53 for double).
template <typename T, typename URBG>
T unit_interval(URBG& g) {
  using R = typename URBG::result_type;
  constexpr std::uint64_t range = static_cast<std::uint64_t>(URBG::max()) - static_cast<std::uint64_t>(URBG::min());
  constexpr int digits = std::numeric_limits<T>::digits < 64 ? std::numeric_limits<T>::digits : 64;
  if constexpr (range == 0xffffffffull || range == ~std::uint64_t(0)) {
    std::uint64_t bits = static_cast<std::uint64_t>(static_cast<R>(g() - URBG::min()));
    if constexpr (range == 0xffffffffull) bits = (bits << 32) | static_cast<std::uint64_t>(static_cast<R>(g() - URBG::min()));
    bits >>= (64 - digits);
    // bits < 2^digits: exact in T, and times 2^-digits exact.
    return T(T(bits) * power_of_two<T>(-digits));
  } else {
    return T(std::generate_canonical<double, std::numeric_limits<double>::digits>(g));
  }
}

/// θ − sin θ for θ ≥ 0 without cancellation (a series below θ = 1/2).
template <typename T>
T angle_minus_sine(const T& theta) {
  using std::sin;
  if (theta < T(1) / T(2)) {
    const T x = theta * theta;
    T term = theta * x / T(6), sum = T(0);
    for (int k = 1; k < 12; ++k) {  // Σ (−1)^(k+1) θ^(2k+1)/(2k+1)!
      sum += term;
      term = -term * x / T((2 * k + 2) * (2 * k + 3));
    }
    return sum;
  }
  return T(theta - sin(theta));
}

/// A uniform unit vector on the sphere: z uniform in [−1, 1], azimuth uniform (Archimedes).
template <typename T, typename URBG>
Eigen::Matrix<T, 3, 1> random_direction(URBG& g) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T z = T(T(2) * unit_interval<T>(g) - T(1));
  const T phi = T(T(2) * pi<T>() * unit_interval<T>(g));
  const T r = T(sqrt(std::max(T(0), T(T(1) - z * z))));
  return Eigen::Matrix<T, 3, 1>(T(r * cos(phi)), T(r * sin(phi)), z);
}

}  // namespace detail

/// A rotation drawn uniformly (Haar measure) with the bits of `g`, any C++
/// UniformRandomBitGenerator: Shoemake's method (top of this file). T is the scalar type
/// (double unless given: random_rotation<float>(g)). q and −q are equally likely.
template <typename T = double, typename URBG>
Quaternion<T> random_rotation(URBG& g) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T u1 = detail::unit_interval<T>(g);
  const T a2 = T(T(2) * detail::pi<T>() * detail::unit_interval<T>(g));
  const T a3 = T(T(2) * detail::pi<T>() * detail::unit_interval<T>(g));
  const T r1 = T(sqrt(T(T(1) - u1))), r2 = T(sqrt(u1));
  const Quaternion<T> q(T(r2 * cos(a3)), T(r1 * sin(a2)), T(r1 * cos(a2)), T(r2 * sin(a3)));
  return q / q.norm();  // (unit to rounding: the four products round independently)
}

/// A rotation drawn uniformly (Haar measure) from those within the angle max_angle of q0:
/// q0 Exp(θ n) with n uniform on the sphere and θ ∈ [0, α] of density ∝ 1 − cos θ (its
/// distribution function ∝ θ − sin θ inverted by safeguarded Newton steps). max_angle ≥ π gives
/// random_rotation's distribution about q0. Throws std::invalid_argument for a negative or NaN
/// max_angle. Precondition: q0 is unit.
template <typename T = double, typename URBG>
Quaternion<T> random_rotation_near(const Quaternion<T>& q0, const type_identity_t<T>& max_angle, URBG& g) {
  using std::cbrt;
  using std::cos;
  using std::sin;
  if (detail::is_nan(max_angle) || max_angle < T(0)) throw std::invalid_argument("hamilton::random_rotation_near: max_angle must be non-negative");
  if (!(max_angle < detail::pi<T>())) return q0 * random_rotation<T>(g);
  const T target = T(detail::unit_interval<T>(g) * detail::angle_minus_sine(max_angle));
  // θ − sin θ = target: bracketed in [0, α]; start from θ³/6 = target.
  T lo = T(0), hi = max_angle;
  T theta = std::min(max_angle, T(cbrt(T(6) * target)));
  for (int it = 0; it < 100; ++it) {
    const T f = T(detail::angle_minus_sine(theta) - target);
    if (f > T(0)) {
      hi = theta;
    } else {
      lo = theta;
    }
    const T s = sin(theta / T(2));
    const T slope = T(T(2) * s * s);  // 1 − cos θ
    T next = slope > T(0) ? T(theta - f / slope) : T((lo + hi) / T(2));
    if (!(next > lo && next < hi)) next = T((lo + hi) / T(2));
    if (next == theta || hi - lo <= T(4) * detail::epsilon<T>() * hi) {
      theta = next;
      break;
    }
    theta = next;
  }
  const Eigen::Matrix<T, 3, 1> n = detail::random_direction<T>(g);
  return q0 * from_rotation_vector(Eigen::Matrix<T, 3, 1>(theta * n));
}

}  // namespace hamilton
