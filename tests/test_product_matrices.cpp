// Tests of hamilton/product_matrices.hpp: the seed's C_q and C̄_q and their identities.
#include <hamilton/product_matrices.hpp>
#include <hamilton/rotation_matrix.hpp>

#include "support/reference.hpp"

#include <catch2/catch.hpp>

#include <limits>
#include <random>

using hamilton::left_matrix;
using hamilton::Quaterniond;
using hamilton::right_matrix;
using Mat4 = Eigen::Matrix4d;
using namespace hamilton_test;

namespace {
constexpr double eps = std::numeric_limits<double>::epsilon();

Quaterniond random_quaternion(std::mt19937_64& g) {
  std::uniform_real_distribution<double> u(-2, 2);
  return Quaterniond(u(g), u(g), u(g), u(g));
}
Quaterniond random_unit(std::mt19937_64& g) { return to<double>(haar_quaternion(g)); }
}  // namespace

TEST_CASE("C_q and C-bar_q are the seed's matrices entry by entry", "[product_matrices]") {
  const Quaterniond q(1, 2, 3, 4);  // w = q0 = 1, qx = 2, qy = 3, qz = 4
  Mat4 c, cbar;
  c << 1, -2, -3, -4,
       2, 1, -4, 3,
       3, 4, 1, -2,
       4, -3, 2, 1;
  cbar << 1, -2, -3, -4,
          2, 1, 4, -3,
          3, -4, 1, 2,
          4, 3, -2, 1;
  CHECK(left_matrix(q) == c);
  CHECK(right_matrix(q) == cbar);
}

TEST_CASE("q_a q_b = C_qa q_b = C-bar_qb q_a", "[product_matrices]") {
  std::mt19937_64 g(11);
  for (int n = 0; n < 10000; ++n) {
    const Quaterniond a = random_quaternion(g), b = random_quaternion(g);
    const Eigen::Vector4d p = (a * b).coeffs();
    const double tol = 8 * eps * a.norm() * b.norm();
    REQUIRE((left_matrix(a) * b.coeffs() - p).cwiseAbs().maxCoeff() <= tol);
    REQUIRE((right_matrix(b) * a.coeffs() - p).cwiseAbs().maxCoeff() <= tol);
  }
}

TEST_CASE("C C^T = I for unit quaternions, both matrices", "[product_matrices]") {
  std::mt19937_64 g(12);
  for (int n = 0; n < 10000; ++n) {
    const Quaterniond q = random_unit(g);
    // Each entry of C Cᵀ is a 4-term dot product of unit-vector entries: ≤ 4 eps,
    // plus |‖q‖² − 1| ≤ 2 eps from rounding q to double.
    REQUIRE((left_matrix(q) * left_matrix(q).transpose() - Mat4::Identity()).cwiseAbs().maxCoeff() <= 6 * eps);
    REQUIRE((right_matrix(q) * right_matrix(q).transpose() - Mat4::Identity()).cwiseAbs().maxCoeff() <=
            6 * eps);
  }
  // For a general q: C Cᵀ = |q|² I, exactly for small integers.
  const Quaterniond q(1, 2, 3, 4);
  CHECK(left_matrix(q) * left_matrix(q).transpose() == 30 * Mat4::Identity());
  CHECK(right_matrix(q).transpose() * right_matrix(q) == 30 * Mat4::Identity());
}

TEST_CASE("C_{q*} = C_q^T and C-bar_{q*} = C-bar_q^T", "[product_matrices]") {
  std::mt19937_64 g(13);
  for (int n = 0; n < 1000; ++n) {
    const Quaterniond q = random_quaternion(g);
    REQUIRE(left_matrix(q.conjugate()) == Mat4(left_matrix(q).transpose()));
    REQUIRE(right_matrix(q.conjugate()) == Mat4(right_matrix(q).transpose()));
  }
}

TEST_CASE("C_ab = C_a C_b, C-bar_ab = C-bar_b C-bar_a, and C_a, C-bar_b commute", "[product_matrices]") {
  std::mt19937_64 g(14);
  for (int n = 0; n < 1000; ++n) {
    const Quaterniond a = random_quaternion(g), b = random_quaternion(g);
    const double tol = 16 * eps * a.norm() * b.norm();
    REQUIRE((left_matrix(a * b) - left_matrix(a) * left_matrix(b)).cwiseAbs().maxCoeff() <= tol);
    REQUIRE((right_matrix(a * b) - right_matrix(b) * right_matrix(a)).cwiseAbs().maxCoeff() <= tol);
    // (a p) b = a (p b): left and right multiplication commute.
    REQUIRE((left_matrix(a) * right_matrix(b) - right_matrix(b) * left_matrix(a)).cwiseAbs().maxCoeff() <= tol);
  }
}

TEST_CASE("C-bar_q^T C_q = diag(1, R(q)) (the seed's relation, erratum corrected)", "[product_matrices]") {
  std::mt19937_64 g(15);
  for (int n = 0; n < 10000; ++n) {
    const Quaterniond q = random_unit(g);
    const Mat4 m = right_matrix(q).transpose() * left_matrix(q);
    const Mat3L ref = reference_matrix(q);
    REQUIRE(std::abs(m(0, 0) - 1) <= 6 * eps);
    REQUIRE(m.row(0).tail<3>().cwiseAbs().maxCoeff() <= 6 * eps);
    REQUIRE(m.col(0).tail<3>().cwiseAbs().maxCoeff() <= 6 * eps);
    REQUIRE(max_abs_diff(m.bottomRightCorner<3, 3>(), ref) <= 6 * eps);
    // And q v q* = C̄_qᵀ C_q v for a pure quaternion v.
    const Eigen::Vector4d v(0, 0.3, -1.2, 2.0);
    const Eigen::Vector4d rotated = (q * Quaterniond(v) * q.conjugate()).coeffs();
    REQUIRE((m * v - rotated).cwiseAbs().maxCoeff() <= 16 * eps * v.norm());
  }
  // The uncorrected form C̄_q C_q is not diag(1, R) in general.
  const Quaterniond q = Quaterniond(1, 2, 3, 4).normalized();
  const Mat4 wrong = right_matrix(q) * left_matrix(q);
  CHECK(std::abs(wrong(0, 0) - 1) > 0.1);
}

TEST_CASE("(q v q*).(q v q*) = v.v through the C-matrices", "[product_matrices]") {
  std::mt19937_64 g(16);
  for (int n = 0; n < 1000; ++n) {
    const Quaterniond q = random_unit(g);
    const Eigen::Vector4d v(0, 1.5, -0.5, 2);
    const Eigen::Vector4d r = right_matrix(q).transpose() * left_matrix(q) * v;
    REQUIRE(std::abs(r.dot(r) - v.dot(v)) <= 32 * eps * v.dot(v));
  }
}
