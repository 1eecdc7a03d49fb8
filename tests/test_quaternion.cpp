// Tests of hamilton/quaternion.hpp: the seed's algebra, statement by statement.
#include <hamilton/quaternion.hpp>

#include "support/build_flags.hpp"
#include "support/reference.hpp"
#include "support/tolerance.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

using hamilton::dot;
using hamilton::Quaterniond;
using hamilton::Quaternionf;
using namespace hamilton_test;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

// Random quaternions with coefficients in [-2, 2] (not unit), a fixed seed per test.
Quaterniond random_quaternion(std::mt19937_64& g) {
  std::uniform_real_distribution<double> u(-2, 2);
  return Quaterniond(u(g), u(g), u(g), u(g));
}

// The product written out from the multiplication table of i, j, k: sixteen terms
// placed by i² = j² = k² = −1, ij = k = −ji, jk = i = −kj, ki = j = −ik. Evaluated in
// long double so that it also serves as the accuracy reference.
QuatL table_product(const QuatL& a, const QuatL& b) {
  // basis index: 0 = 1, 1 = i, 2 = j, 3 = k; unit[m][n] = (sign, index) of e_m e_n.
  static const int sign[4][4] = {{1, 1, 1, 1}, {1, -1, 1, -1}, {1, -1, -1, 1}, {1, 1, -1, -1}};
  static const int index[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};
  LD c[4] = {0, 0, 0, 0};
  for (int m = 0; m < 4; ++m)
    for (int n = 0; n < 4; ++n) c[index[m][n]] += sign[m][n] * a[m] * b[n];
  return QuatL(c[0], c[1], c[2], c[3]);
}

}  // namespace

TEST_CASE("i^2 = j^2 = k^2 = ijk = -1", "[quaternion]") {
  constexpr Quaterniond one(1, 0, 0, 0), i(0, 1, 0, 0), j(0, 0, 1, 0), k(0, 0, 0, 1);
  CHECK(i * i == -one);
  CHECK(j * j == -one);
  CHECK(k * k == -one);
  CHECK(i * j * k == -one);
}

TEST_CASE("ij = k = -ji, jk = i = -kj, ki = j = -ik", "[quaternion]") {
  constexpr Quaterniond i(0, 1, 0, 0), j(0, 0, 1, 0), k(0, 0, 0, 1);
  CHECK(i * j == k);
  CHECK(j * i == -k);
  CHECK(j * k == i);
  CHECK(k * j == -i);
  CHECK(k * i == j);
  CHECK(i * k == -j);
}

TEST_CASE("the table of i, j, k is the one the seed derives the product from", "[quaternion]") {
  // The reference product above must itself reproduce the seed's rules.
  const QuatL i(0, 1, 0, 0), j(0, 0, 1, 0), k(0, 0, 0, 1), one(1, 0, 0, 0);
  CHECK(table_product(i, j) == k);
  CHECK(table_product(j, k) == i);
  CHECK(table_product(k, i) == j);
  CHECK(table_product(i, i) == -one);
  CHECK(table_product(table_product(i, j), k) == -one);
}

TEST_CASE("product formula (a0 b0 - a.b, a0 b + b0 a + a x b) against the component expansion",
          "[quaternion]") {
  std::mt19937_64 g(1);
  double worst = 0;
  for (int n = 0; n < 100000; ++n) {
    const Quaterniond a = random_quaternion(g), b = random_quaternion(g);
    const Quaterniond p = a * b;
    const QuatL ref = table_product(a.cast<LD>(), b.cast<LD>());
    // Each coefficient is a sum of four products of magnitude ≤ |a||b| ≤ 16: the
    // rounding bound is 4 roundings of the largest partial sum, relative to |a||b|.
    const LD scale = a.cast<LD>().norm() * b.cast<LD>().norm();
    for (int c = 0; c < 4; ++c) worst = std::max(worst, in_eps<double>(std::abs(p[c] - ref[c]) / scale));
    // The seed's vector form, computed with Eigen's dot and cross.
    const Eigen::Vector3d av = a.vec(), bv = b.vec();
    const Eigen::Vector3d v = a.w() * bv + b.w() * av + av.cross(bv);
    REQUIRE(std::abs(p.w() - (a.w() * b.w() - av.dot(bv))) <= 8 * eps * static_cast<double>(scale));
    REQUIRE((p.vec() - v).cwiseAbs().maxCoeff() <= 8 * eps * static_cast<double>(scale));
  }
  INFO("worst product error relative to |a||b|: " << worst << " eps");
  CHECK(worst <= 3.0);  // four terms: at most 2 eps from the sum, plus slack for contraction
}

TEMPLATE_TEST_CASE("operator* and the written-out formula of the batch loops agree, float and double",
                   "[quaternion]", float, double) {
  // In baseline x86-64 builds operator* runs in SSE2 registers with its products summed in
  // pairs (HAMILTON_SSE_PRODUCT); hamilton's vectorised loops use product_by_components.
  // Both are checked against the long-double table product: 4 products, ≤ 2 roundings each
  // way of sums bounded by |a||b|, so ≤ 2 eps (3 allowed for contraction), and against each
  // other; non-finite results agree in kind.
  using T = TestType;
  using Q = hamilton::Quaternion<T>;
  constexpr double e = std::numeric_limits<T>::epsilon();
  std::mt19937_64 g(7);
  std::uniform_real_distribution<T> u(T(-2), T(2));
  double worst_sse = 0, worst_formula = 0;
  for (int n = 0; n < 100000; ++n) {
    const Q a(u(g), u(g), u(g), u(g)), b(u(g), u(g), u(g), u(g));
    const Q p = a * b, f = hamilton::detail::product_by_components(a, b);
    const QuatL ref = table_product(a.template cast<LD>(), b.template cast<LD>());
    const LD scale = a.template cast<LD>().norm() * b.template cast<LD>().norm();
    for (int c = 0; c < 4; ++c) {
      worst_sse = std::max(worst_sse, static_cast<double>(std::abs(LD(p[c]) - ref[c]) / scale) / e);
      worst_formula = std::max(worst_formula, static_cast<double>(std::abs(LD(f[c]) - ref[c]) / scale) / e);
    }
  }
  INFO("operator*: " << worst_sse << " eps, written out: " << worst_formula << " eps of |a||b|");
  CHECK(worst_sse <= 3.0);
  CHECK(worst_formula <= 3.0);
  // Exact cases: the basis table, and integers small enough that every sum is exact.
  const Q a(T(1), T(-2), T(3), T(4)), b(T(5), T(6), T(-7), T(8));
  CHECK(a * b == hamilton::detail::product_by_components(a, b));
  CHECK(a * b == Q(T(6), T(48), T(48), T(24)));  // by hand: w = 5 + 12 + 21 - 32, ...
  if constexpr (nan_propagates) {
    const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
    for (const Q& bad : {Q(nan, 0, 0, 0), Q(0, 0, inf, 0), Q(inf, inf, 0, 0)}) {
      const Q p = bad * a, f = hamilton::detail::product_by_components(bad, a);
      for (int c = 0; c < 4; ++c) {
        CHECK(std::isnan(p[c]) == std::isnan(f[c]));
        CHECK(std::isinf(p[c]) == std::isinf(f[c]));
      }
    }
  }
}

TEST_CASE("product against Eigen's quaternion product, coefficient orders mapped", "[quaternion]") {
  std::mt19937_64 g(2);
  for (int n = 0; n < 10000; ++n) {
    const Quaterniond a = random_quaternion(g), b = random_quaternion(g);
    // Eigen's constructor takes (w, x, y, z), its coeffs() are (x, y, z, w).
    const Eigen::Quaterniond ea(a.w(), a.x(), a.y(), a.z()), eb(b.w(), b.x(), b.y(), b.z());
    const Eigen::Quaterniond ep = ea * eb;
    const Quaterniond p = a * b;
    const double tol = 8 * eps * a.norm() * b.norm();
    REQUIRE(std::abs(p.w() - ep.w()) <= tol);
    REQUIRE(std::abs(p.x() - ep.x()) <= tol);
    REQUIRE(std::abs(p.y() - ep.y()) <= tol);
    REQUIRE(std::abs(p.z() - ep.z()) <= tol);
  }
}

TEST_CASE("associative, not commutative, |ab| = |a||b|", "[quaternion]") {
  std::mt19937_64 g(3);
  for (int n = 0; n < 10000; ++n) {
    const Quaterniond a = random_quaternion(g), b = random_quaternion(g), c = random_quaternion(g);
    const double s = a.norm() * b.norm() * c.norm();
    REQUIRE(hamilton::is_approx((a * b) * c, a * (b * c), 16 * eps * s));
    // |ab| = |a||b|: a norm of products; relative error a few eps.
    REQUIRE(std::abs((a * b).norm() - a.norm() * b.norm()) <= 8 * eps * a.norm() * b.norm());
  }
  const Quaterniond a(1, 2, 3, 4), b(-2, 0.5, 1, 3);
  CHECK(a * b != b * a);
  // ab − ba = 2 (0; a × b): exactly the commutator.
  const Quaterniond comm = a * b - b * a;
  const Eigen::Vector3d cross = Eigen::Vector3d(2, 3, 4).cross(Eigen::Vector3d(0.5, 1, 3));
  CHECK(comm == Quaterniond(0, 2 * cross(0), 2 * cross(1), 2 * cross(2)));
}

TEST_CASE("q q* = (|q|^2, 0), and (1, 0) for unit q", "[quaternion]") {
  std::mt19937_64 g(4);
  for (int n = 0; n < 10000; ++n) {
    const Quaterniond q = random_quaternion(g);
    const Quaterniond p = q * q.conjugate();
    const double n2 = q.squared_norm();
    REQUIRE(std::abs(p.w() - n2) <= 4 * eps * n2);
    // The vector part is q0 v − q0 v + v × v: every term cancels exactly in pairs.
    REQUIRE(p.vec().cwiseAbs().maxCoeff() <= 4 * eps * n2);
    const Quaterniond u = q.normalized();
    REQUIRE(hamilton::is_approx(u * u.conjugate(), Quaterniond::identity(), 4 * eps));
  }
}

TEST_CASE("inverse: q q^-1 = q^-1 q = 1", "[quaternion]") {
  std::mt19937_64 g(5);
  for (int n = 0; n < 10000; ++n) {
    const Quaterniond q = random_quaternion(g);
    REQUIRE(hamilton::is_approx(q * q.inverse(), Quaterniond::identity(), 8 * eps));
    REQUIRE(hamilton::is_approx(q.inverse() * q, Quaterniond::identity(), 8 * eps));
  }
}

TEST_CASE("dot: q_a.(q_b q_c q_b*) = (q_a q_b).(q_b q_c)", "[quaternion]") {
  std::mt19937_64 g(6);
  for (int n = 0; n < 10000; ++n) {
    const Quaterniond a = random_quaternion(g), b = random_quaternion(g), c = random_quaternion(g);
    const double lhs = dot(a, b * c * b.conjugate());
    const double rhs = dot(a * b, b * c);
    const double scale = a.norm() * b.squared_norm() * c.norm();
    REQUIRE(std::abs(lhs - rhs) <= 32 * eps * scale);
  }
  CHECK(dot(Quaterniond(1, 2, 3, 4), Quaterniond(5, 6, 7, 8)) == 70.0);
}

TEST_CASE("pure quaternions, construction and access", "[quaternion]") {
  const Eigen::Vector3d v(1, -2, 3);
  const Quaterniond p = Quaterniond::pure(v);
  CHECK(p.is_pure());
  CHECK(p == Quaterniond(0, 1, -2, 3));
  CHECK(p.vec() == v);
  const Quaterniond q(4, v);
  CHECK(q.coeffs() == Eigen::Vector4d(4, 1, -2, 3));
  CHECK(Quaterniond(Eigen::Vector4d(4, 1, -2, 3)) == q);
  CHECK(q.data()[0] == 4);
  CHECK(q.scalar() == 4);
  CHECK(q.data()[3] == 3);
  Quaterniond m = q;
  m.coeffs() = Eigen::Vector4d(1, 2, 3, 4);
  CHECK(m == Quaterniond(1, 2, 3, 4));
  m.vec() = Eigen::Vector3d(0, 0, 0);
  CHECK(m == Quaterniond(1, 0, 0, 0));
  CHECK(Quaterniond() == Quaterniond::identity());
  // A pure unit quaternion squares to −1: (0; u)(0; u) = (−u·u; u × u).
  const Quaterniond u = Quaterniond::pure(Eigen::Vector3d(0.6, 0, 0.8));
  CHECK(hamilton::is_approx(u * u, Quaterniond(-1, 0, 0, 0), 2 * eps));
}

TEST_CASE("arithmetic operators and compound assignment", "[quaternion]") {
  const Quaterniond a(1, 2, 3, 4), b(0.5, -1, 2, -0.25);
  CHECK(a + b == Quaterniond(1.5, 1, 5, 3.75));
  CHECK(a - b == Quaterniond(0.5, 3, 1, 4.25));
  CHECK(-a == Quaterniond(-1, -2, -3, -4));
  CHECK(2.0 * a == Quaterniond(2, 4, 6, 8));
  CHECK(a * 2.0 == Quaterniond(2, 4, 6, 8));
  CHECK(a / 2.0 == Quaterniond(0.5, 1, 1.5, 2));
  Quaterniond c = a;
  c += b;
  CHECK(c == a + b);
  c -= b;
  CHECK(c == a);
  c *= b;
  CHECK(c == a * b);
  c = a;
  c *= 3.0;
  CHECK(c == Quaterniond(3, 6, 9, 12));
  c /= 3.0;
  CHECK(c == a);
  CHECK(a.conjugate() == Quaterniond(1, -2, -3, -4));
  CHECK(a.squared_norm() == 30.0);
  CHECK(Quaterniond(1, 2, 2, 4).norm() == 5.0);
  CHECK(equal_or_within_ulps4(Quaterniond(0, 0, 3, 4).normalized(), Quaterniond(0, 0, 0.6, 0.8)));  // 1 ulp: -ffast-math
}

TEST_CASE("constexpr: everything without a square root", "[quaternion]") {
  constexpr Quaterniond a(1, 2, 3, 4), b(5, 6, 7, 8);
  static_assert((a * b).w() == 1 * 5 - 2 * 6 - 3 * 7 - 4 * 8, "product w");
  static_assert((a * b).x() == 1 * 6 + 2 * 5 + 3 * 8 - 4 * 7, "product x");
  static_assert((a * b).y() == 1 * 7 - 2 * 8 + 3 * 5 + 4 * 6, "product y");
  static_assert((a * b).z() == 1 * 8 + 2 * 7 - 3 * 6 + 4 * 5, "product z");
  static_assert(a.conjugate() == Quaterniond(1, -2, -3, -4), "conjugate");
  static_assert(a.squared_norm() == 30, "squared norm");
  static_assert(dot(a, b) == 70, "dot");
  static_assert(a + b == Quaterniond(6, 8, 10, 12), "sum");
  static_assert(b - a == Quaterniond(4, 4, 4, 4), "difference");
  static_assert(-a == Quaterniond(-1, -2, -3, -4), "negation");
  static_assert(2.0 * a == Quaterniond(2, 4, 6, 8) && a / 2.0 == Quaterniond(0.5, 1, 1.5, 2), "scaling");
  static_assert(Quaterniond::identity() * a == a && a * Quaterniond::identity() == a, "identity");
  static_assert(Quaterniond(0, 1, 2, 3).is_pure() && !a.is_pure(), "pure");
  static_assert(a[2] == 3 && a.data()[3] == 4 && a.scalar() == 1, "access");
  constexpr Quaternionf f(1, 0, 0, 0);
  static_assert(f * f == f, "float");
  CHECK(true);  // the assertions above are checked by the compiler
}

TEST_CASE("bad input: the zero quaternion has no inverse and no direction", "[quaternion]") {
  const Quaterniond zero(0, 0, 0, 0);
  CHECK_THROWS_AS(zero.checked_inverse(), std::invalid_argument);
  CHECK_THROWS_AS(zero.checked_normalized(), std::invalid_argument);
  CHECK_THROWS_WITH(zero.checked_inverse(), Catch::Contains("no inverse"));
  CHECK_THROWS_WITH(zero.checked_normalized(), Catch::Contains("zero or non-finite"));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(Quaterniond(nan, 0, 0, 0).checked_normalized(), std::invalid_argument);
  CHECK_THROWS_AS(Quaterniond(inf, 1, 0, 0).checked_inverse(), std::invalid_argument);
  CHECK_NOTHROW(Quaterniond(1, 0, 0, 0).checked_inverse());
  CHECK(equal_or_within_ulps4(Quaterniond(3, 0, 4, 0).checked_normalized(), Quaterniond(0.6, 0, 0.8, 0)));
  // A quaternion whose squared norm underflows still has a direction.
  const Quaterniond tiny = Quaterniond(1e-200, 0, 0, -1e-200).checked_normalized();
  CHECK(hamilton::is_approx(tiny, Quaterniond(std::sqrt(0.5), 0, 0, -std::sqrt(0.5)), 2 * eps));
  const double denormal = std::numeric_limits<double>::denorm_min();
  if (denormals_work()) {  // -ffast-math reads denormals as 0 (then: std::invalid_argument)
    CHECK(Quaterniond(0, denormal, 0, 0).checked_normalized() == Quaterniond(0, 1, 0, 0));
  }
  // ... but no inverse that double can hold.
  CHECK_THROWS_AS(Quaterniond(0, denormal, 0, 0).checked_inverse(), std::invalid_argument);
}

TEST_CASE("orientations: q and -q are the same rotation", "[quaternion]") {
  std::mt19937_64 g(7);
  for (int n = 0; n < 1000; ++n) {
    const Quaterniond q = random_quaternion(g).normalized();
    CHECK(hamilton::is_same_rotation(q, -q, 4 * eps));
    CHECK(q != -q);
    CHECK_FALSE(hamilton::is_approx(q, -q, 0.1));
  }
  // Two rotations about z by 0.3 and 0.3 + 1e-6 rad differ by 1e-6 rad.
  const Quaterniond a(std::cos(0.15), 0, 0, std::sin(0.15));
  const Quaterniond b(std::cos(0.15 + 5e-7), 0, 0, std::sin(0.15 + 5e-7));
  CHECK_THAT(hamilton::angular_distance(a, b), within_rel(1e-6, 1e-8));
  CHECK_THAT(hamilton::angular_distance(a, -b), within_rel(1e-6, 1e-8));
  CHECK(hamilton::is_same_rotation(a, b, 2e-6));
  CHECK_FALSE(hamilton::is_same_rotation(a, b, 0.5e-6));
  // A half turn is π away from the identity, in either sign.
  CHECK_THAT(hamilton::angular_distance(Quaterniond(1, 0, 0, 0), Quaterniond(0, 1, 0, 0)), within_rel(3.141592653589793, 1e-15));
}

TEST_CASE("operator<< prints the seed notation (w, then x y z)", "[quaternion]") {
  std::ostringstream os;
  os << Quaterniond(1, -2, 3.5, 0);
  CHECK(os.str() == "(1; -2, 3.5, 0)");
}
