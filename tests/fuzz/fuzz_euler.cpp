// Fuzz harness: euler.hpp. Invariants: for any angles and any of the 12 sequences, read
// intrinsically or extrinsically, extraction returns angles in the canonical ranges that
// reproduce the rotation; at a reported lock within 2 eps of it the third (extrinsic: first)
// angle is 0 and the middle angle is on its lock value; any finite non-zero quaternion, however far from unit,
// gives finite angles of its own rotation; a NaN or infinite one NaN angles and no lock, and
// NaN or infinite angles a quaternion with a NaN.
#include <hamilton/euler.hpp>
#include <hamilton/rotation.hpp>

#include "fuzz_support.hpp"

using hamilton_fuzz::finite;

namespace {

template <typename T>
void check_angles(hamilton::EulerSequence s, bool extrinsic, const hamilton::EulerAngles<T>& r,
                  const hamilton::Quaternion<T>& q) {
  const T pi = hamilton::detail::pi<T>();
  const T eps = std::numeric_limits<T>::epsilon();
  const bool proper = hamilton::detail::euler_axes(s).proper;
  for (int i = 0; i < 3; ++i) HAMILTON_FUZZ_CHECK(hamilton::detail::is_finite(r.angles[static_cast<std::size_t>(i)]));
  HAMILTON_FUZZ_CHECK(std::abs(r[0]) <= pi && std::abs(r[2]) <= pi);
  if (proper) {
    HAMILTON_FUZZ_CHECK(r[1] >= T(0) && r[1] <= pi);
  } else {
    HAMILTON_FUZZ_CHECK(std::abs(r[1]) <= pi / T(2));
  }
  HAMILTON_FUZZ_CHECK(r.lock_distance >= T(0));
  if (r.gimbal_lock) {
    HAMILTON_FUZZ_CHECK(r.lock_distance <= T(4) * eps);
    // Within 2 eps of the lock the split rule: the third (extrinsic: first) angle 0, the middle
    // one on its lock value; beyond, the general angles (the rotation is checked below).
    const T b = r[1];
    const bool on_lock = proper ? (b == T(0) || b == pi) : std::abs(b) == pi / T(2);
    const bool split = r[extrinsic ? 0 : 2] == T(0) && on_lock;
    HAMILTON_FUZZ_CHECK(split || r.lock_distance > T(1.9) * eps);
  }
  const hamilton::Quaternion<T> back = extrinsic ? hamilton::from_euler_extrinsic(s, r[0], r[1], r[2])
                                                 : hamilton::from_euler(s, r[0], r[1], r[2]);
  HAMILTON_FUZZ_CHECK(hamilton::angular_distance(back, q) <= T(32) * eps);
}

template <typename T>
void run(hamilton_fuzz::Input& in) {
  const auto s = static_cast<hamilton::EulerSequence>(in.index(12));
  const bool extrinsic = in.index(2) == 1;
  const T a = in.value<T>(T(7)), b = in.value<T>(T(7)), c = in.value<T>(T(7));
  if (hamilton::detail::is_finite(a) && hamilton::detail::is_finite(b) && hamilton::detail::is_finite(c) &&
      std::abs(a) < T(1e6) && std::abs(b) < T(1e6) && std::abs(c) < T(1e6)) {
    const hamilton::Quaternion<T> q =
        extrinsic ? hamilton::from_euler_extrinsic(s, a, b, c) : hamilton::from_euler(s, a, b, c);
    HAMILTON_FUZZ_CHECK(hamilton_fuzz::unit(q, T(8)));
    const hamilton::EulerAngles<T> r = extrinsic ? hamilton::to_euler_extrinsic(s, q) : hamilton::to_euler(s, q);
    check_angles(s, extrinsic, r, q);
    // Through the matrix.
    const hamilton::EulerAngles<T> rm =
        extrinsic ? hamilton::to_euler_extrinsic(s, hamilton::from_rotation_matrix(hamilton::to_rotation_matrix(q)))
                  : hamilton::to_euler(s, hamilton::to_rotation_matrix(q));
    check_angles(s, extrinsic, rm, q);
  }
  // Any finite non-zero quaternion, at any scale.
  const hamilton::Quaternion<T> p = in.quaternion<T>();
  const T scale = std::ldexp(T(1), static_cast<int>(in.index(400)) - 200);
  const hamilton::Quaternion<T> ps = p * scale;
  if (!finite(ps)) {  // docs/input_policy.md: NaN or ±∞ gives NaN angles and no lock
    const hamilton::EulerAngles<T> r = extrinsic ? hamilton::to_euler_extrinsic(s, ps) : hamilton::to_euler(s, ps);
    for (int i = 0; i < 3; ++i) HAMILTON_FUZZ_CHECK(hamilton::detail::is_nan(r.angles[static_cast<std::size_t>(i)]));
    HAMILTON_FUZZ_CHECK(!r.gimbal_lock);
  }
  if (!hamilton::detail::is_finite(a) || !hamilton::detail::is_finite(b) || !hamilton::detail::is_finite(c)) {
    const hamilton::Quaternion<T> q =
        extrinsic ? hamilton::from_euler_extrinsic(s, a, b, c) : hamilton::from_euler(s, a, b, c);
    HAMILTON_FUZZ_CHECK(hamilton_fuzz::has_nan(q));  // NaN or ±∞ angles: NaN
  }
  if (finite(ps)) {
    try {
      const hamilton::Quaternion<T> unit = ps.checked_normalized();
      const hamilton::EulerAngles<T> r = extrinsic ? hamilton::to_euler_extrinsic(s, ps) : hamilton::to_euler(s, ps);
      // Denormal coefficients carry few digits: check the rotation only for normal ones.
      T smallest = T(1);
      for (int i = 0; i < 4; ++i) {
        if (ps[i] != T(0)) smallest = std::min(smallest, std::abs(ps[i]));
      }
      if (smallest >= std::numeric_limits<T>::min() * T(1e6) || std::abs(ps.squared_norm()) > T(0)) {
        for (int i = 0; i < 3; ++i) HAMILTON_FUZZ_CHECK(hamilton::detail::is_finite(r.angles[static_cast<std::size_t>(i)]));
      }
      if (smallest >= std::numeric_limits<T>::min() * T(1e6)) check_angles(s, extrinsic, r, unit);
    } catch (const std::invalid_argument&) {
    }
  }
}

}  // namespace

void hamilton_fuzz::harness(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  double_or_float(in, run<double>, run<float>);
}
