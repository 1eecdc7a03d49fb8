// Test support: random and adversarial inputs, and reference computations in
// higher precision by formulas independent of the ones under test.
//
// The reference precision is long double (64-bit significand on x86-64, 11 bits
// more than double) for double and float inputs: its own rounding is below
// 1/1000 ulp of double, so errors measured against it are the code's.
#pragma once

#include <hamilton/quaternion.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace hamilton_test {

using LD = long double;
using Vec3L = Eigen::Matrix<LD, 3, 1>;
using Mat3L = Eigen::Matrix<LD, 3, 3>;
using QuatL = hamilton::Quaternion<LD>;

inline LD pi_ld() { return 3.141592653589793238462643383279502884197L; }

/// A rotation given by a unit axis and an angle, both in long double.
struct RotationCase {
  Vec3L axis;
  LD angle;
};

/// A uniformly distributed (Haar) random unit quaternion in long double: a normalised
/// 4-vector of independent standard normals.
inline QuatL haar_quaternion(std::mt19937_64& g) {
  std::normal_distribution<LD> n(0, 1);
  QuatL q(n(g), n(g), n(g), n(g));
  return q / q.norm();
}

inline Vec3L random_unit_vector(std::mt19937_64& g) {
  std::normal_distribution<LD> n(0, 1);
  Vec3L v(n(g), n(g), n(g));
  return v / v.norm();
}

/// q = cos(θ/2) + sin(θ/2) u in long double, straight from the definition.
inline QuatL quaternion_of(const RotationCase& c) {
  const LD s = std::sin(c.angle / 2), w = std::cos(c.angle / 2);
  return QuatL(w, s * c.axis(0), s * c.axis(1), s * c.axis(2));
}

/// Axis and angle of a non-zero long-double quaternion (angle in [0, 2π)).
inline RotationCase case_of(const QuatL& q) {
  const Vec3L v(q.x(), q.y(), q.z());
  const LD s = v.norm();
  RotationCase c;
  c.angle = 2 * std::atan2(s, q.w());
  c.axis = s > 0 ? Vec3L(v / s) : Vec3L(1, 0, 0);
  return c;
}

/// Rodrigues' formula R = I + sin θ K + (1 − cos θ) K², K = [u]×: the rotation matrix
/// by a route that shares nothing with the quaternion formulas under test.
inline Mat3L rodrigues(const RotationCase& c) {
  Mat3L K;
  K << 0, -c.axis(2), c.axis(1), c.axis(2), 0, -c.axis(0), -c.axis(1), c.axis(0), 0;
  return Mat3L::Identity() + std::sin(c.angle) * K + (1 - std::cos(c.angle)) * (K * K);
}

/// The exact rotation matrix of q/|q| for any non-zero q given in T, in long double.
template <typename T>
Mat3L reference_matrix(const hamilton::Quaternion<T>& q) {
  return rodrigues(case_of(q.template cast<LD>()));
}

/// Haar-random rotations plus adversarial ones: angles 10^-k and π − 10^-k for
/// k = 1 … 17, axes random and within 10^-m of a coordinate axis, exact half turns
/// about x, y, z and about the diagonals, the identity. `n_random` random ones and
/// about as many adversarial ones.
inline std::vector<RotationCase> rotation_cases(std::size_t n_random, std::uint64_t seed = 12345) {
  std::mt19937_64 g(seed);
  std::vector<RotationCase> out;
  out.reserve(2 * n_random + 64);
  for (std::size_t i = 0; i < n_random; ++i) out.push_back(case_of(haar_quaternion(g)));

  std::vector<LD> angles;
  for (int k = 1; k <= 17; ++k) {
    const LD d = std::pow(10.0L, -static_cast<LD>(k));
    angles.push_back(d);
    angles.push_back(pi_ld() - d);
    angles.push_back(pi_ld() / 2 + d);
  }
  angles.push_back(0);
  angles.push_back(pi_ld());
  angles.push_back(pi_ld() / 2);
  const std::size_t per_angle = std::max<std::size_t>(1, n_random / angles.size());
  std::uniform_int_distribution<int> pick_axis(0, 2);
  std::uniform_int_distribution<int> pick_exp(1, 16);
  std::uniform_real_distribution<LD> sign(-1, 1);
  for (const LD a : angles) {
    for (std::size_t i = 0; i < per_angle; ++i) {
      Vec3L u;
      if (i % 2 == 0) {
        u = random_unit_vector(g);
      } else {
        // Within 10^-m of a coordinate axis, either direction.
        u = random_unit_vector(g) * std::pow(10.0L, -static_cast<LD>(pick_exp(g)));
        u(pick_axis(g)) += sign(g) < 0 ? -1 : 1;
        u /= u.norm();
      }
      out.push_back({u, a});
    }
  }
  const LD r = 1 / std::sqrt(2.0L), t = 1 / std::sqrt(3.0L);
  const Vec3L exact_axes[] = {Vec3L(1, 0, 0), Vec3L(0, 1, 0), Vec3L(0, 0, 1), Vec3L(-1, 0, 0),
                              Vec3L(r, r, 0), Vec3L(0, r, -r), Vec3L(r, 0, r), Vec3L(t, t, t)};
  for (const Vec3L& u : exact_axes) {
    out.push_back({u, pi_ld()});
    out.push_back({u, pi_ld() / 2});
    out.push_back({u, 0});
  }
  return out;
}

/// A quaternion rounded from long double to T.
template <typename T>
hamilton::Quaternion<T> to(const QuatL& q) {
  return q.template cast<T>();
}

/// max |a − b| over the entries, in long double.
template <typename A, typename B>
LD max_abs_diff(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return (a.template cast<LD>() - b.template cast<LD>()).cwiseAbs().maxCoeff();
}

/// ‖q − ref‖∞ for the better of ±q: the distance of two representations of one rotation.
template <typename T>
LD quaternion_error(const hamilton::Quaternion<T>& q, const QuatL& ref) {
  LD plus = 0, minus = 0;
  for (int i = 0; i < 4; ++i) {
    plus = std::max(plus, std::abs(static_cast<LD>(q[i]) - ref[i]));
    minus = std::max(minus, std::abs(static_cast<LD>(q[i]) + ref[i]));
  }
  return std::min(plus, minus);
}

/// |‖q‖ − 1| in long double.
template <typename T>
LD norm_error(const hamilton::Quaternion<T>& q) {
  return std::abs(q.template cast<LD>().norm() - 1);
}

/// An error expressed in units of T's machine epsilon.
template <typename T>
double in_eps(LD err) {
  return static_cast<double>(err / static_cast<LD>(std::numeric_limits<T>::epsilon()));
}

}  // namespace hamilton_test
