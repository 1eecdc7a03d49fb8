// Tests of hamilton/conventions.hpp: exact round trips; JPL's matrix and product written out
// here from Trawny & Roumeliotis (2005) against hamilton's; Eigen's Quaternion against its own
// toRotationMatrix, product and rotation; scipy's scalar-last order on a value it documents;
// passive quaternions as frame changes.
#include <hamilton/conventions.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/rotation_matrix.hpp>

#include <Eigen/Geometry>
#include "support/random_double.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <random>

using Eigen::Matrix3d;
using Eigen::Vector3d;
using hamilton::Quaterniond;

namespace {

using hamilton_test::random_rotation;
using hamilton_test::random_unit;

constexpr double eps = std::numeric_limits<double>::epsilon();


Matrix3d skew(const Vector3d& v) {
  Matrix3d k;
  k << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return k;
}

// JPL (Trawny & Roumeliotis, "Indirect Kalman filter for 3D attitude estimation", 2005,
// eqs. 62 and 8–10): q̄ = (q1, q2, q3, q4), C(q̄) = (2q4² − 1) I − 2 q4 [q×] + 2 q qᵀ, and
// q̄ ⊗ p̄ = (q4 p + p4 q − q × p; q4 p4 − q·p).
Matrix3d jpl_matrix(const std::array<double, 4>& j) {
  const Vector3d q(j[0], j[1], j[2]);
  return (2 * j[3] * j[3] - 1) * Matrix3d::Identity() - 2 * j[3] * skew(q) + 2 * q * q.transpose();
}
std::array<double, 4> jpl_product(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  const Vector3d q(a[0], a[1], a[2]), p(b[0], b[1], b[2]);
  const Vector3d v = a[3] * p + b[3] * q - q.cross(p);
  return {v.x(), v.y(), v.z(), a[3] * b[3] - q.dot(p)};
}

}  // namespace

TEST_CASE("scalar last, JPL, Eigen, passive: round trips are exact", "[conventions]") {
  std::mt19937_64 g(1);
  for (int i = 0; i < 10000; ++i) {
    const Quaterniond q = random_rotation(g);
    CHECK(hamilton::from_scalar_last(hamilton::to_scalar_last(q)) == q);
    CHECK(hamilton::from_jpl(hamilton::to_jpl(q)) == q);
    CHECK(hamilton::from_eigen(hamilton::to_eigen(q)) == q);
    CHECK(hamilton::passive_to_active(hamilton::active_to_passive(q)) == q);
    const std::array<double, 4> s = hamilton::to_scalar_last(q);
    CHECK(s[0] == q.x());
    CHECK(s[3] == q.w());
    const double raw[4] = {q.x(), q.y(), q.z(), q.w()};
    CHECK(hamilton::from_scalar_last(raw) == q);
  }
}

TEST_CASE("scipy's scalar-last order: Rotation.from_euler('z', 90 deg).as_quat() = (0, 0, sin 45, cos 45)",
          "[conventions]") {
  // scipy documents as_quat() as (x, y, z, w); a quarter turn about z.
  const double h = std::sqrt(0.5);
  const Quaterniond q = hamilton::from_scalar_last(std::array<double, 4>{0.0, 0.0, h, h});
  const Vector3d x = hamilton::rotate(q, Vector3d(1, 0, 0));
  CHECK((x - Vector3d(0, 1, 0)).norm() <= 2 * eps);
}

TEST_CASE("JPL: C(to_jpl(q)) = R(q), the JPL product matches hamilton's, the same numbers read as JPL give R^T",
          "[conventions]") {
  std::mt19937_64 g(2);
  double worst_matrix = 0, worst_product = 0, worst_transpose = 0;
  for (int i = 0; i < 10000; ++i) {
    const Quaterniond q = random_rotation(g), p = random_rotation(g);
    const Matrix3d r = hamilton::to_rotation_matrix(q);
    worst_matrix = std::max(worst_matrix, (jpl_matrix(hamilton::to_jpl(q)) - r).lpNorm<Eigen::Infinity>() / eps);
    const Quaterniond from_product = hamilton::from_jpl(jpl_product(hamilton::to_jpl(q), hamilton::to_jpl(p)));
    worst_product = std::max(worst_product, (from_product.coeffs() - (q * p).coeffs()).lpNorm<Eigen::Infinity>() / eps);
    // The same four numbers (w last) read as a JPL quaternion: the transpose.
    const std::array<double, 4> same = {q.x(), q.y(), q.z(), q.w()};
    worst_transpose = std::max(worst_transpose, (jpl_matrix(same) - r.transpose()).lpNorm<Eigen::Infinity>() / eps);
  }
  INFO("matrix " << worst_matrix << " eps, product " << worst_product << " eps, transpose " << worst_transpose << " eps");
  CHECK(worst_matrix <= 8);
  CHECK(worst_product <= 8);
  CHECK(worst_transpose <= 8);
}

TEST_CASE("Eigen's Quaternion: the same rotation, product and action as hamilton's", "[conventions]") {
  std::mt19937_64 g(3);
  std::normal_distribution<double> n;
  double worst = 0;
  for (int i = 0; i < 10000; ++i) {
    const Quaterniond q = random_rotation(g), p = random_rotation(g);
    const Eigen::Quaterniond e = hamilton::to_eigen(q), f = hamilton::to_eigen(p);
    CHECK(e.coeffs()(0) == q.x());  // Eigen stores x, y, z, w
    CHECK(e.coeffs()(3) == q.w());
    worst = std::max(worst, (e.toRotationMatrix() - hamilton::to_rotation_matrix(q)).lpNorm<Eigen::Infinity>() / eps);
    worst = std::max(worst, (hamilton::from_eigen(Eigen::Quaterniond(e * f)).coeffs() - (q * p).coeffs()).lpNorm<Eigen::Infinity>() / eps);
    const Vector3d v(n(g), n(g), n(g));
    worst = std::max(worst, (e * v - hamilton::rotate(q, v)).lpNorm<Eigen::Infinity>() / (eps * v.norm()));
    const Eigen::AngleAxisd aa(1.2, Vector3d(n(g), n(g), n(g)).normalized());
    worst = std::max(worst, (hamilton::from_eigen(Eigen::Quaterniond(aa)).coeffs() -
                             hamilton::from_axis_angle(aa.axis(), aa.angle()).coeffs())
                                .lpNorm<Eigen::Infinity>() /
                                eps);
  }
  INFO("worst " << worst << " eps");
  CHECK(worst <= 8);
}

TEST_CASE("passive quaternions: coordinates in the rotated frame", "[conventions]") {
  // A frame turned a quarter turn about z (active q): the fixed x axis has coordinates
  // (0, −1, 0) in the turned frame.
  const Quaterniond q = hamilton::from_axis_angle(Vector3d(0, 0, 1), std::acos(-1.0) / 2);
  const Quaterniond p = hamilton::active_to_passive(q);
  CHECK((hamilton::rotate(p, Vector3d(1, 0, 0)) - Vector3d(0, -1, 0)).norm() <= 2 * eps);
  CHECK((hamilton::to_rotation_matrix(p) - hamilton::to_rotation_matrix(q).transpose()).lpNorm<Eigen::Infinity>() <= 2 * eps);
}
