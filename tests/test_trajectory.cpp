// Tests of hamilton/trajectory.hpp: interpolation, batches, extrapolation policies,
// angular velocity and every bad-input path with its message.
#include <hamilton/rotation.hpp>
#include <hamilton/trajectory.hpp>

#include "support/reference.hpp"
#include "support/tolerance.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <random>
#include <type_traits>

using hamilton::AttitudeTrajectory;
using hamilton::Extrapolation;
using hamilton::Quaterniond;
using Eigen::Vector3d;
using namespace hamilton_test;

namespace {
constexpr double eps = std::numeric_limits<double>::epsilon();

// A 200 Hz trajectory of random attitudes with random signs, over 5 s.
struct Random200Hz {
  std::vector<double> t;
  std::vector<Quaterniond> q;
  explicit Random200Hz(std::uint64_t seed, std::size_t n = 1001) {
    std::mt19937_64 g(seed);
    Quaterniond cur = to<double>(haar_quaternion(g));
    for (std::size_t i = 0; i < n; ++i) {
      t.push_back(static_cast<double>(i) / 200.0);
      const Vector3d w = 0.05 * random_unit_vector(g).cast<double>();
      cur = (cur * hamilton::from_rotation_vector(w)).normalized();
      q.push_back((i % 3 == 0) ? Quaterniond(-cur) : cur);  // sign flips between neighbours
    }
  }
};
}  // namespace

TEST_CASE("trajectory: exact at the keys, SLERP between them", "[trajectory]") {
  const Random200Hz r(51);
  const AttitudeTrajectory<double> traj(r.t, r.q);
  REQUIRE(traj.size() == r.t.size());
  for (std::size_t i = 0; i < r.t.size(); ++i) {
    REQUIRE(traj.at(r.t[i]) == traj.attitudes()[i]);
    REQUIRE(hamilton::is_same_rotation(traj.attitudes()[i], r.q[i], 8 * eps));
    if (i > 0) REQUIRE(hamilton::dot(traj.attitudes()[i - 1], traj.attitudes()[i]) >= 0);
  }
  std::mt19937_64 g(52);
  std::uniform_real_distribution<double> U(0, 5);
  for (int n = 0; n < 10000; ++n) {
    const double t = U(g);
    const std::size_t i = traj.segment_index(t);
    REQUIRE(r.t[i] <= t);
    REQUIRE(t <= r.t[i + 1]);
    const double tau = (t - r.t[i]) / (r.t[i + 1] - r.t[i]);
    const Quaterniond expect = hamilton::slerp(r.q[i].normalized(), r.q[i + 1].normalized(), tau);
    REQUIRE(hamilton::is_same_rotation(traj.at(t), expect, 8 * eps));
  }
}

TEST_CASE("trajectory: equal cosines between equal time steps within a segment", "[trajectory]") {
  const std::vector<double> t = {0.0, 0.01};
  const std::vector<Quaterniond> q = {hamilton::from_axis_angle(Vector3d(1, 0, 0), 0.2),
                                      hamilton::from_axis_angle(Vector3d(0, 1, 1), 0.9)};
  const AttitudeTrajectory<double> traj(t, q);
  const double c0 = hamilton::dot(traj.at(0.0), traj.at(0.001));
  for (int k = 1; k < 9; ++k) {
    REQUIRE_THAT(hamilton::dot(traj.at(0.001 * k), traj.at(0.001 * (k + 1))), within_abs(c0, 4 * eps));
  }
}

TEST_CASE("trajectory: batch sampling equals at(), sorted or not", "[trajectory]") {
  const Random200Hz r(53);
  const AttitudeTrajectory<double> traj(r.t, r.q);
  std::mt19937_64 g(54);
  std::uniform_real_distribution<double> U(0, 5);
  std::vector<double> times(20000);
  for (double& t : times) t = U(g);
  times.push_back(0.0);
  times.push_back(5.0);
  times.push_back(r.t[17]);
  const std::vector<Quaterniond> unsorted = traj.sample(times);
  std::vector<double> sorted_times = times;
  std::sort(sorted_times.begin(), sorted_times.end());
  const std::vector<Quaterniond> sorted = traj.sample(sorted_times);
  // The batch loop may be vectorised and contract multiply-adds differently: 1 eps.
  for (std::size_t i = 0; i < times.size(); ++i) {
    REQUIRE(hamilton::is_approx(unsorted[i], traj.at(times[i]), eps));
    REQUIRE(hamilton::is_approx(sorted[i], traj.at(sorted_times[i]), eps));
  }
  // Exact where exactness is promised: at the keys, first and last included.
  const std::vector<Quaterniond> at_keys = traj.sample(r.t);
  for (std::size_t i = 0; i < r.t.size(); ++i) REQUIRE(at_keys[i] == traj.attitudes()[i]);
  // Sparse queries on a long trajectory, and queries in the last segment only.
  const std::vector<double> sparse = {0.0125, 1.5, 4.99, 5.0};
  const std::vector<Quaterniond> ss = traj.sample(sparse);
  for (std::size_t i = 0; i < sparse.size(); ++i) REQUIRE(hamilton::is_approx(ss[i], traj.at(sparse[i]), eps));
  const std::vector<double> tail = {4.996, 4.998, 5.0};
  const std::vector<Quaterniond> st = traj.sample(tail);
  for (std::size_t i = 0; i < tail.size(); ++i) REQUIRE(hamilton::is_approx(st[i], traj.at(tail[i]), eps));
  // Repeated times, and an empty batch.
  const std::vector<double> same(5, 2.5);
  for (const Quaterniond& q : traj.sample(same)) REQUIRE(hamilton::is_approx(q, traj.at(2.5), eps));
  CHECK(traj.sample(std::vector<double>{}).empty());
}

TEST_CASE("trajectory: angular velocity per segment", "[trajectory]") {
  // A constant turn rate of 0.5 rad/s about z, sampled at 10 Hz.
  std::vector<double> t;
  std::vector<Quaterniond> q;
  const Quaterniond base = hamilton::from_axis_angle(Vector3d(1, 0, 0), 0.7);
  for (int i = 0; i <= 20; ++i) {
    t.push_back(0.1 * i);
    q.push_back(hamilton::from_axis_angle(Vector3d::UnitZ(), 0.5 * t.back()) * base);
  }
  const AttitudeTrajectory<double> traj(t, q);
  for (std::size_t i = 0; i < 20; ++i) {
    REQUIRE((traj.segment_angular_velocity_world(i) - Vector3d(0, 0, 0.5)).cwiseAbs().maxCoeff() <= 1e-13);
    // In the body frame: base* z base.
    const Vector3d body = hamilton::rotate(q[i].conjugate(), Vector3d(0, 0, 0.5));
    REQUIRE((traj.segment_angular_velocity_body(i) - body).cwiseAbs().maxCoeff() <= 1e-13);
  }
  CHECK_THROWS_AS(traj.segment_angular_velocity_world(20), std::out_of_range);
  // Interpolation follows the constant rate exactly.
  REQUIRE(hamilton::is_same_rotation(traj.at(0.537),
                                     hamilton::from_axis_angle(Vector3d::UnitZ(), 0.5 * 0.537) * base, 1e-14));
}

TEST_CASE("trajectory: outside the span", "[trajectory]") {
  const std::vector<double> t = {1.0, 2.0, 3.0};
  const std::vector<Quaterniond> q = {Quaterniond::identity(), hamilton::from_axis_angle(Vector3d::UnitZ(), 0.2),
                                      hamilton::from_axis_angle(Vector3d::UnitZ(), 0.6)};
  const AttitudeTrajectory<double> none(t, q);
  CHECK_THROWS_AS(none.at(0.5), std::out_of_range);
  CHECK_THROWS_WITH(none.at(3.5), Catch::Contains("time 3.5 is outside the span [1, 3]"));
  CHECK_THROWS_AS(none.sample(std::vector<double>{1.5, 4.0}), std::out_of_range);
  CHECK_THROWS_WITH(none.at(std::nan("")), Catch::Contains("NaN"));

  const AttitudeTrajectory<double> clamp(t, q, Extrapolation::clamp);
  CHECK(clamp.at(-10.0) == clamp.attitudes().front());
  CHECK(clamp.at(10.0) == clamp.attitudes().back());
  CHECK_THROWS_AS(clamp.at(std::nan("")), std::invalid_argument);

  const AttitudeTrajectory<double> cv(t, q, Extrapolation::constant_velocity);
  // The last segment turns 0.4 rad/s about z; 0.5 s after the end: 0.6 + 0.2 rad.
  CHECK(hamilton::is_same_rotation(cv.at(3.5), hamilton::from_axis_angle(Vector3d::UnitZ(), 0.8), 1e-14));
  // The first turns 0.2 rad/s; 1 s before the start: −0.2 rad.
  CHECK(hamilton::is_same_rotation(cv.at(0.0), hamilton::from_axis_angle(Vector3d::UnitZ(), -0.2), 1e-14));
  const std::vector<Quaterniond> s = cv.sample(std::vector<double>{0.0, 2.0, 3.5});
  CHECK(s[0] == cv.at(0.0));
  CHECK(s[2] == cv.at(3.5));
}

TEST_CASE("trajectory: bad input is rejected with a clear message", "[trajectory]") {
  const Quaterniond id = Quaterniond::identity();
  using V = std::vector<double>;
  using Q = std::vector<Quaterniond>;
  CHECK_THROWS_WITH(AttitudeTrajectory<double>(V{0.0}, Q{id}), Catch::Contains("at least 2 samples to interpolate, got 1"));
  CHECK_THROWS_WITH(AttitudeTrajectory<double>(V{}, Q{}), Catch::Contains("at least 2 samples to interpolate, got 0"));
  CHECK_THROWS_WITH(AttitudeTrajectory<double>(V{0.0, 1.0, 2.0}, Q{id, id}),
                    Catch::Contains("3 times but 2 attitudes"));
  CHECK_THROWS_WITH(AttitudeTrajectory<double>(V{0.0, std::nan(""), 2.0}, Q{id, id, id}),
                    Catch::Contains("time 1 is not finite"));
  CHECK_THROWS_WITH(AttitudeTrajectory<double>(V{0.0, std::numeric_limits<double>::infinity()}, Q{id, id}),
                    Catch::Contains("time 1 is not finite"));
  CHECK_THROWS_WITH(AttitudeTrajectory<double>(V{0.0, 2.0, 1.0}, Q{id, id, id}),
                    Catch::Contains("strictly increasing, but time 2 (1) follows 2"));
  CHECK_THROWS_WITH(AttitudeTrajectory<double>(V{0.0, 1.0, 1.0}, Q{id, id, id}),
                    Catch::Contains("strictly increasing"));
  CHECK_THROWS_WITH(AttitudeTrajectory<double>(V{0.0, 1.0}, Q{id, Quaterniond(0, 0, 0, 0)}),
                    Catch::Contains("attitude 1 is the zero quaternion"));
  CHECK_THROWS_WITH(AttitudeTrajectory<double>(V{0.0, 1.0}, Q{Quaterniond(std::nan(""), 0, 0, 0), id}),
                    Catch::Contains("attitude 0 (nan; 0, 0, 0) is not finite"));
  CHECK_THROWS_WITH(AttitudeTrajectory<double>(V{0.0, 1.0}, Q{id, Quaterniond(1, 1, 0, 0)}),
                    Catch::Contains("attitude 1 (1; 1, 0, 0) has norm 1.41421"));
  // Within the norm tolerance: normalised on input.
  const AttitudeTrajectory<double> ok(V{0.0, 1.0}, Q{Quaterniond(1.0004, 0, 0, 0), Quaterniond(0, 0, 0.9996, 0)});
  CHECK(std::abs(ok.attitudes()[0].norm() - 1) <= eps);
  CHECK(std::abs(ok.attitudes()[1].norm() - 1) <= eps);
  // The tolerance is the caller's to choose.
  hamilton::TrajectoryOptions<double> strict;
  strict.norm_tolerance = 1e-6;
  CHECK_THROWS_AS(AttitudeTrajectory<double>(V{0.0, 1.0}, Q{Quaterniond(1.0004, 0, 0, 0), id}, strict),
                  std::invalid_argument);
}

TEST_CASE("trajectory: float and long double", "[trajectory]") {
  const std::vector<float> t = {0.f, 0.005f, 0.01f};
  const std::vector<hamilton::Quaternionf> q = {
      hamilton::Quaternionf::identity(), hamilton::from_axis_angle(Eigen::Vector3f::UnitY(), 0.01f),
      hamilton::from_axis_angle(Eigen::Vector3f::UnitY(), 0.02f)};
  const AttitudeTrajectory<float> tf(t, q);
  CHECK(hamilton::is_same_rotation(tf.at(0.0075f), hamilton::from_axis_angle(Eigen::Vector3f::UnitY(), 0.015f),
                                   1e-6f));
  const std::vector<long double> tl = {0, 1};
  const std::vector<hamilton::Quaternionld> ql = {hamilton::Quaternionld::identity(),
                                                  hamilton::Quaternionld(0, 0, 0, 1)};
  const AttitudeTrajectory<long double> tld(tl, ql);
  CHECK(hamilton::is_same_rotation(tld.at(0.5L),
                                   hamilton::from_axis_angle(Eigen::Matrix<long double, 3, 1>::UnitZ(), pi_ld() / 2),
                                   1e-18L));
}

// Time has a type of its own. Loggers keep attitudes in float and time in
// double (GPS seconds of week ~3.5·10^5 s, Unix time ~1.7·10^9 s), where float times are
// 0.03 s and 128 s apart and a 200 Hz stream cannot even be stored strictly increasing.
static_assert(std::is_same_v<AttitudeTrajectory<float>::TimeType, double>);
static_assert(std::is_same_v<AttitudeTrajectory<double>::TimeType, double>);
static_assert(std::is_same_v<AttitudeTrajectory<long double>::TimeType, long double>);
static_assert(std::is_same_v<AttitudeTrajectory<float, float>::TimeType, float>);

namespace {
// 2 s of a 200 Hz INS stream starting at `epoch`: a motion turning at up to ~1.5 rad/s,
// float attitudes, double times epoch + i/200; and 4000 query times epoch + u, u uniform.
struct Epoch200Hz {
  std::vector<double> key_t, query_t;
  std::vector<hamilton::Quaternionf> key_q;
  explicit Epoch200Hz(double epoch) {
    for (int i = 0; i <= 400; ++i) {
      const double s = i / 200.0;
      key_t.push_back(epoch + s);
      const Vector3d w(0.3 * std::sin(3.0 * s), 0.2 * s, 0.5 * std::cos(2.0 * s));
      key_q.push_back(hamilton::from_rotation_vector(w).cast<float>());
    }
    std::mt19937_64 g(10);
    std::uniform_real_distribution<double> u(0, 2);
    for (int j = 0; j < 4000; ++j) query_t.push_back(epoch + u(g));
    std::sort(query_t.begin(), query_t.end());
    query_t.push_back(epoch + 2.0);  // the last key
  }
};
}  // namespace

TEST_CASE("float attitudes on double GPS and Unix time interpolate as at epoch 0", "[trajectory][time]") {
  const float feps = std::numeric_limits<float>::epsilon();
  for (const double epoch : {345600.0, 1.7e9}) {
    INFO("epoch " << epoch);
    const Epoch200Hz at_epoch(epoch);
    // The same stream on times counted from the epoch: t − epoch is exact in double
    // (Sterbenz), so these are the same instants, and so are the queries.
    Epoch200Hz from_zero(0.0);
    for (std::size_t i = 0; i < from_zero.key_t.size(); ++i) from_zero.key_t[i] = at_epoch.key_t[i] - epoch;
    for (std::size_t j = 0; j < from_zero.query_t.size(); ++j) from_zero.query_t[j] = at_epoch.query_t[j] - epoch;
    const AttitudeTrajectory<float> traj(at_epoch.key_t, at_epoch.key_q);
    const AttitudeTrajectory<float> ref(from_zero.key_t, from_zero.key_q);
    const std::vector<hamilton::Quaternionf> batch = traj.sample(at_epoch.query_t);
    const std::vector<hamilton::Quaternionf> batch_ref = ref.sample(from_zero.query_t);
    float worst = 0;
    for (std::size_t j = 0; j < at_epoch.query_t.size(); ++j) {
      const hamilton::Quaternionf a = traj.at(at_epoch.query_t[j]), b = ref.at(from_zero.query_t[j]);
      worst = std::max({worst, (a.coeffs() - b.coeffs()).cwiseAbs().maxCoeff(),
                        (batch[j].coeffs() - batch_ref[j].coeffs()).cwiseAbs().maxCoeff()});
    }
    INFO("worst difference " << worst / feps << " eps(float)");
    CHECK(worst <= 2 * feps);
    CHECK(traj.at(epoch + 2.0) == traj.attitudes().back());
    // Float time cannot hold this stream: consecutive keys round to the same float (the
    // failure this guards against), and the trajectory says so.
    const std::vector<float> times_in_float(at_epoch.key_t.begin(), at_epoch.key_t.end());
    CHECK_THROWS_WITH((AttitudeTrajectory<float, float>(times_in_float, at_epoch.key_q)),
                      Catch::Contains("times must be strictly increasing"));
  }
}

TEST_CASE("times in the attitudes' scalar still construct and sample", "[trajectory][time]") {
  // AttitudeTrajectory<float> once took float times; they convert to double
  // exactly, so the results are the same as with the double times.
  const std::vector<float> tf = {0.f, 0.005f, 0.01f};
  const std::vector<double> td(tf.begin(), tf.end());
  const std::vector<hamilton::Quaternionf> q = {
      hamilton::Quaternionf::identity(), hamilton::from_axis_angle(Eigen::Vector3f::UnitX(), 0.02f),
      hamilton::from_axis_angle(Eigen::Vector3f::UnitX(), 0.05f)};
  const AttitudeTrajectory<float> from_float(tf, q, Extrapolation::clamp), from_double(td, q, Extrapolation::clamp);
  const std::vector<float> query = {-1.f, 0.f, 0.0025f, 0.0075f, 0.01f, 2.f};
  const std::vector<double> query_d(query.begin(), query.end());
  const std::vector<hamilton::Quaternionf> a = from_float.sample(query), b = from_double.sample(query_d);
  for (std::size_t j = 0; j < query.size(); ++j) {
    CHECK(a[j] == b[j]);
    CHECK(from_float.at(query[j]) == b[j]);
  }
  // Against the exact rotation about x: 0.01 rad at t = 0.0025 (halfway to 0.02).
  CHECK(hamilton::is_same_rotation(a[2], hamilton::from_axis_angle(Eigen::Vector3f::UnitX(), 0.01f), 1e-6f));
  // Extrapolating at constant velocity from a time far beyond float's range of τ: a clear
  // out_of_range, no conversion overflow.
  const AttitudeTrajectory<float> cv(td, q, Extrapolation::constant_velocity);
  CHECK_THROWS_AS(cv.at(1e300), std::out_of_range);
  CHECK_THROWS_WITH(cv.at(1e300), Catch::Contains("too far outside the span"));
}
