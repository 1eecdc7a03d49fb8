// Tests of hamilton/euler.hpp: all twelve sequences, canonical ranges, gimbal lock,
// against long-double references by independent formulas and against Eigen.
#include <hamilton/euler.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/rotation_matrix.hpp>

#include "support/build_flags.hpp"
#include "support/euler_reference.hpp"
#include "support/tolerance.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <limits>
#include <random>

using hamilton::EulerSequence;
using hamilton::Quaterniond;
using namespace hamilton_test;

namespace {
constexpr double eps = std::numeric_limits<double>::epsilon();
const double pi = 3.141592653589793238462643383279502884;
const auto& all = all_sequences();

void check_ranges(EulerSequence s, const hamilton::EulerAngles<double>& r) {
  REQUIRE(std::abs(r[0]) <= pi);
  REQUIRE(std::abs(r[2]) <= pi);
  if (proper(s)) {
    REQUIRE(r[1] >= 0);
    REQUIRE(r[1] <= pi);
  } else {
    REQUIRE(std::abs(r[1]) <= pi / 2);
  }
}
}  // namespace

TEST_CASE("from_euler equals the product of elementary rotations, all 12 sequences", "[euler]") {
  std::mt19937_64 g(61);
  std::uniform_real_distribution<double> U(-pi, pi);
  for (const EulerSequence s : all) {
    INFO(name(s));
    for (int n = 0; n < 2000; ++n) {
      const double a = U(g), b = U(g), c = U(g);
      const Mat3L ref = product_of_elementary(s, a, b, c);
      REQUIRE(max_abs_diff(hamilton::to_rotation_matrix(hamilton::from_euler(s, a, b, c)), ref) <= 8 * eps);
      REQUIRE(max_abs_diff(hamilton::euler_to_rotation_matrix(s, a, b, c), ref) <= 8 * eps);
    }
  }
}

TEST_CASE("to_euler round trips in all 12 sequences, angles in the canonical ranges, R(angles) within 4 eps of R",
          "[euler]") {
  std::mt19937_64 g(62);
  double worst_matrix = 0;  // docs/accuracy.md: "Euler angles → R, … random rotations", bound 4
  for (const EulerSequence s : all) {
    INFO(name(s));
    for (int n = 0; n < 20000; ++n) {
      const Quaterniond q = to<double>(haar_quaternion(g));
      const hamilton::EulerAngles<double> r = hamilton::to_euler(s, q);
      check_ranges(s, r);
      worst_matrix = std::max(
          worst_matrix, in_eps<double>(max_abs_diff(product_of_elementary(s, r[0], r[1], r[2]), reference_matrix(q))));
      REQUIRE(hamilton::is_same_rotation(hamilton::from_euler(s, r[0], r[1], r[2]), q, 16 * eps));
      // Angles in range come back as they went in.
      const double a = r[0], b = r[1], c = r[2];
      const hamilton::EulerAngles<double> back = hamilton::to_euler(s, hamilton::from_euler(s, a, b, c));
      if (r.lock_distance > 1e-6) {
        REQUIRE(std::abs(back[0] - a) <= 1e-9);
        REQUIRE(std::abs(back[1] - b) <= 1e-12);
        REQUIRE(std::abs(back[2] - c) <= 1e-9);
      }
    }
  }
  INFO("worst |R(angles) - R| over random rotations: " << worst_matrix << " eps");
  CHECK(worst_matrix <= 4);
}

TEST_CASE("near and at gimbal lock the angles reproduce the rotation: 4 eps, or lock_distance + 3 eps at lock",
          "[euler]") {
  // Where a lock is reported the split rule drops the vanishing pair of components, which
  // moves R by up to the lock distance (≤ 4 eps); elsewhere the angles are the rotation's.
  double worst = 0, worst_matrix_input = 0, worst_locked_excess = 0, worst_locked = 0;
  int locks = 0, splits = 0;
  const auto record = [&](EulerSequence s, const Quaterniond& q, const hamilton::EulerAngles<double>& r,
                          double& worst_unlocked) {
    for (std::size_t i = 0; i < 3; ++i) REQUIRE(std::isfinite(r[i]));
    check_ranges(s, r);
    // |R(angles) − R(q)|, both in long double: R(angles) from the elementary rotations.
    const double err = in_eps<double>(max_abs_diff(product_of_elementary(s, r[0], r[1], r[2]), reference_matrix(q)));
    if (r.gimbal_lock) {
      ++locks;
      REQUIRE(r.lock_distance <= 4 * eps);
      // Within 2 eps of the lock the split rule (middle angle on the lock value, third 0);
      // beyond, the general angles, which keep the rotation.
      const bool split = r[2] == 0 && r[1] == lock_value(s, proper(s) ? r[1] > 1 : r[1] > 0);
      REQUIRE((split || r.lock_distance > 1.9 * eps));  // (the rule's test is on the radius)
      if (split) ++splits;
      worst_locked = std::max(worst_locked, err);
      worst_locked_excess = std::max(worst_locked_excess, err - (split ? r.lock_distance / eps : 0.0));
    } else {
      worst_unlocked = std::max(worst_unlocked, err);
    }
  };
  for (const EulerSequence s : all) {
    for (const Quaterniond& q : near_lock_rotations(s, 400, 63)) {
      record(s, q, hamilton::to_euler(s, q), worst);
      // From a matrix: includes the matrix → quaternion step.
      const Eigen::Matrix3d R = reference_matrix(q).cast<double>();
      record(s, q, hamilton::to_euler(s, R), worst_matrix_input);
    }
  }
  INFO("worst |R(angles) - R| near lock, no lock reported: " << worst << " eps (quaternion input), "
                                                             << worst_matrix_input << " eps (matrix input); at lock: "
                                                             << worst_locked << " eps, " << worst_locked_excess
                                                             << " eps above lock_distance; locks reported: " << locks);
  CHECK(worst <= 4);
  CHECK(worst_matrix_input <= 4);
  CHECK(worst_locked_excess <= 3);
  CHECK(locks > splits);
  CHECK(splits > 0);
}

TEST_CASE("q -> Euler -> q near gimbal lock: within 2.5 eps, lock reported or not, against long double",
          "[euler]") {
  // The middle angle 10^-1 … 10^-17 rad from lock and exactly at it, first and third angles
  // random (101 520 rotations): from_euler of to_euler's angles, evaluated in long double,
  // against q: the angle of the rotation between them. The split rule, applied only within 2 eps of the lock, moves the rotation by at most
  // 1 eps there; snapping over the whole 4-eps band measured 4.28 eps.
  // The angle of the rotation between the two, in long double.
  const auto rotation_angle_between = [](const QuatL& x, const Quaterniond& y) {
    const QuatL d = x.conjugate() * y.cast<LD>();
    return 2 * std::atan2(std::sqrt(d.x() * d.x() + d.y() * d.y() + d.z() * d.z()), std::abs(d.w()));
  };
  double worst = 0, worst_eigen = 0, worst_flagged = 0, worst_unflagged = 0;
  std::size_t n = 0;
  for (const EulerSequence s : all) {
    for (const Quaterniond& q : near_lock_rotations(s, 470, 65)) {
      const hamilton::EulerAngles<double> r = hamilton::to_euler(s, q);
      const QuatL back = hamilton::from_euler(s, LD(r[0]), LD(r[1]), LD(r[2]));
      const double err = in_eps<double>(rotation_angle_between(back, q));
      worst = std::max(worst, err);
      (r.gimbal_lock ? worst_flagged : worst_unflagged) = std::max(r.gimbal_lock ? worst_flagged : worst_unflagged, err);
      const Eigen::Vector3d a = hamilton::to_rotation_matrix(q).eulerAngles(letters(s)[0], letters(s)[1], letters(s)[2]);
      worst_eigen = std::max(worst_eigen, in_eps<double>(rotation_angle_between(hamilton::from_euler(s, LD(a(0)), LD(a(1)), LD(a(2))), q)));
      ++n;
    }
  }
  INFO("Eigen's eulerAngles: " << worst_eigen << " eps; hamilton where the lock is reported " << worst_flagged
                                 << " eps, elsewhere " << worst_unflagged << " eps");
  INFO("worst round trip " << worst << " eps over " << n << " rotations");
  // Where the lock is reported 2.06 eps measured (Clang 2.08); elsewhere 2.29 (GCC), 2.28
  // (Clang), up to 2.43 with -march=native (measured on 86 400 of these): the angles'
  // (sine, cosine) pairs formed with their roundings carried within 0.25 rad of the lock
  // (detail::euler_sum_difference; as written, 2.55 and 2.60). Eigen: 2.03 (Clang 1.95).
  // Correctly rounded angles alone leave 2.04–2.12.
  // Under -ffast-math the carried roundings fold to 0, and the rest is reassociated: GCC
  // 3.15, Clang 2.77, as before they were carried (docs/input_policy.md).
  const double bound = hamilton_test::fast_math ? 3.25 : 2.5;
  CHECK(worst_flagged <= bound);
  CHECK(worst_unflagged <= bound);
  CHECK(n > 100000);
}

TEST_CASE("away from lock the middle angle is within 2 eps", "[euler]") {
  std::mt19937_64 g(64);
  double worst = 0;
  for (const EulerSequence s : all) {
    const auto l = letters(s);
    // ε of (i, j, k): +1 for cyclic letters.
    const int k = 3 - l[0] - l[1];
    const LD parity = ((l[1] - l[0] + 3) % 3 == 1) ? 1 : -1;
    for (int n = 0; n < 20000; ++n) {
      const Quaterniond q = to<double>(haar_quaternion(g));
      const hamilton::EulerAngles<double> r = hamilton::to_euler(s, q);
      if (r.lock_distance < 0.1) continue;
      // Independent reference from the long-double matrix: sin b = ε R(i, k), or cos b = R(i, i).
      const Mat3L R = reference_matrix(q);
      const LD ref = proper(s) ? std::acos(R(l[0], l[0])) : std::asin(parity * R(l[0], k));
      worst = std::max(worst, in_eps<double>(std::abs(r[1] - ref)));
    }
  }
  INFO("worst middle-angle error: " << worst << " eps");
  CHECK(worst <= 2);
}

TEST_CASE("the seed's example: (90, 90, 90) and (180, 90, 0) omega-phi-kappa are one rotation", "[euler]") {
  using hamilton::deg_to_rad;
  const Quaterniond a = hamilton::from_omega_phi_kappa(deg_to_rad(90.0), deg_to_rad(90.0), deg_to_rad(90.0));
  const Quaterniond b = hamilton::from_omega_phi_kappa(deg_to_rad(180.0), deg_to_rad(90.0), deg_to_rad(0.0));
  CHECK(hamilton::is_same_rotation(a, b, 4 * eps));
  CHECK(hamilton::from_euler(EulerSequence::omega_phi_kappa, 0.1, 0.2, 0.3) ==
        hamilton::from_euler(EulerSequence::XYZ, 0.1, 0.2, 0.3));
  const hamilton::EulerAngles<double> r = hamilton::to_omega_phi_kappa(a);
  CHECK(r.gimbal_lock);
  CHECK_THAT(r[1], within_abs(pi / 2, 2 * eps));
  CHECK(r[2] == 0);             // the split rule: κ = 0
  CHECK_THAT(r[0], within_abs(pi, 4 * eps));  // ω carries ω + κ = 180°
  CHECK(hamilton::is_same_rotation(hamilton::from_omega_phi_kappa(r[0], r[1], r[2]), a, 4 * eps));
  // At φ = 90°, changing ω and κ by opposite amounts changes nothing.
  const Quaterniond c = hamilton::from_omega_phi_kappa(deg_to_rad(90.0) + 0.3, deg_to_rad(90.0), deg_to_rad(90.0) - 0.3);
  CHECK(hamilton::is_same_rotation(a, c, 8 * eps));
  // Away from lock, no lock is reported.
  CHECK_FALSE(hamilton::to_omega_phi_kappa(hamilton::from_omega_phi_kappa(0.1, 0.2, 0.3)).gimbal_lock);
  CHECK_THAT(hamilton::to_omega_phi_kappa(hamilton::from_omega_phi_kappa(0.1, 0.2, 0.3)).lock_distance, within_abs(pi / 2 - 0.2, 1e-15));
}

TEST_CASE("extrinsic reading: XYZ extrinsic = R_Z(c) R_Y(b) R_X(a)", "[euler]") {
  std::mt19937_64 g(65);
  std::uniform_real_distribution<double> U(-1.5, 1.5);
  for (const EulerSequence s : all) {
    const auto l = letters(s);
    for (int n = 0; n < 1000; ++n) {
      const double a = U(g), b = U(g) + (proper(s) ? 1.6 : 0.0), c = U(g);
      const Quaterniond q = hamilton::from_euler_extrinsic(s, a, b, c);
      const Mat3L ref = elementary(l[2], c) * elementary(l[1], b) * elementary(l[0], a);
      REQUIRE(max_abs_diff(hamilton::to_rotation_matrix(q), ref) <= 8 * eps);
      const hamilton::EulerAngles<double> r = hamilton::to_euler_extrinsic(s, q);
      REQUIRE_THAT(r[0], within_abs(a, 1e-12));
      REQUIRE_THAT(r[1], within_abs(b, 1e-12));
      REQUIRE_THAT(r[2], within_abs(c, 1e-12));
    }
  }
}

TEST_CASE("against Eigen's eulerAngles: the same rotation, different ranges", "[euler]") {
  std::mt19937_64 g(66);
  int eigen_first_outside_our_range = 0, tait_bryan_cases = 0;
  for (const EulerSequence s : all) {
    const auto l = letters(s);
    for (int n = 0; n < 2000; ++n) {
      const Quaterniond q = to<double>(haar_quaternion(g));
      const Eigen::Matrix3d R = hamilton::to_rotation_matrix(q);
      const Eigen::Vector3d e = R.eulerAngles(l[0], l[1], l[2]);  // intrinsic, first angle in [0, π]
      const hamilton::EulerAngles<double> r = hamilton::to_euler(s, q);
      const Quaterniond qe = hamilton::from_euler(s, e(0), e(1), e(2));
      REQUIRE(hamilton::is_same_rotation(qe, q, 1e-12));
      REQUIRE(hamilton::is_same_rotation(hamilton::from_euler(s, r[0], r[1], r[2]), q, 16 * eps));
      if (!proper(s) && std::abs(e(1)) > pi / 2) ++eigen_first_outside_our_range;
      if (!proper(s)) ++tait_bryan_cases;
    }
  }
  // Eigen's Tait–Bryan middle angle leaves [−π/2, π/2] for about half the rotations.
  INFO("Eigen middle angle outside [-pi/2, pi/2]: " << eigen_first_outside_our_range << " of " << tait_bryan_cases);
  CHECK(eigen_first_outside_our_range > 1000);
}

TEST_CASE("no NaN for slightly non-unit input, degree helpers", "[euler]") {
  std::mt19937_64 g(67);
  std::uniform_real_distribution<double> scale(0.999, 1.001);
  for (const EulerSequence s : all) {
    for (int n = 0; n < 2000; ++n) {
      const Quaterniond q = to<double>(haar_quaternion(g)) * scale(g);
      const hamilton::EulerAngles<double> r = hamilton::to_euler(s, q);
      for (std::size_t i = 0; i < 3; ++i) REQUIRE(std::isfinite(r[i]));
      REQUIRE(hamilton::is_same_rotation(hamilton::from_euler(s, r[0], r[1], r[2]), q.normalized(), 16 * eps));
    }
    // Exactly at lock, at both lock values: no NaN, the lock reported, the middle angle on
    // its lock value, the third 0, and the rotation kept (within lock_distance + 3 eps).
    for (const bool upper : {true, false}) {
      INFO(name(s) << (upper ? " upper" : " lower") << " lock");
      const Quaterniond locked = hamilton::from_euler(s, 0.7, lock_value(s, upper), 0.0);
      const hamilton::EulerAngles<double> r = hamilton::to_euler(s, locked);
      for (std::size_t i = 0; i < 3; ++i) REQUIRE(std::isfinite(r[i]));
      CHECK(r.gimbal_lock);
      CHECK(r[1] == lock_value(s, upper));
      CHECK(r[2] == 0.0);
      CHECK(in_eps<double>(max_abs_diff(product_of_elementary(s, r[0], r[1], r[2]), reference_matrix(locked))) <=
            r.lock_distance / eps + 3);
    }
  }
  CHECK_THAT(hamilton::deg_to_rad(180.0), within_rel(pi, 1e-16));
  CHECK_THAT(hamilton::deg_to_rad(90), within_rel(pi / 2, 1e-16));
  CHECK_THAT(hamilton::rad_to_deg(pi / 4), within_rel(45.0, 1e-15));
}
