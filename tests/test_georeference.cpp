// Tests of hamilton/georeference.hpp: a synthetic survey whose ground truth is
// computed here in long double from the true motion (explicit matrices, no hamilton
// rotation code) and georeferenced back through a 200 Hz SBET; the equation against a
// long-double evaluation of the same trajectory; inverse ∘ forward; time offset, float
// points and outputs with a local origin; unsorted times, extrapolation, refusals with the
// point's index, nothing written past n.
#include <hamilton/georeference.hpp>
#include <hamilton/navigation_frames.hpp>

#include "support/euler_reference.hpp"
#include "support/build_flags.hpp"
#include "support/reference.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

using hamilton::GeoreferenceParameters;
using hamilton::PoseTrajectory;
using hamilton::Quaterniond;
using hamilton_test::LD;
using hamilton_test::Mat3L;
using hamilton_test::rx;
using hamilton_test::ry;
using hamilton_test::rz;
using hamilton_test::Vec3L;
using Eigen::Vector3d;
using Eigen::Vector3f;

namespace {

const LD pi = hamilton_test::pi_ld();
const LD deg = pi / 180;


// The true flight, in a projected ENU grid frame: 60 m/s north, an S-turn of 150 m east
// between two flight lines (a tanh step), 300 m over flat ground (U = 0) with a gentle
// vertical oscillation; attitude from the velocity (grid azimuth + convergence = true
// heading, flight-path pitch + 2°, coordinated-turn bank) plus turbulence.
struct Flight {
  LD gamma = LD(1.2) * deg;  // grid convergence
  LD e0 = 500000, n0 = 5500000;
  static constexpr LD D = 150, tau = 3, tc = 1;
  Vec3L position(LD t) const {
    return Vec3L(e0 + D * (1 + std::tanh((t - tc) / tau)) / 2, n0 + 60 * t,
                 300 + LD(0.5) * std::sin(2 * pi * LD(0.2) * t));
  }
  Vec3L velocity(LD t) const {
    const LD c = 1 / std::cosh((t - tc) / tau);
    return Vec3L(D * c * c / (2 * tau), 60, LD(0.5) * 2 * pi * LD(0.2) * std::cos(2 * pi * LD(0.2) * t));
  }
  LD east_acceleration(LD t) const {
    const LD u = (t - tc) / tau, c = 1 / std::cosh(u);
    return -D * c * c * std::tanh(u) / (tau * tau);
  }
  // roll, pitch, true heading
  Vec3L rph(LD t) const {
    const Vec3L v = velocity(t);
    const LD vh2 = v.x() * v.x() + v.y() * v.y();
    const LD azimuth_rate = (v.y() * east_acceleration(t)) / vh2;  // d/dt atan2(vE, vN), aN = 0
    const LD heading = std::atan2(v.x(), v.y()) + gamma + LD(0.2) * deg * std::sin(2 * pi * LD(0.5) * t);
    const LD pitch = std::atan2(v.z(), std::sqrt(vh2)) + 2 * deg + LD(0.3) * deg * std::sin(2 * pi * LD(1.1) * t);
    const LD roll = std::atan(std::sqrt(vh2) * azimuth_rate / LD(9.81)) +
                    LD(0.5) * deg * std::sin(2 * pi * LD(0.7) * t + LD(0.3));
    return Vec3L(roll, pitch, heading);
  }
  // R_b^m = R_n^m R_b^n, R_n^m = (NED → ENU swap) R_z(−γ).
  Mat3L body_to_mapping(LD t) const {
    const Vec3L a = rph(t);
    Mat3L swap;
    swap << 0, 1, 0, 1, 0, 0, 0, 0, -1;
    return swap * rz(-gamma) * rz(a.z()) * ry(a.y()) * rx(a.x());
  }
};

struct Mount {
  Mat3L boresight = rz(LD(0.2) * deg) * ry(LD(-0.05) * deg) * rx(LD(0.1) * deg);
  Vec3L lever{LD(0.3), LD(-0.1), LD(0.5)};
};

// The attitude an INS would report for a long-double rotation matrix (hamilton's
// four-branch extraction run in long double, then rounded).
Quaterniond quaternion_of(const Mat3L& R) { return hamilton_test::to<double>(hamilton::from_rotation_matrix(R)); }

// The SBET: 200 Hz from t0 to t1, positions, velocities and attitudes of the true flight.
PoseTrajectory<double> sbet(const Flight& f, LD t0, LD t1, hamilton::PoseOptions<double> o, bool velocities) {
  std::vector<double> t;
  std::vector<Quaterniond> q;
  std::vector<Vector3d> p, v;
  for (int i = 0; LD(i) / 200 <= t1 - t0 + LD(1e-9); ++i) {
    const LD ti = t0 + LD(i) / 200;
    t.push_back(static_cast<double>(ti));
    const Vec3L a = f.rph(ti);
    q.push_back(quaternion_of(rz(a.z()) * ry(a.y()) * rx(a.x())));  // body → NED, as an INS reports it
    p.push_back(f.position(ti).cast<double>());
    v.push_back(f.velocity(ti).cast<double>());
  }
  if (velocities) return PoseTrajectory<double>(t, q, p, v, o);
  return PoseTrajectory<double>(t, q, p, o);
}

struct Scan {
  std::vector<double> t;
  std::vector<Vector3d> point;  // sensor frame
  std::vector<Vec3L> ground;    // truth, mapping frame
};

// 100 lines/s, `per_line` points sweeping −30° … +30° across track; ray (0, sin α, cos α)
// in the scanner frame; the range to the flat ground U = 0 from the true pose.
Scan scan(const Flight& f, const Mount& m, LD t0, int lines, int per_line) {
  Scan s;
  for (int l = 0; l < lines; ++l) {
    for (int k = 0; k < per_line; ++k) {
      const LD t = t0 + LD(l) / 100 + LD(k) / (LD(100) * per_line);
      const LD alpha = (-30 + 60 * LD(k) / (per_line - 1)) * deg;
      const Vec3L ray(0, std::sin(alpha), std::cos(alpha));
      const Mat3L R = f.body_to_mapping(t);
      const Vec3L o = f.position(t) + R * m.lever;
      const Vec3L d = R * m.boresight * ray;
      const LD range = -o.z() / d.z();
      s.t.push_back(static_cast<double>(t));
      s.point.push_back((range * ray).cast<double>());
      s.ground.push_back(o + range * d);
    }
  }
  return s;
}

GeoreferenceParameters<double> parameters(const Flight& f, const Mount& m, bool origin) {
  GeoreferenceParameters<double> g;
  g.boresight = quaternion_of(m.boresight);
  g.lever_arm = m.lever.cast<double>();
  g.navigation_to_mapping = hamilton::ned_to_grid_enu(static_cast<double>(f.gamma));
  if (origin) g.origin = Vector3d(static_cast<double>(f.e0), static_cast<double>(f.n0), 0);
  return g;
}

}  // namespace

TEST_CASE("georeference: a synthetic survey back onto its ground truth, within the documented errors at 200 Hz",
          "[georeference]") {
  const Flight f;
  const Mount m;
  const Scan s = scan(f, m, LD(0.25), 150, 400);  // 1.5 s through the S-turn, 6·10⁴ points
  const GeoreferenceParameters<double> g = parameters(f, m, true);
  const Vec3L o(f.e0, f.n0, 0);
  const auto rms_error = [&](const PoseTrajectory<double>& traj, double* worst) {
    std::vector<Vector3d> out(s.t.size());
    hamilton::to_mapping_frame(traj, g, s.t.data(), s.point.data(), s.t.size(), out.data());
    LD sum = 0;
    *worst = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
      const LD e = (out[i].cast<LD>() + o - s.ground[i]).norm();
      sum += e * e;
      *worst = std::max(*worst, static_cast<double>(e));
    }
    return static_cast<double>(std::sqrt(sum / LD(out.size())));
  };
  hamilton::PoseOptions<double> spline;
  hamilton::PoseOptions<double> slerp;
  slerp.attitude = hamilton::AttitudeInterpolation::slerp;
  slerp.position = hamilton::PositionInterpolation::linear;
  double worst_spline = 0, worst_slerp = 0;
  const double rms_spline = rms_error(sbet(f, 0, 2, spline, true), &worst_spline);
  const double rms_slerp = rms_error(sbet(f, 0, 2, slerp, false), &worst_slerp);
  INFO("spline + Hermite: RMS " << rms_spline * 1e3 << " mm, max " << worst_spline * 1e3 << " mm; SLERP + linear: RMS "
                                << rms_slerp * 1e3 << " mm, max " << worst_slerp * 1e3 << " mm");
  // docs/georeferencing.md's table (the example's 20 s survey): spline + Hermite 5·10⁻⁵ mm RMS,
  // 1.3·10⁻⁴ mm at most; SLERP + linear 0.35 mm RMS, 0.91 mm at most. These 1.5 s through
  // the S-turn measure 2.8·10⁻⁶ mm and 6.5·10⁻⁶ mm, 0.24 and 0.67 mm (a time offset wrong by
  // 1 µs alone would add 0.06 mm).
  CHECK(rms_spline <= 5e-8);
  CHECK(worst_spline <= 1.3e-7);
  CHECK(rms_slerp <= 0.35e-3);
  CHECK(worst_slerp <= 0.91e-3);
  CHECK(rms_slerp > 100 * rms_spline);  // the second-order interpolation is far the worse one
}

TEST_CASE("georeference: the equation, against the same trajectory evaluated in long double", "[georeference]") {
  const Flight f;
  const Mount m;
  const PoseTrajectory<double> traj = sbet(f, 0, 2, hamilton::PoseOptions<double>(), true);
  GeoreferenceParameters<double> g = parameters(f, m, false);
  g.time_offset = 0.0013;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ut(0.1, 1.9), ur(-400, 400);
  std::vector<double> t(5000);
  std::vector<Vector3d> pts(t.size()), out(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    t[i] = ut(rng);
    pts[i] = Vector3d(ur(rng), ur(rng), ur(rng));
  }
  std::sort(t.begin(), t.end());
  hamilton::to_mapping_frame(traj, g, t.data(), pts.data(), t.size(), out.data());
  double worst = 0;
  const Mat3L B = hamilton_test::reference_matrix(g.boresight), N = hamilton_test::reference_matrix(g.navigation_to_mapping);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double ti = t[i] + g.time_offset;
    const Mat3L R = hamilton_test::reference_matrix(traj.attitude(ti));
    const Vec3L expect = traj.position(ti).cast<LD>() + N * R * (B * pts[i].cast<LD>() + g.lever_arm.cast<LD>());
    worst = std::max(worst, static_cast<double>((out[i].cast<LD>() - expect).norm() / expect.norm()));
    REQUIRE((out[i] - hamilton::to_mapping_frame(traj, g, t[i], pts[i])).norm() <= 1e-8);  // one point
  }
  CHECK(worst <= 4 * std::numeric_limits<double>::epsilon());
  // The offset: sensor time t with δt is INS time t + δt.
  GeoreferenceParameters<double> g0 = g;
  g0.time_offset = 0;
  CHECK(hamilton::to_mapping_frame(traj, g0, 1.0 + 0.0013, pts[0]) == hamilton::to_mapping_frame(traj, g, 1.0, pts[0]));
}

TEST_CASE("georeference: inverse ∘ forward is the identity to 4 eps of the coordinates", "[georeference]") {
  const Flight f;
  const Mount m;
  for (const bool origin : {false, true}) {
    const PoseTrajectory<double> traj = sbet(f, 0, 2, hamilton::PoseOptions<double>(), true);
    const GeoreferenceParameters<double> g = parameters(f, m, origin);
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> ut(0, 2), ur(-500, 500);
    std::vector<double> t(20000);
    std::vector<Vector3d> pts(t.size()), there(t.size()), back(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
      t[i] = ut(rng);  // unsorted
      pts[i] = Vector3d(ur(rng), ur(rng), ur(rng));
    }
    hamilton::to_mapping_frame(traj, g, t.data(), pts.data(), t.size(), there.data());
    hamilton::to_sensor_frame(traj, g, t.data(), there.data(), t.size(), back.data());
    double worst = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double scale = std::max((there[i] + g.origin).norm(), pts[i].norm());
      worst = std::max(worst, (back[i] - pts[i]).norm() / scale);
    }
    INFO("origin " << origin << ": " << worst / std::numeric_limits<double>::epsilon() << " eps");
    CHECK(worst <= 4 * std::numeric_limits<double>::epsilon());
  }
}

TEST_CASE("georeference: float points and outputs keep millimetres with a local origin", "[georeference]") {
  const Flight f;
  const Mount m;
  const PoseTrajectory<float> traj = [&] {
    const PoseTrajectory<double> d = sbet(f, 0, 2, hamilton::PoseOptions<double>(), true);
    std::vector<hamilton::Quaternionf> q;
    std::vector<Vector3d> v;
    for (const double t : d.times()) {
      q.push_back(d.attitude(t).cast<float>());
      v.push_back(d.velocity(t));
    }
    return PoseTrajectory<float>(d.times(), q, d.positions(), v);
  }();
  const PoseTrajectory<double> traj_d = sbet(f, 0, 2, hamilton::PoseOptions<double>(), true);
  const Scan s = scan(f, m, LD(0.5), 20, 200);
  const GeoreferenceParameters<double> gd = parameters(f, m, true);
  GeoreferenceParameters<float> gf;
  gf.boresight = gd.boresight;
  gf.lever_arm = gd.lever_arm;
  gf.navigation_to_mapping = gd.navigation_to_mapping;
  gf.origin = gd.origin;
  std::vector<Vector3f> pf(s.point.size()), out_f(s.point.size());
  for (std::size_t i = 0; i < pf.size(); ++i) pf[i] = s.point[i].cast<float>();
  std::vector<Vector3d> out_d(s.point.size());
  hamilton::to_mapping_frame(traj, gf, s.t.data(), pf.data(), pf.size(), out_f.data());
  hamilton::to_mapping_frame(traj_d, gd, s.t.data(), s.point.data(), s.point.size(), out_d.data());
  double worst = 0;
  for (std::size_t i = 0; i < pf.size(); ++i) worst = std::max(worst, (out_f[i].cast<double>() - out_d[i]).norm());
  INFO("float attitudes, points and outputs against double: " << worst * 1e3 << " mm");
  CHECK(worst <= 1e-3);  // float attitudes (6e-8 rad at 400 m) and points (30 µm at 400 m)
  // Double attitudes (the fused loop), float points and outputs: the points' and the
  // outputs' rounding only (30 µm at 400 m, 0.5 mm at 5 km from the origin).
  std::vector<Vector3f> out_df(s.point.size());
  hamilton::to_mapping_frame(traj_d, gd, s.t.data(), pf.data(), pf.size(), out_df.data());
  double worst_df = 0;
  for (std::size_t i = 0; i < pf.size(); ++i) {
    const double ulp = std::ldexp(1.0, std::ilogb(static_cast<double>(out_d[i].cwiseAbs().maxCoeff())) - 23);
    worst_df = std::max(worst_df, (out_df[i].cast<double>() - out_d[i]).norm() - ulp);
  }
  INFO("double attitudes, float points and outputs against double, less an output ulp: " << worst_df * 1e3 << " mm");
  CHECK(worst_df <= 1e-4);
}

TEST_CASE("georeference: unsorted times, extrapolation, refusals naming the point, nothing past n", "[georeference]") {
  const Flight f;
  const Mount m;
  const PoseTrajectory<double> traj = sbet(f, 0, 1, hamilton::PoseOptions<double>(), true);
  const GeoreferenceParameters<double> g = parameters(f, m, true);
  const std::size_t n = 2000;
  std::vector<double> t(n);
  std::vector<Vector3d> pts(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = 0.0005 * static_cast<double>(i);
    pts[i] = Vector3d(0, 10 * std::sin(0.01 * static_cast<double>(i)), 300);
  }
  const Vector3d sentinel(-7, -7, -7);
  std::vector<Vector3d> sorted(n + 3, sentinel);
  hamilton::to_mapping_frame(traj, g, t.data(), pts.data(), n, sorted.data());
  for (std::size_t i = n; i < n + 3; ++i) CHECK(sorted[i] == sentinel);
  // Scan lines in reverse order, each sorted, and a full shuffle: the same points.
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = (n / 100 - 1 - i / 100) * 100 + i % 100;
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) std::shuffle(order.begin(), order.end(), std::mt19937(2));
    std::vector<double> t2(n);
    std::vector<Vector3d> p2(n), out(n + 3, sentinel);
    for (std::size_t i = 0; i < n; ++i) {
      t2[i] = t[order[i]];
      p2[i] = pts[order[i]];
    }
    hamilton::to_mapping_frame(traj, g, t2.data(), p2.data(), n, out.data());
    double worst = 0;
    for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, (out[i] - sorted[order[i]]).norm());
    CHECK(worst <= 1e-9);
    for (std::size_t i = n; i < n + 3; ++i) CHECK(out[i] == sentinel);
  }
  // Outside the span: out_of_range naming the point and its time; NaN times and
  // non-finite points: invalid_argument naming the point; the earlier offender wins.
  const auto message = [&](std::vector<double> tt, std::vector<Vector3d> pp) -> std::string {
    std::vector<Vector3d> out(n + 3, sentinel);
    try {
      hamilton::to_mapping_frame(traj, g, tt.data(), pp.data(), n, out.data());
    } catch (const std::out_of_range& e) {
      for (std::size_t i = n; i < n + 3; ++i) REQUIRE(out[i] == sentinel);
      return std::string("range: ") + e.what();
    } catch (const std::invalid_argument& e) {
      for (std::size_t i = n; i < n + 3; ++i) REQUIRE(out[i] == sentinel);
      return std::string("argument: ") + e.what();
    }
    return "no throw";
  };
  std::vector<double> late = t;
  late[1500] = 1.25;
  CHECK_THAT(message(late, pts), Catch::StartsWith("range: hamilton::to_mapping_frame: point 1500 (time 1.25)") &&
                                     Catch::Contains("outside the trajectory's span"));
  std::vector<double> nan = late;
  nan[1499] = std::nan("");
  CHECK_THAT(message(nan, pts), Catch::StartsWith("argument: hamilton::to_mapping_frame: point 1499") &&
                                    Catch::Contains("NaN"));
  std::vector<Vector3d> bad = pts;
  bad[700] = Vector3d(0, std::numeric_limits<double>::infinity(), 1);
  CHECK_THAT(message(late, bad), Catch::StartsWith("argument: hamilton::to_mapping_frame: point 700") &&
                                     Catch::Contains("not finite"));
  bad[700] = pts[700];
  bad[1600] = Vector3d(std::nan(""), 0, 0);
  CHECK_THAT(message(late, bad), Catch::StartsWith("range: hamilton::to_mapping_frame: point 1500"));
  // With clamp, a late point takes the end pose.
  hamilton::PoseOptions<double> clamp;
  clamp.extrapolation = hamilton::Extrapolation::clamp;
  const PoseTrajectory<double> clamped = sbet(f, 0, 1, clamp, true);
  const Vector3d at_end = hamilton::to_mapping_frame(clamped, g, 1.0, pts[3]);
  CHECK(hamilton::to_mapping_frame(clamped, g, 1.25, pts[3]) == at_end);
  // Parameters: rotations unit to 10⁻³ (normalised), everything finite, else refused.
  GeoreferenceParameters<double> off = g;
  off.boresight = Quaterniond(1.0005 * g.boresight.w(), 1.0005 * g.boresight.x(), 1.0005 * g.boresight.y(),
                              1.0005 * g.boresight.z());
  CHECK((hamilton::to_mapping_frame(traj, off, 0.5, pts[3]) - hamilton::to_mapping_frame(traj, g, 0.5, pts[3])).norm() <=
        1e-9);
  off.boresight = Quaterniond(0.9, 0, 0, 0);
  CHECK_THROWS_WITH(hamilton::to_mapping_frame(traj, off, 0.5, pts[3]), Catch::Contains("boresight") &&
                                                                          Catch::Contains("not a unit quaternion"));
  off = g;
  off.navigation_to_mapping = Quaterniond(0, 0, 0, 0);
  CHECK_THROWS_WITH(hamilton::to_mapping_frame(traj, off, 0.5, pts[3]), Catch::Contains("navigation_to_mapping"));
  off = g;
  off.lever_arm.y() = std::nan("");
  CHECK_THROWS_WITH(hamilton::to_mapping_frame(traj, off, 0.5, pts[3]), Catch::Contains("lever arm is not finite"));
  off = g;
  off.time_offset = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(hamilton::to_sensor_frame(traj, off, 0.5, pts[3]), Catch::Contains("time offset is not finite"));
  // The inverse refuses in the same words.
  CHECK_THROWS_WITH(hamilton::to_sensor_frame(traj, g, 2.0, Vector3d(0, 0, 0)),
                    Catch::StartsWith("hamilton::to_sensor_frame: point 0 (time 2)"));
}

TEST_CASE("georeference: the fused loop of sorted double batches, on segments of every series class, against long double",
          "[georeference]") {
  // Keys at 100 Hz turning at 0.3, 10 and 50 rad/s: 0.003 rad per segment (the loop's short
  // series), 0.1 rad (the longer series), 0.5 rad (beyond it: the general form), about an
  // axis that wanders; spline and SLERP; with and without a local origin.
  const Mount mount;
  // Each dispatch level forced in turn (the loop is compiled once per clone).
  struct RestoreLimit {
    ~RestoreLimit() { hamilton::set_simd_limit(hamilton::SimdLevel::avx512); }
  } restore;
  for (const auto level : {hamilton::SimdLevel::baseline, hamilton::SimdLevel::avx2, hamilton::SimdLevel::avx512}) {
  hamilton::set_simd_limit(level);
  for (const double rate : {0.3, 10.0, 50.0}) {
    for (const auto attitude : {hamilton::AttitudeInterpolation::spline, hamilton::AttitudeInterpolation::slerp}) {
      for (const bool origin : {false, true}) {
        std::vector<double> kt;
        std::vector<Quaterniond> kq;
        std::vector<Vector3d> kp;
        for (int i = 0; i <= 100; ++i) {
          const double ti = 0.01 * i;
          kt.push_back(ti);
          const Vector3d axis = Vector3d(std::cos(3 * ti), std::sin(3 * ti), 0.5).normalized();
          kq.push_back(hamilton::from_rotation_vector(Vector3d(rate * ti * axis)));
          kp.push_back(Vector3d(512345.25 + 60 * ti, 5412345.5 + 3 * std::sin(ti), 300 + ti * ti));
        }
        hamilton::PoseOptions<double> o;
        o.attitude = attitude;
        const PoseTrajectory<double> traj(kt, kq, kp, o);
        GeoreferenceParameters<double> g;
        g.boresight = quaternion_of(mount.boresight);
        g.lever_arm = mount.lever.cast<double>();
        g.navigation_to_mapping = hamilton::ned_to_grid_enu(0.02);
        g.time_offset = -0.0004;
        if (origin) g.origin = Vector3d(512000, 5412000, 0);
        std::mt19937_64 rng(17);
        std::uniform_real_distribution<double> ut(0.001, 0.999), ur(-400, 400);
        const std::size_t n = 3000;
        std::vector<double> t(n);
        std::vector<Vector3d> pts(n), out(n);
        for (std::size_t i = 0; i < n; ++i) {
          t[i] = ut(rng);
          pts[i] = Vector3d(ur(rng), ur(rng), ur(rng));
        }
        std::sort(t.begin(), t.end());
        t[n - 1] = 1.0004;  // INS time 1: the end key
        hamilton::to_mapping_frame(traj, g, t.data(), pts.data(), n, out.data());
        // The general form: the same points in reverse order (unsorted times).
        std::vector<double> tr(t.rbegin(), t.rend());
        std::vector<Vector3d> pr(pts.rbegin(), pts.rend()), outr(n);
        hamilton::to_mapping_frame(traj, g, tr.data(), pr.data(), n, outr.data());
        const Mat3L B = hamilton_test::reference_matrix(g.boresight);
        const Mat3L N = hamilton_test::reference_matrix(g.navigation_to_mapping);
        double worst = 0, worst_general = 0;
        for (std::size_t i = 0; i < n; ++i) {
          const double ti = t[i] + g.time_offset;
          const Mat3L R = hamilton_test::reference_matrix(traj.attitude(ti));
          const Vec3L arm = B * pts[i].cast<LD>() + g.lever_arm.cast<LD>();
          // The position cubic of the segment evaluated in long double (a double position of
          // 5·10⁶ m would carry its own rounding, 10⁻⁹ m, into a result 500 m from the origin).
          const std::size_t k = std::min<std::size_t>(
              static_cast<std::size_t>(std::upper_bound(kt.begin(), kt.end(), ti) - kt.begin()) - 1, kt.size() - 2);
          const hamilton::PoseSegment<double, double> seg = traj.segment(k);
          const LD sl = (LD(ti) - LD(kt[k])) / (LD(kt[k + 1]) - LD(kt[k]));
          const Vec3L dp = ((seg.c3.cast<LD>() * sl + seg.c2.cast<LD>()) * sl + seg.c1.cast<LD>()) * sl;
          const Vec3L offset = (seg.position.cast<LD>() - g.origin.cast<LD>()) + dp;
          const Vec3L expect = offset + N * R * arm;
          // The scale of the terms summed: the rotated vector and the position less the origin.
          const double scale = static_cast<double>(arm.norm() + offset.norm());
          // The general form adds the position before subtracting the origin: its rounding
          // at |r_ins| too.
          const double general_scale = scale + traj.position(ti).norm();
          const double error = static_cast<double>((out[i].cast<LD>() - expect).norm());
          worst = std::max(worst, error / (rate < 50 ? scale : general_scale));
          worst_general = std::max(worst_general, (out[i] - outr[n - 1 - i]).norm() / general_scale);
        }
        const double eps = std::numeric_limits<double>::epsilon();
        INFO("level " << static_cast<int>(hamilton::simd_level()) << ", rate " << rate << " rad/s, " << (attitude == hamilton::AttitudeInterpolation::spline ? "spline" : "slerp")
                     << ", origin " << origin << ": against long double " << worst / eps
                     << " eps, against the general form " << worst_general / eps << " eps");
        // docs/georeferencing.md: ≤ 1.35 eps of |R r + a| + |r_ins − o| (GCC 1.30 measured,
        // Clang 1.22; the kernel 1.25); 0.5 rad per segment takes the general form, whose
        // position is rounded at |r_ins| (0.5 nm at 5·10⁶ m): the same bound with |r_ins|
        // added to the scale (0.39 measured). Under -ffast-math 2.5 eps (Clang 2.10 measured).
        const double bound = (hamilton_test::fast_math ? 2.5 : 1.35) * eps;
        CHECK(worst <= bound);
        CHECK(worst_general <= 2 * bound);  // both within the bound of the reference
      }
    }
  }
  }
}

TEST_CASE("georeference: the fused loop refuses the first non-finite point, after the times pass", "[georeference]") {
  const Flight f;
  const Mount m;
  const PoseTrajectory<double> traj = sbet(f, 0, 1, hamilton::PoseOptions<double>(), true);
  const GeoreferenceParameters<double> g = parameters(f, m, true);
  const std::size_t n = 1500;
  std::vector<double> t(n);
  std::vector<Vector3d> pts(n, Vector3d(0, 5, 300));
  for (std::size_t i = 0; i < n; ++i) t[i] = 0.0006 * static_cast<double>(i);
  const Vector3d sentinel(-7, -7, -7);
  for (const std::size_t at : {std::size_t(0), std::size_t(700), std::size_t(1499)}) {
    for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
      std::vector<Vector3d> p = pts, out(n + 2, sentinel);
      p[at](static_cast<Eigen::Index>(at % 3)) = bad;
      if (at == 700) p[1200].x() = bad;  // a later one too: the first is named
      std::string what = "no throw";
      try {
        hamilton::to_mapping_frame(traj, g, t.data(), p.data(), n, out.data());
      } catch (const std::invalid_argument& e) {
        what = e.what();
      }
      CHECK_THAT(what, Catch::StartsWith("hamilton::to_mapping_frame: point " + std::to_string(at) + " (") &&
                           Catch::Contains("not finite"));
      CHECK(out[n] == sentinel);
      CHECK(out[n + 1] == sentinel);
    }
  }
  // Float points, each component and sign; and the largest finite values, which are points
  // (their results overflow, as the general form's do), not refused.
  std::vector<Eigen::Vector3f> pf(n, Eigen::Vector3f(0, 5, 300));
  std::vector<Eigen::Vector3f> outf(n);
  for (const float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                          -std::numeric_limits<float>::infinity()}) {
    for (Eigen::Index c = 0; c < 3; ++c) {
      std::vector<Eigen::Vector3f> p = pf;
      p[900](c) = bad;
      CHECK_THROWS_WITH(hamilton::to_mapping_frame(traj, g, t.data(), p.data(), n, outf.data()),
                        Catch::StartsWith("hamilton::to_mapping_frame: point 900 (") && Catch::Contains("not finite"));
    }
  }
  std::vector<Eigen::Vector3f> huge_f = pf;
  huge_f[3] = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  huge_f[4] = Eigen::Vector3f::Constant(-std::numeric_limits<float>::max());
  CHECK_NOTHROW(hamilton::to_mapping_frame(traj, g, t.data(), huge_f.data(), n, outf.data()));
  std::vector<Vector3d> huge_d = pts, outd(n);
  huge_d[5] = Vector3d::Constant(std::numeric_limits<double>::max());
  huge_d[6] = Vector3d(std::numeric_limits<double>::denorm_min(), -std::numeric_limits<double>::max(), 0);
  CHECK_NOTHROW(hamilton::to_mapping_frame(traj, g, t.data(), huge_d.data(), n, outd.data()));
}

// The kernel against the plain loop (see the test case below) for points of S and outputs
// of Q on one trajectory: the worst difference over the scale summed, in eps of double, less
// for float outputs one float ulp of each output (their rounding may fall either side).
template <typename S, typename Q>
double kernel_against_plain_loop(const PoseTrajectory<double>& traj, const GeoreferenceParameters<double>& g,
                                 hamilton::SimdLevel kernel_level) {
  using VS = Eigen::Matrix<S, 3, 1>;
  using VQ = Eigen::Matrix<Q, 3, 1>;
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> ur(-400, 400);
  const VQ sentinel = VQ::Constant(Q(-7));
  double worst = 0;
  for (std::size_t n = 1; n <= 80; ++n) {
    for (std::size_t offset = 0; offset < 16; ++offset) {
      // The batch from element `offset` of its arrays (12- or 24-byte points from a 16-byte
      // boundary: every 4- or 8-byte offset mod 64), a point each 1/2000 s from
      // 0.013 + offset/200 s (the last offsets' runs cross the key at 0.1 s).
      std::vector<double> tb(n + 16);
      std::vector<VS> pb(n + 16);
      std::vector<VQ> plain(n + 18, sentinel), kernel(n + 18, sentinel);
      for (std::size_t i = 0; i < n; ++i) {
        tb[offset + i] = 0.013 + static_cast<double>(offset) / 200 + static_cast<double>(i) / 2000;
        pb[offset + i] = Vector3d(ur(rng), ur(rng), ur(rng)).cast<S>();
      }
      const double* t = tb.data() + offset;
      const VS* pts = pb.data() + offset;
      hamilton::set_simd_limit(hamilton::SimdLevel::baseline);
      hamilton::to_mapping_frame(traj, g, t, pts, n, plain.data() + offset);
      hamilton::set_simd_limit(kernel_level);
      hamilton::to_mapping_frame(traj, g, t, pts, n, kernel.data() + offset);
      for (std::size_t i = 0; i < n; ++i) {
        const VQ& k = kernel[offset + i];
        const VQ& p = plain[offset + i];
        const double scale =
            (g.lever_arm + pts[i].template cast<double>()).norm() + (traj.position(t[i]) - g.origin).norm();
        double error = 0;
        for (Eigen::Index c = 0; c < 3; ++c) {
          const Q a = std::abs(p(c));
          const double rounding = std::is_same_v<Q, float> ? double(std::nextafter(a, std::numeric_limits<Q>::infinity()) - a) : 0.0;
          error = std::max(error, std::max(0.0, std::abs(double(k(c)) - double(p(c))) - rounding));
        }
        worst = std::max(worst, error / scale);
      }
      CHECK(kernel[offset + n] == sentinel);
      CHECK(plain[offset + n] == sentinel);
    }
  }
  return worst / std::numeric_limits<double>::epsilon();
}

TEST_CASE("georeference: the fused loop's AVX-512 and AVX2 kernels against its plain loop, at every length, offset and "
          "lane",
          "[georeference]") {
  // The kernels (kernels/georeference_avx512.hpp, kernels/georeference_avx2.hpp) contract the
  // plain loop's products and sums into FMA: within 2 eps of the scale summed
  // (|R r + a| + |r_ins − o|) of the plain loop, which the baseline level runs; float outputs
  // within that and their own rounding. Float and double points and outputs; runs of every
  // length from 1 to 80 (the kernels' groups of 16, 8 and 4, the plain tail); arrays at every
  // offset mod 64; prefetches bounded by the arrays; a run that crosses a key; both series
  // classes; nothing written past n. A kernel that the CPU cannot run (or the build did not
  // compile), or that is the build's only path (built for its target: no dispatch), has
  // nothing to compare, and the test says so (a visible SKIP) rather than compare a path with
  // itself.
  std::vector<hamilton::SimdLevel> levels;
#if defined(__AVX512F__)
  WARN("SKIPPED for AVX-512: built for it, the kernel is this build's only path");
#else
  if (HAMILTON_AVX512_KERNELS && hamilton::detail::avx512_kernels_active()) {
    levels.push_back(hamilton::SimdLevel::avx512);
  } else {
    WARN("SKIPPED for AVX-512: no AVX-512 kernel here (not compiled in, or the CPU has no AVX-512)");
  }
#endif
#if defined(__AVX2__) && defined(__FMA__)
  WARN("SKIPPED for AVX2: built for it, the AVX2 kernel runs at every level");
#else
  if (HAMILTON_AVX2_KERNELS && hamilton::detail::avx2_kernels_active()) {
    levels.push_back(hamilton::SimdLevel::avx2);
  } else {
    WARN("SKIPPED for AVX2: no AVX2 kernel here (not compiled in, or the CPU has no AVX2)");
  }
#endif
  if (levels.empty()) return;
  struct RestoreLimit {
    ~RestoreLimit() { hamilton::set_simd_limit(hamilton::SimdLevel::avx512); }
  } restore;
  const Mount mount;
  for (const double rate : {0.05, 1.0}) {  // 0.005 and 0.1 rad per 10 Hz segment: both classes
    std::vector<double> kt;
    std::vector<Quaterniond> kq;
    std::vector<Vector3d> kp;
    for (int i = 0; i <= 3; ++i) {
      const double ti = 0.1 * i;
      const Vector3d axis = Vector3d(std::cos(3 * ti), std::sin(3 * ti), 0.5).normalized();
      kq.push_back(hamilton::from_rotation_vector(Vector3d(rate * ti * axis)));
      kt.push_back(ti);
      kp.push_back(Vector3d(512345.25 + 6 * ti, 5412345.5 + 3 * std::sin(7 * ti), 300 + ti * ti));
    }
    const PoseTrajectory<double> traj(kt, kq, kp, hamilton::PoseOptions<double>());
    GeoreferenceParameters<double> g;
    g.boresight = quaternion_of(mount.boresight);
    g.lever_arm = mount.lever.cast<double>();
    g.navigation_to_mapping = hamilton::ned_to_grid_enu(0.02);
    g.origin = Vector3d(512000, 5412000, 0);
    for (const hamilton::SimdLevel level : levels) {
      const double dd = kernel_against_plain_loop<double, double>(traj, g, level);
      const double fd = kernel_against_plain_loop<float, double>(traj, g, level);
      const double df = kernel_against_plain_loop<double, float>(traj, g, level);
      const double ff = kernel_against_plain_loop<float, float>(traj, g, level);
      INFO("rate " << rate << " rad/s, level " << static_cast<int>(level) << ": kernel against the plain loop " << dd
                   << " eps (double points and outputs), " << fd << " (float points), " << df << " (float outputs), "
                   << ff << " (float both)");
      CHECK(dd <= 2);
      CHECK(fd <= 2);
      CHECK(df <= 2);
      CHECK(ff <= 2);
      CHECK((dd > 0 || fd > 0 || df > 0 || ff > 0));  // the kernel ran: FMA moved some result
    }
    // Float outputs beyond ±FLT_MAX are ±∞ on both paths (narrow_to), the finite ones equal.
    std::vector<double> t(40);
    std::vector<Vector3d> huge(40);
    std::vector<Vector3f> plain(40), kernel(40);
    for (std::size_t i = 0; i < 40; ++i) {
      t[i] = 0.02 + static_cast<double>(i) / 2000;
      const double x = (i % 2 ? 1 : -1) * std::ldexp(1.0, 100 + static_cast<int>(i % 40));
      huge[i] = Vector3d(x, i % 3 ? x : 1.0, 3.0);
    }
    hamilton::set_simd_limit(hamilton::SimdLevel::baseline);
    hamilton::to_mapping_frame(traj, g, t.data(), huge.data(), 40, plain.data());
    // (Compared by their bits: -ffast-math folds std::isinf and comparisons with ∞.)
    const auto bits = [](float x) {
      std::uint32_t b;
      std::memcpy(&b, &x, sizeof b);
      return b;
    };
    for (const hamilton::SimdLevel level : levels) {
      hamilton::set_simd_limit(level);
      hamilton::to_mapping_frame(traj, g, t.data(), huge.data(), 40, kernel.data());
      int infinite = 0;
      for (std::size_t i = 0; i < 40; ++i) {
        for (Eigen::Index c = 0; c < 3; ++c) {
          const bool inf = (bits(plain[i](c)) & 0x7FFFFFFFu) == 0x7F800000u;
          infinite += inf ? 1 : 0;
          if (inf) CHECK(bits(kernel[i](c)) == bits(plain[i](c)));
        }
      }
      CHECK(infinite > 20);
    }
  }
  // Just beyond ±FLT_MAX, where rounding to float gives ±FLT_MAX but narrow_to ±∞ (and just
  // below, where both give FLT_MAX): with the identity everywhere each output is its point.
  const PoseTrajectory<double> still({0.0, 1.0}, {Quaterniond::identity(), Quaterniond::identity()},
                                     {Vector3d::Zero(), Vector3d::Zero()}, hamilton::PoseOptions<double>());
  const double top = double(std::numeric_limits<float>::max());
  std::vector<double> t(40);
  std::vector<Vector3d> edge(40);
  for (std::size_t i = 0; i < 40; ++i) {
    t[i] = 0.1 + static_cast<double>(i) / 100;
    const double beyond = (i % 2 ? 1 : -1) * top * (1 + std::ldexp(1.0, -26 - static_cast<int>(i % 5)));
    edge[i] = Vector3d(beyond, -beyond, top * (1 - std::ldexp(1.0, -30)));
  }
  std::vector<Vector3f> plain(40), kernel(40);
  hamilton::set_simd_limit(hamilton::SimdLevel::baseline);
  hamilton::to_mapping_frame(still, GeoreferenceParameters<double>(), t.data(), edge.data(), 40, plain.data());
  for (std::size_t i = 0; i < 40; ++i) {
    std::uint32_t b;  // (by its bits: -ffast-math folds std::isinf)
    std::memcpy(&b, &plain[i].x(), sizeof b);
    REQUIRE((b & 0x7FFFFFFFu) == 0x7F800000u);
    REQUIRE(plain[i].z() == std::numeric_limits<float>::max());
  }
  for (const hamilton::SimdLevel level : levels) {
    hamilton::set_simd_limit(level);
    hamilton::to_mapping_frame(still, GeoreferenceParameters<double>(), t.data(), edge.data(), 40, kernel.data());
    CHECK(std::memcmp(plain.data(), kernel.data(), sizeof(Vector3f) * plain.size()) == 0);
  }
}

TEST_CASE("georeference: the fused loop refuses a non-finite point in every lane of its groups", "[georeference]") {
  // Points 2048 … 2088, one run in the second chunk (a point each 10 µs, 500 a segment): the
  // kernel's groups of 16 and 8 and the plain tail; each component and NaN, +Inf, −Inf in
  // turn; at each dispatch level.
  struct RestoreLimit {
    ~RestoreLimit() { hamilton::set_simd_limit(hamilton::SimdLevel::avx512); }
  } restore;
  const Flight f;
  const Mount m;
  const PoseTrajectory<double> traj = sbet(f, 0, 1, hamilton::PoseOptions<double>(), true);
  const GeoreferenceParameters<double> g = parameters(f, m, true);
  const std::size_t n = 2048 + 41;
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = 0.00001 * static_cast<double>(i);
  const std::vector<Vector3d> pts(n, Vector3d(0, 5, 300));
  std::vector<Vector3d> out(n);
  const double bad[] = {std::nan(""), std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const auto level : {hamilton::SimdLevel::baseline, hamilton::SimdLevel::avx2, hamilton::SimdLevel::avx512}) {
    hamilton::set_simd_limit(level);
    int refused = 0;
    for (std::size_t at = 2048; at < n; ++at) {
      std::vector<Vector3d> p = pts;
      p[at](static_cast<Eigen::Index>(at % 3)) = bad[(at / 3) % 3];
      try {
        hamilton::to_mapping_frame(traj, g, t.data(), p.data(), n, out.data());
      } catch (const std::invalid_argument& e) {
        if (std::string(e.what()).rfind("hamilton::to_mapping_frame: point " + std::to_string(at) + " (", 0) == 0) ++refused;
      }
    }
    // Float points: the same lanes.
    const std::vector<Vector3f> pf(n, Vector3f(0, 5, 300));
    int refused_float = 0;
    for (std::size_t at = 2048; at < n; ++at) {
      std::vector<Vector3f> p = pf;
      p[at](static_cast<Eigen::Index>(at % 3)) = static_cast<float>(bad[(at / 3) % 3]);
      try {
        hamilton::to_mapping_frame(traj, g, t.data(), p.data(), n, out.data());
      } catch (const std::invalid_argument& e) {
        if (std::string(e.what()).rfind("hamilton::to_mapping_frame: point " + std::to_string(at) + " (", 0) == 0) {
          ++refused_float;
        }
      }
    }
    INFO("level " << static_cast<int>(hamilton::simd_level()));
    CHECK(refused == static_cast<int>(n - 2048));
    CHECK(refused_float == static_cast<int>(n - 2048));
  }
}
