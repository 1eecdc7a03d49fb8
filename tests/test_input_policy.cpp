// The input policy of docs/input_policy.md, one TEST_CASE per row of its table: what every
// public function does with NaN, ±∞, zero, denormal and huge inputs and with out-of-range
// parameters. Built with -ffast-math as well (test_input_policy_fast_math), where the rows'
// fast-math column applies.
#include <hamilton/hamilton.hpp>

#include "support/build_flags.hpp"
#include "support/reference.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>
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
  std::vector<Quaterniond> x(3, a), y(3, b), out(3);
  hamilton::batch::multiply(x.data(), y.data(), 3, out.data());
  CHECK_NAN_PROPAGATES(any_nan(out[2]));
  // Huge values overflow to ∞ as the IEEE products do.
  CHECK(!is_finite((Quaterniond(huge, 0, 0, 0) * Quaterniond(huge, 0, 0, 0)).w()));
}

TEST_CASE("policy: norm and squared_norm over- and underflow beyond sqrt(max) and sqrt(min)", "[policy]") {
  CHECK(!is_finite(Quaterniond(huge, 0, 0, 0).norm()));
  CHECK(Quaterniond(1e-200, 0, 0, 0).squared_norm() == 0.0);
  CHECK_NAN_PROPAGATES(is_nan(Quaterniond(nan_, 0, 0, 0).norm()));
}

TEST_CASE("policy: checked_normalized throws for zero, NaN, infinity; any finite scale works", "[policy]") {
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
}

TEST_CASE("policy: unit preconditions are asserts; NaN quaternions give NaN where asserts are off", "[policy]") {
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
  }
#endif
  CHECK_NAN_PROPAGATES(is_nan(hamilton::rotate(unit_q, Eigen::Vector3d(nan_, 0, 0))(1)));
  const double n1 = v_nan, n2 = v_nan;  // two loads: -ffast-math folds x - x to 0 for one value
  CHECK_FALSE(hamilton::is_approx(Quaterniond(n1, 0, 0, 0), Quaterniond(n2, 0, 0, 0), 1.0));
}

TEST_CASE("policy: to_rotation_matrix_nonunit works at any scale whose square is finite", "[policy]") {
  const Eigen::Matrix3d R = hamilton::to_rotation_matrix(unit_q);
  CHECK((hamilton::to_rotation_matrix_nonunit(Quaterniond(unit_q * 1e100)) - R).cwiseAbs().maxCoeff() <= 4 * eps);
  CHECK((hamilton::to_rotation_matrix_nonunit(Quaterniond(unit_q * 1e-100)) - R).cwiseAbs().maxCoeff() <= 4 * eps);
  CHECK(!is_finite(hamilton::to_rotation_matrix_nonunit(Quaterniond(unit_q * huge))(0, 0)));
}

TEST_CASE("policy: from_axis_angle takes any finite non-zero axis; NaN or infinite angles give NaN", "[policy]") {
  const Quaterniond q = hamilton::from_axis_angle(Eigen::Vector3d(1, 2, 3), 0.7);
  CHECK(hamilton::is_approx(hamilton::from_axis_angle(Eigen::Vector3d(1e300, 2e300, 3e300), 0.7), q, 2 * eps));
  CHECK(hamilton::is_approx(hamilton::from_axis_angle(Eigen::Vector3d(1e-300, 2e-300, 3e-300), 0.7), q, 2 * eps));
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
  // The identity: angle 0, axis x.
  CHECK(hamilton::to_axis_angle(Quaterniond(2, 0, 0, 0)).angle == 0);
  CHECK(hamilton::to_axis_angle(Quaterniond(2, 0, 0, 0)).axis == Eigen::Vector3d::UnitX());
  CHECK_NAN_PROPAGATES(is_nan(hamilton::to_axis_angle(Quaterniond(nan_, 0, 0, 0)).angle));
}

TEST_CASE("policy: from_rotation_vector: any finite vector; NaN gives NaN", "[policy]") {
  const Eigen::Vector3d rv(0.3, -0.2, 0.1);
  CHECK(hamilton::from_rotation_vector(Eigen::Vector3d(0, 0, 0)) == Quaterniond::identity());
  CHECK(hamilton::is_approx(hamilton::from_rotation_vector(Eigen::Vector3d(1e-300, 0, 0)),
                            Quaterniond(1, 0.5e-300, 0, 0), 1e-310));
  CHECK(std::abs(hamilton::from_rotation_vector(Eigen::Vector3d(1e200, 1e200, 0)).norm() - 1) <= 4 * eps);
  CHECK_NAN_PROPAGATES(any_nan(hamilton::from_rotation_vector(Eigen::Vector3d(nan_, 0, 0))));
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
}

TEST_CASE("policy: checked_from_rotation_matrix rejects non-finite, non-orthonormal and reflected matrices",
          "[policy]") {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  R(0, 1) = nan_;
  CHECK_THROWS_WITH(hamilton::checked_from_rotation_matrix(R), Catch::Contains("not finite"));
  R(0, 1) = inf_;
  CHECK_THROWS_WITH(hamilton::checked_from_rotation_matrix(R), Catch::Contains("not finite"));
  CHECK_THROWS_WITH(hamilton::checked_from_rotation_matrix(Eigen::Matrix3d(Eigen::Matrix3d::Zero())),
                    Catch::Contains("not orthonormal"));
  CHECK_THROWS_WITH(hamilton::checked_from_rotation_matrix(Eigen::Matrix3d(Eigen::DiagonalMatrix<double, 3>(1, 1, -1))),
                    Catch::Contains("reflection"));
  // A NaN tolerance accepts nothing.
  CHECK_THROWS_AS(hamilton::checked_from_rotation_matrix(Eigen::Matrix3d(Eigen::Matrix3d::Identity()), nan_),
                  std::invalid_argument);
}

TEST_CASE("policy: nearest_rotation: any finite matrix at any scale; non-finite entries throw", "[policy]") {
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

TEST_CASE("policy: orthonormality_error propagates NaN", "[policy]") {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  CHECK(hamilton::orthonormality_error(R) == 0);
  R(2, 0) = nan_;
  CHECK_NAN_PROPAGATES(is_nan(hamilton::orthonormality_error(R)));
}

TEST_CASE("policy: slerp: any finite t gives a unit quaternion; NaN or infinite t gives NaN", "[policy]") {
  const Quaterniond b = to<double>(QuatL(0.8L, 0.3L, -0.2L, 0.4L).normalized());
  for (const double t : {-1e300, -3.0, 0.0, 0.5, 1.0, 7.0, 1e20, std::numeric_limits<double>::max()}) {
    INFO("t = " << t);
    CHECK(std::abs(hamilton::slerp(unit_q, b, t).norm() - 1) <= 2 * eps);
  }
  CHECK_NAN_PROPAGATES(any_nan(hamilton::slerp(unit_q, b, nan_)));
  CHECK_NAN_PROPAGATES(any_nan(hamilton::slerp(unit_q, b, inf_)));
  CHECK(hamilton::slerp(unit_q, b, 0.0) == unit_q);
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
  std::vector<Quaterniond> out(2, Quaterniond(7, 7, 7, 7));
  const std::vector<double> ts = {0.5, nan_};
  CHECK_THROWS_AS(none.sample(ts.data(), 2, out.data()), std::invalid_argument);
  CHECK(out[0] == Quaterniond(7, 7, 7, 7));  // nothing written
}

TEST_CASE("policy: from_euler: NaN or infinite angles give NaN; huge ones their sine and cosine", "[policy]") {
  using hamilton::EulerSequence;
  CHECK_NAN_PROPAGATES(any_nan(hamilton::from_euler(EulerSequence::ZYX, nan_, 0.0, 0.0)));
  CHECK_NAN_PROPAGATES(any_nan(hamilton::from_euler(EulerSequence::XYZ, 0.0, inf_, 0.0)));
  CHECK(std::abs(hamilton::from_euler(EulerSequence::XYX, 1e300, 0.2, -1e300).norm() - 1) <= 4 * eps);
}

TEST_CASE("policy: to_euler: any finite non-zero scale; NaN gives NaN angles, no lock", "[policy]") {
  using hamilton::EulerSequence;
  const hamilton::EulerAngles<double> r = hamilton::to_euler(EulerSequence::ZYX, unit_q);
  for (const double s : {1e300, 1e-300, 1e155}) {
    const hamilton::EulerAngles<double> rs = hamilton::to_euler(EulerSequence::ZYX, Quaterniond(unit_q * s));
    for (std::size_t i = 0; i < 3; ++i) CHECK(std::abs(rs[i] - r[i]) <= 8 * eps);
  }
  const hamilton::EulerAngles<double> n = hamilton::to_euler(EulerSequence::ZYX, Quaterniond(nan_, 0, 0, 0));
  CHECK_NAN_PROPAGATES(is_nan(n[0]));
  if (nan_propagates) CHECK_FALSE(n.gimbal_lock);
  // The zero quaternion (a precondition): finite angles, meaningless.
  const hamilton::EulerAngles<double> z = hamilton::to_euler(EulerSequence::ZYX, Quaterniond(0, 0, 0, 0));
  for (std::size_t i = 0; i < 3; ++i) CHECK(is_finite(z[i]));
}

TEST_CASE("policy: batch functions: n = 0 writes nothing; elements as the scalar functions", "[policy]") {
  std::vector<Quaterniond> a(1, unit_q), out(1, Quaterniond(7, 7, 7, 7));
  std::vector<double> t(1, 0.5);
  hamilton::batch::multiply(a.data(), a.data(), 0, out.data());
  hamilton::batch::slerp(a.data(), a.data(), t.data(), 0, out.data());
  hamilton::batch::slerp(unit_q, unit_q, t.data(), 0, out.data());
  hamilton::batch::from_rotation_matrix(static_cast<const Eigen::Matrix3d*>(nullptr), 0, out.data());
  CHECK(out[0] == Quaterniond(7, 7, 7, 7));
  t[0] = nan_;
  hamilton::batch::slerp(unit_q, unit_q, t.data(), 1, out.data());
  CHECK_NAN_PROPAGATES(any_nan(out[0]));
}
