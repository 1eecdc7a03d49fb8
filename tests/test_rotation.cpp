// Tests of hamilton/rotation.hpp: axis-angle, rotation vectors, rotating vectors,
// composite rotations, and the seed's properties of rotation.
#include <hamilton/product_matrices.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/rotation_matrix.hpp>

#include "support/accuracy.hpp"
#include "support/build_flags.hpp"
#include "support/tolerance.hpp"

#include <catch2/catch.hpp>

#include <limits>
#include <random>

using hamilton::Quaterniond;
using hamilton::Quaternionf;
using Eigen::Vector3d;
using namespace hamilton_test;

namespace {
constexpr double eps = std::numeric_limits<double>::epsilon();
const double pi = 3.141592653589793238462643383279502884;

const std::vector<RotationCase>& cases() {
  static const std::vector<RotationCase> c = rotation_cases(100000);
  return c;
}
}  // namespace

TEST_CASE("from_axis_angle is cos(theta/2) + sin(theta/2) u", "[rotation]") {
  const Quaterniond q = hamilton::from_axis_angle(Vector3d(0, 0, 2), pi / 3);  // axis normalised inside
  CHECK_THAT(q.w(), within_rel(std::cos(pi / 6), 1e-15));
  CHECK_THAT(q.z(), within_rel(std::sin(pi / 6), 1e-15));
  CHECK(q.x() == 0);
  CHECK(q.y() == 0);
  // A quarter turn about z takes x to y (active, right-handed).
  const Vector3d r = hamilton::rotate(hamilton::from_axis_angle(Vector3d::UnitZ(), pi / 2), Vector3d::UnitX());
  CHECK((r - Vector3d::UnitY()).cwiseAbs().maxCoeff() <= 2 * eps);
  const hamilton::AxisAngle<double> aa{Vector3d::UnitX(), 0.25};
  CHECK(hamilton::from_axis_angle(aa) == hamilton::from_axis_angle(Vector3d::UnitX(), 0.25));
}

TEST_CASE("to_axis_angle: angle in [0, pi], accurate near 0 and near pi", "[rotation]") {
  double worst_angle = 0, worst_axis = 0;
  for (const RotationCase& c : cases()) {
    const Quaterniond q = to<double>(quaternion_of(c));
    const hamilton::AxisAngle<double> aa = hamilton::to_axis_angle(q);
    REQUIRE(aa.angle >= 0);
    REQUIRE(aa.angle <= pi);
    // Reference: the angle and axis of the rounded q, in long double, folded to [0, π].
    RotationCase ref = case_of(q.cast<LD>());
    if (ref.angle > pi_ld()) {
      ref.angle = 2 * pi_ld() - ref.angle;
      ref.axis = -ref.axis;
    }
    worst_angle = std::max(worst_angle, in_eps<double>(std::abs(aa.angle - ref.angle)));
    // The axis is only defined when the rotation is not the identity; its sensitivity
    // grows as 1/sin(θ/2), so it is checked relative to that.
    // At a half turn ±axis are the same rotation, and rounding decides the sign.
    const LD s = std::sin(ref.angle / 2);
    if (s > 1e-12L) {
      LD e = max_abs_diff(aa.axis, ref.axis);
      if (pi_ld() - ref.angle < 1e-9L) e = std::min(e, max_abs_diff(aa.axis, (-ref.axis).eval()));
      worst_axis = std::max(worst_axis, in_eps<double>(e * s));
    }
  }
  INFO("worst angle error " << worst_angle << " eps, axis error x sin(angle/2) " << worst_axis << " eps");
  CHECK(worst_angle <= 4);  // 2·atan2: 2 × (1 ulp of atan2 + 1 from |v|)
  CHECK(worst_axis <= 4);
  // The identity has angle 0 and the documented axis x.
  const hamilton::AxisAngle<double> id = hamilton::to_axis_angle(Quaterniond::identity());
  CHECK(id.angle == 0);
  CHECK(id.axis == Vector3d::UnitX());
  // q and −q give the same axis and angle.
  const Quaterniond q = hamilton::from_axis_angle(Vector3d(1, 2, 3), 2.5);
  CHECK(hamilton::to_axis_angle(-q).angle == hamilton::to_axis_angle(q).angle);
  CHECK(hamilton::to_axis_angle(-q).axis == hamilton::to_axis_angle(q).axis);
  // An exact half turn.
  const hamilton::AxisAngle<double> half = hamilton::to_axis_angle(Quaterniond(0, 0, -1, 0));
  CHECK_THAT(half.angle, within_rel(pi, 1e-16));
  CHECK(half.axis == Vector3d(0, -1, 0));
}

TEST_CASE("rotation vectors both ways, stable for tiny angles", "[rotation]") {
  std::mt19937_64 g(21);
  for (int k = 0; k <= 300; k += 3) {
    const Vector3d u = random_unit_vector(g).cast<double>();
    const double theta = std::pow(10.0, -k);
    const Vector3d rv = theta * u;
    const Quaterniond q = hamilton::from_rotation_vector(rv);
    // q = (cos(θ/2); sin(θ/2) u): relative accuracy of the vector part at every scale.
    REQUIRE(std::abs(q.w() - std::cos(theta / 2)) <= eps);
    REQUIRE((q.vec() - std::sin(theta / 2) * u).cwiseAbs().maxCoeff() <= 2 * eps * std::sin(theta / 2));
    const Vector3d back = hamilton::to_rotation_vector(q);
    REQUIRE((back - rv).cwiseAbs().maxCoeff() <= 4 * eps * theta);
  }
  CHECK(hamilton::from_rotation_vector(Vector3d::Zero().eval()) == Quaterniond::identity());
  CHECK(hamilton::to_rotation_vector(Quaterniond::identity()) == Vector3d::Zero());
  // Larger angles, up to π.
  for (const RotationCase& c : cases()) {
    const Quaterniond q = to<double>(quaternion_of(c));
    const Vector3d rv = hamilton::to_rotation_vector(q);
    REQUIRE(rv.norm() <= pi * (1 + 2 * eps));
    REQUIRE(hamilton::is_same_rotation(hamilton::from_rotation_vector(rv), q, 8 * eps));
  }
}

TEST_CASE("rotate: error <= 4 eps |v|, double and float", "[rotation]") {
  const double err_d =
      rotate_error<double>(cases(), [](const Quaterniond& q, const Vector3d& v) { return hamilton::rotate(q, v); });
  const double err_f = rotate_error<float>(
      cases(), [](const Quaternionf& q, const Eigen::Vector3f& v) { return hamilton::rotate(q, v); });
  INFO("rotate: worst error " << err_d << " eps (double), " << err_f << " eps (float)");
  CHECK(err_d <= 4);
  CHECK(err_f <= 4);
}

TEST_CASE("rotate equals the seed's q v q* and R v", "[rotation]") {
  std::mt19937_64 g(22);
  for (int n = 0; n < 10000; ++n) {
    const Quaterniond q = to<double>(haar_quaternion(g));
    const Vector3d v = 3 * random_unit_vector(g).cast<double>();
    const Vector3d r = hamilton::rotate(q, v);
    const Vector3d full = (q * Quaterniond::pure(v) * q.conjugate()).vec();
    REQUIRE((r - full).cwiseAbs().maxCoeff() <= 16 * eps * 3);
    REQUIRE((r - hamilton::to_rotation_matrix(q) * v).cwiseAbs().maxCoeff() <= 16 * eps * 3);
  }
}

TEST_CASE("properties: norm, angle and triple product preserved, the axis fixed", "[rotation]") {
  std::mt19937_64 g(23);
  for (const RotationCase& c : cases()) {
    const Quaterniond q = to<double>(quaternion_of(c));
    const Vector3d a = random_unit_vector(g).cast<double>();
    const Vector3d b = 2 * random_unit_vector(g).cast<double>();
    const Vector3d d = 0.5 * random_unit_vector(g).cast<double>();
    const Vector3d ra = hamilton::rotate(q, a), rb = hamilton::rotate(q, b), rd = hamilton::rotate(q, d);
    // Each rotated vector carries ≤ 4 eps |v| error (the bound tested above); the
    // products below propagate it with factors of the other vectors' lengths.
    REQUIRE(std::abs(ra.norm() - 1) <= 8 * eps);
    REQUIRE(std::abs(ra.dot(rb) - a.dot(b)) <= 24 * eps);
    REQUIRE(std::abs(ra.dot(rb.cross(rd)) - a.dot(b.cross(d))) <= 32 * eps);
    // A vector along the axis is unchanged (the seed's q a u q* = a u).
    const Vector3d u = c.axis.cast<double>();
    REQUIRE((hamilton::rotate(q, u) - u).cwiseAbs().maxCoeff() <= 8 * eps);
    // q and −q rotate alike.
    // (Exactly under IEEE arithmetic; -ffast-math may round the two differently.)
    REQUIRE((hamilton::rotate(-q, a) - ra).cwiseAbs().maxCoeff() <= (fast_math ? 4 * eps * a.norm() : 0.0));
  }
}

TEST_CASE("composite rotations: q_a q_b about one axis rotates by 2(a + b)", "[rotation]") {
  std::mt19937_64 g(24);
  std::uniform_real_distribution<double> ang(-pi, pi);
  for (int n = 0; n < 10000; ++n) {
    const Vector3d u = random_unit_vector(g).cast<double>();
    const double alpha = ang(g) / 2, beta = ang(g) / 2;  // the seed's half angles
    const Quaterniond qa(std::cos(alpha), std::sin(alpha) * u), qb(std::cos(beta), std::sin(beta) * u);
    const Quaterniond expect(std::cos(alpha + beta), std::sin(alpha + beta) * u);
    REQUIRE(hamilton::is_approx(qa * qb, expect, 8 * eps));
    REQUIRE(hamilton::is_same_rotation(qa * qb, hamilton::from_axis_angle(u, 2 * (alpha + beta)), 16 * eps));
  }
}

TEST_CASE("composition: q1 q2 rotates by q2 first, then q1", "[rotation]") {
  std::mt19937_64 g(25);
  for (int n = 0; n < 10000; ++n) {
    const Quaterniond q1 = to<double>(haar_quaternion(g)), q2 = to<double>(haar_quaternion(g));
    const Vector3d v = random_unit_vector(g).cast<double>();
    const Vector3d lhs = hamilton::rotate(q1 * q2, v);
    const Vector3d rhs = hamilton::rotate(q1, hamilton::rotate(q2, v));
    REQUIRE((lhs - rhs).cwiseAbs().maxCoeff() <= 16 * eps);
  }
}
