// Tests of hamilton/jacobians.hpp: every Jacobian against central differences of hamilton's own
// functions evaluated in cpp_bin_float_50 (step 10⁻²⁰, so truncation 10⁻⁴⁰ and rounding
// 10⁻³⁰), with the perturbation and the difference of the header's convention (right:
// q Exp(δ) and Log(f* f'); left for the left forms), on random inputs and on arcs 10⁻¹ … 10⁻¹⁷
// from 0 and 10⁻¹ … 10⁻¹² from the half turn. Bar: ≤ 10⁻¹² relative (∞-norm).
#include <hamilton/jacobians.hpp>
#include <hamilton/slerp.hpp>

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/eigen.hpp>
#include "support/random_double.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using boost::multiprecision::cpp_bin_float_50;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using hamilton::Quaterniond;

namespace {

using hamilton_test::random_rotation;
using hamilton_test::random_unit;

using MP = cpp_bin_float_50;
using QMP = hamilton::Quaternion<MP>;
using VMP = Eigen::Matrix<MP, 3, 1>;
using MMP = Eigen::Matrix<MP, 3, Eigen::Dynamic>;

#ifdef __OPTIMIZE__
constexpr int random_count = 300;
#else
constexpr int random_count = 20;  // unoptimised (sanitizer) builds: multiprecision is slow
#endif
const double pi = 3.14159265358979323846;

QMP to_mp_raw(const Quaterniond& q) { return QMP(MP(q.w()), MP(q.x()), MP(q.y()), MP(q.z())); }
// Unit in 50 digits (the functions' precondition, asserted to √eps of the type): a change of
// 10⁻¹⁶ relative in the point, far below the bar.
QMP to_mp(const Quaterniond& q) { return to_mp_raw(q).normalized(); }
VMP to_mp(const Vector3d& v) { return VMP(MP(v.x()), MP(v.y()), MP(v.z())); }

const MP& step() {
  static const MP h("1e-20");
  return h;
}

// The perturbation and the difference of a rotation, on the right (body) or left (world).
QMP perturb(const QMP& q, const VMP& d, bool left) {
  return left ? hamilton::plus_left(q, d) : hamilton::plus_right(q, d);
}
VMP difference(const QMP& a, const QMP& b, bool left) {
  return left ? hamilton::minus_left(a, b) : hamilton::minus_right(a, b);
}
VMP difference(const VMP& a, const VMP& b, bool) { return VMP(a - b); }

// Central differences: column i from the argument moved by ±h e_i.
template <typename F>
MMP fd_wrt_rotation(F f, const Quaterniond& q, bool left = false) {
  const QMP x = to_mp(q);
  const auto f0 = f(x);
  MMP j(3, 3);
  for (int i = 0; i < 3; ++i) {
    const VMP e = step() * VMP::Unit(i);
    j.col(i) = (difference(f(perturb(x, e, left)), f0, left) - difference(f(perturb(x, VMP(-e), left)), f0, left)) /
               (2 * step());
  }
  return j;
}
template <typename F>
MMP fd_wrt_vector(F f, const Vector3d& v, bool left = false) {
  const VMP x = to_mp(v);
  const auto f0 = f(x);
  MMP j(3, 3);
  for (int i = 0; i < 3; ++i) {
    const VMP e = step() * VMP::Unit(i);
    j.col(i) = (difference(f(VMP(x + e)), f0, left) - difference(f(VMP(x - e)), f0, left)) / (2 * step());
  }
  return j;
}

// ‖got − ref‖∞ / ‖ref‖∞; where the derivative is exactly 0 (slerp at t = 1 by q1, as slerp
// returns q2 there exactly), ‖got‖∞ against the unit size of its neighbours.
double relative(const Eigen::MatrixXd& got, const MMP& ref) {
  MP e = 0, n = 0;
  for (Eigen::Index i = 0; i < ref.rows(); ++i) {
    MP re = 0, rn = 0;
    for (Eigen::Index k = 0; k < ref.cols(); ++k) {
      re += abs(MP(got(i, k)) - ref(i, k));
      rn += abs(ref(i, k));
    }
    e = std::max(e, re);
    n = std::max(n, rn);
  }
  if (n == 0) return static_cast<double>(e);
  return static_cast<double>(e / n);
}


// Pairs (q1, q2) with q2 = q1 Exp(τ): τ of random angle, and 10⁻¹ … 10⁻¹⁷ from 0, 10⁻¹ … 10⁻¹²
// from π, and 0, along coordinate axes and random ones.
struct Pair {
  Quaterniond q1, q2;
};
std::vector<Pair> pairs(int n_random, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0, pi);
  std::vector<Pair> out;
  const auto add = [&](const Vector3d& tau) {
    const Quaterniond q1 = random_rotation(g);
    out.push_back({q1, hamilton::plus_right(q1, tau)});
  };
  for (int i = 0; i < n_random; ++i) add(u(g) * random_unit(g));
  std::vector<Vector3d> axes = {Vector3d::UnitX(), Vector3d::UnitY(), -Vector3d::UnitZ(), random_unit(g)};
  for (const Vector3d& a : axes) {
    add(Vector3d::Zero());
    for (int k = 1; k <= 17; ++k) add(std::pow(10.0, -k) * a);
    for (int k = 1; k <= 12; ++k) add((pi - std::pow(10.0, -k)) * a);
  }
  return out;
}

}  // namespace

TEST_CASE("rotate, product and inverse: the Jacobians against 50-digit central differences", "[jacobians]") {
  std::mt19937_64 g(31);
  std::uniform_real_distribution<double> len(0.01, 100);
  double worst = 0;
  for (const Pair& p : pairs(random_count, 1)) {
    const Quaterniond q = p.q1, q2 = p.q2;
    const Vector3d v = len(g) * random_unit(g);
    const QMP q2m = to_mp(q2), qm = to_mp(q);
    const VMP vm = to_mp(v);
    worst = std::max(worst, relative(hamilton::jacobian_rotate_wrt_rotation(q, v),
                                     fd_wrt_rotation([&](const QMP& x) { return VMP(hamilton::rotate(x, vm)); }, q)));
    worst = std::max(worst, relative(hamilton::jacobian_rotate_wrt_vector(q),
                                     fd_wrt_vector([&](const VMP& x) { return VMP(hamilton::rotate(qm, x)); }, v)));
    worst = std::max(worst, relative(hamilton::jacobian_product_wrt_first(q, q2),
                                     fd_wrt_rotation([&](const QMP& x) { return QMP(x * q2m); }, q)));
    worst = std::max(worst, relative(hamilton::jacobian_product_wrt_second(q, q2),
                                     fd_wrt_rotation([&](const QMP& x) { return QMP(qm * x); }, q2)));
    worst = std::max(worst, relative(hamilton::jacobian_inverse(q),
                                     fd_wrt_rotation([&](const QMP& x) { return QMP(x.conjugate()); }, q)));
  }
  INFO("worst relative difference: " << worst);
  CHECK(worst <= 1e-12);
}

TEST_CASE("Log: J_r^-1 and the 3x4 component derivative against 50-digit differences, finite at pi - 1e-12",
          "[jacobians]") {
  double worst = 0, worst_components = 0;
  const MP h = step();
  for (const Pair& p : pairs(random_count, 2)) {
    const Quaterniond q = p.q1.conjugate() * p.q2;  // rotation angle: the pair's
    worst = std::max(worst, relative(hamilton::jacobian_log(q),
                                     fd_wrt_rotation([](const QMP& x) { return hamilton::to_rotation_vector(x); }, q)));
    // By the components, at q, −q and a non-unit multiple (θ is the same for all three).
    for (const double scale : {1.0, -1.0, 3.5}) {
      const Quaterniond qs(scale * q.w(), scale * q.x(), scale * q.y(), scale * q.z());
      const QMP x = to_mp_raw(qs);
      MMP ref(3, 4);
      for (int i = 0; i < 4; ++i) {
        QMP a = x, b = x;
        a[i] += h;
        b[i] -= h;
        ref.col(i) = (hamilton::to_rotation_vector(a) - hamilton::to_rotation_vector(b)) / (2 * h);
      }
      const Eigen::Matrix<double, 3, 4> j = hamilton::jacobian_log_wrt_components(qs);
      worst_components = std::max(worst_components, relative(j, ref));
      // θ does not change along q: the derivative times q vanishes (to rounding of |J| |q|).
      const Vector3d along = j * Eigen::Vector4d(qs.w(), qs.x(), qs.y(), qs.z());
      CHECK(along.lpNorm<Eigen::Infinity>() <= 1e-14 * j.lpNorm<Eigen::Infinity>() * std::abs(scale));
    }
  }
  INFO("worst relative difference: J_r^-1 " << worst << ", components " << worst_components);
  CHECK(worst <= 1e-12);
  CHECK(worst_components <= 1e-12);

  // At π − 10⁻¹² the gradient neither vanishes nor explodes: J_r⁻¹ has eigenvalues 1 along the
  // axis and |(φ/2)(cot(φ/2) ± i)| ≈ π/2 across it, the component form stays of size π/|v|.
  const Vector3d axis = Vector3d(1, -2, 2) / 3;
  const Quaterniond q = hamilton::from_rotation_vector(Vector3d((pi - 1e-12) * axis));
  const Matrix3d j = hamilton::jacobian_log(q);
  CHECK(j.allFinite());
  CHECK((j * axis - axis).norm() <= 1e-12);
  const Vector3d across = Vector3d(2, 2, 1) / 3;
  CHECK(std::abs((j * across).norm() - pi / 2) <= 1e-9);
  const Eigen::Matrix<double, 3, 4> jc = hamilton::jacobian_log_wrt_components(q);
  CHECK(jc.allFinite());
  CHECK(jc.lpNorm<Eigen::Infinity>() <= 10);
  CHECK(jc.lpNorm<Eigen::Infinity>() >= 1);
}

TEST_CASE("slerp: d/dq1, d/dq2 and d/dt against 50-digit differences, arcs near 0 and pi", "[jacobians]") {
  double worst = 0, worst_time = 0;
  const MP h = step();
  for (const Pair& p : pairs(random_count, 3)) {
    const QMP a = to_mp(p.q1), b = to_mp(p.q2);
    for (const double t : {0.0, 0.25, 0.5, 1.0, 1.3, -0.2}) {
      const MP tm(t);
      worst = std::max(worst, relative(hamilton::jacobian_slerp_wrt_first(p.q1, p.q2, t),
                                       fd_wrt_rotation([&](const QMP& x) { return hamilton::slerp(x, b, tm); }, p.q1)));
      worst = std::max(worst, relative(hamilton::jacobian_slerp_wrt_second(p.q1, p.q2, t),
                                       fd_wrt_rotation([&](const QMP& x) { return hamilton::slerp(a, x, tm); }, p.q2)));
      const QMP s0 = hamilton::slerp(a, b, tm);
      MMP ref(3, 1);
      ref.col(0) = (hamilton::minus_right(hamilton::slerp(a, b, MP(tm + h)), s0) -
                    hamilton::minus_right(hamilton::slerp(a, b, MP(tm - h)), s0)) /
                   (2 * h);
      // d/dt = τ = Log(q1* q2): the product q1* q2 rounds to eps absolute, so for arcs below 10⁻⁴
      // τ is eps-accurate absolutely, not relatively (the conditioning of the difference of two
      // nearby attitudes, in every method working in double): measured against max(|τ|, 1).
      const Eigen::Vector3d jt = hamilton::jacobian_slerp_wrt_time(p.q1, p.q2, t);
      MP dt_error = 0;
      for (int k = 0; k < 3; ++k) dt_error = std::max(dt_error, MP(abs(MP(jt(k)) - ref(k, 0))));
      worst_time = std::max(worst_time, static_cast<double>(dt_error / std::max(MP(ref.col(0).cwiseAbs().maxCoeff()), MP(1))));
    }
  }
  INFO("worst relative difference: " << worst << "; d/dt " << worst_time);
  CHECK(worst <= 1e-12);
  CHECK(worst_time <= 1e-15);
  // Limits: (1 − t) I and t I for equal ends; at t = 1 the result does not move with q1.
  const Quaterniond q(0.5, -0.5, 0.5, 0.5);
  CHECK((hamilton::jacobian_slerp_wrt_first(q, q, 0.25) - 0.75 * Matrix3d::Identity()).norm() <= 1e-15);
  CHECK((hamilton::jacobian_slerp_wrt_second(q, q, 0.25) - 0.25 * Matrix3d::Identity()).norm() <= 1e-15);
  const Quaterniond r = hamilton::plus_right(q, Vector3d(0.3, -1.2, 2.0));
  CHECK(hamilton::jacobian_slerp_wrt_first(q, r, 1.0).norm() <= 1e-14);
}

TEST_CASE("plus and minus, right and left: the Jacobians against 50-digit differences", "[jacobians]") {
  double worst = 0;
  for (const Pair& p : pairs(random_count, 4)) {
    const Quaterniond q = p.q1;
    const QMP qm = to_mp(q), q1m = to_mp(p.q1), q2m = to_mp(p.q2);
    const Vector3d d = hamilton::minus_right(p.q2, p.q1);  // the pair's τ, any angle up to π
    const VMP dm = to_mp(d);
    for (const bool left : {false, true}) {
      const auto plus = [left](const QMP& x, const VMP& y) { return left ? hamilton::plus_left(x, y) : hamilton::plus_right(x, y); };
      const auto minus = [left](const QMP& x, const QMP& y) { return left ? hamilton::minus_left(x, y) : hamilton::minus_right(x, y); };
      const Matrix3d jq = left ? hamilton::jacobian_plus_left_wrt_rotation(q, d) : hamilton::jacobian_plus_right_wrt_rotation(q, d);
      const Matrix3d jd = left ? hamilton::jacobian_plus_left_wrt_delta(q, d) : hamilton::jacobian_plus_right_wrt_delta(q, d);
      worst = std::max(worst, relative(jq, fd_wrt_rotation([&](const QMP& x) { return plus(x, dm); }, q, left)));
      worst = std::max(worst, relative(jd, fd_wrt_vector([&](const VMP& x) { return plus(qm, x); }, d, left)));
      // ⊖ of the pair (their difference up to 10⁻¹² from the half turn).
      const Matrix3d j1 = left ? hamilton::jacobian_minus_left_wrt_first(p.q2, p.q1) : hamilton::jacobian_minus_right_wrt_first(p.q2, p.q1);
      const Matrix3d j2 = left ? hamilton::jacobian_minus_left_wrt_second(p.q2, p.q1) : hamilton::jacobian_minus_right_wrt_second(p.q2, p.q1);
      const auto fd_minus = [&](bool first) {
        const QMP x0 = first ? q2m : q1m;
        MMP j(3, 3);
        for (int i = 0; i < 3; ++i) {
          const VMP e = step() * VMP::Unit(i);
          const QMP xp = perturb(x0, e, left), xm = perturb(x0, VMP(-e), left);
          j.col(i) = (first ? VMP(minus(xp, q1m) - minus(xm, q1m)) : VMP(minus(q2m, xp) - minus(q2m, xm))) / (2 * step());
        }
        return j;
      };
      worst = std::max(worst, relative(j1, fd_minus(true)));
      worst = std::max(worst, relative(j2, fd_minus(false)));
    }
  }
  INFO("worst relative difference: " << worst);
  CHECK(worst <= 1e-12);
}

TEST_CASE("the left convention is Ad(f) J Ad(x)^T of the right one", "[jacobians]") {
  std::mt19937_64 g(5);
  for (int i = 0; i < 1000; ++i) {
    const Quaterniond q = random_rotation(g), q2 = random_rotation(g);
    const Vector3d v = random_unit(g) * 3.0, d = random_unit(g) * 2.5;
    const Matrix3d r = hamilton::adjoint(q);
    // rotate: −R[v]× on the right is −[R v]× on the left.
    CHECK((hamilton::jacobian_rotate_wrt_rotation(q, v) * r.transpose() + hamilton::hat(Vector3d(hamilton::rotate(q, v))))
              .lpNorm<Eigen::Infinity>() <= 1e-14);
    // plus: plus_left(q, δ) = plus_right(q, R(q)ᵀ δ), so its left-differenced δ-Jacobian J_l(δ)
    // is Ad(result) J_r(R(q)ᵀ δ) R(q)ᵀ; and q Exp(d) moves with q's left perturbation unchanged.
    const Vector3d db = r.transpose() * d;
    const Matrix3d ao = hamilton::adjoint(hamilton::plus_left(q, d));
    CHECK((ao * hamilton::jacobian_plus_right_wrt_delta(q, db) * r.transpose() - hamilton::jacobian_plus_left_wrt_delta(q, d))
              .lpNorm<Eigen::Infinity>() <= 1e-14);
    CHECK((hamilton::adjoint(hamilton::plus_right(q, d)) * hamilton::jacobian_plus_right_wrt_rotation(q, d) * r.transpose() -
           Matrix3d::Identity())
              .lpNorm<Eigen::Infinity>() <= 1e-14);
    // minus: Log(q2* q) = R(q2)ᵀ Log(q q2*), and J_l⁻¹ = R J_r⁻¹ Rᵀ of the same rotation.
    const Matrix3d a2 = hamilton::adjoint(q2);
    CHECK((hamilton::jacobian_minus_right_wrt_first(q, q2) * r.transpose() -
           a2.transpose() * hamilton::jacobian_minus_left_wrt_first(q, q2))
              .lpNorm<Eigen::Infinity>() <= 1e-13);
  }
}
