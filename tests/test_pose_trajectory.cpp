// Tests of hamilton/pose_trajectory.hpp: positions by scipy's natural cubic
// spline (data from tests/data/make_spline_reference.py), cubic Hermite on a cubic motion,
// linear; attitude by SLERP or the spline; extrapolation and validation.
#include <hamilton/pose_trajectory.hpp>

#include "support/reference.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

using hamilton::AttitudeInterpolation;
using hamilton::Extrapolation;
using hamilton::PoseOptions;
using hamilton::PoseTrajectory;
using hamilton::PositionInterpolation;
using hamilton::Quaterniond;
using hamilton::Quaternionf;
using Eigen::Vector3d;

TEST_CASE("pose trajectory: natural cubic positions agree with scipy's CubicSpline", "[pose]") {
  std::ifstream in(HAMILTON_TEST_DATA_DIR "/cubic_spline_scipy.txt");
  REQUIRE(in.good());
  std::string line, word;
  std::getline(in, line);  // the header comment
  std::size_t keys = 0, queries = 0;
  in >> word >> keys >> queries;
  REQUIRE(word == "positions");
  std::vector<double> t(keys);
  std::vector<Vector3d> p(keys);
  for (std::size_t i = 0; i < keys; ++i) in >> t[i] >> p[i].x() >> p[i].y() >> p[i].z();
  // Float attitudes: positions stay double.
  const PoseTrajectory<float> pose(t, std::vector<Quaternionf>(keys, Quaternionf::identity()), p);
  CHECK(pose.position_interpolation() == PositionInterpolation::natural_cubic);
  double worst_p = 0, worst_v = 0;
  for (std::size_t j = 0; j < queries; ++j) {
    double tq;
    Vector3d pr, vr;
    in >> tq >> pr.x() >> pr.y() >> pr.z() >> vr.x() >> vr.y() >> vr.z();
    REQUIRE(in.good());
    worst_p = std::max(worst_p, (pose.position(tq) - pr).cwiseAbs().maxCoeff());
    worst_v = std::max(worst_v, (pose.velocity(tq) - vr).cwiseAbs().maxCoeff() / vr.norm());
  }
  INFO("worst position " << worst_p << " m at ~5e6 m, velocity " << worst_v << " relative");
  // A few ulps of 5e6 m (9.3e-10 m each; 1 measured): the two solves round differently.
  CHECK(worst_p <= 4e-9);
  CHECK(worst_v <= 1e-9);
  // Exactly through the keys, C² inside.
  for (std::size_t i = 0; i < keys; ++i) REQUIRE(pose.position(t[i]) == p[i]);
}

TEST_CASE("pose trajectory: cubic Hermite reproduces a cubic motion, linear is linear", "[pose]") {
  // p(t) = a + b t + c t² + d t³, v = p': the Hermite cubic on each segment is p itself.
  const Vector3d a(6378137.0, -12.5, 1000.0), b(3.0, -1.0, 0.5), c(0.2, 0.1, -0.3), d(-0.05, 0.02, 0.01);
  const auto p = [&](double t) { return Vector3d(a + b * t + c * t * t + d * t * t * t); };
  const auto v = [&](double t) { return Vector3d(b + 2 * c * t + 3 * d * t * t); };
  std::vector<double> t;
  std::vector<Vector3d> ps, vs;
  for (int i = 0; i <= 20; ++i) {
    t.push_back(0.37 * i + 0.01 * (i % 3));
    ps.push_back(p(t.back()));
    vs.push_back(v(t.back()));
  }
  const std::vector<Quaterniond> q(t.size(), Quaterniond::identity());
  const PoseTrajectory<double> hermite(t, q, ps, vs);
  CHECK(hermite.position_interpolation() == PositionInterpolation::cubic_hermite);
  PoseOptions<double> lin;
  lin.position = PositionInterpolation::linear;
  const PoseTrajectory<double> linear(t, q, ps, lin);
  double worst_p = 0, worst_v = 0;
  for (int j = 0; j < 500; ++j) {
    const double x = t.front() + (t.back() - t.front()) * j / 499.0;
    worst_p = std::max(worst_p, (hermite.position(x) - p(x)).cwiseAbs().maxCoeff());
    worst_v = std::max(worst_v, (hermite.velocity(x) - v(x)).cwiseAbs().maxCoeff());
    const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin()) - 1, t.size() - 2);
    const double s = (x - t[i]) / (t[i + 1] - t[i]);
    REQUIRE((linear.position(x) - (ps[i] + s * (ps[i + 1] - ps[i]))).cwiseAbs().maxCoeff() <= 4e-9);
  }
  INFO("Hermite: position " << worst_p << " m, velocity " << worst_v << " m/s");
  CHECK(worst_p <= 4e-9);  // a few ulps of 6.4e6 m
  CHECK(worst_v <= 1e-8);
}

TEST_CASE("pose trajectory: attitude by SLERP or by the spline, poses and batches", "[pose]") {
  std::vector<double> t;
  std::vector<Quaterniond> q;
  std::vector<Vector3d> p;
  for (int i = 0; i <= 50; ++i) {
    const double s = i / 100.0;
    t.push_back(1.7e9 + s);
    q.push_back(hamilton::from_rotation_vector(Vector3d(0.3 * std::sin(4 * s), 0.2 * s, -0.4 * std::cos(3 * s))));
    p.push_back(Vector3d(100 * s, 5 * std::sin(s), 0.1 * s * s));
  }
  PoseOptions<double> slerp_options;
  slerp_options.attitude = AttitudeInterpolation::slerp;
  const PoseTrajectory<double> by_slerp(t, q, p, slerp_options), by_spline(t, q, p);
  CHECK(by_slerp.attitude_interpolation() == AttitudeInterpolation::slerp);
  CHECK(by_spline.attitude_interpolation() == AttitudeInterpolation::spline);
  const hamilton::AttitudeTrajectory<double> slerp(t, q);
  const hamilton::AttitudeSpline<double> spline(t, q);
  std::vector<double> query;
  for (int j = 0; j < 300; ++j) query.push_back(1.7e9 + 0.5 * j / 299.0);
  PoseOptions<double> parabolic_options;
  parabolic_options.spline_ends = hamilton::SplineEnds::parabolic;
  const PoseTrajectory<double> by_parabolic(t, q, p, parabolic_options);
  hamilton::SplineOptions<double> so;
  so.ends = hamilton::SplineEnds::parabolic;
  const hamilton::AttitudeSpline<double> parabolic(t, q, so);
  // (Within rounding rather than equal: PoseTrajectory normalises the attitudes once more
  // than the interpolator alone does, which may move a last bit — Clang's -ffast-math does.)
  const double tight = 4 * std::numeric_limits<double>::epsilon();
  for (const double x : {1.7e9, 1.7e9 + 0.003, 1.7e9 + 0.497})
    CHECK(hamilton::is_approx(by_parabolic.attitude(x), parabolic.at(x), tight));
  CHECK(by_parabolic.attitude(1.7e9 + 0.003) != by_spline.attitude(1.7e9 + 0.003));
  const std::vector<hamilton::Pose<double>> poses = by_spline.sample(query);
  for (std::size_t j = 0; j < query.size(); ++j) {
    REQUIRE(hamilton::is_approx(by_slerp.attitude(query[j]), slerp.at(query[j]), tight));
    REQUIRE(hamilton::is_approx(by_spline.attitude(query[j]), spline.at(query[j]), tight));
    REQUIRE(hamilton::is_approx(poses[j].attitude, spline.at(query[j]), 4 * std::numeric_limits<double>::epsilon()));
    // The batch's positions come from the same cubic in a loop that may run as an AVX clone
    // (Clang contracts it into FMAs): within rounding of the position.
    const double eps = std::numeric_limits<double>::epsilon();
    const Vector3d single = by_spline.position(query[j]);
    REQUIRE((poses[j].position - single).norm() <= 2 * eps * (1 + single.norm()));
    const hamilton::Pose<double> one = by_spline.pose(query[j]);
    REQUIRE(one.position == single);
  }
}

TEST_CASE("pose trajectory: extrapolation and validation", "[pose][input]") {
  const std::vector<double> t = {0.0, 1.0, 2.0};
  const std::vector<Quaterniond> q(3, Quaterniond::identity());
  const std::vector<Vector3d> p = {Vector3d(0, 0, 0), Vector3d(1, 2, 0), Vector3d(2, 4, 1)};
  const PoseTrajectory<double> none(t, q, p);
  CHECK_THROWS_WITH(none.position(3.0), Catch::Contains("outside the span"));
  CHECK_THROWS_AS(none.attitude(-1.0), std::out_of_range);
  CHECK_THROWS_WITH(none.position(std::nan("")), Catch::Contains("query time is NaN"));
  PoseOptions<double> o;
  o.extrapolation = Extrapolation::clamp;
  const PoseTrajectory<double> clamp(t, q, p, o);
  CHECK(clamp.position(5.0) == p.back());
  CHECK(clamp.velocity(5.0) == Vector3d::Zero());
  o.extrapolation = Extrapolation::constant_velocity;
  const PoseTrajectory<double> cv(t, q, p, o);
  const Vector3d v_end = cv.velocity(2.0);
  CHECK((cv.position(3.0) - (p.back() + v_end)).norm() <= 1e-14);
  CHECK((cv.velocity(3.0) - v_end).norm() == 0.0);
  // Validation, under PoseTrajectory's name.
  CHECK_THROWS_WITH(PoseTrajectory<double>(t, q, std::vector<Vector3d>(2)), Catch::Contains("3 times but 2 positions"));
  std::vector<Vector3d> bad = p;
  bad[1].y() = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(PoseTrajectory<double>(t, q, bad), Catch::Contains("position 1"));
  CHECK_THROWS_WITH(PoseTrajectory<double>(t, q, p, std::vector<Vector3d>(1)), Catch::Contains("3 times but 1 velocities"));
  CHECK_THROWS_WITH(PoseTrajectory<double>(std::vector<double>{0.0, 0.0, 1.0}, q, p),
                    Catch::Contains("hamilton::PoseTrajectory: times must be strictly increasing"));
  PoseOptions<double> hermite_without;
  hermite_without.position = PositionInterpolation::cubic_hermite;
  CHECK_THROWS_WITH(PoseTrajectory<double>(t, q, p, hermite_without), Catch::Contains("need the velocities"));
}

TEST_CASE("pose trajectory: a segment of 10^304 s (found by fuzz_georeference)", "[pose][input]") {
  // Two keys: the natural spline's second derivatives are 0, and h² overflows; the cubic's
  // terms are formed as (h M) h, so the positions stay the straight line.
  const std::vector<double> t = {-1e6, 6.7e304};
  const std::vector<Quaterniond> q(2, Quaterniond::identity());
  const std::vector<Vector3d> p = {Vector3d(-77340.4, 620565, -1e5), Vector3d(-972551, 388569, 0)};
  hamilton::PoseOptions<double> o;
  o.attitude = AttitudeInterpolation::slerp;
#ifdef __FAST_MATH__
  // -ffast-math may reassociate (h M) h into h² M = ∞ · 0: then a clear refusal instead.
  try {
    const PoseTrajectory<double> natural(t, q, p, o);
    CHECK(natural.position(-1e6) == p[0]);
  } catch (const std::invalid_argument& e) {
    CHECK_THAT(e.what(), Catch::Contains("segment 0's position cubic"));
  }
  return;
#endif
  const PoseTrajectory<double> natural(t, q, p, o);
  CHECK(natural.position(-1e6) == p[0]);
  const Vector3d mid = natural.position(3.35e304);
  CHECK((mid - (p[0] + p[1]) / 2).norm() <= 1e-9 * p[1].norm());
  std::vector<hamilton::Quaterniond> qs(3);
  std::vector<Vector3d> ps(3);
  const std::vector<double> times = {-1e6, 1e300, 6.7e304};
  natural.sample(times.data(), times.size(), qs.data(), ps.data());
  for (const Vector3d& x : ps) CHECK(x.allFinite());
  // Velocities that the duration turns into more than the double range: refused, named.
  const std::vector<Vector3d> v = {Vector3d(1e5, 0, 0), Vector3d(0, 0, 0)};
  CHECK_THROWS_WITH(PoseTrajectory<double>(t, q, p, v, o), Catch::Contains("segment 0's position cubic"));
}
