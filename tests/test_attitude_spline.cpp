// Tests of hamilton/attitude_spline.hpp: agreement with scipy's RotationSpline
// (reference values committed as data, tests/data/make_spline_reference.py), C² continuity
// at the keys, derivatives against central differences of at() in long double, two keys
// equal to SLERP, sampling, extrapolation and validation.
#include <hamilton/attitude_spline.hpp>
#include <hamilton/dispatch.hpp>
#include <hamilton/slerp.hpp>

#include "support/build_flags.hpp"
#include "support/reference.hpp"
#include "support/tolerance.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using hamilton::AttitudeSpline;
using hamilton::Extrapolation;
using hamilton::Quaterniond;
using hamilton::Quaternionf;
using Eigen::Vector3d;
using namespace hamilton_test;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

struct ScipyCase {
  std::string name;
  std::vector<double> key_t;
  std::vector<Quaterniond> key_q;
  std::vector<double> t;
  std::vector<Quaterniond> q;
  std::vector<Vector3d> rate, acceleration;
};

std::vector<ScipyCase> scipy_cases() {
  std::ifstream in(HAMILTON_TEST_DATA_DIR "/rotation_spline_scipy.txt");
  REQUIRE(in.good());
  std::vector<ScipyCase> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream head(line);
    std::string word;
    ScipyCase c;
    std::size_t keys = 0, queries = 0;
    head >> word >> c.name >> keys >> queries;
    REQUIRE(word == "case");
    for (std::size_t i = 0; i < keys; ++i) {
      double t, w, x, y, z;
      in >> t >> w >> x >> y >> z;
      c.key_t.push_back(t);
      c.key_q.push_back(Quaterniond(w, x, y, z));
    }
    for (std::size_t i = 0; i < queries; ++i) {
      double t, w, x, y, z, rx, ry, rz, ax, ay, az;
      in >> t >> w >> x >> y >> z >> rx >> ry >> rz >> ax >> ay >> az;
      c.t.push_back(t);
      c.q.push_back(Quaterniond(w, x, y, z));
      c.rate.emplace_back(rx, ry, rz);
      c.acceleration.emplace_back(ax, ay, az);
    }
    REQUIRE(in.good());
    std::getline(in, line);  // the rest of the last line
    cases.push_back(c);
  }
  REQUIRE(cases.size() == 4);
  return cases;
}

// |a − ref| relative to |ref|, or to `scale` where ref nearly vanishes.
double relative(const Vector3d& a, const Vector3d& ref, double scale) {
  return (a - ref).norm() / std::max(ref.norm(), scale);
}

}  // namespace

TEST_CASE("attitude spline: agrees with scipy's RotationSpline", "[spline]") {
  for (const ScipyCase& c : scipy_cases()) {
    INFO("case " << c.name);
    const AttitudeSpline<double> spline(c.key_t, c.key_q);
    double rate_scale = 0, acc_scale = 0;
    for (std::size_t j = 0; j < c.t.size(); ++j) {
      rate_scale = std::max(rate_scale, c.rate[j].norm());
      acc_scale = std::max(acc_scale, c.acceleration[j].norm());
    }
    double worst_angle = 0, worst_rate = 0, worst_acc = 0;
    for (std::size_t j = 0; j < c.t.size(); ++j) {
      worst_angle = std::max(worst_angle, hamilton::angular_distance(spline.at(c.t[j]), c.q[j].normalized()));
      // Relative to the vector, or to 10^-3 of the case's largest where it nearly vanishes
      // (and for the acceleration of two keys, 0 up to rounding, to the rate squared).
      worst_rate = std::max(worst_rate, relative(spline.angular_velocity_body(c.t[j]), c.rate[j], 1e-3 * rate_scale));
      worst_acc = std::max(worst_acc, relative(spline.angular_acceleration_body(c.t[j]), c.acceleration[j],
                                               std::max(1e-3 * acc_scale, rate_scale * rate_scale)));
    }
    INFO("worst angle " << worst_angle << " rad, rate " << worst_rate << ", acceleration " << worst_acc
                        << " relative; " << spline.solver_iterations() << " iterations");
    // docs/trajectories.md: within 2·10⁻¹⁵ rad of scipy's converged answer (1.05·10⁻¹⁵ measured,
    // the order of scipy's own double rounding), the rate within 10⁻¹³ relative (3.4·10⁻¹⁴)
    // and the acceleration within 10⁻¹⁰ (2.7·10⁻¹¹: scipy's, a difference of rates).
    CHECK(worst_angle <= 2e-15);
    CHECK(worst_rate <= 1e-13);
    CHECK(worst_acc <= 1e-10);
  }
}

namespace {

// Keys of a smooth motion at irregular times, and a rougher random walk, both double.
struct Keys {
  std::vector<double> t;
  std::vector<Quaterniond> q;
};

Keys random_keys(std::uint64_t seed, std::size_t n, double max_step) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> dt(0.05, 0.3), step(0, max_step);
  Keys k;
  Quaterniond cur = to<double>(haar_quaternion(g));
  double t = 10;
  for (std::size_t i = 0; i < n; ++i) {
    k.t.push_back(t);
    k.q.push_back(i % 4 == 1 ? Quaterniond(-cur) : cur);  // signs flipped: the spline does not care
    t += dt(g);
    cur = (cur * hamilton::from_rotation_vector(Vector3d(step(g) * random_unit_vector(g).cast<double>()))).normalized();
  }
  return k;
}

}  // namespace

TEST_CASE("attitude spline: C2 at every interior key, through every key", "[spline]") {
  for (const double max_step : {0.01, 0.5, 1.5}) {
    INFO("steps up to " << max_step << " rad");
    const Keys k = random_keys(101, 40, max_step);
    const AttitudeSpline<double> spline(k.t, k.q);
    for (std::size_t i = 0; i < k.t.size(); ++i) {
      REQUIRE(spline.at(k.t[i]) == spline.attitudes()[i]);
      REQUIRE(hamilton::is_same_rotation(spline.attitudes()[i], k.q[i], 4 * eps));  // normalised again
    }
    double worst_w = 0, worst_a = 0, worst_end = 0;
    for (std::size_t i = 1; i + 1 < k.t.size(); ++i) {
      // Left limit: the last double before t_i, on segment i − 1 at s = 1 − 4e-17;
      // right: t_i itself, segment i at s = 0.
      const double left = std::nextafter(k.t[i], 0.0);
      const Vector3d wl = spline.angular_velocity_body(left), wr = spline.angular_velocity_body(k.t[i]);
      const Vector3d al = spline.angular_acceleration_body(left), ar = spline.angular_acceleration_body(k.t[i]);
      worst_w = std::max(worst_w, (wl - wr).norm() / std::max(wr.norm(), 1e-3));
      worst_a = std::max(worst_a, (al - ar).norm() / std::max(ar.norm(), 1e-3));
      // The cubic reaches the next key at s = 1: within rounding of q_i there, once the turn
      // in the one ulp of time between left and t_i is taken off.
      worst_end = std::max(worst_end, hamilton::angular_distance(spline.at(left), spline.attitudes()[i]) -
                                          wr.norm() * (k.t[i] - left));
    }
    INFO("rate jump " << worst_w << ", acceleration jump " << worst_a << " (relative); end gap " << worst_end / eps
                      << " eps");
    CHECK(worst_w <= 1e-9);
    CHECK(worst_a <= 1e-9);
    CHECK(worst_end <= 8 * eps);
  }
}

TEST_CASE("attitude spline: rate and acceleration are the derivatives of at() (long double differences)", "[spline]") {
  using QL = hamilton::Quaternion<LD>;
  using VL = Eigen::Matrix<LD, 3, 1>;
  const Keys k = random_keys(202, 12, 0.8);
  std::vector<LD> t(k.t.begin(), k.t.end());
  std::vector<QL> q;
  for (const Quaterniond& x : k.q) q.push_back(x.cast<LD>());
  const AttitudeSpline<LD> spline(t, q);
  // Body rate from attitudes h apart: log(q(t − h)* q(t + h))/(2h), error O(h²) (about
  // h²·jerk/|ω| ≈ 10^-10 here) plus rounding (10^-19/h); the acceleration as the central
  // difference of that H apart, error O(H²) + the rate's error/H.
  const LD h = 1e-7L;
  const auto rate_of_at = [&](LD x) {
    return VL(hamilton::to_rotation_vector(QL(spline.at(x - h).conjugate() * spline.at(x + h))) / (2 * h));
  };
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> u(0, 1);
  double worst_w = 0, worst_a = 0;
  for (int n = 0; n < 200; ++n) {
    const std::size_t i = static_cast<std::size_t>(n) % (t.size() - 1);
    const LD x = t[i] + (t[i + 1] - t[i]) * LD(0.05 + 0.9 * u(g));
    const VL w = spline.angular_velocity_body(x);
    const VL w_fd = rate_of_at(x);
    const VL a = spline.angular_acceleration_body(x);
    const LD H = 1e-5L;
    const VL a_fd = (rate_of_at(x + H) - rate_of_at(x - H)) / (2 * H);
    worst_w = std::max(worst_w, static_cast<double>((w - w_fd).norm() / std::max(w.norm(), LD(1e-3))));
    worst_a = std::max(worst_a, static_cast<double>((a - a_fd).norm() / std::max(a.norm(), LD(1e-3))));
    // World frame: the body vectors rotated by q(t).
    const VL ww = spline.angular_velocity_world(x);
    const VL w_world_fd =
        hamilton::to_rotation_vector(QL(spline.at(x + h) * spline.at(x - h).conjugate())) / (2 * h);
    worst_w = std::max(worst_w, static_cast<double>((ww - w_world_fd).norm() / std::max(ww.norm(), LD(1e-3))));
    REQUIRE(std::abs(static_cast<double>(spline.angular_acceleration_world(x).norm() - a.norm())) <= 1e-12 * (1 + static_cast<double>(a.norm())));
  }
  INFO("rate " << worst_w << ", acceleration " << worst_a << " relative to the differences");
  CHECK(worst_w <= 1e-8);
  CHECK(worst_a <= 1e-7);
}

TEST_CASE("attitude spline: two keys give SLERP's constant-rate motion", "[spline]") {
  const Quaterniond a = hamilton::from_rotation_vector(Vector3d(0.1, -0.4, 0.2));
  const Quaterniond b = a * hamilton::from_rotation_vector(Vector3d(0.5, 0.3, -0.9));
  const AttitudeSpline<double> spline(std::vector<double>{2.0, 2.5}, std::vector<Quaterniond>{a, b});
  CHECK(spline.solver_iterations() == 0);
  const Vector3d chord = hamilton::to_rotation_vector(Quaterniond(a.conjugate() * b)) / 0.5;
  for (int i = 0; i <= 50; ++i) {
    const double t = 2.0 + 0.01 * i;
    // Two paths of a few roundings each (the angle between them counts both twice): 4 eps;
    // under Clang's -ffast-math 4.16 was measured (docs/input_policy.md), so 5 there.
    const double apart = hamilton::angular_distance(spline.at(t), hamilton::slerp(a, b, (t - 2.0) / 0.5));
    INFO("t = " << t << ": " << apart / eps << " eps");
    CHECK(apart <= (hamilton_test::fast_math ? 5 : 4) * eps);
    CHECK((spline.angular_velocity_body(t) - chord).norm() <= 8 * eps * chord.norm());
    CHECK(spline.angular_acceleration_body(t).norm() <= 1e-12 * chord.norm());
  }
}

TEST_CASE("attitude spline: sample equals at(), sorted or not, on every dispatch path", "[spline][dispatch]") {
  const Keys k = random_keys(303, 60, 0.6);
  const AttitudeSpline<double> spline(k.t, k.q, Extrapolation::constant_velocity);
  std::vector<hamilton::Quaternionf> qf;
  for (const Quaterniond& x : k.q) qf.push_back(x.cast<float>());
  const AttitudeSpline<float> spline_f(k.t, qf, Extrapolation::constant_velocity);
  std::mt19937_64 g(4);
  std::uniform_real_distribution<double> u(k.t.front() - 0.5, k.t.back() + 0.5);
  std::vector<double> query;
  for (int i = 0; i < 3000; ++i) query.push_back(u(g));
  for (const double t : k.t) query.push_back(t);
  std::vector<double> sorted = query;
  std::sort(sorted.begin(), sorted.end());
  const double tol = eps * (hamilton_test::fast_math ? 8 : 2 * hamilton_test::dispatch_eps);
  const float tol_f = std::numeric_limits<float>::epsilon() * (hamilton_test::fast_math ? 8.f : 2.f * float(hamilton_test::dispatch_eps));
  const hamilton::SimdLevel best = hamilton::simd_level();
  for (const hamilton::SimdLevel level :
       {hamilton::SimdLevel::baseline, hamilton::SimdLevel::avx2, hamilton::SimdLevel::avx512}) {
    hamilton::set_simd_limit(level);
    INFO("simd level " << static_cast<int>(hamilton::simd_level()));
    for (const std::vector<double>* times : {&query, &sorted}) {
      const std::vector<Quaterniond> out = spline.sample(*times);
      const std::vector<hamilton::Quaternionf> out_f = spline_f.sample(*times);
      for (std::size_t i = 0; i < times->size(); ++i) {
        REQUIRE(hamilton::is_approx(out[i], spline.at((*times)[i]), tol));
        REQUIRE(hamilton::is_approx(out_f[i], spline_f.at((*times)[i]), tol_f));
        // Float attitudes (solved in double, coefficients in float) follow the double spline.
        REQUIRE(hamilton::angular_distance(out_f[i].cast<double>().normalized(), out[i]) <= 2e-6);  // unit in double too
      }
    }
  }
  hamilton::set_simd_limit(best);
}

TEST_CASE("attitude spline: extrapolation policies and validation messages", "[spline][input]") {
  const Keys k = random_keys(404, 6, 0.4);
  const AttitudeSpline<double> none(k.t, k.q);
  CHECK_THROWS_AS(none.at(k.t.back() + 1), std::out_of_range);
  CHECK_THROWS_WITH(none.at(k.t.front() - 1), Catch::Contains("outside the span"));
  CHECK_THROWS_AS(none.angular_velocity_body(k.t.back() + 1), std::out_of_range);
  CHECK_THROWS_WITH(none.at(std::nan("")), Catch::Contains("query time is NaN"));
  const AttitudeSpline<double> clamp(k.t, k.q, Extrapolation::clamp);
  CHECK(clamp.at(k.t.back() + 5) == clamp.attitudes().back());
  CHECK(clamp.at(k.t.front() - 5) == clamp.attitudes().front());
  CHECK(clamp.angular_velocity_body(k.t.back() + 5) == Vector3d::Zero());
  const AttitudeSpline<double> cv(k.t, k.q, Extrapolation::constant_velocity);
  // The end rate is the last segment's chord rate (scipy's end condition), and beyond the
  // end the attitude turns on at it.
  const std::size_t n = k.t.size();
  const Vector3d chord = hamilton::to_rotation_vector(Quaterniond(cv.attitudes()[n - 2].conjugate() * cv.attitudes()[n - 1])) /
                         (k.t[n - 1] - k.t[n - 2]);
  CHECK((cv.key_angular_velocities().back() - chord).norm() <= 16 * eps * chord.norm());
  CHECK((cv.angular_velocity_body(k.t.back()) - chord).norm() <= 1e-12 * chord.norm());
  CHECK(hamilton::angular_distance(cv.at(k.t.back() + 0.7),
                                   cv.attitudes().back() * hamilton::from_rotation_vector(Vector3d(0.7 * chord))) <= 8 * eps);
  CHECK((cv.angular_velocity_body(k.t.back() + 0.7) - chord).norm() <= 16 * eps * chord.norm());
  CHECK_THROWS_WITH(cv.at(1e308), Catch::Contains("too far outside the span"));
  // Validation: AttitudeTrajectory's checks and messages under the spline's name.
  using V = std::vector<double>;
  using Q = std::vector<Quaterniond>;
  const Quaterniond id = Quaterniond::identity();
  CHECK_THROWS_WITH(AttitudeSpline<double>(V{0.0}, Q{id}), Catch::Contains("hamilton::AttitudeSpline: needs at least 2 samples"));
  CHECK_THROWS_WITH(AttitudeSpline<double>(V{0.0, 1.0, 2.0}, Q{id, id}), Catch::Contains("3 times but 2 attitudes"));
  CHECK_THROWS_WITH(AttitudeSpline<double>(V{0.0, 2.0, 1.0}, Q{id, id, id}), Catch::Contains("strictly increasing"));
  CHECK_THROWS_WITH(AttitudeSpline<double>(V{0.0, 1.0}, Q{id, Quaterniond(0, 0, 0, 0)}), Catch::Contains("zero quaternion"));
  CHECK_THROWS_WITH(AttitudeSpline<double>(V{0.0, std::nan("")}, Q{id, id}), Catch::Contains("not finite"));
  CHECK_THROWS_WITH(AttitudeSpline<double>(V{0.0, 1.0}, Q{id, Quaterniond(1, 1, 0, 0)}), Catch::Contains("not a unit quaternion"));
  // Keys whose spline would overflow or lose its angle: refused with a message, rather than
  // NaN rates later (found by fuzz_trajectory).
  const Quaterniond turn = hamilton::from_rotation_vector(Vector3d(0.1, 0.2, 0.0));
  // (The rate 1e299 rad/s itself is representable, its acceleration not; under -ffast-math's
  // flush-to-zero the rate check fires first.)
  CHECK_THROWS_WITH(AttitudeSpline<double>(V{0.0, 1e-300}, Q{id, turn}),
                    Catch::Contains("beyond the range") || Catch::Contains("not representable"));
  CHECK_THROWS_WITH(AttitudeSpline<double>(V{0.0, 1e-6, 1e20}, Q{id, turn, id}), Catch::Contains("hamilton::AttitudeSpline"));
  CHECK_THROWS_WITH(AttitudeSpline<float>(V{0.0, 1e-300}, std::vector<hamilton::Quaternionf>{hamilton::Quaternionf::identity(), turn.cast<float>()}),
                    Catch::Contains("hamilton::AttitudeSpline"));
}

TEST_CASE("attitude spline: float attitudes on GPS time, and 200 Hz keys at 1.7e9 s", "[spline][time]") {
  // 200 Hz keys of a smooth motion at Unix time; the same keys counted from 0.
  const double epoch = 1.7e9;
  std::vector<double> t, t0;
  std::vector<hamilton::Quaternionf> q;
  for (int i = 0; i <= 200; ++i) {
    t.push_back(epoch + i / 200.0);
    t0.push_back(t.back() - epoch);  // exact (Sterbenz)
    const double s = i / 200.0;
    q.push_back(hamilton::from_rotation_vector(Vector3d(0.4 * std::sin(2 * s), 0.3 * s, 0.2 * std::cos(3 * s))).cast<float>());
  }
  const AttitudeSpline<float> at_epoch(t, q), from_zero(t0, q);
  const float feps = std::numeric_limits<float>::epsilon();
  float worst = 0;
  for (int j = 0; j < 1000; ++j) {
    const double query = epoch + 0.000999 * j;
    const hamilton::Quaternionf a = at_epoch.at(query), b = from_zero.at(query - epoch);  // the same instant
    worst = std::max(worst, (a.coeffs() - b.coeffs()).cwiseAbs().maxCoeff());
  }
  INFO("worst difference " << worst / feps << " eps(float)");
  CHECK(worst <= 2 * feps);
}

TEST_CASE("attitude spline: parabolic end rates are second order, chord rates first", "[spline]") {
  // A smooth motion sampled at 50 and 100 Hz: the end-rate error of the chord condition
  // halves with the spacing (first order), the parabola's quarters (second order), and the
  // spline's worst attitude error over the whole span drops with it.
  const auto truth = [](double t) {
    return hamilton::from_rotation_vector(Vector3d(0.3 * std::sin(1.7 * t), 0.5 * t + 0.2 * std::cos(t), 0.1 * t * t));
  };
  const auto true_rate = [&](double t) {  // body rate by a central difference, error ~1e-10
    const double h = 1e-5;
    return Vector3d(hamilton::to_rotation_vector(Quaterniond(truth(t - h).conjugate() * truth(t + h))) / (2 * h));
  };
  double chord_err[2], parabolic_err[2], span_err[2][2];
  for (int k = 0; k < 2; ++k) {
    const double dt = k == 0 ? 0.02 : 0.01;
    std::vector<double> t;
    std::vector<Quaterniond> q;
    for (int i = 0; i * dt <= 1.0 + 1e-9; ++i) {
      t.push_back(i * dt);
      q.push_back(truth(i * dt));
    }
    hamilton::SplineOptions<double> o;
    const AttitudeSpline<double> chord(t, q, o);
    o.ends = hamilton::SplineEnds::parabolic;
    const AttitudeSpline<double> parabolic(t, q, o);
    chord_err[k] = (chord.key_angular_velocities().front() - true_rate(0.0)).norm();
    parabolic_err[k] = (parabolic.key_angular_velocities().front() - true_rate(0.0)).norm();
    span_err[k][0] = span_err[k][1] = 0;
    for (int j = 0; j <= 2000; ++j) {
      const double x = t.back() * j / 2000.0;
      span_err[k][0] = std::max(span_err[k][0], hamilton::angular_distance(chord.at(x), truth(x)));
      span_err[k][1] = std::max(span_err[k][1], hamilton::angular_distance(parabolic.at(x), truth(x)));
    }
  }
  INFO("end-rate errors: chord " << chord_err[0] << " -> " << chord_err[1] << ", parabolic " << parabolic_err[0]
                                 << " -> " << parabolic_err[1] << "; span errors chord " << span_err[0][0] << " -> "
                                 << span_err[1][0] << ", parabolic " << span_err[0][1] << " -> " << span_err[1][1]);
  CHECK_THAT(chord_err[0] / chord_err[1], within_rel(2.0, 0.15));
  CHECK_THAT(parabolic_err[0] / parabolic_err[1], within_rel(4.0, 0.15));
  CHECK(span_err[1][1] * 10 < span_err[1][0]);
}

TEST_CASE("attitude spline: the series exp is within 2 eps of exp in long double up to 3.1 rad", "[spline][accuracy]") {
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> angle(0, 3.1);
  double worst = 0;
  float worst_f = 0;
  for (int n = 0; n < 200000; ++n) {
    const double th = n % 7 == 0 ? angle(g) * 1e-6 : angle(g);
    const Vector3d r = th * random_unit_vector(g).cast<double>();
    const hamilton::Quaternion<long double> ref = hamilton::from_rotation_vector(r.cast<long double>());
    const Quaterniond q = hamilton::detail::exp_rotation_vector(r.x(), r.y(), r.z());
    for (int i = 0; i < 4; ++i) worst = std::max(worst, static_cast<double>(std::abs(q[i] - ref[i])));
    const Eigen::Vector3f rf = r.cast<float>();
    const hamilton::Quaternion<long double> ref_f = hamilton::from_rotation_vector(rf.cast<long double>());
    const Quaternionf qf = hamilton::detail::exp_rotation_vector(rf.x(), rf.y(), rf.z());
    for (int i = 0; i < 4; ++i) worst_f = std::max(worst_f, static_cast<float>(std::abs(qf[i] - ref_f[i])));
  }
  INFO("worst " << worst / eps << " eps (double), " << worst_f / std::numeric_limits<float>::epsilon()
                << " eps (float)");
  CHECK(worst <= 2 * eps);  // 1.34 measured
  CHECK(worst_f <= 2 * std::numeric_limits<float>::epsilon());  // 1.26 measured
}

TEST_CASE("attitude spline: the short series exp is within 2 eps of exp in long double up to its bound", "[spline][accuracy]") {
  // The segments of INS streams (|r| ≤ 0.3 rad) take the series to n ≤ 5 (float 3).
  std::mt19937_64 g(6);
  const double bound = hamilton::detail::short_series_bound;
  std::uniform_real_distribution<double> angle(0, bound);
  double worst = 0;
  float worst_f = 0;
  for (int n = 0; n < 200000; ++n) {
    const double th = n % 7 == 0 ? angle(g) * 1e-6 : n % 11 == 0 ? bound * (1 - 1e-3 * angle(g)) : angle(g);
    const Vector3d r = th * random_unit_vector(g).cast<double>();
    const hamilton::Quaternion<long double> ref = hamilton::from_rotation_vector(r.cast<long double>());
    const Quaterniond q = hamilton::detail::exp_rotation_vector<double, true>(r.x(), r.y(), r.z());
    for (int i = 0; i < 4; ++i) worst = std::max(worst, static_cast<double>(std::abs(q[i] - ref[i])));
    const Eigen::Vector3f rf = r.cast<float>();
    const hamilton::Quaternion<long double> ref_f = hamilton::from_rotation_vector(rf.cast<long double>());
    const Quaternionf qf = hamilton::detail::exp_rotation_vector<float, true>(rf.x(), rf.y(), rf.z());
    for (int i = 0; i < 4; ++i) worst_f = std::max(worst_f, static_cast<float>(std::abs(qf[i] - ref_f[i])));
  }
  INFO("worst " << worst / eps << " eps (double), " << worst_f / std::numeric_limits<float>::epsilon()
                << " eps (float)");
  CHECK(worst <= 2 * eps);
  CHECK(worst_f <= 2 * std::numeric_limits<float>::epsilon());
}
