// Tests of hamilton/alignment.hpp: from_two_vectors against long-double directions and angles
// (10⁻¹⁵ … π − 10⁻¹⁵ and antipodal); align_vectors against scipy 1.10 (data from
// tests/data/make_estimation_reference.py) and, with align_points, against an SVD Kabsch /
// Umeyama solution (Eigen's JacobiSVD) on 10⁴ random problems; the infinite weight by the
// optimality conditions of the constrained problem; bad input.
#include <hamilton/alignment.hpp>
#include <hamilton/rotation_matrix.hpp>

#include "support/build_flags.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/eigen.hpp>
#include "support/random_double.hpp"
#include "support/tolerance.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using Eigen::Matrix3d;
using Eigen::Vector3d;
using hamilton::Quaterniond;
using hamilton_test::within_rel;

namespace {

using hamilton_test::random_rotation;
using hamilton_test::random_unit;

constexpr double eps = std::numeric_limits<double>::epsilon();
const double pi = 3.14159265358979323846;
using V3L = Eigen::Matrix<long double, 3, 1>;
using MP = boost::multiprecision::cpp_bin_float_50;


// The rotation angle between two unit quaternions (the shorter way), in long double.
double angle_between(const Quaterniond& a, const Quaterniond& b) {
  long double d = 0;
  for (int i = 0; i < 4; ++i) d += static_cast<long double>(a[i]) * b[i];
  long double s = 0;
  for (int i = 0; i < 4; ++i) {
    const long double e = static_cast<long double>(a[i]) - (d < 0 ? -1.0L : 1.0L) * b[i];
    s += e * e;
  }
  // |a ∓ b| = 2 sin(θ/4): θ = 4 asin(|a ∓ b|/2), accurate for small angles.
  return static_cast<double>(4 * std::asin(std::sqrt(s) / 2));
}

// The rotation angle from a unit double quaternion to a 50-digit one.
double angle_to(const Quaterniond& a, const hamilton::Quaternion<MP>& b) {
  MP d = 0;
  for (int i = 0; i < 4; ++i) d += MP(a[i]) * b[i];
  MP s = 0;
  for (int i = 0; i < 4; ++i) {
    const MP e = MP(a[i]) - (d < 0 ? -1 : 1) * b[i];
    s += e * e;
  }
  return static_cast<double>(4 * asin(sqrt(s) / 2));
}

// R(q) x in long double from q's double components.
V3L rotate_long(const Quaterniond& q, const V3L& x) {
  const long double w = q.w(), a = q.x(), b = q.y(), c = q.z();
  const V3L u(a, b, c);
  const V3L t = 2 * u.cross(x);
  return x + w * t + u.cross(t);
}

V3L to_long(const Vector3d& v) { return V3L(v.x(), v.y(), v.z()); }

// The SVD solution of Wahba's problem (Kabsch): B = Σ w a bᵀ = U S Vᵀ, R = U diag(1, 1, d) Vᵀ.
Matrix3d kabsch(const Matrix3d& B) {
  Eigen::JacobiSVD<Matrix3d> svd(B, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Matrix3d d = Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

}  // namespace

TEST_CASE("from_two_vectors: u to v within 8 eps, angle equal, for 1e-15 ... pi - 1e-15 and antipodal",
          "[alignment]") {
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> len(-3, 3);
  double worst = 0, worst_angle = 0, worst_eigen = 0;
  int cases = 0;
  bool compare_eigen = true;  // (on the sweep; the special inputs below are ours alone)
  const auto check = [&](const Vector3d& u, const Vector3d& v) {
    const Quaterniond q = hamilton::from_two_vectors(u, v);
    const V3L ul = to_long(u) / to_long(u).norm(), vl = to_long(v) / to_long(v).norm();
    worst = std::max(worst, static_cast<double>((rotate_long(q, ul) - vl).norm()) / eps);
    // Eigen's setFromTwoVectors on the same input, for the comparison (1 + cos θ cancels near π).
    Eigen::Quaterniond e;
    e.setFromTwoVectors(u, v);
    if (compare_eigen) worst_eigen = std::max(worst_eigen, static_cast<double>((rotate_long(Quaterniond(e.w(), e.x(), e.y(), e.z()), ul) - vl).norm()) / eps);
    const long double between = std::atan2(ul.cross(vl).norm(), ul.dot(vl));
    const long double angle = 2 * std::atan2(V3L(q.x(), q.y(), q.z()).norm(), static_cast<long double>(q.w()));
    worst_angle = std::max(worst_angle, static_cast<double>(std::abs(angle - between)) / eps);
    CHECK(std::abs(q.squared_norm() - 1) <= 4 * eps);
    ++cases;
  };
  for (int i = 0; i < 20000; ++i) {
    const Vector3d u = std::pow(10.0, len(g)) * random_unit(g);
    const Vector3d n = random_unit(g).cross(u).normalized();  // ⊥ u
    const Vector3d uh = u.normalized();
    double angle;
    const int k = 1 + i % 15;
    switch (i % 4) {
      case 0: angle = std::pow(10.0, -k); break;
      case 1: angle = pi - std::pow(10.0, -k); break;
      case 2: angle = pi * std::uniform_real_distribution<double>(0, 1)(g); break;
      default: angle = pi; break;  // antipodal (to the rounding of the construction)
    }
    const Vector3d v = std::pow(10.0, len(g)) * (std::cos(angle) * uh + std::sin(angle) * n);
    check(u, v);
  }
  // Exactly antipodal, also along the axes, and exactly parallel.
  compare_eigen = false;
  for (const Vector3d& u : {Vector3d(1, 0, 0), Vector3d(0, -2, 0), Vector3d(0, 0, 5), Vector3d(1, 2, 3), Vector3d(-1e-300, 1e-300, 0)}) {
    check(u, Vector3d(-u));
    check(u, Vector3d(-7.5 * u));
    check(u, u);
    check(u, Vector3d(3 * u));
  }
  // Components near the largest double (their sum, and their squares, overflow).
  const Vector3d huge(1e308, 1e308, -1e308);
  check(huge, Vector3d(-huge));
  check(huge, Vector3d(1e308, -1e308, 0));
  if (hamilton_test::denormals_work()) check(Vector3d(1e-320, 0, 5e-324), huge);  // (-ffast-math flushes denormals to 0)
  INFO(cases << " cases: |R u - v| worst " << worst << " eps, angle worst " << worst_angle << " eps; Eigen's setFromTwoVectors "
              << worst_eigen << " eps");
  CHECK(worst <= 8);
  CHECK(worst < worst_eigen);
  CHECK(worst_angle <= 8);
  // Deterministic: the same antipodal input gives the same rotation, a half turn about an axis
  // perpendicular to u.
  const Quaterniond h = hamilton::from_two_vectors(Vector3d(1, 2, 3), Vector3d(-1, -2, -3));
  CHECK(h == hamilton::from_two_vectors(Vector3d(1, 2, 3), Vector3d(-1, -2, -3)));
  CHECK(h.w() == 0.0);
  CHECK(std::abs(h.vec().dot(Vector3d(1, 2, 3))) <= 4 * eps);
  // Bad input.
  CHECK_THROWS_AS(hamilton::from_two_vectors(Vector3d::Zero(), Vector3d(1, 0, 0)), std::invalid_argument);
  CHECK_THROWS_AS(hamilton::from_two_vectors(Vector3d(1, 0, 0), Vector3d(0, std::nan(""), 0)), std::invalid_argument);
  CHECK_THROWS_AS(hamilton::from_two_vectors(Vector3d(1, 0, 0), Vector3d(0, std::numeric_limits<double>::infinity(), 0)),
                  std::invalid_argument);
}

TEST_CASE("align_vectors against scipy 1.10 and the 50-digit optimum: rotation within 1e-12 rad, rssd, sensitivity",
          "[alignment]") {
  std::ifstream in(std::string(HAMILTON_TEST_DATA_DIR) + "/estimation_scipy.txt");
  REQUIRE(in);
  std::string line;
  int cases = 0;
  double worst_angle = 0, worst_truth = 0, worst_rssd = 0, worst_sensitivity = 0;
  while (std::getline(in, line)) {
    std::istringstream head(line);
    std::string kind, name;
    std::size_t n = 0;
    head >> kind >> name >> n;
    if (kind == "mean") {
      for (std::size_t i = 0; i <= n; ++i) std::getline(in, line);
      continue;
    }
    if (kind != "align") continue;
    std::vector<Vector3d> a(n), b(n);
    std::vector<double> w(n);
    for (std::size_t i = 0; i < n; ++i) {
      in >> a[i].x() >> a[i].y() >> a[i].z() >> b[i].x() >> b[i].y() >> b[i].z() >> w[i];
    }
    Quaterniond q;
    double rssd;
    Matrix3d s;
    in >> q.w() >> q.x() >> q.y() >> q.z() >> rssd;
    for (int i = 0; i < 9; ++i) in >> s(i / 3, i % 3);
    std::getline(in, line);
    const auto r = hamilton::align_vectors(a, b, w);
    INFO(name);
    // The optimum itself, to 40 digits: the q-method in cpp_bin_float_50 on B formed exactly.
    Eigen::Matrix<MP, 3, 3> Bm = Eigen::Matrix<MP, 3, 3>::Zero();
    for (std::size_t i = 0; i < n; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) Bm(j, k) += MP(w[i]) * MP(a[i](j)) * MP(b[i](k));
    const hamilton::Quaternion<MP> best = hamilton::nearest_rotation(Bm);
    const double ours = angle_to(r.rotation, best), theirs = angle_to(q, best);
    const double angle = angle_between(r.rotation, q);
    worst_angle = std::max(worst_angle, angle);
    // The conditioning: B rounded to eps ‖B‖ moves the optimum by up to eps ‖B‖ / λ_min(H),
    // H = tr(S) I − S the Hessian (its eigenvalues the sums of two singular values of B).
    const Matrix3d Bd = Bm.cast<double>();
    const Matrix3d M = hamilton::to_rotation_matrix(r.rotation).transpose() * Bd;
    const Matrix3d S = (M + M.transpose()) / 2;
    const double lambda_min = Eigen::SelfAdjointEigenSolver<Matrix3d>(S.trace() * Matrix3d::Identity() - S).eigenvalues()(0);
    const double conditioning = eps * Bd.norm() / lambda_min;
    INFO("from the optimum: hamilton " << ours << ", scipy " << theirs << " rad; conditioning eps |B|/lambda_min " << conditioning);
    CHECK(ours <= std::max(1e-12, conditioning));
    if (conditioning < 1e-13) worst_truth = std::max(worst_truth, ours);
    // Against scipy: 1e-12 rad, except where scipy's own answer is further than that from the
    // optimum (the nearly collinear set, 1.4e-11: its conditioning) — there closer than scipy.
    if (theirs <= 0.5e-12) {
      CHECK(angle <= 1e-12);
    } else {
      CHECK(ours < theirs);
    }
    // rssd: hamilton sums the residuals; scipy takes √(Σ w(|a|² + |b|²) − 2 Σ sᵢ), which
    // cancels (1e-8 relative on the nearly collinear set, rounding noise ~1e-8 absolute for
    // exact data). Both against the residual of the optimum in 50 digits: hamilton's to 1e-12
    // relative, scipy's to its cancellation bound.
    MP sum = 0, size = 0;
    for (std::size_t i = 0; i < n; ++i) {
      Eigen::Matrix<MP, 3, 1> am(a[i].x(), a[i].y(), a[i].z()), bm(b[i].x(), b[i].y(), b[i].z());
      sum += MP(w[i]) * (am - hamilton::rotate(best, bm)).squaredNorm();
      size += MP(w[i]) * (am.squaredNorm() + bm.squaredNorm());
    }
    const double ref = static_cast<double>(sqrt(sum));
    const double rel = std::abs(r.rssd - ref) / std::max(ref, 1e-300);
    CHECK((rel <= 1e-12 || std::abs(r.rssd - ref) <= 1e-15 * static_cast<double>(sqrt(size))));
    if (ref > 1e-6) worst_rssd = std::max(worst_rssd, rel);
    CHECK(std::abs(rssd * rssd - ref * ref) <= 64 * eps * static_cast<double>(size));
    const double sens = (r.covariance - s).lpNorm<Eigen::Infinity>() / s.lpNorm<Eigen::Infinity>();
    worst_sensitivity = std::max(worst_sensitivity, sens);
    CHECK(sens <= 1e-10);
    ++cases;
  }
  INFO(cases << " cases: from scipy " << worst_angle << " rad, from the optimum " << worst_truth << " rad, rssd "
             << worst_rssd << " relative, sensitivity " << worst_sensitivity << " relative");
  CHECK(cases >= 12);
  CHECK(worst_truth <= 1e-12);
}

TEST_CASE("align_vectors and align_points equal the SVD solution on 1e4 random problems, noise 0 ... 0.1",
          "[alignment]") {
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> nd;
  double worst_vectors = 0, worst_points = 0, worst_translation = 0, worst_scale = 0;
  for (int k = 0; k < 10000; ++k) {
    const std::size_t n = 3 + static_cast<std::size_t>(u(g) * 20);
    const double noise = 0.1 * u(g) * (k % 5 == 0 ? 0 : 1);
    const Quaterniond truth = k % 50 == 0 ? hamilton::from_rotation_vector(Vector3d((pi - 1e-9) * random_unit(g)))
                                          : random_rotation(g);
    const Matrix3d rt = hamilton::to_rotation_matrix(truth);
    const double s_true = 0.5 + 2 * u(g);
    const Vector3d t_true(10 * nd(g), 10 * nd(g), 10 * nd(g));
    std::vector<Vector3d> a(n), b(n), pa(n);
    std::vector<double> w(n);
    Matrix3d B = Matrix3d::Zero();
    double wsum = 0;
    Vector3d ca = Vector3d::Zero(), cb = Vector3d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      b[i] = Vector3d(nd(g), nd(g), nd(g));
      w[i] = 0.1 + u(g);
      a[i] = rt * b[i] + noise * Vector3d(nd(g), nd(g), nd(g));
      pa[i] = s_true * (rt * b[i]) + t_true + noise * Vector3d(nd(g), nd(g), nd(g));
      B += w[i] * a[i] * b[i].transpose();
      wsum += w[i];
      ca += w[i] * pa[i];
      cb += w[i] * b[i];
    }
    const Matrix3d r_svd = kabsch(B);
    const auto r = hamilton::align_vectors(a, b, w);
    worst_vectors = std::max(worst_vectors, angle_between(r.rotation, hamilton::from_rotation_matrix(r_svd)));
    // Umeyama with the SVD: centred cross-covariance, scale = tr(D S)/σ_b².
    ca /= wsum;
    cb /= wsum;
    Matrix3d C = Matrix3d::Zero();
    double var_b = 0;
    for (std::size_t i = 0; i < n; ++i) {
      C += w[i] * (pa[i] - ca) * (b[i] - cb).transpose();
      var_b += w[i] * (b[i] - cb).squaredNorm();
    }
    Eigen::JacobiSVD<Matrix3d> svd(C, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Vector3d d(1, 1, (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0);
    const Matrix3d rp = svd.matrixU() * d.asDiagonal() * svd.matrixV().transpose();
    const double sp = svd.singularValues().dot(d) / var_b;
    const Vector3d tp = ca - sp * rp * cb;
    const auto p = hamilton::align_points(pa, b, w, true);
    worst_points = std::max(worst_points, angle_between(p.rotation, hamilton::from_rotation_matrix(rp)));
    worst_scale = std::max(worst_scale, std::abs(p.scale - sp) / sp);
    worst_translation = std::max(worst_translation, (p.translation - tp).norm() / (1 + tp.norm()));
    // Without scale: the rotation is the same, the scale 1.
    const auto rigid = hamilton::align_points(pa, b, w);
    CHECK(rigid.scale == 1.0);
    CHECK(angle_between(rigid.rotation, p.rotation) <= 1e-12);
  }
  INFO("align_vectors " << worst_vectors << " rad, align_points " << worst_points << " rad, scale " << worst_scale
                        << ", translation " << worst_translation);
  CHECK(worst_vectors <= 1e-12);
  CHECK(worst_points <= 1e-12);
  CHECK(worst_scale <= 1e-12);
  CHECK(worst_translation <= 1e-12);
}

TEST_CASE("align_vectors: one pair, one infinite weight, the residuals and the covariance", "[alignment]") {
  std::mt19937_64 g(13);
  std::normal_distribution<double> nd;
  for (int k = 0; k < 200; ++k) {
    // One pair: the smallest rotation, as from_two_vectors.
    const Vector3d a0 = 2 * random_unit(g), b0 = 0.5 * random_unit(g);
    const auto one = hamilton::align_vectors<double>({a0}, {b0});
    CHECK(angle_between(one.rotation, hamilton::from_two_vectors(b0, a0)) <= 4 * eps);
    // ∞, from the bits (also under -ffast-math)
    CHECK((hamilton::detail::ieee_exponent_all_ones(one.covariance(0, 0)) && !hamilton::detail::is_nan(one.covariance(0, 0))));
    // A single non-zero weight among several: the same.
    const auto single = hamilton::align_vectors<double>({a0, random_unit(g)}, {b0, random_unit(g)}, {1.5, 0.0});
    CHECK(angle_between(single.rotation, one.rotation) <= 4 * eps);

    // An infinite weight: that pair's directions aligned exactly, and about it the rest best
    // fit: the derivative of Σ w a·R b by a rotation about â vanishes, the second derivative
    // is negative (a maximum). And large finite weights approach it like 1/W.
    const Quaterniond truth = random_rotation(g);
    std::vector<Vector3d> a, b;
    std::vector<double> w;
    for (int i = 0; i < 6; ++i) {
      b.push_back(Vector3d(nd(g), nd(g), nd(g)));
      a.push_back(hamilton::rotate(truth, b.back()) + 0.05 * Vector3d(nd(g), nd(g), nd(g)));
      w.push_back(1.0 + i);
    }
    w[2] = std::numeric_limits<double>::infinity();
    const auto r = hamilton::align_vectors(a, b, w);
    const Vector3d n = a[2].normalized();
    CHECK((hamilton::rotate(r.rotation, b[2]).normalized() - n).norm() <= 8 * eps);
    double first = 0, second = 0, scale = 0;
    for (std::size_t i = 0; i < 6; ++i) {
      if (i == 2) continue;
      const Vector3d c = hamilton::rotate(r.rotation, b[i]);
      first += w[i] * a[i].dot(n.cross(c));
      second += w[i] * (a[i].dot(c) - n.dot(a[i]) * n.dot(c));
      scale += w[i] * a[i].norm() * c.norm();
    }
    CHECK(std::abs(first) <= 1e-14 * scale);
    CHECK(second > 0);
    CHECK(hamilton::detail::is_nan(r.covariance(0, 0)));
    double previous = 0.05;
    for (const double big : {1e5, 1e6, 1e7}) {
      std::vector<double> wf = w;
      wf[2] = big;
      const double d = angle_between(hamilton::align_vectors(a, b, wf).rotation, r.rotation);
      CHECK(d <= previous / (big == 1e5 ? 1 : 5));  // shrinking as 1/W
      previous = d;
    }
  }
  // The residuals: rssd² = Σ w |a − R b|², rms² = rssd² / Σ w, exact data gives 0.
  const Quaterniond q = hamilton::from_rotation_vector(Vector3d(0.3, -0.2, 1.1));
  std::vector<Vector3d> a = {Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1), Vector3d(1, 1, 0)};
  std::vector<Vector3d> b(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) b[i] = hamilton::rotate(q.conjugate(), a[i]);
  const auto exact = hamilton::align_vectors(a, b, {1.0, 2.0, 3.0, 4.0});
  CHECK(angle_between(exact.rotation, q) <= 4 * eps);
  CHECK(exact.rssd <= 8 * eps);
  a[0] += Vector3d(0, 0.1, 0);
  const auto off = hamilton::align_vectors(a, b, {1.0, 2.0, 3.0, 4.0});
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (1.0 + static_cast<double>(i)) * (a[i] - hamilton::rotate(off.rotation, b[i])).squaredNorm();
  CHECK_THAT(off.rssd, within_rel(std::sqrt(sum), 1e-14));
  CHECK_THAT(off.rms, within_rel(std::sqrt(sum / 10), 1e-14));
}

TEST_CASE("align_vectors and align_points refuse bad input with a message", "[alignment]") {
  const std::vector<Vector3d> a = {Vector3d(1, 0, 0), Vector3d(0, 1, 0)}, b = a;
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(hamilton::align_vectors<double>({}, {}), Catch::Contains("no vectors"));
  CHECK_THROWS_WITH(hamilton::align_vectors<double>(a, {b[0]}), Catch::Contains("a has 2 vectors and b 1"));
  CHECK_THROWS_WITH(hamilton::align_vectors(a, b, {1.0}), Catch::Contains("1 weights for 2"));
  CHECK_THROWS_WITH(hamilton::align_vectors(a, b, {1.0, -1.0}), Catch::Contains("weight 1 is -1"));
  CHECK_THROWS_WITH(hamilton::align_vectors(a, b, {std::nan(""), 1.0}), Catch::Contains("weight 0"));
  CHECK_THROWS_WITH(hamilton::align_vectors(a, b, {0.0, 0.0}), Catch::Contains("all weights are zero"));
  CHECK_THROWS_WITH(hamilton::align_vectors(a, b, {inf, inf}), Catch::Contains("more than one infinite"));
  CHECK_THROWS_WITH(hamilton::align_vectors<double>({a[0], Vector3d(0, inf, 0)}, b), Catch::Contains("pair 1"));
  CHECK_THROWS_WITH(hamilton::align_vectors<double>({Vector3d::Zero(), a[1]}, b, {inf, 1.0}), Catch::Contains("zero vector"));
  // With an infinite weight no covariance is summed: a non-finite component of another weighted
  // pair (fuzz_estimation's finding, with a denormal weight: a tiny normal one where the build
  // flushes denormals to zero, which would make it a weight 0), or finite sums that overflow.
  const double nan = std::nan("");
  const double tiny = hamilton_test::denormals_work() ? std::numeric_limits<double>::denorm_min() : 1e-300;
  CHECK_THROWS_WITH(hamilton::align_vectors<double>({Vector3d(nan, nan, nan), a[1]}, b, {tiny, inf}), Catch::Contains("pair 0 has a non-finite"));
  CHECK_THROWS_WITH(hamilton::align_vectors<double>({a[0], a[1]}, {Vector3d(0, inf, 1), b[1]}, {1.0, inf}), Catch::Contains("pair 0 has a non-finite"));
  CHECK_NOTHROW(hamilton::align_vectors<double>({Vector3d(nan, 0, 0), a[1], a[0]}, {b[0], b[1], b[0]}, {0.0, inf, 1.0}));  // weight 0: not examined
  const std::vector<Vector3d> big = {Vector3d(1e200, 1e200, 0), Vector3d(-1e200, 1e200, 0), Vector3d(0, 0, 1)};
  CHECK_THROWS_WITH(hamilton::align_vectors<double>(big, big, {1e300, 1e300, inf}), Catch::Contains("overflow"));
  CHECK_THROWS_WITH(hamilton::align_points(a, b, {inf, 1.0}), Catch::Contains("finite"));
  CHECK_THROWS_WITH(hamilton::align_points(a, b, {0.0, 0.0}), Catch::Contains("all weights are zero"));
}
