// Test support for Euler angles: sequences by their letters, elementary rotations in
// long double, and rotations at and near gimbal lock.
#pragma once

#include <hamilton/euler.hpp>

#include "support/reference.hpp"

#include <array>
#include <random>
#include <vector>

namespace hamilton_test {

inline const std::array<hamilton::EulerSequence, 12>& all_sequences() {
  using S = hamilton::EulerSequence;
  static const std::array<S, 12> all = {S::XYZ, S::XZY, S::YXZ, S::YZX, S::ZXY, S::ZYX,
                                        S::XYX, S::XZX, S::YXY, S::YZY, S::ZXZ, S::ZYZ};
  return all;
}

inline const char* name(hamilton::EulerSequence s) {
  static const char* names[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX",
                                "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"};
  return names[static_cast<int>(s)];
}

/// Axis letters of a sequence, as 0 = x, 1 = y, 2 = z.
inline std::array<int, 3> letters(hamilton::EulerSequence s) {
  const char* n = name(s);
  return {n[0] - 'X', n[1] - 'X', n[2] - 'X'};
}

inline bool proper(hamilton::EulerSequence s) { return letters(s)[0] == letters(s)[2]; }

/// R_axis(angle) in long double, the textbook elementary matrix.
inline Mat3L elementary(int axis, LD a) {
  const LD c = std::cos(a), s = std::sin(a);
  Mat3L m = Mat3L::Identity();
  const int p = (axis + 1) % 3, q = (axis + 2) % 3;
  m(p, p) = c;
  m(p, q) = -s;
  m(q, p) = s;
  m(q, q) = c;
  return m;
}

/// R_x(a), R_y(a), R_z(a): the elementary matrices by name (roll, pitch, heading).
inline Mat3L rx(LD a) { return elementary(0, a); }
inline Mat3L ry(LD a) { return elementary(1, a); }
inline Mat3L rz(LD a) { return elementary(2, a); }

/// R_i(a) R_j(b) R_k(c) in long double.
inline Mat3L product_of_elementary(hamilton::EulerSequence s, LD a, LD b, LD c) {
  const auto l = letters(s);
  return elementary(l[0], a) * elementary(l[1], b) * elementary(l[2], c);
}

/// The lock values of the middle angle: ±π/2 (Tait–Bryan), 0 and π (proper).
inline double lock_value(hamilton::EulerSequence s, bool upper) {
  const double pi = 3.141592653589793238462643383279502884;
  if (proper(s)) return upper ? pi : 0.0;
  return upper ? pi / 2 : -pi / 2;
}

/// Rotations of sequence s with the middle angle at a lock value ± 10^-k, k = 1 … 17,
/// and exactly at it; first and third angles uniform in [−π, π]. `per_k` of each.
inline std::vector<hamilton::Quaterniond> near_lock_rotations(hamilton::EulerSequence s, int per_k,
                                                              std::uint64_t seed) {
  const double pi = 3.141592653589793238462643383279502884;
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> U(-pi, pi), coin(0, 1);
  std::vector<hamilton::Quaterniond> out;
  for (int k = 1; k <= 18; ++k) {
    const double delta = k == 18 ? 0.0 : std::pow(10.0, -k);
    for (int n = 0; n < per_k; ++n) {
      const double b = lock_value(s, coin(g) < 0.5) + (coin(g) < 0.5 ? delta : -delta);
      out.push_back(hamilton::from_euler(s, U(g), b, U(g)));
    }
  }
  return out;
}

}  // namespace hamilton_test
