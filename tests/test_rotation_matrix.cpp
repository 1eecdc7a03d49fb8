// Tests of hamilton/rotation_matrix.hpp: q ↔ R accuracy against long-double
// references, round trips, the checked entry point and the nearest rotation.
#include <hamilton/product_matrices.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/rotation_matrix.hpp>

#include "support/accuracy.hpp"
#include "support/build_flags.hpp"
#include "support/tolerance.hpp"

#include <Eigen/SVD>
#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <random>

using hamilton::Quaterniond;
using hamilton::Quaternionf;
using Eigen::Matrix3d;
using Eigen::Matrix3f;
using Eigen::Vector3d;
using namespace hamilton_test;

namespace {
constexpr double eps = std::numeric_limits<double>::epsilon();
const double pi = 3.141592653589793238462643383279502884;

const std::vector<RotationCase>& cases() {
  static const std::vector<RotationCase> c = rotation_cases(100000);
  return c;
}

template <typename T>
Mat3<T> to_matrix(const hamilton::Quaternion<T>& q) {
  return hamilton::to_rotation_matrix(q);
}
template <typename T>
hamilton::Quaternion<T> from_matrix(const Mat3<T>& R) {
  return hamilton::from_rotation_matrix(R);
}
}  // namespace

TEST_CASE("to_rotation_matrix: the seed's r11 ... r33 entry by entry", "[rotation_matrix]") {
  const Quaterniond q = Quaterniond(1, 2, 3, 4).normalized();
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  Matrix3d seed;
  seed << x * x + w * w - z * z - y * y, 2 * x * y - 2 * w * z, 2 * x * z + 2 * w * y,
          2 * x * y + 2 * w * z, y * y - z * z + w * w - x * x, 2 * y * z - 2 * w * x,
          2 * x * z - 2 * w * y, 2 * y * z + 2 * w * x, z * z - y * y - x * x + w * w;
  CHECK((hamilton::to_rotation_matrix(q) - seed).cwiseAbs().maxCoeff() <= 4 * eps);
  CHECK(hamilton::to_rotation_matrix(-q) == hamilton::to_rotation_matrix(q));
}

TEST_CASE("to_rotation_matrix: max |R - R_ref| <= 3 eps", "[rotation_matrix]") {
  const double d = to_matrix_error<double>(cases(), to_matrix<double>);
  const double f = to_matrix_error<float>(cases(), to_matrix<float>);
  const double nd = to_matrix_error<double>(
      cases(), [](const Quaterniond& q) { return hamilton::to_rotation_matrix_nonunit(q); });
  INFO("to_rotation_matrix: " << d << " eps (double), " << f << " eps (float); nonunit form " << nd);
  CHECK(d <= 3);
  CHECK(f <= 3);
  CHECK(nd <= 3);
  // The non-unit form gives the rotation of q/|q| for any scale.
  std::mt19937_64 g(5);
  const Quaterniond q = to<double>(haar_quaternion(g));
  CHECK(max_abs_diff(hamilton::to_rotation_matrix_nonunit(Quaterniond(1e-3 * q)), reference_matrix(q)) <=
        4 * eps);
  CHECK(max_abs_diff(hamilton::to_rotation_matrix_nonunit(Quaterniond(7e5 * q)), reference_matrix(q)) <=
        4 * eps);
}

TEST_CASE("from_rotation_matrix: ||q - q_ref|| <= 2 eps and |‖q‖ - 1| <= 2 eps", "[rotation_matrix]") {
  const FromMatrixError d = from_matrix_error<double>(cases(), from_matrix<double>);
  const FromMatrixError f = from_matrix_error<float>(cases(), from_matrix<float>);
  INFO("from_rotation_matrix: " << d.coefficients << " eps, norm " << d.norm << " eps (double); "
                                << f.coefficients << " eps, norm " << f.norm << " eps (float)");
  CHECK(d.coefficients <= 2);
  CHECK(d.norm <= 2);
  CHECK(f.coefficients <= 2);
  CHECK(f.norm <= 2);
}

TEST_CASE("round trips q -> R -> q and R -> q -> R", "[rotation_matrix]") {
  const FromMatrixError qrq = quaternion_round_trip_error<double>(cases(), to_matrix<double>, from_matrix<double>);
  const double rqr = matrix_round_trip_error<double>(cases(), to_matrix<double>, from_matrix<double>);
  const FromMatrixError qrq_f = quaternion_round_trip_error<float>(cases(), to_matrix<float>, from_matrix<float>);
  const double rqr_f = matrix_round_trip_error<float>(cases(), to_matrix<float>, from_matrix<float>);
  INFO("q->R->q " << qrq.coefficients << " eps (norm " << qrq.norm << "), R->q->R " << rqr << " eps (double); "
                  << qrq_f.coefficients << ", " << rqr_f << " eps (float)");
  CHECK(qrq.coefficients <= 2);
  CHECK(qrq.norm <= 2);
  CHECK(rqr <= 3);
  CHECK(qrq_f.coefficients <= 2);
  // Built -ffast-math, Clang's reassociation and contraction reach 3.09 eps here
  // (docs/input_policy.md, "-ffast-math").
  CHECK(rqr_f <= (fast_math ? 3.5 : 3));
}

TEST_CASE("from_rotation_matrix: option chosen by the largest of the four traces, sign w >= 0",
          "[rotation_matrix]") {
  // Exact half turns: each of the options 2–4 is the only one that works.
  Matrix3d Rx, Ry, Rz;
  Rx << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  Ry << -1, 0, 0, 0, 1, 0, 0, 0, -1;
  Rz << -1, 0, 0, 0, -1, 0, 0, 0, 1;
  CHECK(hamilton::from_rotation_matrix(Rx) == Quaterniond(0, 1, 0, 0));
  CHECK(hamilton::from_rotation_matrix(Ry) == Quaterniond(0, 0, 1, 0));
  CHECK(hamilton::from_rotation_matrix(Rz) == Quaterniond(0, 0, 0, 1));
  CHECK(hamilton::from_rotation_matrix(Matrix3d::Identity()) == Quaterniond(1, 0, 0, 0));
  // Trace near −1: a rotation by π − 1e-9 about (1, 2, 2)/3; w must come out ≥ 0.
  const Vector3d u(1.0 / 3, 2.0 / 3, 2.0 / 3);
  for (const double a : {pi - 1e-9, -(pi - 1e-9), pi + 1e-9}) {
    const Quaterniond q = hamilton::from_axis_angle(u, a);
    const Quaterniond back = hamilton::from_rotation_matrix(hamilton::to_rotation_matrix(q));
    CHECK(back.w() >= 0);
    CHECK(hamilton::is_same_rotation(back, q, 8 * eps));
  }
  // The seed's uncorrected formula √((t + 1)/2) would not give a unit quaternion.
  const Quaterniond q = hamilton::from_rotation_matrix(hamilton::to_rotation_matrix(
      hamilton::from_axis_angle(Vector3d(0.3, -0.2, 0.9), 0.7)));
  CHECK(std::abs(q.norm() - 1) <= 2 * eps);
}

// On AVX-512VL builds (test_rotation_matrix_native) a plain column-major Matrix3d/3f takes the
// branch-free kernel, and a row-major copy or a block of a larger matrix the plain code.
TEST_CASE("from_rotation_matrix: the same quaternion whatever the matrix's storage", "[rotation_matrix]") {
  using RowMajor3d = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
  double worst = 0, worst_f = 0;
  for (const RotationCase& c : cases()) {
    const Matrix3d R = rodrigues(c).cast<double>();
    Eigen::Matrix4d big = Eigen::Matrix4d::Constant(9);
    big.topLeftCorner<3, 3>() = R;
    const Quaterniond a = hamilton::from_rotation_matrix(R);
    const Quaterniond b = hamilton::from_rotation_matrix(RowMajor3d(R));
    const Quaterniond d = hamilton::from_rotation_matrix(big.topLeftCorner<3, 3>());
    REQUIRE(a.w() >= 0);
    worst = std::max({worst, (a.coeffs() - b.coeffs()).cwiseAbs().maxCoeff(),
                      (a.coeffs() - d.coeffs()).cwiseAbs().maxCoeff()});
    const Matrix3f Rf = R.cast<float>();
    const Eigen::Matrix<float, 3, 3, Eigen::RowMajor> Rf_rows = Rf;
    const Quaternionf af = hamilton::from_rotation_matrix(Rf), bf = hamilton::from_rotation_matrix(Rf_rows);
    REQUIRE(af.w() >= 0);
    worst_f = std::max(worst_f, double((af.coeffs() - bf.coeffs()).cwiseAbs().maxCoeff()));
  }
  INFO("largest difference " << worst / eps << " eps (double), "
                             << worst_f / std::numeric_limits<float>::epsilon() << " eps (float)");
  // docs/conventions.md: the kernels are bit-identical to the plain code; under -ffast-math
  // the paths may sum in other orders (docs/input_policy.md: 4 eps, same sign).
  CHECK(worst <= (hamilton_test::fast_math ? 4 * eps : 0.0));
  CHECK(worst_f <= (hamilton_test::fast_math ? 4 * std::numeric_limits<float>::epsilon() : 0.0f));
#if !HAMILTON_HAVE_AVX512VL_KERNELS && !HAMILTON_HAVE_AVX2_KERNELS
  if (hamilton_test::native_build) {
    WARN("SKIPPED in part: this -march build has no R -> q kernel (no AVX2 + FMA or AVX-512VL): plain code on every path");
  }
#endif
}

TEST_CASE("from_rotation_matrix: ties between the four options", "[rotation_matrix]") {
  // 120° about (1, 1, 1)/√3: a permutation matrix, all four options tie; the first (w)
  // is taken and every value is exact.
  Matrix3d P;
  P << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  CHECK(hamilton::from_rotation_matrix(P) == Quaterniond(0.5, 0.5, 0.5, 0.5));
  CHECK(hamilton::from_rotation_matrix(Matrix3f(P.cast<float>())) == Quaternionf(0.5f, 0.5f, 0.5f, 0.5f));
  // Half turns about axes with equal |components|: options x, y (and z) tie, and the
  // components' relative signs must survive the choice.
  for (const Vector3d& axis : {Vector3d(1, -1, 0), Vector3d(1, 1, 0), Vector3d(1, -1, 1), Vector3d(-1, 1, 1),
                              Vector3d(0, 1, -1)}) {
    const Quaterniond q = hamilton::from_axis_angle(axis.normalized(), pi);
    const Quaterniond back = hamilton::from_rotation_matrix(hamilton::to_rotation_matrix(q));
    INFO("axis " << axis.transpose() << ": " << back);
    CHECK(back.w() >= 0);
    CHECK(hamilton::is_same_rotation(back, q, 4 * eps));
    const Quaternionf qf = q.cast<float>();
    const Quaternionf back_f = hamilton::from_rotation_matrix(hamilton::to_rotation_matrix(qf));
    CHECK(hamilton::is_same_rotation(back_f, qf, 4 * std::numeric_limits<float>::epsilon()));
  }
}

TEST_CASE("checked_from_rotation_matrix rejects what is not a rotation", "[rotation_matrix]") {
  Matrix3d R = hamilton::to_rotation_matrix(hamilton::from_axis_angle(Vector3d(1, 2, 3), 1.0));
  CHECK(hamilton::is_same_rotation(hamilton::checked_from_rotation_matrix(R), hamilton::from_rotation_matrix(R), 0));
  Matrix3d nan = R;
  nan(1, 2) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(hamilton::checked_from_rotation_matrix(nan), Catch::Contains("(1, 2) is not finite"));
  Matrix3d inf = R;
  inf(0, 0) = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(hamilton::checked_from_rotation_matrix(inf), std::invalid_argument);
  Matrix3d scaled = 1.001 * R;
  CHECK_THROWS_WITH(hamilton::checked_from_rotation_matrix(scaled), Catch::Contains("not orthonormal"));
  Matrix3d sheared = R;
  sheared(0, 1) += 1e-6;
  CHECK_THROWS_AS(hamilton::checked_from_rotation_matrix(sheared), std::invalid_argument);
  CHECK_NOTHROW(hamilton::checked_from_rotation_matrix(sheared, 1e-5));
  const Matrix3d reflection = -R;
  CHECK_THROWS_WITH(hamilton::checked_from_rotation_matrix(reflection), Catch::Contains("reflection"));
  CHECK_THROWS_AS(hamilton::checked_from_rotation_matrix(Matrix3d::Zero().eval()), std::invalid_argument);
  // Rounding of a true rotation is far inside the default tolerance.
  for (const RotationCase& c : cases()) {
    const Matrix3d Rc = rodrigues(c).cast<double>();
    REQUIRE(hamilton::orthonormality_error(Rc) <= 4 * eps);
  }
  CHECK_THAT(hamilton::default_orthonormality_tolerance<double>(), within_rel(1.49e-8, 0.01));
}

TEST_CASE("nearest_rotation agrees with the SVD projection to 1e-12 rad for noise up to 0.1",
          "[rotation_matrix]") {
  std::mt19937_64 g(31);
  double worst = 0, worst_plain = 0;
  for (const double sigma : {1e-12, 1e-6, 1e-3, 1e-2, 0.05, 0.1}) {
    std::normal_distribution<double> noise(0, sigma);
    for (int n = 0; n < 5000; ++n) {
      const Quaterniond q = to<double>(haar_quaternion(g));
      Matrix3d M = hamilton::to_rotation_matrix(q);
      for (int i = 0; i < 9; ++i) M.data()[i] += noise(g);
      // The SVD reference, with the determinant correction.
      const Eigen::JacobiSVD<Eigen::Matrix<LD, 3, 3>> svd(M.cast<LD>(), Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Matrix<LD, 3, 3> D = Eigen::Matrix<LD, 3, 3>::Identity();
      D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
      const Eigen::Matrix<LD, 3, 3> Rsvd = svd.matrixU() * D * svd.matrixV().transpose();
      const Quaterniond qn = hamilton::nearest_rotation(M);
      REQUIRE(qn.w() >= 0);
      REQUIRE(std::abs(qn.norm() - 1) <= 4 * eps);
      const Quaterniond qsvd = hamilton::from_rotation_matrix(Matrix3d(Rsvd.cast<double>()));
      worst = std::max(worst, hamilton::angular_distance(qn, qsvd));
      // (normalised: M is no rotation, so the plain extraction is not unit either)
      worst_plain = std::max(worst_plain, hamilton::angular_distance(hamilton::from_rotation_matrix(M).normalized(), qsvd));
    }
  }
  INFO("nearest_rotation vs SVD: " << worst << " rad; plain four-branch extraction: " << worst_plain << " rad");
  CHECK(worst <= 1e-12);
  CHECK(worst_plain > 1e-3);  // what the projection is for
  CHECK_THROWS_AS(hamilton::nearest_rotation(Matrix3d::Constant(std::nan(""))), std::invalid_argument);
}
