// Tests of hamilton/uncertainty.hpp: the georeferencing equation's Jacobian, column by column,
// against central differences of the equation written out here in 50-digit arithmetic
// (Boost.Multiprecision); the linearised covariance against a Monte Carlo of 10⁵ draws at nadir,
// 30° and 60° off nadir at 1000 m range; the projection's part against differences of
// utm_forward; PoseTrajectory's angular rate; and the budget file's errors.
#include <hamilton/dispatch.hpp>
#include <hamilton/geodetic_trajectory.hpp>
#include <hamilton/transverse_mercator.hpp>
#include <hamilton/uncertainty.hpp>

#include <boost/multiprecision/cpp_dec_float.hpp>
#include <catch2/catch.hpp>
#include <support/synthetic_flight.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Big = boost::multiprecision::cpp_dec_float_50;

const double pi = 3.14159265358979323846;
const double deg = pi / 180;

template <typename T>
using M3 = Eigen::Matrix<T, 3, 3>;
template <typename T>
using V3 = Eigen::Matrix<T, 3, 1>;

/// The rotation by angle about a coordinate axis (0 x, 1 y, 2 z), written out.
template <typename T>
M3<T> axis(int k, const T& angle) {
  using std::cos;
  using std::sin;
  const T c = cos(angle), s = sin(angle);
  M3<T> m = M3<T>::Identity();
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  m(i, i) = c;
  m(j, j) = c;
  m(i, j) = -s;
  m(j, i) = s;
  return m;
}

/// R_z(c) R_y(b) R_x(a).
template <typename T>
M3<T> zyx(const T& a, const T& b, const T& c) {
  return axis(2, c) * axis(1, b) * axis(0, a);
}

/// exp of the skew matrix of v (Rodrigues).
template <typename T>
M3<T> exp_skew(const V3<T>& v) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T angle = sqrt(v.squaredNorm());
  M3<T> K;
  K << T(0), -v.z(), v.y(), v.z(), T(0), -v.x(), -v.y(), v.x(), T(0);
  if (angle == T(0)) return M3<T>::Identity();
  return M3<T>::Identity() + K * (sin(angle) / angle) + K * K * ((T(1) - cos(angle)) / (angle * angle));
}

/// A survey geometry: the NED frame at the aircraft, its roll, pitch, heading, the motion, the
/// mounting (boresight angles), the return.
struct Scene {
  double latitude = 47 * deg, longitude = 11 * deg;
  Vector3d position = Vector3d::Zero();  // ECEF
  Vector3d rph = Vector3d(2 * deg, 1.5 * deg, 30 * deg);
  Vector3d velocity = Vector3d(30, 50, -1);          // ECEF, m/s
  Vector3d angular_velocity = Vector3d(0.01, -0.02, 0.03);  // ECEF, rad/s
  Vector3d boresight = Vector3d(0.1 * deg, -0.05 * deg, 0.2 * deg);
  Vector3d lever = Vector3d(0.3, -0.1, 0.5);
  Vector3d p = Vector3d(0, 0, 1000);

  Scene() { position = hamilton::to_ecef(hamilton::Geodetic<double>{latitude, longitude, 1200}); }

  Matrix3d ned_to_ecef() const { return hamilton::to_rotation_matrix(hamilton::ned_to_ecef(latitude, longitude)); }

  /// The return's ECEF position with the 15 inputs perturbed by e (the header's column order),
  /// in T arithmetic: x = r + v e12 + R_n^e e0..2 + exp([ω] e12) R_n^e R_b^n(rph + e3..5)
  /// (R_s^b(boresight + e6..8) p(e13, e14) + a + e9..11), p(e13, e14) = R_x(e14) p (1 + e13/|p|).
  template <typename T>
  V3<T> equation(const Eigen::Matrix<T, 15, 1>& e) const {
    const M3<T> Rne = ned_to_ecef().cast<T>();
    const V3<T> lever_t = lever.cast<T>() + e.template segment<3>(9);
    using std::sqrt;
    const V3<T> p0 = p.cast<T>();
    const V3<T> pe = axis(0, e(14)) * (p0 * (T(1) + e(13) / sqrt(p0.squaredNorm())));
    const M3<T> Rsb = zyx(T(boresight.x()) + e(6), T(boresight.y()) + e(7), T(boresight.z()) + e(8));
    const M3<T> Rbn = zyx(T(rph.x()) + e(3), T(rph.y()) + e(4), T(rph.z()) + e(5));
    const V3<T> w = exp_skew(V3<T>(angular_velocity.cast<T>() * e(12))) * Rne * Rbn * (Rsb * pe + lever_t);
    return position.cast<T>() + velocity.cast<T>() * e(12) + Rne * e.template segment<3>(0) + w;
  }

  hamilton::ReturnGeometry geometry() const {
    hamilton::ReturnGeometry g;
    g.ned_to_ecef = ned_to_ecef();
    g.body_to_ecef = hamilton::ned_to_ecef(latitude, longitude) * hamilton::from_roll_pitch_heading(rph.x(), rph.y(), rph.z());
    g.velocity = velocity;
    g.angular_velocity = angular_velocity;
    g.boresight = hamilton::from_roll_pitch_heading(boresight.x(), boresight.y(), boresight.z());
    g.lever_arm = lever;
    g.sensor_point = p;
    return g;
  }
};

/// The budget of the example (1σ; angles in degrees there).
hamilton::UncertaintyBudget example_budget() {
  hamilton::UncertaintyBudget b;
  b.position_ned = Vector3d(0.05, 0.05, 0.10);
  b.attitude = Vector3d(0.0025, 0.0025, 0.003) * deg;
  b.boresight = Vector3d(0.001, 0.001, 0.004) * deg;
  b.lever_arm = Vector3d(0.02, 0.02, 0.02);
  b.range = 0.02;
  b.scan_angle = 0.001 * deg;
  return b;
}

/// The per-return path, the batch form's reference: return_geometry, return_covariance_ecef, and
/// the local frame at the return's geodetic position.
Matrix3d per_return_enu(const hamilton::PoseTrajectory<double>& traj, const hamilton::GeoreferenceParameters<double>& g,
                        const hamilton::UncertaintyBudget& b, double t, const Vector3d& p) {
  const hamilton::ReturnGeometry r = hamilton::return_geometry(traj, g, t, p);
  const hamilton::Geodetic<double> at = hamilton::to_geodetic(hamilton::to_mapping_frame(traj, g, t, p));
  return hamilton::ecef_to_enu_covariance(hamilton::return_covariance_ecef(r, b), at.latitude, at.longitude);
}

}  // namespace

TEST_CASE("return_jacobian: every column within 1e-10 of central differences of the equation in 50 digits",
          "[uncertainty]") {
  std::mt19937_64 g(41);
  std::uniform_real_distribution<double> U(-1, 1);
  double worst = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Scene s;
    s.latitude = 80 * deg * U(g);
    s.longitude = pi * U(g);
    s.position = hamilton::to_ecef(hamilton::Geodetic<double>{s.latitude, s.longitude, 1000 + 500 * U(g)});
    s.rph = Vector3d(0.5 * U(g), 0.4 * U(g), pi * U(g));
    s.boresight = Vector3d(0.05 * U(g), 0.05 * U(g), 0.05 * U(g));
    s.velocity = 80 * Vector3d(U(g), U(g), U(g));
    s.angular_velocity = 0.1 * Vector3d(U(g), U(g), U(g));
    s.lever = Vector3d(U(g), U(g), U(g));
    const double scan = 60 * deg * U(g);
    s.p = (300 + 3000 * (0.5 + 0.5 * U(g))) * Vector3d(0.1 * U(g), std::sin(scan), std::cos(scan));
    const Eigen::Matrix<double, 3, 15> J = hamilton::return_jacobian(s.geometry());
    for (int k = 0; k < 15; ++k) {
      const Big h("1e-20");
      Eigen::Matrix<Big, 15, 1> e = Eigen::Matrix<Big, 15, 1>::Zero();
      e(k) = h;
      const V3<Big> plus = s.equation<Big>(e);
      e(k) = -h;
      const V3<Big> minus = s.equation<Big>(e);
      const V3<Big> d = (plus - minus) / (2 * h);
      const Vector3d reference(static_cast<double>(d.x()), static_cast<double>(d.y()), static_cast<double>(d.z()));
      worst = std::max(worst, (J.col(k) - reference).norm() / reference.norm());
    }
  }
  INFO("worst column, relative to its norm: " << worst);
  CHECK(worst <= 1e-10);
}

TEST_CASE("return_covariance_ecef: the linearised sigma within 2 % of a Monte Carlo of 1e5 draws at nadir, 30 and 60 "
          "degrees off nadir, 1000 m range",
          "[uncertainty]") {
  const hamilton::UncertaintyBudget b = example_budget();
  const Eigen::Matrix<double, 15, 1> sigma = b.variances().cwiseSqrt();
  for (const double off_nadir : {0.0, 30.0, 60.0}) {
    Scene s;
    s.p = 1000 * Vector3d(0, std::sin(off_nadir * deg), std::cos(off_nadir * deg));
    const Vector3d x0 = s.equation<double>(Eigen::Matrix<double, 15, 1>::Zero());
    const hamilton::Geodetic<double> at = hamilton::to_geodetic(x0);
    const Matrix3d linear = hamilton::ecef_to_enu_covariance(hamilton::return_covariance_ecef(s.geometry(), b),
                                                             at.latitude, at.longitude);
    const Matrix3d M = hamilton::to_rotation_matrix(hamilton::enu_to_ecef(at.latitude, at.longitude)).transpose();
    std::mt19937_64 g(43 + static_cast<unsigned>(off_nadir));
    std::normal_distribution<double> N(0, 1);
    const int draws = 100000;
    Matrix3d sum = Matrix3d::Zero();
    for (int i = 0; i < draws; ++i) {
      Eigen::Matrix<double, 15, 1> e;
      for (int k = 0; k < 15; ++k) e(k) = sigma(k) * N(g);
      const Vector3d d = M * (s.equation<double>(e) - x0);
      sum += d * d.transpose();
    }
    const Matrix3d mc = sum / draws;
    const hamilton::Uncertainty95 u = hamilton::uncertainty95(linear), v = hamilton::uncertainty95(mc);
    INFO(off_nadir << " deg off nadir: sigma E, N, U linearised " << std::sqrt(linear(0, 0)) << ", " << std::sqrt(linear(1, 1))
                   << ", " << std::sqrt(linear(2, 2)) << "; Monte Carlo " << std::sqrt(mc(0, 0)) << ", "
                   << std::sqrt(mc(1, 1)) << ", " << std::sqrt(mc(2, 2)) << "; THU95 " << u.horizontal << " / "
                   << v.horizontal << ", TVU95 " << u.vertical << " / " << v.vertical);
    for (int k = 0; k < 3; ++k) CHECK(std::abs(std::sqrt(linear(k, k)) / std::sqrt(mc(k, k)) - 1) <= 0.02);
    CHECK(std::abs(u.horizontal / v.horizontal - 1) <= 0.02);
    CHECK(std::abs(u.vertical / v.vertical - 1) <= 0.02);
  }
}

TEST_CASE("enu_to_grid_covariance: the projection's own Jacobian, against differences of utm_forward", "[uncertainty]") {
  // Displacements east and north of a point 2.3° east of zone 32's central meridian, their grid
  // images by utm_forward: the 2×2 Jacobian, against the rotation by γ and the scale k.
  const hamilton::Geodetic<double> at{48.2 * deg, 11.3 * deg, 0};
  const hamilton::GridPoint<double> u = hamilton::utm_forward(at, 32, true);
  const hamilton::LocalFrame<double> local(at);
  Eigen::Matrix2d D;
  for (int k = 0; k < 2; ++k) {
    const double h = 0.5;  // metres: second-order terms below 1e-9 relative
    Vector3d step = Vector3d::Zero();
    step[k] = h;
    const hamilton::GridPoint<double> a = hamilton::utm_forward(local.to_geodetic(step), 32, true);
    const hamilton::GridPoint<double> b = hamilton::utm_forward(local.to_geodetic(Vector3d(-step)), 32, true);
    D(0, k) = (a.easting - b.easting) / (2 * h);
    D(1, k) = (a.northing - b.northing) / (2 * h);
  }
  Matrix3d c = Matrix3d::Zero();
  c(0, 0) = 0.04;
  c(1, 1) = 0.09;
  c(0, 1) = c(1, 0) = 0.01;
  c(2, 2) = 0.16;
  const Matrix3d grid = hamilton::enu_to_grid_covariance(c, u.convergence, u.scale);
  const Eigen::Matrix2d expected = D * c.topLeftCorner<2, 2>() * D.transpose();
  INFO("convergence " << u.convergence / deg << " deg, scale " << u.scale);
  CHECK((grid.topLeftCorner<2, 2>() - expected).cwiseAbs().maxCoeff() <= 1e-9);
  CHECK(grid(2, 2) == c(2, 2));
  CHECK(std::abs(u.convergence) > 1 * deg);  // (a rotation the test can see)
}

TEST_CASE("PoseTrajectory::angular_velocity_world: the spline's and SLERP's rates against differences of the attitude",
          "[uncertainty]") {
  std::vector<double> times;
  std::vector<hamilton::Quaterniond> q;
  std::vector<Vector3d> x;
  for (int i = 0; i <= 50; ++i) {
    const double t = 0.005 * i;
    times.push_back(t);
    q.push_back(hamilton::from_roll_pitch_heading(0.2 * std::sin(3 * t), 0.1 * std::cos(2 * t), 1 + 0.5 * t));
    x.emplace_back(t, 2 * t, 0);
  }
  for (const auto mode : {hamilton::AttitudeInterpolation::spline, hamilton::AttitudeInterpolation::slerp}) {
    hamilton::PoseOptions<double> o;
    o.attitude = mode;
    const hamilton::PoseTrajectory<double> traj(times, q, x, o);
    const double t = 0.1234, h = 1e-6;
    // ω from q(t + h) q(t − h)*: its rotation vector over 2h (world frame).
    const Vector3d w = hamilton::to_rotation_vector(hamilton::Quaterniond(traj.attitude(t + h) * traj.attitude(t - h).conjugate())) / (2 * h);
    CHECK((traj.angular_velocity_world(t) - w).norm() <= 1e-6 * w.norm());
  }
  const hamilton::PoseTrajectory<double> traj(times, q, x);
  CHECK_THROWS_AS(traj.angular_velocity_world(1.0), std::out_of_range);
}

TEST_CASE("read_uncertainty_budget: the documented file read, and an unknown key, a negative sigma or a non-number "
          "named by its line",
          "[uncertainty][input]") {
  const std::string path = "hamilton_budget_" + std::to_string(std::random_device{}()) + ".txt";
  const auto write = [&](const std::string& text) { std::ofstream(path) << text; };
  write("position_north = 0.05     # m\nposition_east = 0.05\nposition_down = 0.10\nroll = 0.0025  # degrees\n"
        "pitch = 0.0025\nheading = 0.003\nboresight_roll = 0.001\nboresight_pitch = 0.001\nboresight_yaw = 0.004\n"
        "lever_arm_x = 0.02\nlever_arm_y = 0.02\nlever_arm_z = 0.02\nrange = 0.02\n\n  # scanner\nscan_angle = 0.001\n"
        "time_offset = 0\n");
  const hamilton::UncertaintyBudget b = hamilton::read_uncertainty_budget(path);
  const hamilton::UncertaintyBudget e = example_budget();
  CHECK((b.variances() - e.variances()).cwiseAbs().maxCoeff() <= 1e-18);
  CHECK(std::abs(b.attitude.z() - 0.003 * deg) <= 1e-20);
  // The beam divergence γ adds (γ/4)² to the scan angle's variance; every other variance is its σ².
  hamilton::UncertaintyBudget d;
  d.scan_angle = 0.003;
  d.beam_divergence = 0.004;
  d.time_offset = 2e-6;
  d.lever_arm.y() = 0.5;
  CHECK(std::abs(d.variances()(14) - (9e-6 + 1e-6)) <= 1e-20);
  CHECK(d.variances()(12) == 4e-12);
  CHECK(d.variances()(10) == 0.25);
  const auto error = [&](const std::string& text) -> std::string {
    write(text);
    try {
      (void)hamilton::read_uncertainty_budget(path);
    } catch (const std::runtime_error& x) {
      return x.what();
    }
    return "";
  };
  CHECK(error("range = 0.02\nrnage = 0.1\n").find("line 2: unknown key \"rnage\"") != std::string::npos);
  CHECK(error("# σ\nroll = -0.1\n").find("line 2: roll = -0.1 is negative") != std::string::npos);
  CHECK(error("\n\npitch = 0.1deg\n").find("line 3: pitch = \"0.1deg\" is not a number") != std::string::npos);
  CHECK(error("range = 0.02\nrange = 0.03\n").find("line 2: range is given twice") != std::string::npos);
  CHECK(error("range 0.02\n").find("line 1: not a \"key = value\" line") != std::string::npos);
  CHECK(error("range = nan\n").find("not a number") != std::string::npos);
  CHECK(error("range = 0.02\n").empty());
  std::remove(path.c_str());
  CHECK(error("").empty());
  CHECK_THROWS_WITH(hamilton::read_uncertainty_budget(path + ".missing"), Catch::Contains("cannot open"));
}

TEST_CASE("return_covariance_enu: the batch form agrees with return_geometry and return_covariance_ecef per return, "
          "at every SIMD level",
          "[uncertainty]") {
  // The synthetic flight's SBET as a pose trajectory in ECEF; returns below and beside it with a
  // time offset, spline and SLERP, the time offset's σ zero (its column skipped) and not.
  const hamilton_test::Flight f;
  std::vector<hamilton::SbetRecord> records;
  for (int i = 0; i <= 2000; ++i) records.push_back(f.record(i / 200.0));
  for (const auto mode : {hamilton::AttitudeInterpolation::spline, hamilton::AttitudeInterpolation::slerp}) {
    hamilton::PoseOptions<double> o;
    o.attitude = mode;
    const hamilton::PoseTrajectory<double> traj = hamilton::ecef_pose_trajectory(records, o);
    hamilton::GeoreferenceParameters<double> g;
    g.boresight = hamilton::from_roll_pitch_heading(0.1 * deg, -0.05 * deg, 0.2 * deg);
    g.lever_arm = Vector3d(0.3, -0.1, 0.5);
    g.time_offset = 0.002;
    std::vector<double> t;
    std::vector<Vector3d> p;
    for (int i = 0; i < 5000; ++i) {
      t.push_back(345600 + 0.5 + 0.0018 * i);
      const double a = 0.9 * std::sin(0.37 * i);
      p.push_back(1500 * Vector3d(0.05 * std::cos(0.11 * i), std::sin(a), std::cos(a)));
    }
    struct Reset {
      ~Reset() { hamilton::set_simd_limit(hamilton::SimdLevel::avx512); }
    } reset;
    for (const auto level : {hamilton::SimdLevel::baseline, hamilton::SimdLevel::avx2, hamilton::SimdLevel::avx512})
    for (const double time_sigma : {0.0, 1e-4}) {
      hamilton::set_simd_limit(level);
      hamilton::UncertaintyBudget b = example_budget();
      b.time_offset = time_sigma;
      std::vector<Matrix3d> c(t.size());
      hamilton::return_covariance_enu(traj, g, b, t.data(), p.data(), t.size(), c.data());
      double worst = 0;
      for (std::size_t i = 0; i < t.size(); i += 7) {
        const Matrix3d expected = per_return_enu(traj, g, b, t[i], p[i]);
        worst = std::max(worst, (c[i] - expected).cwiseAbs().maxCoeff() / expected.norm());
      }
      INFO("level " << static_cast<int>(level) << ", time offset sigma " << time_sigma << ": worst relative difference "
                    << worst);
      CHECK(worst <= 1e-12);
    }
  }
}

TEST_CASE("EpochAccuracy: an smrmsg file's sigma interpolated per return, in the batch form as per return",
          "[uncertainty]") {
  const hamilton_test::Flight f;
  std::vector<hamilton::SbetRecord> records;
  for (int i = 0; i <= 2000; ++i) records.push_back(f.record(i / 200.0));
  const hamilton::PoseTrajectory<double> traj = hamilton::ecef_pose_trajectory(records);
  std::vector<hamilton::SmrmsgRecord> accuracy;  // 1 Hz, growing and shrinking
  for (int i = 0; i <= 10; ++i) {
    hamilton::SmrmsgRecord r;
    r.time = 345600 + i;
    r.position_rms = Vector3d(0.02 + 0.01 * i, 0.03 + 0.005 * i, 0.05 + 0.02 * (i % 3));
    r.roll_rms = 0.1 + 0.02 * i;  // arc-minutes
    r.pitch_rms = 0.15;
    r.heading_rms = 0.3 - 0.01 * i;
    accuracy.push_back(r);
  }
  const hamilton::EpochAccuracy e(accuracy);
  // Interpolation, by hand: halfway between epochs 3 and 4, and held outside the span.
  const Eigen::Matrix<double, 6, 1> mid = e.sigmas(345603.5);
  CHECK(std::abs(mid(0) - 0.055) <= 1e-15);
  CHECK(std::abs(mid(3) - (0.1 + 0.07) * pi / (180 * 60)) <= 1e-18);
  CHECK(e.sigmas(345500)(1) == 0.03);
  CHECK(std::abs(e.sigmas(345700)(5) - 0.2 * pi / (180 * 60)) <= 1e-18);
  CHECK_THROWS_AS(hamilton::EpochAccuracy(std::vector<hamilton::SmrmsgRecord>()), std::invalid_argument);
  hamilton::GeoreferenceParameters<double> g;
  g.lever_arm = Vector3d(0.3, -0.1, 0.5);
  g.time_offset = 0.002;
  std::vector<double> t;
  std::vector<Vector3d> p;
  for (int i = 0; i < 3000; ++i) {
    t.push_back(345600 + 0.5 + 0.003 * i);
    const double a = 0.9 * std::sin(0.37 * i);
    p.push_back(1500 * Vector3d(0, std::sin(a), std::cos(a)));
  }
  const hamilton::UncertaintyBudget b = example_budget();
  std::vector<Matrix3d> c(t.size());
  hamilton::return_covariance_enu(traj, g, b, t.data(), p.data(), t.size(), c.data(), &e);
  double worst = 0;
  for (std::size_t i = 0; i < t.size(); i += 11) {
    hamilton::UncertaintyBudget bi = b;
    const Eigen::Matrix<double, 6, 1> s = e.sigmas(t[i] + g.time_offset);
    bi.position_ned = s.head<3>();
    bi.attitude = s.tail<3>();
    const Matrix3d expected = per_return_enu(traj, g, bi, t[i], p[i]);
    worst = std::max(worst, (c[i] - expected).cwiseAbs().maxCoeff() / expected.norm());
  }
  INFO("worst relative difference " << worst);
  CHECK(worst <= 1e-12);
}
