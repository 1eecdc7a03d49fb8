// hamilton with Ceres' automatic differentiation: ceres::Jet carried through hamilton's own
// functions (⊕, ⊖, rotate, the product, the inverse, Log, SLERP, exp/log) gives the same
// derivatives as hamilton/jacobians.hpp's closed forms — including at the identity (where
// Log and Exp would take a square root of 0 and a naive implementation returns NaN
// derivatives) and 10⁻¹² from the half turn. Built when Ceres is installed.
#include <hamilton/jacobians.hpp>
#include <hamilton/slerp.hpp>

#include <ceres/jet.h>
#include "support/random_double.hpp"

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/eigen.hpp>
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

using Eigen::Matrix3d;
using Eigen::Vector3d;
using hamilton::Quaterniond;

namespace {

using hamilton_test::random_rotation;
using hamilton_test::random_unit;

using J3 = ceres::Jet<double, 3>;
using QJ = hamilton::Quaternion<J3>;
using VJ = Eigen::Matrix<J3, 3, 1>;
const double pi = 3.14159265358979323846;

QJ constant(const Quaterniond& q) { return QJ(J3(q.w()), J3(q.x()), J3(q.y()), J3(q.z())); }
VJ constant(const Vector3d& v) { return VJ(J3(v.x()), J3(v.y()), J3(v.z())); }
VJ seeded(const Vector3d& v) { return VJ(J3(v.x(), 0), J3(v.y(), 1), J3(v.z(), 2)); }
VJ seeded_zero() { return seeded(Vector3d::Zero()); }

// The 3×3 derivative carried by a 3-vector of jets.
Matrix3d derivative(const VJ& f) {
  Matrix3d j;
  for (int i = 0; i < 3; ++i) j.row(i) = f(i).v.transpose();
  return j;
}

double relative(const Eigen::MatrixXd& got, const Eigen::MatrixXd& ref) {
  REQUIRE(got.allFinite());
  const double n = ref.lpNorm<Eigen::Infinity>();
  return (got - ref).lpNorm<Eigen::Infinity>() / (n > 0 ? n : 1.0);
}


// Arcs: random, 10⁻¹ … 10⁻¹⁷ from 0, 10⁻¹ … 10⁻¹² from π, and exactly 0.
std::vector<Vector3d> arcs(std::mt19937_64& g) {
  std::uniform_real_distribution<double> u(0, pi);
  std::vector<Vector3d> out = {Vector3d::Zero()};
  for (int i = 0; i < 200; ++i) out.push_back(u(g) * random_unit(g));
  for (int k = 1; k <= 17; ++k) out.push_back(std::pow(10.0, -k) * random_unit(g));
  for (int k = 1; k <= 12; ++k) out.push_back((pi - std::pow(10.0, -k)) * random_unit(g));
  return out;
}

}  // namespace

TEST_CASE("Jet through hamilton's functions equals the closed-form Jacobians", "[jet]") {
  std::mt19937_64 g(17);
  double worst = 0;
  const auto track = [&worst](const Eigen::MatrixXd& got, const Eigen::MatrixXd& ref) {
    worst = std::max(worst, relative(got, ref));
  };
  for (const Vector3d& tau : arcs(g)) {
    const Quaterniond q1 = random_rotation(g), q2 = hamilton::plus_right(q1, tau);
    const Vector3d v = 5.0 * random_unit(g);
    const QJ a = constant(q1), b = constant(q2);
    const VJ d = seeded_zero();
    // rotate by a perturbed q, and of a perturbed v
    track(derivative(hamilton::rotate(hamilton::plus_right(a, d), constant(v))), hamilton::jacobian_rotate_wrt_rotation(q1, v));
    track(derivative(hamilton::rotate(a, seeded(v))), hamilton::jacobian_rotate_wrt_vector(q1));
    // product, inverse: the result differenced on the right, at δ = 0 (a Log of the identity)
    const QJ ab = a * b;
    track(derivative(hamilton::minus_right(QJ(hamilton::plus_right(a, d) * b), ab)), hamilton::jacobian_product_wrt_first(q1, q2));
    track(derivative(hamilton::minus_right(QJ(a * hamilton::plus_right(b, d)), ab)), hamilton::jacobian_product_wrt_second(q1, q2));
    track(derivative(hamilton::minus_right(QJ(hamilton::plus_right(a, d).conjugate()), QJ(a.conjugate()))),
          hamilton::jacobian_inverse(q1));
    // Log, of the relative rotation q1* q2 (angle |τ|)
    const Quaterniond r = q1.conjugate() * q2;
    track(derivative(hamilton::to_rotation_vector(hamilton::plus_right(constant(r), d))), hamilton::jacobian_log(r));
    // ⊕ and ⊖, right and left
    track(derivative(hamilton::minus_right(hamilton::plus_right(hamilton::plus_right(a, d), constant(tau)), b)),
          hamilton::jacobian_plus_right_wrt_rotation(q1, tau));
    track(derivative(hamilton::minus_right(hamilton::plus_right(a, seeded(tau)), b)), hamilton::jacobian_plus_right_wrt_delta(q1, tau));
    track(derivative(hamilton::minus_right(hamilton::plus_right(b, d), a)), hamilton::jacobian_minus_right_wrt_first(q2, q1));
    track(derivative(hamilton::minus_right(b, hamilton::plus_right(a, d))), hamilton::jacobian_minus_right_wrt_second(q2, q1));
    const Quaterniond c = hamilton::plus_left(q1, tau);
    const QJ cj = constant(c);
    track(derivative(hamilton::minus_left(hamilton::plus_left(hamilton::plus_left(a, d), constant(tau)), cj)),
          hamilton::jacobian_plus_left_wrt_rotation(q1, tau));
    track(derivative(hamilton::minus_left(hamilton::plus_left(a, seeded(tau)), cj)), hamilton::jacobian_plus_left_wrt_delta(q1, tau));
    track(derivative(hamilton::minus_left(hamilton::plus_left(cj, d), a)), hamilton::jacobian_minus_left_wrt_first(c, q1));
    track(derivative(hamilton::minus_left(cj, hamilton::plus_left(a, d))), hamilton::jacobian_minus_left_wrt_second(c, q1));
    // SLERP by either end and by t
    for (const double t : {0.0, 0.3, 0.5, 0.9, 1.4}) {
      const QJ s = hamilton::slerp(a, b, J3(t));
      track(derivative(hamilton::minus_right(hamilton::slerp(hamilton::plus_right(a, d), b, J3(t)), s)),
            hamilton::jacobian_slerp_wrt_first(q1, q2, t));
      track(derivative(hamilton::minus_right(hamilton::slerp(a, hamilton::plus_right(b, d), J3(t)), s)),
            hamilton::jacobian_slerp_wrt_second(q1, q2, t));
      const VJ dt = hamilton::minus_right(hamilton::slerp(a, b, J3(t, 0)), s);
      // d/dt = τ is eps-accurate absolutely (see test_jacobians), so measured against max(|τ|, 1).
      const Vector3d got(dt(0).v(0), dt(1).v(0), dt(2).v(0));
      const Vector3d ref = hamilton::jacobian_slerp_wrt_time(q1, q2, t);
      worst = std::max(worst, (got - ref).lpNorm<Eigen::Infinity>() / std::max(ref.lpNorm<Eigen::Infinity>(), 1.0));
    }
  }
  INFO("worst relative difference: " << worst);
  CHECK(worst <= 1e-12);
}

TEST_CASE("Jet: the SO(3) Jacobians and the component derivative of Log, at 0 and near pi", "[jet]") {
  std::mt19937_64 g(23);
  double worst = 0;
  for (const Vector3d& theta : arcs(g)) {
    // Exp(θ + δ) = Exp(θ) Exp(J_r δ): J_r from Log(Exp(θ)* Exp(θ + δ)), J_l from the left.
    const QJ e = hamilton::from_rotation_vector(constant(theta));
    const QJ ed = hamilton::from_rotation_vector(VJ(constant(theta) + seeded_zero()));
    worst = std::max(worst, relative(derivative(hamilton::minus_right(ed, e)), hamilton::right_jacobian(theta)));
    worst = std::max(worst, relative(derivative(hamilton::minus_left(ed, e)), hamilton::left_jacobian(theta)));
    worst = std::max(worst, relative(derivative(hamilton::to_rotation_vector(hamilton::plus_right(e, seeded_zero()))),
                                     hamilton::right_jacobian_inverse(theta)));
    // θ by the four raw components (Sophus#269 asked for this at the identity).
    const Quaterniond q = hamilton::from_rotation_vector(theta);
    using J4 = ceres::Jet<double, 4>;
    const hamilton::Quaternion<J4> qj(J4(q.w(), 0), J4(q.x(), 1), J4(q.y(), 2), J4(q.z(), 3));
    const Eigen::Matrix<J4, 3, 1> t = hamilton::to_rotation_vector(qj);
    Eigen::Matrix<double, 3, 4> jc;
    for (int i = 0; i < 3; ++i) jc.row(i) = t(i).v.transpose();
    worst = std::max(worst, relative(jc, hamilton::jacobian_log_wrt_components(q)));
  }
  INFO("worst relative difference: " << worst);
  CHECK(worst <= 1e-12);
  // At the identity exactly: 2/w I by the vector part, 0 by w.
  using J4 = ceres::Jet<double, 4>;
  const hamilton::Quaternion<J4> id(J4(1.0, 0), J4(0.0, 1), J4(0.0, 2), J4(0.0, 3));
  const Eigen::Matrix<J4, 3, 1> t = hamilton::to_rotation_vector(id);
  for (int i = 0; i < 3; ++i) {
    CHECK(t(i).v(0) == 0.0);
    for (int k = 0; k < 3; ++k) CHECK(t(i).v(k + 1) == (i == k ? 2.0 : 0.0));
  }
  // And Exp at 0: the derivative of the vector part is ½ I, of w 0 (not NaN).
  const QJ e0 = hamilton::from_rotation_vector(seeded_zero());
  CHECK(e0.w().v.isZero());
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) CHECK(e0.vec()(i).v(k) == (i == k ? 0.5 : 0.0));
}

TEST_CASE("Jet: quaternion exp and log differentiate as their closed forms, against 50-digit differences", "[jet]") {
  // d exp(q)/dq and d log(q)/dq by jets (double) against central differences of hamilton's
  // exp and log evaluated in cpp_bin_float_50 at h = 10⁻²⁰ (truncation O(h²) = 10⁻⁴⁰,
  // rounding 10⁻⁵⁰/h = 10⁻³⁰: the reference is exact to double), on quaternions of any norm.
  using MP = boost::multiprecision::cpp_bin_float_50;
  std::mt19937_64 g(29);
  std::normal_distribution<double> n;
  using J4 = ceres::Jet<double, 4>;
  double worst = 0;
  const MP h("1e-20");
  for (int k = 0; k < 200; ++k) {
    const Quaterniond q(n(g), n(g), n(g), n(g));
    const hamilton::Quaternion<J4> qj(J4(q.w(), 0), J4(q.x(), 1), J4(q.y(), 2), J4(q.z(), 3));
    const hamilton::Quaternion<J4> e = hamilton::exp(qj), l = hamilton::log(qj);
    Eigen::Matrix4d je, jl, fe, fl;
    for (int i = 0; i < 4; ++i) {
      je.row(i) = e[i].v.transpose();
      jl.row(i) = l[i].v.transpose();
    }
    const hamilton::Quaternion<MP> qm(MP(q.w()), MP(q.x()), MP(q.y()), MP(q.z()));
    for (int c = 0; c < 4; ++c) {
      hamilton::Quaternion<MP> p = qm, m = qm;
      p[c] += h;
      m[c] -= h;
      const hamilton::Quaternion<MP> ep = hamilton::exp(p), em = hamilton::exp(m), lp = hamilton::log(p),
                                     lm = hamilton::log(m);
      for (int i = 0; i < 4; ++i) {
        fe(i, c) = static_cast<double>((ep[i] - em[i]) / (2 * h));
        fl(i, c) = static_cast<double>((lp[i] - lm[i]) / (2 * h));
      }
    }
    worst = std::max({worst, relative(je, fe), relative(jl, fl)});
  }
  INFO("worst relative difference to the 50-digit central difference: " << worst);
  CHECK(worst <= 5e-15);  // 6.2e-16 measured
}
