// Tests of hamilton/tangent.hpp: exp, log, pow, hat/vee, ⊕/⊖ in both conventions, the
// adjoint, the SO(3) Jacobians and their inverses, integrate. References in
// boost::multiprecision (cpp_bin_float_50; the Jacobians' closed forms in cpp_bin_float_100,
// whose (φ − sin φ)/φ³ keeps 30 digits at φ = 10⁻¹⁷), and the Jacobians also against central
// differences of hamilton's own Exp and Log evaluated in cpp_bin_float_50 (step 10⁻²⁰).
#include <hamilton/tangent.hpp>

#include "support/build_flags.hpp"
#include "support/tolerance.hpp"

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/eigen.hpp>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using boost::multiprecision::cpp_bin_float_100;
using boost::multiprecision::cpp_bin_float_50;
using hamilton::Quaterniond;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using hamilton_test::within_rel;

namespace {

using MP = cpp_bin_float_50;
using MP100 = cpp_bin_float_100;
using QMP = hamilton::Quaternion<MP>;
using VMP = Eigen::Matrix<MP, 3, 1>;
using MMP = Eigen::Matrix<MP100, 3, 3>;

constexpr double eps = std::numeric_limits<double>::epsilon();

// 10⁵ random inputs (the figures in docs/tangent.md) where the build optimises; unoptimised builds
// (CI's sanitizer run, where multiprecision arithmetic is some 30× slower) check the same
// bounds on 5·10³, plus every adversarial input.
#ifdef __OPTIMIZE__
constexpr int random_count = 100000;
#else
constexpr int random_count = 5000;
#endif
const double pi = 3.14159265358979323846;

QMP to_mp(const Quaterniond& q) { return QMP(MP(q.w()), MP(q.x()), MP(q.y()), MP(q.z())); }
VMP to_mp(const Vector3d& v) { return VMP(MP(v.x()), MP(v.y()), MP(v.z())); }

// ∞-norm of (a − b) over `scale`, in eps.
double error_in_eps(const Quaterniond& a, const QMP& b, const MP& scale) {
  MP m = 0;
  for (int i = 0; i < 4; ++i) m = std::max(m, MP(abs(MP(a[i]) - b[i])));
  return static_cast<double>(m / scale) / eps;
}

// exp and log of the definitions, in 50 digits.
QMP exp_reference(const QMP& q) {
  const MP a = sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
  const MP e = exp(q.w());
  const MP k = a > 0 ? MP(e * sin(a) / a) : e;
  return QMP(e * cos(a), k * q.x(), k * q.y(), k * q.z());
}
QMP log_reference(const QMP& q) {
  const MP a = sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
  const MP r = log(q.w() * q.w() + a * a) / 2;
  if (a == 0) return QMP(r, q.w() < 0 ? boost::math::constants::pi<MP>() : MP(0), 0, 0);
  const MP k = atan2(a, q.w()) / a;
  return QMP(r, k * q.x(), k * q.y(), k * q.z());
}

// The closed forms J_r = I − (1 − cos φ)/φ² K + (φ − sin φ)/φ³ K² and J_r⁻¹ = I + K/2 +
// (1/φ² − (1 + cos φ)/(2φ sin φ)) K², in 100 digits (a different arrangement from the library's).
MMP hat100(const Vector3d& t) {
  MMP k;
  k << 0, -MP100(t.z()), MP100(t.y()), MP100(t.z()), 0, -MP100(t.x()), -MP100(t.y()), MP100(t.x()), 0;
  return k;
}
MMP right_jacobian_reference(const Vector3d& t) {
  const MMP k = hat100(t);
  const MP100 phi = sqrt(MP100(t.x()) * t.x() + MP100(t.y()) * t.y() + MP100(t.z()) * t.z());
  if (phi == 0) return MMP::Identity();
  return MMP(MMP::Identity() - ((1 - cos(phi)) / (phi * phi)) * k + ((phi - sin(phi)) / (phi * phi * phi)) * (k * k));
}
MMP right_jacobian_inverse_reference(const Vector3d& t) {
  const MMP k = hat100(t);
  const MP100 phi = sqrt(MP100(t.x()) * t.x() + MP100(t.y()) * t.y() + MP100(t.z()) * t.z());
  if (phi == 0) return MMP::Identity();
  const MP100 c = 1 / (phi * phi) - (1 + cos(phi)) / (2 * phi * sin(phi));
  return MMP(MMP::Identity() + k / 2 + c * (k * k));
}

// Relative ∞-norm error of a 3×3 double matrix, in eps.
double matrix_error(const Matrix3d& m, const MMP& ref) {
  MP100 e = 0, n = 0;
  for (int i = 0; i < 3; ++i) {
    MP100 row_e = 0, row_n = 0;
    for (int j = 0; j < 3; ++j) {
      row_e += abs(MP100(m(i, j)) - ref(i, j));
      row_n += abs(ref(i, j));
    }
    e = std::max(e, row_e);
    n = std::max(n, row_n);
  }
  return static_cast<double>(e / n) / eps;
}

Vector3d random_unit(std::mt19937_64& g) {
  std::normal_distribution<double> n;
  Vector3d v(n(g), n(g), n(g));
  return v / v.norm();
}

// Rotation vectors: random angles in [0, π] and the adversarial ones — 10⁻¹ … 10⁻¹⁷ from 0
// and from π, exactly π (the double nearest), along coordinate axes and random axes.
std::vector<Vector3d> rotation_vectors(int n_random, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0, pi);
  std::vector<Vector3d> out;
  for (int i = 0; i < n_random; ++i) out.push_back(u(g) * random_unit(g));
  std::vector<Vector3d> axes = {Vector3d::UnitX(), Vector3d::UnitY(), Vector3d::UnitZ(), -Vector3d::UnitY()};
  for (int i = 0; i < 4; ++i) axes.push_back(random_unit(g));
  for (const Vector3d& a : axes) {
    out.push_back(Vector3d::Zero());
    out.push_back(pi * a);
    for (int k = 1; k <= 17; ++k) {
      const double d = std::pow(10.0, -k);
      out.push_back(d * a);
      out.push_back((pi - d) * a);
    }
  }
  return out;
}

}  // namespace

TEST_CASE("hat and vee: [v]x w = v x w, vee(hat(v)) = v exactly, vee takes the skew part", "[tangent]") {
  std::mt19937_64 g(1);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int n = 0; n < 1000; ++n) {
    const Vector3d v(u(g), u(g), u(g)), w(u(g), u(g), u(g));
    const Vector3d c(v.y() * w.z() - v.z() * w.y(), v.z() * w.x() - v.x() * w.z(), v.x() * w.y() - v.y() * w.x());
    REQUIRE((hamilton::hat(v) * w - c).cwiseAbs().maxCoeff() <= 4 * eps * 9);
    REQUIRE(hamilton::vee(hamilton::hat(v)) == v);
    REQUIRE((hamilton::hat(v) + hamilton::hat(v).transpose()).isZero(0));
    const Matrix3d s = Vector3d(u(g), u(g), u(g)).asDiagonal();
    REQUIRE((hamilton::vee(Matrix3d(hamilton::hat(v) + s)) - v).cwiseAbs().maxCoeff() <= eps * 4);
  }
}

TEST_CASE("exp and log of quaternions against 50-digit references, any norm, <= 2 eps", "[tangent]") {
  std::mt19937_64 g(2);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_real_distribution<double> scale_exp(-6, 6);
  double worst_exp = 0, worst_exp_far = 0, worst_log = 0, worst_log_unit = 0;
  std::vector<Quaterniond> qs;
  for (int n = 0; n < random_count; ++n) {
    const double s = std::pow(10.0, scale_exp(g));
    qs.emplace_back(s * u(g), s * u(g), s * u(g), s * u(g));
  }
  // Unit quaternions of the adversarial rotation vectors (tiny angles, near and at the half
  // turn), with both signs, and real quaternions of both signs.
  for (const Vector3d& t : rotation_vectors(0, 3)) {
    const Quaterniond q = hamilton::from_rotation_vector(t);
    qs.push_back(q);
    qs.push_back(-q);
  }
  qs.emplace_back(2, 0, 0, 0);
  qs.emplace_back(-0.5, 0, 0, 0);
  qs.emplace_back(1e-300, 1e-300, 0, 0);
  qs.emplace_back(1e300, 0, 1e300, 0);
  for (const Quaterniond& q : qs) {
    const QMP l = log_reference(to_mp(q));
    const Quaterniond ld = hamilton::log(q);
    const double el = error_in_eps(ld, l, l.norm());
    worst_log = std::max(worst_log, el);
    if (std::abs(q.squared_norm() - 1) < 4 * eps) worst_log_unit = std::max(worst_log_unit, el);
    // exp of the log (its argument small enough for a finite exp) and of q itself where finite.
    const Quaterniond e_arg(std::min(ld.w(), 700.0), ld.x(), ld.y(), ld.z());
    const QMP e = exp_reference(to_mp(e_arg));
    worst_exp = std::max(worst_exp, error_in_eps(hamilton::exp(e_arg), e, e.norm()));
    if (std::abs(q.w()) < 700) {
      // exp(q) itself, |v| up to 2·10⁶: cos and sin of |v| move by the rounding of |v|
      // (≤ 1 ulp), so the bound there is (2 + |v|) eps.
      const QMP e2 = exp_reference(to_mp(q));
      const double a = q.vec().norm();
      const double err = error_in_eps(hamilton::exp(q), e2, e2.norm());
      if (a <= pi) worst_exp = std::max(worst_exp, err);
      worst_exp_far = std::max(worst_exp_far, err / (2 + a));
    }
  }
  INFO("exp " << worst_exp << " eps (|v| <= pi; beyond, " << worst_exp_far << " (2 + |v|) eps), log "
              << worst_log << " eps (unit inputs " << worst_log_unit << "), of the result's norm");
  CHECK(worst_exp <= 2.0);
  CHECK(worst_exp_far <= 1.0);
  CHECK(worst_log <= 2.0);
}

// Sophus's SO(3) exp and log (SO3::expAndTheta, SO3Base::logAndTheta of strasdat/Sophus, as
// of 2023), written out from their formulas so that their accuracy can be measured on the same
// inputs: Constants<double>::epsilon() = 1e-10; exp from the series below θ² = ε², else
// cos(θ/2) and sin(θ/2)/θ; log on w ≥ 0 from the series 2/w − (2/3)n²/w³ below n² = ε², else
// θ = 4 atan(n/(w + 1)) (which takes |q| = 1), θ = π for w < ε.
Quaterniond sophus_exp(const Vector3d& t) {
  const double eps_s = 1e-10;
  const double t2 = t.squaredNorm();
  double re, im;
  if (t2 < eps_s * eps_s) {
    re = 1 - t2 / 8 + t2 * t2 / 384;
    im = 0.5 - t2 / 48 + t2 * t2 / 3840;
  } else {
    const double th = std::sqrt(t2);
    re = std::cos(th / 2);
    im = std::sin(th / 2) / th;
  }
  return Quaterniond(re, im * t.x(), im * t.y(), im * t.z());
}
Vector3d sophus_log(const Quaterniond& q) {
  const double eps_s = 1e-10;
  const double n2 = q.vec().squaredNorm(), n = std::sqrt(n2);
  double w = q.w(), sign = 1;
  if (w < 0) {
    sign = -1;
    w = -w;
  }
  double k;
  if (n2 < eps_s * eps_s) {
    k = 2 / w - (2.0 / 3.0) * n2 / (w * w * w);
  } else {
    const double th = w < eps_s ? pi : 4 * std::atan(n / (w + 1));
    k = th / n;
  }
  return Vector3d(k * sign * q.vec());
}

TEST_CASE("SO(3) Exp and Log beside Sophus's formulas on the same inputs, against 50 digits", "[tangent]") {
  // Exp: the unit quaternion of θ, ∞-norm error in eps. Log: of the double quaternion Exp(θ)
  // (an exact input), the rotation vector's ∞-norm error over |θ|, in eps.
  double ours_exp = 0, theirs_exp = 0, ours_log = 0, theirs_log = 0;
  for (const Vector3d& t : rotation_vectors(random_count, 21)) {
    const VMP tm = to_mp(t);
    const MP a = sqrt(tm.squaredNorm());
    const QMP e = a > 0 ? QMP(cos(a / 2), sin(a / 2) / a * tm.x(), sin(a / 2) / a * tm.y(), sin(a / 2) / a * tm.z())
                        : QMP(1, 0, 0, 0);
    ours_exp = std::max(ours_exp, error_in_eps(hamilton::from_rotation_vector(t), e, MP(1)));
    theirs_exp = std::max(theirs_exp, error_in_eps(sophus_exp(t), e, MP(1)));
    const Quaterniond q = hamilton::from_rotation_vector(t);
    if (q.w() <= 0) continue;  // (at π: the two take opposite, equally right, signs)
    const QMP qm = to_mp(q);
    const MP n = sqrt(qm.x() * qm.x() + qm.y() * qm.y() + qm.z() * qm.z());
    if (n == 0) continue;
    const MP k = 2 * atan2(n, qm.w()) / n;
    const VMP ref(k * qm.x(), k * qm.y(), k * qm.z());
    const MP scale = std::max(MP(ref.cwiseAbs().maxCoeff()), MP(1e-300));
    const auto err = [&](const Vector3d& got) {
      MP m = 0;
      for (int i = 0; i < 3; ++i) m = std::max(m, MP(abs(MP(got(i)) - ref(i))));
      return static_cast<double>(m / scale) / eps;
    };
    ours_log = std::max(ours_log, err(hamilton::to_rotation_vector(q)));
    theirs_log = std::max(theirs_log, err(sophus_log(q)));
  }
  INFO("Exp: hamilton " << ours_exp << " eps, Sophus's formulas " << theirs_exp << " eps; Log: hamilton " << ours_log
                        << " eps, Sophus's formulas " << theirs_log << " eps");
  CHECK(ours_exp <= 2);
  CHECK(ours_log <= 2);
  // Exp's sine and cosine are the inline polynomial kernel (≤ 1 ulp) rather than libm's, for
  // speed (1.10x Eigen's time with libm): within a quarter eps of Sophus's
  // libm-based formulas on the same inputs, not below them.
  CHECK(ours_exp <= theirs_exp + 0.25);
  CHECK(ours_log <= theirs_log);
}

TEST_CASE("exp(log q) = q, log of a unit quaternion is (0, theta/2), the factor 2 between the exponentials",
          "[tangent]") {
  for (const Vector3d& t : rotation_vectors(2000, 4)) {
    const Quaterniond q = hamilton::from_rotation_vector(t);
    const Quaterniond l = hamilton::log(q);
    // log(Exp(θ)) = (0; θ/2) to rounding: |scalar part| is of the size of q's own rounding.
    REQUIRE(std::abs(l.w()) <= 2 * eps);
    REQUIRE((l.vec() - t / 2).norm() <= 4 * eps * std::max(1.0, t.norm()));
    // exp((0; θ/2)) = Exp(θ).
    const Quaterniond e = hamilton::exp(Quaterniond(0, t.x() / 2, t.y() / 2, t.z() / 2));
    REQUIRE((e.coeffs() - q.coeffs()).cwiseAbs().maxCoeff() <= 2 * eps);
    REQUIRE((hamilton::exp(l).coeffs() - q.coeffs()).cwiseAbs().maxCoeff() <= 3 * eps);
  }
  // A negative real quaternion: the axis is x, the angle π.
  const Quaterniond l = hamilton::log(Quaterniond(-2, 0, 0, 0));
  CHECK_THAT(l.w(), within_rel(std::log(2.0), 1e-15));
  CHECK_THAT(l.x(), within_rel(pi, 1e-15));
  CHECK(l.y() == 0);
  CHECK(l.z() == 0);
  if constexpr (hamilton_test::nan_propagates) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK(std::isnan(hamilton::exp(Quaterniond(0, nan, 0, 0)).x()));
    CHECK(std::isnan(hamilton::log(Quaterniond(1, 0, nan, 0)).y()));
  }
}

TEST_CASE("pow(q, t) against 50 digits, pow(q, 0) = 1, pow(q, 1) = q, pow(q, 1/2)^2 = q", "[tangent]") {
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> ut(-3, 3);
  double worst = 0, worst_far = 0;
  for (const Vector3d& th : rotation_vectors(random_count, 6)) {
    for (const double sign : {1.0, -1.0}) {
      const Quaterniond q = sign * hamilton::from_rotation_vector(th);
      const double t = ut(g);
      const QMP qm = to_mp(q);
      const QMP l = log_reference(qm);
      const QMP ref = exp_reference(QMP(t * l.w(), t * l.x(), t * l.y(), t * l.z()));
      // q^t moves by t·δφ for an error δφ in q's angle (itself ≤ 1 ulp of π here): the bar is
      // for |t| ≤ 1; beyond, the bound grows as |t|.
      const double e = error_in_eps(hamilton::pow(q, t), ref, MP(1));
      if (std::abs(t) <= 1) worst = std::max(worst, e);
      worst_far = std::max(worst_far, e / std::max(1.0, std::abs(t)));
      REQUIRE(hamilton::pow(q, 0.0) == Quaterniond(1, 0, 0, 0));
      REQUIRE((hamilton::pow(q, 1.0).coeffs() - q.coeffs()).cwiseAbs().maxCoeff() <= 2 * eps);
      const Quaterniond h = hamilton::pow(q, 0.5);
      REQUIRE(((h * h).coeffs() - q.coeffs()).cwiseAbs().maxCoeff() <= 4 * eps);
    }
  }
  INFO("pow: " << worst << " eps for |t| <= 1, " << worst_far << " |t| eps for 1 < |t| <= 3");
  CHECK(worst <= 2.0);
  CHECK(worst_far <= 2.0);
}

TEST_CASE("plus and minus, right and left: the identities, and left = right through the adjoint", "[tangent]") {
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> ua(0, pi * (1 - 1e-9));
  double worst = 0, worst_adjoint = 0;
  for (int n = 0; n < 20000; ++n) {
    const Quaterniond q = hamilton::from_rotation_vector(Vector3d(ua(g) * random_unit(g)));
    const Quaterniond q2 = hamilton::from_rotation_vector(Vector3d(ua(g) * random_unit(g)));
    const Vector3d d = ua(g) * random_unit(g);
    const double scale = std::max(1.0, d.norm());
    worst = std::max(worst, (hamilton::minus_right(hamilton::plus_right(q, d), q) - d).norm() / scale / eps);
    worst = std::max(worst, (hamilton::minus_left(hamilton::plus_left(q, d), q) - d).norm() / scale / eps);
    // plus(q, minus(q2, q)) is q2 as a rotation.
    REQUIRE(hamilton::angular_distance(hamilton::plus_right(q, hamilton::minus_right(q2, q)), q2) <= 8 * eps);
    REQUIRE(hamilton::angular_distance(hamilton::plus_left(q, hamilton::minus_left(q2, q)), q2) <= 8 * eps);
    // q Exp(δ) = Exp(Ad(q) δ) q, and the right difference is the left one taken back by Ad(q)ᵀ.
    worst_adjoint = std::max(worst_adjoint, hamilton::angular_distance(hamilton::plus_right(q, d),
                                                                     hamilton::plus_left(q, Vector3d(hamilton::adjoint(q) * d))) / eps);
  }
  INFO("minus(plus(q, d), q) - d: " << worst << " eps of max(1, |d|); q Exp(d) against Exp(Ad(q) d) q: "
                                       << worst_adjoint << " eps of angle");
  CHECK(worst_adjoint <= 16);
  // Log after two products: a few roundings, absolute (relative to |d| only above 1).
  CHECK(worst <= 8);
}

TEST_CASE("J_r, J_l and inverses against 100-digit closed forms: <= 4 eps relative, near 0 and at pi", "[tangent]") {
  double wr = 0, wl = 0, wri = 0, wli = 0;
  for (const Vector3d& t : rotation_vectors(random_count, 8)) {
    const MMP r = right_jacobian_reference(t), ri = right_jacobian_inverse_reference(t);
    const MMP l = right_jacobian_reference(Vector3d(-t)), li = right_jacobian_inverse_reference(Vector3d(-t));
    wr = std::max(wr, matrix_error(hamilton::right_jacobian(t), r));
    wl = std::max(wl, matrix_error(hamilton::left_jacobian(t), l));
    wri = std::max(wri, matrix_error(hamilton::right_jacobian_inverse(t), ri));
    wli = std::max(wli, matrix_error(hamilton::left_jacobian_inverse(t), li));
    // J_l = J_rᵀ, and J J⁻¹ = I.
    REQUIRE((hamilton::left_jacobian(t) - hamilton::right_jacobian(t).transpose()).cwiseAbs().maxCoeff() <= 2 * eps);
    REQUIRE((hamilton::right_jacobian(t) * hamilton::right_jacobian_inverse(t) - Matrix3d::Identity())
                .cwiseAbs()
                .maxCoeff() <= 16 * eps);
  }
  INFO("J_r " << wr << ", J_l " << wl << ", J_r^-1 " << wri << ", J_l^-1 " << wli << " eps");
  CHECK(wr <= 4);
  CHECK(wl <= 4);
  CHECK(wri <= 4);
  CHECK(wli <= 4);
}

TEST_CASE("the Jacobians against central differences of Exp and Log in 50 digits (step 1e-20)", "[tangent]") {
  // Exp(θ + h e_i) = Exp(θ) Exp(J_r h e_i + O(h²)), so J_r e_i = Log(Exp(θ)* Exp(θ + h e_i))/h to
  // O(h) = 10⁻²⁰; J_l from Exp(θ + h e_i) Exp(θ)*; J_r⁻¹ e_i = (Log(Exp(θ) Exp(h e_i)) − θ)/h.
  const MP h("1e-20");
  double worst = 0;
  for (const Vector3d& t : rotation_vectors(random_count / 300, 9)) {
    if (t.norm() > pi - 1e-15) continue;  // a step across π would wrap Log
    const VMP tm = to_mp(t);
    const QMP e = hamilton::from_rotation_vector(tm);
    const Matrix3d jr = hamilton::right_jacobian(t), jl = hamilton::left_jacobian(t);
    const Matrix3d jri = hamilton::right_jacobian_inverse(t), jli = hamilton::left_jacobian_inverse(t);
    for (int i = 0; i < 3; ++i) {
      const VMP ei = VMP::Unit(i);
      const QMP ep = hamilton::from_rotation_vector(VMP(tm + h * ei)), em = hamilton::from_rotation_vector(VMP(tm - h * ei));
      const VMP dr = (hamilton::to_rotation_vector(e.conjugate() * ep) - hamilton::to_rotation_vector(e.conjugate() * em)) / (2 * h);
      const VMP dl = (hamilton::to_rotation_vector(ep * e.conjugate()) - hamilton::to_rotation_vector(em * e.conjugate())) / (2 * h);
      const QMP sp = hamilton::from_rotation_vector(VMP(h * ei)), sm = hamilton::from_rotation_vector(VMP(-h * ei));
      const VMP dri = (hamilton::to_rotation_vector(e * sp) - hamilton::to_rotation_vector(e * sm)) / (2 * h);
      const VMP dli = (hamilton::to_rotation_vector(sp * e) - hamilton::to_rotation_vector(sm * e)) / (2 * h);
      const auto rel = [](const Vector3d& got, const VMP& ref) {
        MP m = 0, n = 0;
        for (int k = 0; k < 3; ++k) {
          m = std::max(m, MP(abs(MP(got(k)) - ref(k))));
          n = std::max(n, MP(abs(ref(k))));
        }
        return static_cast<double>(m / std::max(n, MP(1)));
      };
      worst = std::max({worst, rel(jr.col(i), dr), rel(jl.col(i), dl), rel(jri.col(i), dri), rel(jli.col(i), dli)});
    }
  }
  INFO("worst relative difference: " << worst);
  CHECK(worst <= 1e-12);
}

TEST_CASE("integrate: a constant body rate for dt is q Exp(omega dt), and steps compose", "[tangent]") {
  std::mt19937_64 g(10);
  for (int n = 0; n < 1000; ++n) {
    const Quaterniond q = hamilton::from_rotation_vector(Vector3d(2.0 * random_unit(g)));
    const Vector3d w = 3.0 * random_unit(g);
    // Ten steps of 0.01 equal one of 0.1: a constant rate about a fixed body axis.
    Quaterniond s = q;
    for (int k = 0; k < 10; ++k) s = hamilton::integrate(s, w, 0.01);
    REQUIRE(hamilton::angular_distance(s, hamilton::integrate(q, w, 0.1)) <= 32 * eps);
    // The body rate recovered by minus_right.
    REQUIRE((hamilton::minus_right(hamilton::integrate(q, w, 0.1), q) / 0.1 - w).norm() <= 64 * eps * 3);
  }
}
