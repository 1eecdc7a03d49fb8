// The input policy of docs/input_policy.md, one TEST_CASE per row of its table: what every
// public function does with NaN, ±∞, zero, denormal and huge inputs and with out-of-range
// parameters. Built with -ffast-math as well (test_input_policy_fast_math), where the rows'
// fast-math column applies.
#include <hamilton/hamilton.hpp>
#include <hamilton/optech_csd.hpp>
#include <hamilton/sensor_returns.hpp>
#include <hamilton/uncertainty.hpp>

#include "support/build_flags.hpp"
#include "support/reference.hpp"
#include "support/tolerance.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using hamilton::Quaterniond;
using hamilton::detail::is_finite;
using hamilton::detail::is_nan;
using namespace hamilton_test;

namespace {
constexpr double eps = std::numeric_limits<double>::epsilon();
// Values the compiler cannot fold (a NaN or ∞ constant is undefined under -ffinite-math-only).
volatile double v_nan = std::numeric_limits<double>::quiet_NaN();
volatile double v_inf = std::numeric_limits<double>::infinity();
volatile double v_denormal = std::numeric_limits<double>::denorm_min() * 1e6;
const double nan_ = v_nan;
const double inf_ = v_inf;
const double denormal = v_denormal;
const double atan2_pi = 4 * std::atan2(1.0, 1.0);
constexpr double huge = 1e300;
const Quaterniond unit_q = to<double>(QuatL(0.5L, -0.1L, 0.7L, 0.3L).normalized());

bool any_nan(const Quaterniond& q) { return is_nan(q.w()) || is_nan(q.x()) || is_nan(q.y()) || is_nan(q.z()); }
}  // namespace

TEST_CASE("policy: arithmetic propagates NaN and infinity as IEEE does, unchecked", "[policy]") {
  const Quaterniond a(nan_, 0, 0, 0), b(1, 2, 3, 4);
  CHECK_NAN_PROPAGATES(any_nan(a * b));
  CHECK_NAN_PROPAGATES(any_nan(a + b));
  CHECK_NAN_PROPAGATES(is_nan(hamilton::dot(a, b)));
  CHECK_NAN_PROPAGATES(any_nan(Quaterniond(hamilton::left_matrix(a) * b.coeffs())));
  CHECK_NAN_PROPAGATES(any_nan(Quaterniond(hamilton::right_matrix(a) * b.coeffs())));
  CHECK_NAN_PROPAGATES(any_nan(b - a));
  CHECK_NAN_PROPAGATES(any_nan(a.conjugate()));
  std::vector<Quaterniond> x(3, a), y(3, b), out(3);
  hamilton::batch::multiply(x.data(), y.data(), 3, out.data());
  CHECK_NAN_PROPAGATES(any_nan(out[2]));
  // ±∞ propagates as IEEE says: ∞·1 = ∞ where it meets non-zero coefficients, ∞·0 = NaN
  // where it meets a zero.
  const Quaterniond i(inf_, 0, 0, 0), one(1, 0, 0, 0);
  const Quaterniond p = i * b, m = i - b, c = Quaterniond(0, -inf_, 0, 0).conjugate();
  CHECK(p.w() == inf_);
  CHECK(p.z() == 4 * inf_);
  CHECK_NAN_PROPAGATES(any_nan(i * one));  // ∞·0 in the vector part
  CHECK(m.w() == inf_);
  CHECK(c.x() == inf_);
  CHECK(hamilton::dot(i, b) == inf_);
  hamilton::batch::multiply(std::vector<Quaterniond>(3, i).data(), y.data(), 3, out.data());
  CHECK(out[1].w() == inf_);
  CHECK(Quaterniond(hamilton::right_matrix(i) * b.coeffs()).x() == inf_);
  // Zero: exact zeros; denormals: as IEEE (here exact, one factor being 1).
  CHECK(Quaterniond(0, 0, 0, 0) * b == Quaterniond(0, 0, 0, 0));
  if (denormals_work()) {
    const Quaterniond d(denormal, 0, 0, 0);
    CHECK((d * one).w() == denormal);
    CHECK((one * d).w() == denormal);
  }
  // Huge values overflow to ∞ as the IEEE products do.
  CHECK(!is_finite((Quaterniond(huge, 0, 0, 0) * Quaterniond(huge, 0, 0, 0)).w()));
}

TEST_CASE("policy: norm and squared_norm over- and underflow beyond sqrt(max) and sqrt(min)", "[policy]") {
  CHECK(!is_finite(Quaterniond(huge, 0, 0, 0).norm()));
  CHECK(Quaterniond(1e-200, 0, 0, 0).squared_norm() == 0.0);
  CHECK(Quaterniond(1e-200, 0, 0, 0).norm() == 0.0);  // below sqrt(min) the square underflows
  CHECK(Quaterniond(1e-150, 0, 0, 0).norm() > 0.99e-150);  // above it, digits remain
  CHECK_NAN_PROPAGATES(is_nan(Quaterniond(nan_, 0, 0, 0).norm()));
  CHECK(Quaterniond(0, -inf_, 0, 0).norm() == inf_);
  CHECK(Quaterniond(0, -inf_, 0, 0).squared_norm() == inf_);
  CHECK(Quaterniond(0, 0, 0, 0).norm() == 0.0);
}

TEST_CASE("policy: normalized and inverse give NaN for NaN and infinite quaternions where asserts are off",
          "[policy]") {
  // Zero (and NaN, which compares false with 0) is the precondition's assert: the
  // "precondition: normalized|inverse" tests. With asserts off NaN goes through as NaN.
#ifdef NDEBUG
  CHECK_NAN_PROPAGATES(any_nan(Quaterniond(nan_, 0, 0, 0).normalized()));
  CHECK_NAN_PROPAGATES(any_nan(Quaterniond(nan_, 0, 0, 0).inverse()));
#endif
  // ∞: ∞/∞ is NaN.
  CHECK_NAN_PROPAGATES(any_nan(Quaterniond(inf_, 1, 0, 0).normalized()));
  CHECK_NAN_PROPAGATES(any_nan(Quaterniond(0, 0, -inf_, 0).inverse()));
}

TEST_CASE("policy: checked_normalized throws for zero, NaN, infinity, any finite scale works", "[policy]") {
  CHECK_THROWS_AS(Quaterniond(0, 0, 0, 0).checked_normalized(), std::invalid_argument);
  CHECK_THROWS_AS(Quaterniond(nan_, 1, 0, 0).checked_normalized(), std::invalid_argument);
  CHECK_THROWS_AS(Quaterniond(1, 0, inf_, 0).checked_normalized(), std::invalid_argument);
  CHECK(hamilton::is_approx((unit_q * huge).checked_normalized(), unit_q, 2 * eps));
  CHECK(hamilton::is_approx((unit_q * 1e-300).checked_normalized(), unit_q, 2 * eps));
  if (denormals_work()) {
    CHECK(hamilton::is_approx(Quaterniond(denormal, denormal, 0, 0).checked_normalized(),
                              Quaterniond(std::sqrt(0.5), std::sqrt(0.5), 0, 0), 2 * eps));
  } else {  // -ffast-math: denormals read as 0
    CHECK_THROWS_AS(Quaterniond(denormal, denormal, 0, 0).checked_normalized(), std::invalid_argument);
  }
}

TEST_CASE("policy: checked_inverse throws for zero, NaN, infinity and where 1/|q| overflows", "[policy]") {
  CHECK_THROWS_AS(Quaterniond(0, 0, 0, 0).checked_inverse(), std::invalid_argument);
  CHECK_THROWS_AS(Quaterniond(nan_, 0, 0, 0).checked_inverse(), std::invalid_argument);
  CHECK_THROWS_AS(Quaterniond(inf_, 0, 0, 0).checked_inverse(), std::invalid_argument);
  CHECK_THROWS_AS(Quaterniond(denormal, 0, 0, 0).checked_inverse(), std::invalid_argument);
  const Quaterniond p = (unit_q * huge) * (unit_q * huge).checked_inverse();
  CHECK(std::abs(p.w() - 1) <= 4 * eps);
  // Small but 1/|q| finite: exact to rounding.
  const Quaterniond s = (unit_q * 1e-300) * (unit_q * 1e-300).checked_inverse();
  CHECK(std::abs(s.w() - 1) <= 4 * eps);
  CHECK(std::abs(s.x()) + std::abs(s.y()) + std::abs(s.z()) <= 4 * eps);
}

TEST_CASE("policy: unit preconditions are asserts, NaN quaternions give NaN where asserts are off", "[policy]") {
  // rotate, to_rotation_matrix, angular_distance, is_same_rotation: the asserts themselves are
  // tested by the precondition_checks programs. With asserts off a NaN goes through.
#ifdef NDEBUG
  // (Not under -ffast-math: it may fold NaN·0 to 0, docs/input_policy.md.)
  const Quaterniond q(fast_math ? 1.0 : nan_, 0, 0, 0);
  if (!fast_math) {
  CHECK_NAN_PROPAGATES(is_nan(hamilton::rotate(q, Eigen::Vector3d(1, 0, 0))(0)));
  CHECK_NAN_PROPAGATES(is_nan(hamilton::to_rotation_matrix(q)(0, 0)));
  CHECK_NAN_PROPAGATES(is_nan(hamilton::angular_distance(q, unit_q)));
  CHECK_FALSE(hamilton::is_same_rotation(q, unit_q, 1.0));
  const Quaterniond qi(inf_, 0, 0, 0);  // ±∞: NaN (∞·0, ∞ − ∞), never a finite wrong value
  CHECK(!is_finite(hamilton::rotate(qi, Eigen::Vector3d(1, 2, 3))(0)));
  CHECK(!is_finite(hamilton::to_rotation_matrix(qi)(1, 2)));
  // angular_distance's 4·atan2(|a − b|, |a + b|) is 4·atan2(∞, ∞) = π: a meaningless finite
  // value, as for any other non-unit q (the precondition's assert is what catches it).
  CHECK(hamilton::angular_distance(qi, unit_q) == atan2_pi);
  CHECK_FALSE(hamilton::is_same_rotation(qi, unit_q, 1.0));
  }
#endif
  CHECK_NAN_PROPAGATES(is_nan(hamilton::rotate(unit_q, Eigen::Vector3d(nan_, 0, 0))(1)));
}

TEST_CASE("policy: is_approx: false for NaN, for infinities unless within tolerance, and for a NaN tolerance",
          "[policy]") {
  const double n1 = v_nan, n2 = v_nan;  // two loads: -ffast-math folds x - x to 0 for one value
  CHECK_FALSE(hamilton::is_approx(Quaterniond(n1, 0, 0, 0), Quaterniond(n2, 0, 0, 0), 1.0));
  CHECK_FALSE(hamilton::is_approx(unit_q, Quaterniond(n1, 0, 0, 0), inf_));
  // ±∞: ∞ − ∞ is NaN, so equal infinities are not "approximately equal"; an infinite
  // tolerance accepts every finite difference.
  const double i1 = v_inf, i2 = v_inf;
  CHECK_FALSE(hamilton::is_approx(Quaterniond(i1, 0, 0, 0), Quaterniond(i2, 0, 0, 0), inf_));
  CHECK_FALSE(hamilton::is_approx(Quaterniond(i1, 0, 0, 0), unit_q, 1e300));
  CHECK(hamilton::is_approx(unit_q, Quaterniond(-unit_q), inf_));
  // A NaN tolerance accepts nothing, not even equal quaternions.
  CHECK_FALSE(hamilton::is_approx(unit_q, unit_q, nan_));
  CHECK(hamilton::is_approx(unit_q, unit_q, 0.0));
}

TEST_CASE("policy: to_rotation_matrix_nonunit works at any scale whose square is finite", "[policy]") {
  const Eigen::Matrix3d R = hamilton::to_rotation_matrix(unit_q);
  CHECK((hamilton::to_rotation_matrix_nonunit(Quaterniond(unit_q * 1e100)) - R).cwiseAbs().maxCoeff() <= 4 * eps);
  CHECK((hamilton::to_rotation_matrix_nonunit(Quaterniond(unit_q * 1e-100)) - R).cwiseAbs().maxCoeff() <= 4 * eps);
  CHECK(!is_finite(hamilton::to_rotation_matrix_nonunit(Quaterniond(unit_q * huge))(0, 0)));
#ifdef NDEBUG  // a NaN fails the assert q ≠ 0 (NaN > 0 is false) where asserts are on
  CHECK_NAN_PROPAGATES(is_nan(hamilton::to_rotation_matrix_nonunit(Quaterniond(nan_, 0, 0, 0))(1, 1)));
#endif
  CHECK_NAN_PROPAGATES(is_nan(hamilton::to_rotation_matrix_nonunit(Quaterniond(inf_, 0, 0, 0))(1, 1)));  // ∞/∞
  // Small: fine while |q|² is normal (1e-150: |q|² = 1e-300).
  CHECK((hamilton::to_rotation_matrix_nonunit(Quaterniond(unit_q * 1e-150)) - R).cwiseAbs().maxCoeff() <= 4 * eps);
}

TEST_CASE("policy: from_axis_angle takes any finite non-zero axis, NaN or infinite angles give NaN", "[policy]") {
  const Quaterniond q = hamilton::from_axis_angle(Eigen::Vector3d(1, 2, 3), 0.7);
  CHECK(hamilton::is_approx(hamilton::from_axis_angle(Eigen::Vector3d(1e300, 2e300, 3e300), 0.7), q, 2 * eps));
  CHECK(hamilton::is_approx(hamilton::from_axis_angle(Eigen::Vector3d(1e-300, 2e-300, 3e-300), 0.7), q, 2 * eps));
  if (denormals_work()) {  // a denormal axis: exact, its entries multiples of 2^-1074 (1, 2, 3 of them · 2^40)
    const double d = 0x1p-1034;  // denormal
    CHECK(hamilton::is_approx(hamilton::from_axis_angle(Eigen::Vector3d(d, 2 * d, 3 * d), 0.7), q, 2 * eps));
  }
  CHECK_NAN_PROPAGATES(any_nan(hamilton::from_axis_angle(Eigen::Vector3d(1, 0, 0), nan_)));
  CHECK_NAN_PROPAGATES(any_nan(hamilton::from_axis_angle(Eigen::Vector3d(1, 0, 0), inf_)));
  // Huge finite angles: the sine and cosine of the half angle, whatever it is.
  CHECK(std::abs(hamilton::from_axis_angle(Eigen::Vector3d(1, 0, 0), 1e300).norm() - 1) <= 2 * eps);
}

TEST_CASE("policy: to_axis_angle and to_rotation_vector take any finite non-zero scale", "[policy]") {
  const hamilton::AxisAngle<double> aa = hamilton::to_axis_angle(unit_q);
  const Eigen::Vector3d rv = hamilton::to_rotation_vector(unit_q);
  for (const double s : {1e300, 1e-300, 1e200}) {
    INFO("scale " << s);
    const hamilton::AxisAngle<double> as = hamilton::to_axis_angle(Quaterniond(unit_q * s));
    CHECK(std::abs(as.angle - aa.angle) <= 4 * eps);
    CHECK((as.axis - aa.axis).cwiseAbs().maxCoeff() <= 4 * eps);
    CHECK((hamilton::to_rotation_vector(Quaterniond(unit_q * s)) - rv).cwiseAbs().maxCoeff() <= 4 * eps);
  }
  // Denormal coefficients: scaled by a power of two first, so exact for the quaternion they
  // represent (its direction in long double is the reference).
  if (denormals_work()) {
    const Quaterniond d(unit_q * 1e-310);
    const QuatL dl = d.cast<LD>() / d.cast<LD>().norm();
    const LD angle = 2 * std::atan2(std::sqrt(dl.x() * dl.x() + dl.y() * dl.y() + dl.z() * dl.z()), dl.w());
    const hamilton::AxisAngle<double> ad = hamilton::to_axis_angle(d);
    CHECK(std::abs(static_cast<LD>(ad.angle) - angle) <= 4 * eps);
    const Eigen::Vector3d rd = hamilton::to_rotation_vector(d);
    const LD k = angle / std::sqrt(dl.x() * dl.x() + dl.y() * dl.y() + dl.z() * dl.z());
    CHECK(std::abs(static_cast<LD>(rd.x()) - k * dl.x()) <= 4 * eps);
    CHECK(std::abs(static_cast<LD>(rd.y()) - k * dl.y()) <= 4 * eps);
    CHECK(std::abs(static_cast<LD>(rd.z()) - k * dl.z()) <= 4 * eps);
    CHECK(ad.angle != aa.angle);  // the rounding to denormals moved it: a different quaternion
  }
  // The identity (zero vector part): angle 0, axis x; rotation vector 0.
  CHECK(hamilton::to_axis_angle(Quaterniond(2, 0, 0, 0)).angle == 0);
  CHECK(hamilton::to_axis_angle(Quaterniond(2, 0, 0, 0)).axis == Eigen::Vector3d::UnitX());
  CHECK(hamilton::to_rotation_vector(Quaterniond(2, 0, 0, 0)) == Eigen::Vector3d::Zero());
  CHECK_NAN_PROPAGATES(is_nan(hamilton::to_axis_angle(Quaterniond(nan_, 0, 0, 0)).angle));
  CHECK_NAN_PROPAGATES(is_nan(hamilton::to_rotation_vector(Quaterniond(0, nan_, 0, 0)).x()));
  // ±∞: no direction, NaN (not the identity that (∞, 0, 0, 0) would scale to).
  for (const Quaterniond& qi : {Quaterniond(inf_, 0, 0, 0), Quaterniond(0, -inf_, 1, 0)}) {
    CHECK_NAN_PROPAGATES(is_nan(hamilton::to_axis_angle(qi).angle));
    const Eigen::Vector3d r = hamilton::to_rotation_vector(qi);
    CHECK_NAN_PROPAGATES((is_nan(r.x()) && is_nan(r.y()) && is_nan(r.z())));
  }
}

TEST_CASE("policy: from_rotation_vector: any finite vector, NaN gives NaN", "[policy]") {
  const Eigen::Vector3d rv(0.3, -0.2, 0.1);
  CHECK(hamilton::from_rotation_vector(Eigen::Vector3d(0, 0, 0)) == Quaterniond::identity());
  CHECK(hamilton::is_approx(hamilton::from_rotation_vector(Eigen::Vector3d(1e-300, 0, 0)),
                            Quaterniond(1, 0.5e-300, 0, 0), 1e-310));
  CHECK(std::abs(hamilton::from_rotation_vector(Eigen::Vector3d(1e200, 1e200, 0)).norm() - 1) <= 4 * eps);
  CHECK_NAN_PROPAGATES(any_nan(hamilton::from_rotation_vector(Eigen::Vector3d(nan_, 0, 0))));
  CHECK_NAN_PROPAGATES(any_nan(hamilton::from_rotation_vector(Eigen::Vector3d(0, -inf_, 0))));
  if (denormals_work()) {  // a denormal vector: w = 1, v = the vector / 2 exactly
    const double d = 0x1p-1060;
    CHECK(hamilton::from_rotation_vector(Eigen::Vector3d(d, -2 * d, 0)) == Quaterniond(1, d / 2, -d, 0));
  }
  CHECK(hamilton::is_approx(hamilton::from_rotation_vector(rv),
                            hamilton::from_axis_angle(rv, rv.norm()), 2 * eps));
}

TEST_CASE("policy: from_rotation_matrix: unchecked, NaN in gives NaN out, never UB", "[policy]") {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  R(1, 2) = nan_;
  CHECK_NAN_PROPAGATES(any_nan(hamilton::from_rotation_matrix(R)));
  R(1, 2) = inf_;
  CHECK(!hamilton::detail::is_finite(hamilton::from_rotation_matrix(R).norm()));
  // Not a rotation: a quaternion comes back, checked_from_rotation_matrix says why not.
  CHECK(is_finite(hamilton::from_rotation_matrix(Eigen::Matrix3d(2 * Eigen::Matrix3d::Identity())).w()));
  std::vector<Eigen::Matrix3d> ms(20, Eigen::Matrix3d::Identity());
  ms[17](0, 0) = nan_;
  std::vector<Quaterniond> out(20);
  hamilton::batch::from_rotation_matrix(ms.data(), 20, out.data());
  CHECK_NAN_PROPAGATES(any_nan(out[17]));
  CHECK(out[16] == Quaterniond::identity());
  // to_euler(R) goes through from_rotation_matrix: NaN angles, no lock.
  R = Eigen::Matrix3d::Identity();
  R(2, 1) = nan_;
  const hamilton::EulerAngles<double> e = hamilton::to_euler(hamilton::EulerSequence::ZYX, R);
  CHECK_NAN_PROPAGATES((is_nan(e[0]) && is_nan(e[1]) && is_nan(e[2])));
  CHECK_NAN_PROPAGATES(!e.gimbal_lock);
  // Zero and huge matrices: a finite quaternion, unchecked.
  const Quaterniond z = hamilton::from_rotation_matrix(Eigen::Matrix3d(Eigen::Matrix3d::Zero()));
  CHECK((is_finite(z.w()) && is_finite(z.x()) && is_finite(z.y()) && is_finite(z.z())));
  const Quaterniond h = hamilton::from_rotation_matrix(Eigen::Matrix3d(huge * Eigen::Matrix3d::Identity()));
  CHECK((is_finite(h.w()) && h.w() > 1));
  if (denormals_work()) {  // denormal entries: as IEEE arithmetic takes them (no scaling)
    const Quaterniond d = hamilton::from_rotation_matrix(Eigen::Matrix3d(denormal * Eigen::Matrix3d::Identity()));
    CHECK(d.w() == 0.5);  // sqrt(1 + 3d)/2 rounds to 1/2
  }
}

TEST_CASE("policy: checked_from_rotation_matrix rejects non-finite, non-orthonormal and reflected matrices",
          "[policy]") {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  R(0, 1) = nan_;
  CHECK_THROWS_WITH(hamilton::checked_from_rotation_matrix(R), Catch::Contains("entry (0, 1) is not finite"));
  R(0, 1) = inf_;
  CHECK_THROWS_WITH(hamilton::checked_from_rotation_matrix(R), Catch::Contains("not finite"));
  CHECK_THROWS_WITH(hamilton::checked_from_rotation_matrix(Eigen::Matrix3d(Eigen::Matrix3d::Zero())),
                    Catch::Contains("not orthonormal"));
  CHECK_THROWS_WITH(hamilton::checked_from_rotation_matrix(Eigen::Matrix3d(Eigen::DiagonalMatrix<double, 3>(1, 1, -1))),
                    Catch::Contains("reflection"));
  // A NaN tolerance accepts nothing.
  CHECK_THROWS_AS(hamilton::checked_from_rotation_matrix(Eigen::Matrix3d(Eigen::Matrix3d::Identity()), nan_),
                  std::invalid_argument);
  // Huge: not orthonormal.
  CHECK_THROWS_WITH(hamilton::checked_from_rotation_matrix(Eigen::Matrix3d(huge * Eigen::Matrix3d::Identity())),
                    Catch::Contains("not orthonormal"));
  // Denormal perturbations: as IEEE (within the tolerance: accepted).
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(1, 0) = denormal;
  CHECK(hamilton::checked_from_rotation_matrix(D).w() == 1.0);
}

TEST_CASE("policy: nearest_rotation: any finite matrix at any scale, non-finite entries throw", "[policy]") {
  Eigen::Matrix3d M;
  M << 0.9, -0.1, 0.05, 0.12, 0.95, -0.2, -0.03, 0.18, 1.02;
  const Quaterniond q = hamilton::nearest_rotation(M);
  CHECK(hamilton::nearest_rotation(Eigen::Matrix3d(M * 0x1p-1000)) == q);  // exact scalings, the same bits
  CHECK(hamilton::nearest_rotation(Eigen::Matrix3d(M * 0x1p+1020)) == q);
  if (denormals_work()) {  // denormal entries keep about 14 bits of M here
    CHECK(hamilton::angular_distance(hamilton::nearest_rotation(Eigen::Matrix3d(M * 0x1p-1060)), q) <= 1e-3);
  } else {  // -ffast-math: they read as 0, the zero matrix
    CHECK(hamilton::nearest_rotation(Eigen::Matrix3d(M * 0x1p-1060)) == Quaterniond::identity());
  }
  CHECK(hamilton::nearest_rotation(Eigen::Matrix3d::Zero()) == Quaterniond::identity());
  M(2, 2) = nan_;
  CHECK_THROWS_AS(hamilton::nearest_rotation(M), std::invalid_argument);
  M(2, 2) = -inf_;
  CHECK_THROWS_AS(hamilton::nearest_rotation(M), std::invalid_argument);
}

TEST_CASE("policy: orthonormality_error propagates NaN, infinite or huge entries give infinity, zero 1",
          "[policy]") {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  CHECK(hamilton::orthonormality_error(R) == 0);
  CHECK(hamilton::orthonormality_error(Eigen::Matrix3d(Eigen::Matrix3d::Zero())) == 1);
  CHECK(hamilton::orthonormality_error(Eigen::Matrix3d(huge * Eigen::Matrix3d::Identity())) == inf_);
  R(0, 1) = inf_;  // ∞ or NaN (∞ − ∞ and ∞·0 where it meets zeros); never finite
  CHECK(!is_finite(hamilton::orthonormality_error(R)));
  R = Eigen::Matrix3d::Identity();
  R(2, 0) = nan_;
  CHECK_NAN_PROPAGATES(is_nan(hamilton::orthonormality_error(R)));
}

TEST_CASE("policy: slerp: any finite t gives a unit quaternion, NaN or infinite t gives NaN", "[policy]") {
  const Quaterniond b = to<double>(QuatL(0.8L, 0.3L, -0.2L, 0.4L).normalized());
  for (const double t : {-1e300, -3.0, 0.0, 0.5, 1.0, 7.0, 1e20, std::numeric_limits<double>::max()}) {
    INFO("t = " << t);
    CHECK(std::abs(hamilton::slerp(unit_q, b, t).norm() - 1) <= 2 * eps);
  }
  CHECK_NAN_PROPAGATES(any_nan(hamilton::slerp(unit_q, b, nan_)));
  CHECK_NAN_PROPAGATES(any_nan(hamilton::slerp(unit_q, b, inf_)));
  CHECK_NAN_PROPAGATES(any_nan(hamilton::slerp(unit_q, b, -inf_)));
  CHECK(hamilton::slerp(unit_q, b, 0.0) == unit_q);
  // Out of [0, 1]: extrapolation on the great circle, q1 (q1* q2)^t (long-double reference).
  for (const double t : {-3.0, 1.5, 7.0}) {
    INFO("t = " << t);
    const QuatL A = unit_q.cast<LD>(), B = b.cast<LD>();
    const QuatL r = A * hamilton::pow(QuatL(A.conjugate() * B), static_cast<LD>(t));
    const Quaterniond s = hamilton::slerp(unit_q, b, t);
    for (int i = 0; i < 4; ++i) CHECK(std::abs(static_cast<LD>(s[i]) - r[i]) <= 4 * std::abs(t) * eps);
  }
  // Beyond 2^52·π/2 rad of t·θ a double carries no angle: q1, exactly, on every path.
  const double far = 0x1p53 * 4;  // t·θ ≈ 1.5·10^16 for θ ≈ 0.4
  CHECK(hamilton::slerp(unit_q, b, far) == unit_q);
  CHECK(hamilton::slerp(unit_q, b, -far) == unit_q);
  std::vector<double> ts = {far, -far, nan_};
  std::vector<Quaterniond> bo(3);
  hamilton::batch::slerp(unit_q, b, ts.data(), 3, bo.data());
  CHECK(bo[0] == unit_q);
  CHECK(bo[1] == unit_q);
  CHECK_NAN_PROPAGATES(any_nan(bo[2]));
  // float: beyond 2^23·π/2 rad.
  const hamilton::Quaternionf uf = unit_q.cast<float>(), bf = b.cast<float>();
  CHECK(hamilton::slerp(uf, bf, 0x1p26f) == uf);
  // Backward stable in between: unit, on the circle through the ends.
  CHECK(std::abs(hamilton::slerp(unit_q, b, 1e9).norm() - 1) <= 2 * eps);
  CHECK(std::abs(hamilton::slerp(uf, bf, 1e5f).norm() - 1) <= 2 * std::numeric_limits<float>::epsilon());
  // Antipodal ends: the shorter arc is either; the result is unit and ends at -b = ±b.
  CHECK(hamilton::slerp(unit_q, Quaterniond(-unit_q), 1.0) == unit_q);
}

TEST_CASE("policy: AttitudeTrajectory rejects bad samples with std::invalid_argument naming them", "[policy]") {
  using Traj = hamilton::AttitudeTrajectory<double>;
  const Quaterniond q = Quaterniond::identity();
  CHECK_THROWS_WITH(Traj({0.0}, {q}), Catch::Contains("at least 2"));
  CHECK_THROWS_WITH(Traj({0.0, 1.0}, {q}), Catch::Contains("sizes must match"));
  CHECK_THROWS_WITH(Traj({0.0, nan_}, {q, q}), Catch::Contains("time 1 is not finite"));
  CHECK_THROWS_WITH(Traj({0.0, inf_}, {q, q}), Catch::Contains("time 1 is not finite"));
  CHECK_THROWS_WITH(Traj({1.0, 1.0}, {q, q}), Catch::Contains("strictly increasing"));
  CHECK_THROWS_WITH(Traj({0.0, 1.0}, {q, Quaterniond(0, 0, 0, 0)}), Catch::Contains("attitude 1 is the zero"));
  CHECK_THROWS_WITH(Traj({0.0, 1.0}, {q, Quaterniond(nan_, 0, 0, 0)}), Catch::Contains("not finite"));
  CHECK_THROWS_WITH(Traj({0.0, 1.0}, {q, Quaterniond(2, 0, 0, 0)}), Catch::Contains("has norm 2"));
  CHECK_THROWS_WITH(Traj({0.0, 1.0}, {q, Quaterniond(huge, 0, 0, 0)}), Catch::Contains("has norm"));
  if (denormals_work()) {
    CHECK_THROWS_WITH(Traj({0.0, denormal}, {q, q}), Catch::Contains("apart"));
  }
  hamilton::TrajectoryOptions<double> o;
  o.norm_tolerance = nan_;  // accepts nothing
  CHECK_THROWS_WITH(Traj({0.0, 1.0}, {q, q}, o), Catch::Contains("tolerance"));
  // A span beyond the largest double (its length overflows).
  CHECK_THROWS_AS(Traj({-1e308, 1e308}, {q, q}), std::invalid_argument);
}

TEST_CASE("policy: AttitudeTrajectory queries: NaN invalid, outside the span as the extrapolation says", "[policy]") {
  const Quaterniond q = Quaterniond::identity(), r = hamilton::from_axis_angle(Eigen::Vector3d::UnitY(), 0.2);
  const hamilton::AttitudeTrajectory<double> none({0.0, 1.0}, {q, r});
  const hamilton::AttitudeTrajectory<double> clamp({0.0, 1.0}, {q, r}, hamilton::Extrapolation::clamp);
  const hamilton::AttitudeTrajectory<double> cv({0.0, 1.0}, {q, r}, hamilton::Extrapolation::constant_velocity);
  for (const auto* t : {&none, &clamp, &cv}) CHECK_THROWS_AS(t->at(nan_), std::invalid_argument);
  CHECK_THROWS_WITH(none.at(1.5), Catch::Contains("outside the span"));
  CHECK(clamp.at(inf_) == r);
  CHECK_THROWS_AS(cv.at(inf_), std::out_of_range);
  CHECK(std::abs(cv.at(1e12).norm() - 1) <= 4 * eps);
  CHECK_THROWS_AS(none.segment_angular_velocity_world(1), std::out_of_range);
  CHECK_THROWS_AS(none.segment_angular_velocity_body(7), std::out_of_range);
  // Constant velocity far out: once the angle overflows, out of range.
  CHECK(std::abs(cv.at(1e308).norm() - 1) <= 4 * eps);  // 0.2 rad/s: 2·10^307 rad, finite
  const hamilton::AttitudeTrajectory<double> fast(
      {0.0, 1.0}, {q, hamilton::from_axis_angle(Eigen::Vector3d::UnitY(), 3.0)}, hamilton::Extrapolation::constant_velocity);
  CHECK_THROWS_AS(fast.at(1.5e308), std::out_of_range);  // half-angle 1.5 rad/s: t·θ overflows
  // The spline's angular velocity and acceleration at a NaN time: std::invalid_argument.
  const hamilton::AttitudeSpline<double> spline({0.0, 1.0, 2.0}, {q, r, q});
  CHECK_THROWS_AS(spline.angular_velocity_world(nan_), std::invalid_argument);
  CHECK_THROWS_AS(spline.angular_velocity_body(nan_), std::invalid_argument);
  CHECK_THROWS_AS(spline.angular_acceleration_body(nan_), std::invalid_argument);
  CHECK_THROWS_AS(spline.angular_velocity_world(3.0), std::out_of_range);
  std::vector<Quaterniond> out(2, Quaterniond(7, 7, 7, 7));
  const std::vector<double> ts = {0.5, nan_};
  CHECK_THROWS_AS(none.sample(ts.data(), 2, out.data()), std::invalid_argument);
  CHECK(out[0] == Quaterniond(7, 7, 7, 7));  // nothing written
}

TEST_CASE("policy: from_euler: NaN or infinite angles give NaN, huge ones their sine and cosine", "[policy]") {
  using hamilton::EulerSequence;
  CHECK_NAN_PROPAGATES(any_nan(hamilton::from_euler(EulerSequence::ZYX, nan_, 0.0, 0.0)));
  CHECK_NAN_PROPAGATES(any_nan(hamilton::from_euler(EulerSequence::XYZ, 0.0, inf_, 0.0)));
  CHECK(std::abs(hamilton::from_euler(EulerSequence::XYX, 1e300, 0.2, -1e300).norm() - 1) <= 4 * eps);
  CHECK_NAN_PROPAGATES(any_nan(hamilton::from_omega_phi_kappa(0.1, nan_, 0.0)));
  CHECK_NAN_PROPAGATES(any_nan(hamilton::from_omega_phi_kappa(0.1, 0.0, -inf_)));
  CHECK_NAN_PROPAGATES(any_nan(hamilton::from_euler_extrinsic(EulerSequence::ZXZ, 0.0, 0.0, nan_)));
  CHECK_NAN_PROPAGATES(any_nan(hamilton::from_euler_extrinsic(EulerSequence::ZXZ, inf_, 0.0, 0.0)));
  // Zero angles: the identity, exactly; denormal ones as IEEE (cos = 1, sin = the half angle).
  CHECK(hamilton::from_euler(EulerSequence::YZX, 0.0, 0.0, 0.0) == Quaterniond::identity());
  CHECK(hamilton::from_omega_phi_kappa(0.0, 0.0, 0.0) == Quaterniond::identity());
  CHECK(hamilton::from_euler_extrinsic(EulerSequence::XZX, 0.0, 0.0, 0.0) == Quaterniond::identity());
  if (denormals_work()) {
    const Quaterniond d = hamilton::from_euler(EulerSequence::ZYX, 0x1p-1060, 0.0, 0.0);
    CHECK(d == Quaterniond(1, 0, 0, 0x1p-1061));
  }
}

TEST_CASE("policy: to_euler: any finite non-zero scale, NaN gives NaN angles, no lock", "[policy]") {
  using hamilton::EulerSequence;
  const hamilton::EulerAngles<double> r = hamilton::to_euler(EulerSequence::ZYX, unit_q);
  for (const double s : {1e300, 1e-300, 1e155}) {
    const hamilton::EulerAngles<double> rs = hamilton::to_euler(EulerSequence::ZYX, Quaterniond(unit_q * s));
    for (std::size_t i = 0; i < 3; ++i) CHECK(std::abs(rs[i] - r[i]) <= 8 * eps);
  }
  // Denormal coefficients: scaled by a power of two first, the same angles as the quaternion
  // they represent.
  if (denormals_work()) {
    const Quaterniond d(unit_q * 1e-310);
    const hamilton::EulerAngles<double> rd = hamilton::to_euler(EulerSequence::ZYX, d);
    const hamilton::EulerAngles<double> rn = hamilton::to_euler(EulerSequence::ZYX, Quaterniond(d * 0x1p1000));
    for (std::size_t i = 0; i < 3; ++i) CHECK(rd[i] == rn[i]);  // 2^1000 d is exact and normal
  }
  const hamilton::EulerAngles<double> n = hamilton::to_euler(EulerSequence::ZYX, Quaterniond(nan_, 0, 0, 0));
  CHECK_NAN_PROPAGATES(is_nan(n[0]));
  if (nan_propagates) CHECK_FALSE(n.gimbal_lock);
  // The other entry points: NaN angles, no lock; ±∞ (no direction): NaN angles, no lock.
  for (const Quaterniond& bad : {Quaterniond(nan_, 0, 0, 0), Quaterniond(0, 0, inf_, 0), Quaterniond(1, -inf_, 0, 0)}) {
    if (!nan_propagates) continue;  // NaN from ∞ is NaN propagation too: not under -ffast-math
    for (const hamilton::EulerAngles<double>& a :
         {hamilton::to_euler(EulerSequence::XYX, bad), hamilton::to_euler_extrinsic(EulerSequence::XYZ, bad),
          hamilton::to_omega_phi_kappa(bad)}) {
      CHECK((is_nan(a[0]) && is_nan(a[1]) && is_nan(a[2])));
      CHECK_FALSE(a.gimbal_lock);
    }
  }
  // The zero quaternion (a precondition): finite angles, meaningless.
  const hamilton::EulerAngles<double> z = hamilton::to_euler(EulerSequence::ZYX, Quaterniond(0, 0, 0, 0));
  for (std::size_t i = 0; i < 3; ++i) CHECK(is_finite(z[i]));
}

TEST_CASE("policy: batch functions: n = 0 writes nothing, elements as the scalar functions", "[policy]") {
  std::vector<Quaterniond> a(1, unit_q), out(1, Quaterniond(7, 7, 7, 7));
  std::vector<double> t(1, 0.5);
  hamilton::batch::multiply(a.data(), a.data(), 0, out.data());
  hamilton::batch::slerp(a.data(), a.data(), t.data(), 0, out.data());
  hamilton::batch::slerp(unit_q, unit_q, t.data(), 0, out.data());
  hamilton::batch::from_rotation_matrix(static_cast<const Eigen::Matrix3d*>(nullptr), 0, out.data());
  CHECK(out[0] == Quaterniond(7, 7, 7, 7));
  std::vector<Eigen::Vector3d> v(1, Eigen::Vector3d(1, 2, 3)), vo(1, Eigen::Vector3d(7, 7, 7));
  std::vector<Eigen::Matrix3d> mo(1, Eigen::Matrix3d::Constant(7));
  hamilton::batch::rotate(unit_q, v.data(), 0, vo.data());
  hamilton::batch::rotate(a.data(), v.data(), 0, vo.data());
  hamilton::batch::to_rotation_matrix(a.data(), 0, mo.data());
  CHECK(vo[0] == Eigen::Vector3d(7, 7, 7));
  CHECK(mo[0] == Eigen::Matrix3d::Constant(7));
  // Element by element as the scalar function: NaN and ∞ where the scalar gives them.
  v[0] = Eigen::Vector3d(inf_, 0, 0);
  hamilton::batch::rotate(unit_q, v.data(), 1, vo.data());
  const Eigen::Vector3d sv = hamilton::rotate(unit_q, v[0]);
  for (int i = 0; i < 3; ++i) CHECK(is_finite(vo[0](i)) == is_finite(sv(i)));
  t[0] = nan_;
  hamilton::batch::slerp(unit_q, unit_q, t.data(), 1, out.data());
  CHECK_NAN_PROPAGATES(any_nan(out[0]));
}

TEST_CASE("policy: geodesy: NaN in, NaN out, infinities non-finite, finite positions finite geodetic", "[policy]") {
  const hamilton::Geodetic<double> bad{nan_, 0.2, 10.0};
  const Eigen::Vector3d x = hamilton::to_ecef(bad);
  CHECK_NAN_PROPAGATES(is_nan(x.x()));
  CHECK_NAN_PROPAGATES(is_nan(hamilton::to_geodetic(Eigen::Vector3d(nan_, 0, 0)).latitude));
  CHECK_NAN_PROPAGATES(any_nan(hamilton::ned_to_ecef(nan_, 0.0)));
  CHECK_NAN_PROPAGATES(any_nan(hamilton::enu_to_ecef(0.0, nan_)));
  if (!fast_math) {
    const hamilton::Geodetic<double> far = hamilton::to_geodetic(Eigen::Vector3d(inf_, 0, 0));
    CHECK(!(is_finite(far.latitude) && is_finite(far.height)));
    CHECK(!is_finite(hamilton::to_ecef(hamilton::Geodetic<double>{0.1, 0.2, inf_}).x()));
  }
  // Every finite position gives finite coordinates: the centre (the axis rule), huge ones.
  const hamilton::Geodetic<double> centre = hamilton::to_geodetic(Eigen::Vector3d(0, 0, 0));
  CHECK(centre.latitude == atan2_pi / 2);
  CHECK(centre.height == -hamilton::Ellipsoid<>::wgs84().semi_minor_axis());
  const hamilton::Geodetic<double> h = hamilton::to_geodetic(Eigen::Vector3d(1e12, -3e12, 2e12));
  CHECK((is_finite(h.latitude) && is_finite(h.longitude) && is_finite(h.height)));
  // Beyond 1.3e151 m the geocentric direction: finite up to the largest doubles, the height +∞
  // only where |x| itself overflows.
  const double big = std::numeric_limits<double>::max();
  const hamilton::Geodetic<double> g1 = hamilton::to_geodetic(Eigen::Vector3d(big / 4, -big / 4, big / 4));
  CHECK((is_finite(g1.latitude) && is_finite(g1.longitude) && is_finite(g1.height)));
  CHECK_THAT(g1.latitude, within_abs(std::atan2(1.0, std::sqrt(2.0)), 1e-15));
  const hamilton::Geodetic<double> g2 = hamilton::to_geodetic(Eigen::Vector3d(big, -big, 1.0));
  CHECK((is_finite(g2.latitude) && is_finite(g2.longitude)));
  CHECK(std::abs(g2.latitude) < 1e-300);
  const hamilton::LocalFrame<double> frame(hamilton::Geodetic<double>{0.8, 0.1, 0.0});
  CHECK_NAN_PROPAGATES(is_nan(frame.to_local(Eigen::Vector3d(nan_, 0, 0)).x()));
}

TEST_CASE("policy: utm and ellipsoid parameters out of range throw std::invalid_argument with a message", "[policy]") {
  const hamilton::Geodetic<double> p{0.8, 0.15, 0.0};
  CHECK_THROWS_AS(hamilton::utm_forward(p, 0, true), std::invalid_argument);
  CHECK_THROWS_AS(hamilton::utm_forward(p, 61, true), std::invalid_argument);
  CHECK_THROWS_AS(hamilton::utm_forward(hamilton::Geodetic<double>{nan_, 0.15, 0.0}, 33, true), std::invalid_argument);
  CHECK_THROWS_AS(hamilton::utm_forward(hamilton::Geodetic<double>{0.2, inf_, 0.0}, 33, true), std::invalid_argument);
  CHECK_THROWS_AS(hamilton::utm_forward(hamilton::Geodetic<double>{1.6, 0.15, 0.0}, 33, true), std::invalid_argument);
  CHECK_THROWS_AS(hamilton::utm_inverse(inf_, 0.0, 33, true), std::invalid_argument);
  const hamilton::Geodetic<double> batch[3] = {p, {0.8, nan_, 0.0}, p};
  hamilton::GridPoint<double> out[3];
  CHECK_THROWS_WITH(hamilton::batch::utm_forward(batch, 3, 33, true, out), Catch::Contains("point 1"));
  CHECK_THROWS_AS(hamilton::batch::utm_forward(batch, 1, 0, true, out), std::invalid_argument);
  const double easting[2] = {500000.0, nan_}, northing[2] = {5e6, 5e6};
  hamilton::Geodetic<double> back[2];
  CHECK_THROWS_WITH(hamilton::batch::utm_inverse(easting, northing, 2, 33, true, back), Catch::Contains("point 1"));
  CHECK_THROWS_AS(hamilton::utm_zone(nan_, 0.0), std::invalid_argument);
  CHECK_THROWS_WITH(hamilton::utm_zone(1.5, 0.0), Catch::Contains("hamilton::utm_zone") && Catch::Contains("UPS"));
  CHECK_THROWS_AS(hamilton::TransverseMercator<double>(hamilton::Ellipsoid<>::wgs84(), -1.0), std::invalid_argument);
  CHECK_THROWS_WITH(hamilton::Ellipsoid<double>(6378137.0, nan_), Catch::Contains("hamilton::Ellipsoid"));
  CHECK_THROWS_AS(hamilton::Ellipsoid<double>(0.0, 0.003), std::invalid_argument);
}

TEST_CASE("policy: las files: std::runtime_error naming the file, std::invalid_argument naming the point, no output on failure",
          "[policy]") {
  const std::string dir = std::string(HAMILTON_TEST_DATA_DIR) + "/pdal/las/";
  CHECK_THROWS_WITH(hamilton::read_las(dir + "garbage_nVariableLength.las"),
                    Catch::StartsWith("hamilton::read_las") && Catch::Contains("garbage_nVariableLength.las"));
  CHECK_THROWS_AS(hamilton::read_las_header(dir + "missing.las"), std::runtime_error);
  const std::string out = "hamilton_policy_" + std::to_string(std::random_device{}()) + ".las";
  {
    hamilton::LasWriter w(out, hamilton::LasWriterOptions());
    hamilton::LasPoint p;
    p.position.y() = nan_;
    CHECK_THROWS_WITH(w.write(&p, 1), Catch::StartsWith("hamilton::LasWriter") && Catch::Contains("point 0"));
  }
  CHECK(!std::ifstream(out).good());
  hamilton::LasWriterOptions legacy;
  legacy.point_format = 3;
  CHECK_THROWS_WITH(hamilton::LasWriter(out, legacy),
                    Catch::StartsWith("hamilton::LasWriter") && Catch::Contains("point format 3"));
  CHECK(!std::ifstream(out + ".tmp").good());
  CHECK(hamilton::read_las(dir + "1.2_0.las").size() == 1);
}

TEST_CASE("policy: sbet readers throw std::runtime_error naming the file and the record", "[policy]") {
  const std::string dir = std::string(HAMILTON_TEST_DATA_DIR) + "/pdal/";
  CHECK_THROWS_WITH(hamilton::read_sbet(dir + "badfile.sbet"),
                    Catch::StartsWith("hamilton::read_sbet") && Catch::Contains("badfile.sbet"));
  CHECK_THROWS_AS(hamilton::read_smrmsg(dir + "missing.smrmsg"), std::runtime_error);
  std::size_t blocks = 0;
  CHECK_THROWS_AS(hamilton::read_sbet_blocks(dir + "badfile.sbet", [&](const hamilton::SbetRecord*, std::size_t) { ++blocks; }),
                  std::runtime_error);
  CHECK(blocks == 0);  // (the size is checked before any record is read)
  CHECK(hamilton::read_sbet(dir + "2-points.sbet").size() == 2);
}

TEST_CASE("policy: sensor returns files: std::runtime_error naming the file, the line and the record", "[policy]") {
  const std::string path = "hamilton_policy_" + std::to_string(std::random_device{}()) + ".csv";
  std::ofstream(path) << "time,x,y,z\n1,2,3,4\n2,3,nan,5\n";
  CHECK_THROWS_WITH(hamilton::read_csv_returns_blocks(
                        path, [](const hamilton::CsvReturnsHeader&) {},
                        [](const hamilton::SensorReturn*, const std::string*, std::size_t) {}),
                    Catch::StartsWith("hamilton::read_csv_returns") && Catch::Contains(path) &&
                        Catch::Contains("line 3 (record 1)"));
  std::ofstream(path, std::ios::binary) << std::string(33, '\0');
  CHECK_THROWS_WITH(hamilton::read_binary_returns_blocks(path, [](const hamilton::SensorReturn*, std::size_t) {}),
                    Catch::StartsWith("hamilton::read_binary_returns") && Catch::Contains(path));
  std::remove(path.c_str());
  CHECK_THROWS_AS(hamilton::read_csv_returns_header(path), std::runtime_error);
}

TEST_CASE("policy: optech csd files: std::runtime_error naming the file and the pulse", "[policy]") {
  const std::string sample = std::string(HAMILTON_TEST_DATA_DIR) + "/pdal/optech/sample.csd";
  CHECK(hamilton::read_optech_csd(sample).size() == 1000);
  CHECK_THROWS_WITH(hamilton::read_optech_csd(std::string(HAMILTON_TEST_DATA_DIR) + "/pdal/2-points.sbet"),
                    Catch::StartsWith("hamilton::read_optech_csd") && Catch::Contains("2-points.sbet"));
  CHECK_THROWS_AS(hamilton::read_optech_csd_header(sample + ".missing"), std::runtime_error);
}

TEST_CASE("policy: uncertainty budgets: std::runtime_error naming the file and the line", "[policy]") {
  const std::string path = "hamilton_policy_" + std::to_string(std::random_device{}()) + ".budget";
  std::ofstream(path) << "range = 0.02\n# ok\nroll = -1\n";
  CHECK_THROWS_WITH(hamilton::read_uncertainty_budget(path), Catch::StartsWith("hamilton::read_uncertainty_budget") &&
                                                                 Catch::Contains(path) && Catch::Contains("line 3"));
  std::ofstream(path) << "range = 0.02\n";
  CHECK(hamilton::read_uncertainty_budget(path).range == 0.02);
  std::remove(path.c_str());
  CHECK_THROWS_AS(hamilton::read_uncertainty_budget(path), std::runtime_error);
}
