// The seed's use of SLERP: GNSS/INS attitude at 200 Hz interpolated to the timestamps
// of a LiDAR (10^6 points over five seconds), and the C² attitude spline
// and the position beside it.
//
// A smooth motion is simulated; its attitude is sampled at 200 Hz as an INS reports it:
// a quaternion, and heading-pitch-roll (ZYX: R = Rz(heading) Ry(pitch) Rx(roll)). Every
// LiDAR point then gets an attitude by three methods, each compared with the true motion:
//   SLERP (hamilton::AttitudeTrajectory); component-wise linear interpolation of the
//   quaternions, normalised afterwards ("nlerp"); and linear interpolation of heading,
//   pitch and roll (unwrapped across ±180°, the best case for the angles).
// Then the C² spline (hamilton::AttitudeSpline) on the same keys: its attitude error, and
// the angular-rate error of both (SLERP's rate is constant per segment and jumps at keys).
// Positions (hamilton::PoseTrajectory, double): linear, natural cubic, and cubic Hermite
// from the INS's velocities, against the true path.
// Three motions: a car (gentle pitch and roll), a handheld scanner tilted through
// "looking straight down", where heading-pitch-roll pass gimbal lock, and a spinning UAV
// gimbal (yaw 180°/s, a 3 Hz nod of ±0.5 rad: up to 10^4 °/s²).
// Given a directory (example_lidar_attitude DIR) it writes, for every 100th point of each
// motion, the errors of the four methods and the rate errors to DIR/lidar_attitude_<motion>.csv
// (docs/plots.py draws them).
#include <hamilton/hamilton.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace {

using hamilton::EulerSequence;
using hamilton::Quaterniond;
using Eigen::Vector3d;

const double pi = 3.14159265358979323846;

// A motion: the true attitude as a smooth rotation-vector path, q(t) = exp(r(t)), and the
// true position (metres, a local level frame) with its velocity.
struct Motion {
  const char* name;
  Vector3d (*rotation_vector)(double t);
  Vector3d (*position)(double t);
  Vector3d (*velocity)(double t);
};

Vector3d car(double t) {
  return Vector3d(0.06 * std::sin(2.1 * t), 0.04 * std::sin(1.3 * t + 0.2), 0.35 * t + 0.6 * std::sin(0.7 * t));
}

Vector3d scanner(double t) {
  // Mostly a steady tilt about y (pitch through ±90°), with wobble about x and z.
  return Vector3d(0.3 * std::sin(1.3 * t), 0.9 * t - 2.2 + 0.05 * std::sin(4.0 * t), 0.2 * std::cos(0.9 * t));
}

Vector3d gimbal(double t) {
  // Yaw at π rad/s composed with a 3 Hz nod about the body x axis (rotation vectors of
  // the two, composed below through the quaternions).
  return Vector3d(0.5 * std::sin(6 * pi * t), 0.0, 0.0);
}

// Positions: a car at ~15 m/s on a curve, a walker, a UAV circling at 8 m/s.
Vector3d car_position(double t) { return Vector3d(15 * t + 0.8 * std::sin(0.7 * t), 2.0 * t * t, 0.1 * std::sin(2 * t)); }
Vector3d car_velocity(double t) { return Vector3d(15 + 0.56 * std::cos(0.7 * t), 4.0 * t, 0.2 * std::cos(2 * t)); }
Vector3d walk_position(double t) { return Vector3d(1.2 * t, 0.3 * std::sin(1.7 * t), 0.05 * std::sin(11 * t)); }
Vector3d walk_velocity(double t) { return Vector3d(1.2, 0.51 * std::cos(1.7 * t), 0.55 * std::cos(11 * t)); }
Vector3d uav_position(double t) { return Vector3d(20 * std::cos(0.4 * t), 20 * std::sin(0.4 * t), 30 + std::sin(t)); }
Vector3d uav_velocity(double t) { return Vector3d(-8 * std::sin(0.4 * t), 8 * std::cos(0.4 * t), std::cos(t)); }

Quaterniond truth(const Motion& m, double t) {
  if (m.rotation_vector == gimbal) {
    return hamilton::from_axis_angle(Vector3d::UnitZ(), pi * t) * hamilton::from_rotation_vector(gimbal(t));
  }
  return hamilton::from_rotation_vector(m.rotation_vector(t));
}

// The true body angular velocity, by a central difference of the true attitude (error
// ~10^-9 rad/s, far below the interpolation errors printed).
Vector3d true_rate(const Motion& m, double t) {
  const double h = 1e-5;
  return hamilton::to_rotation_vector(Quaterniond(truth(m, t - h).conjugate() * truth(m, t + h))) / (2 * h);
}

double lerp(double a, double b, double s) { return a + s * (b - a); }

// Removes jumps of more than π between consecutive samples of an angle.
void unwrap(std::vector<double>& a) {
  for (std::size_t i = 1; i < a.size(); ++i) {
    while (a[i] - a[i - 1] > pi) a[i] -= 2 * pi;
    while (a[i] - a[i - 1] < -pi) a[i] += 2 * pi;
  }
}

void run(const Motion& m, const char* csv_dir, const char* tag) {
  // INS: 200 Hz for 5 s.
  const double rate = 200, duration = 5;
  std::vector<double> key_t, heading, pitch, roll;
  std::vector<Quaterniond> key_q;
  for (int i = 0; i <= static_cast<int>(rate * duration); ++i) {
    const double t = i / rate;
    key_t.push_back(t);
    key_q.push_back(truth(m, t));
    const hamilton::EulerAngles<double> e = hamilton::to_euler(EulerSequence::ZYX, key_q.back());
    heading.push_back(e[0]);
    pitch.push_back(e[1]);
    roll.push_back(e[2]);
  }
  unwrap(heading);
  unwrap(roll);
  const hamilton::AttitudeTrajectory<double> trajectory(key_t, key_q);

  // LiDAR: 10^6 points at sorted random times inside the span.
  std::mt19937_64 g(2026);
  std::uniform_real_distribution<double> when(0, duration);
  std::vector<double> points(1000000);
  for (double& t : points) t = when(g);
  std::sort(points.begin(), points.end());

  std::vector<Quaterniond> slerped(points.size());
  const auto t0 = std::chrono::steady_clock::now();
  trajectory.sample(points.data(), points.size(), slerped.data());
  const auto t1 = std::chrono::steady_clock::now();
  const double seconds = std::chrono::duration<double>(t1 - t0).count();

  double err_slerp = 0, err_nlerp = 0, err_euler = 0, worst_lerp_norm = 0;
  // Every 100th point for the CSV: t, the errors of SLERP, nlerp, angle lerp and the spline
  // (arcsec), the rate errors of SLERP and the spline (deg/s).
  std::vector<std::array<double, 7>> rows;
  for (std::size_t n = 0; n < points.size(); ++n) {
    const double t = points[n];
    const Quaterniond exact = truth(m, t);
    const std::size_t i = trajectory.segment_index(t);
    const double s = (t - key_t[i]) / (key_t[i + 1] - key_t[i]);
    const Quaterniond& qa = trajectory.attitudes()[i];
    const Quaterniond& qb = trajectory.attitudes()[i + 1];
    const Quaterniond lin = (1 - s) * qa + s * qb;
    worst_lerp_norm = std::max(worst_lerp_norm, std::abs(lin.norm() - 1));
    const Quaterniond euler =
        hamilton::from_euler(EulerSequence::ZYX, lerp(heading[i], heading[i + 1], s), lerp(pitch[i], pitch[i + 1], s),
                             lerp(roll[i], roll[i + 1], s));
    err_slerp = std::max(err_slerp, hamilton::angular_distance(slerped[n], exact));
    err_nlerp = std::max(err_nlerp, hamilton::angular_distance(lin.normalized(), exact));
    err_euler = std::max(err_euler, hamilton::angular_distance(euler, exact));
    if (n % 100 == 0) {
      rows.push_back({t, hamilton::angular_distance(slerped[n], exact), hamilton::angular_distance(lin.normalized(), exact),
                      hamilton::angular_distance(euler, exact), 0, 0, 0});
    }
  }
  const double to_arcsec = 180 / pi * 3600;
  std::printf("%s: %zu INS samples at %.0f Hz, %zu LiDAR points\n", m.name, key_t.size(), rate, points.size());
  std::printf("  max angular error against the true motion:\n");
  std::printf("    SLERP (hamilton::AttitudeTrajectory)  %10.4f arcsec\n", err_slerp * to_arcsec);
  std::printf("    component-wise lerp, normalised       %10.4f arcsec   (unnormalised: |q| off by %.1e)\n",
              err_nlerp * to_arcsec, worst_lerp_norm);
  std::printf("    heading/pitch/roll lerp               %10.4f arcsec   (%.1f x SLERP's)\n", err_euler * to_arcsec,
              err_euler / err_slerp);
  std::printf("  SLERP throughput: %.1f million points/s (%.1f ns per point)\n", static_cast<double>(points.size()) / seconds / 1e6,
              seconds / static_cast<double>(points.size()) * 1e9);

  // The C² spline on the same keys, and the angular rate of both against the truth.
  const hamilton::AttitudeSpline<double> spline(key_t, key_q);
  hamilton::SplineOptions<double> parabolic;
  parabolic.ends = hamilton::SplineEnds::parabolic;
  const hamilton::AttitudeSpline<double> spline_p(key_t, key_q, parabolic);
  std::vector<Quaterniond> splined(points.size());
  const auto t2 = std::chrono::steady_clock::now();
  spline.sample(points.data(), points.size(), splined.data());
  const auto t3 = std::chrono::steady_clock::now();
  const double spline_seconds = std::chrono::duration<double>(t3 - t2).count();
  // Errors over the whole span, and inside it: the spline's end condition (scipy's: the
  // end rate is the end segment's chord rate) is first order, so its two end segments are
  // only as good as SLERP; from the third key on it is fourth order.
  const double inner_from = key_t[2], inner_to = key_t[key_t.size() - 3];
  double err_spline_p = 0, err_spline = 0, err_spline_in = 0, err_slerp_in = 0, rate_slerp = 0, rate_spline = 0, rate_spline_in = 0,
         rate_slerp_in = 0, rate_spline_p = 0, max_rate = 0;
  for (std::size_t n = 0; n < points.size(); ++n) {
    const double t = points[n];
    const bool inner = t >= inner_from && t <= inner_to;
    const double e = hamilton::angular_distance(splined[n], truth(m, t));
    err_spline = std::max(err_spline, e);
    if (n % 10 == 0) err_spline_p = std::max(err_spline_p, hamilton::angular_distance(spline_p.at(t), truth(m, t)));
    if (inner) {
      err_spline_in = std::max(err_spline_in, e);
      err_slerp_in = std::max(err_slerp_in, hamilton::angular_distance(slerped[n], truth(m, t)));
    }
    if (n % 10 != 0) continue;  // rates on every tenth point
    const Vector3d w = true_rate(m, t);
    max_rate = std::max(max_rate, w.norm());
    const double rs = (trajectory.segment_angular_velocity_body(trajectory.segment_index(t)) - w).norm();
    const double rp = (spline.angular_velocity_body(t) - w).norm();
    rate_spline_p = std::max(rate_spline_p, (spline_p.angular_velocity_body(t) - w).norm());
    if (n % 100 == 0) {
      rows[n / 100][4] = e;
      rows[n / 100][5] = rs;
      rows[n / 100][6] = rp;
    }
    rate_slerp = std::max(rate_slerp, rs);
    rate_spline = std::max(rate_spline, rp);
    if (inner) {
      rate_slerp_in = std::max(rate_slerp_in, rs);
      rate_spline_in = std::max(rate_spline_in, rp);
    }
  }
  const double to_deg = 180 / pi;
  std::printf("    C2 spline, scipy's ends (chord rate)  %10.4f arcsec   (%.0fx below SLERP; %.4f arcsec = %.0fx\n"
              "                                                            away from the two end segments)\n",
              err_spline * to_arcsec, err_slerp / err_spline, err_spline_in * to_arcsec, err_slerp_in / err_spline_in);
  std::printf("    C2 spline, SplineEnds::parabolic      %10.4f arcsec   (%.0fx below SLERP)\n", err_spline_p * to_arcsec,
              err_slerp / err_spline_p);
  std::printf("  max angular-rate error (peak rate %.0f deg/s): SLERP %.4f deg/s; spline %.4f deg/s,\n"
              "    %.6f deg/s away from the end segments (SLERP there %.4f), %.6f deg/s with parabolic ends\n",
              max_rate * to_deg, rate_slerp * to_deg, rate_spline * to_deg, rate_spline_in * to_deg,
              rate_slerp_in * to_deg, rate_spline_p * to_deg);
  std::printf("  spline throughput: %.1f million points/s (%.1f ns per point)\n",
              static_cast<double>(points.size()) / spline_seconds / 1e6,
              spline_seconds / static_cast<double>(points.size()) * 1e9);

  // Positions at the same 200 Hz (and the INS velocities), on every tenth point.
  std::vector<Vector3d> key_p, key_v;
  for (const double t : key_t) {
    key_p.push_back(m.position(t));
    key_v.push_back(m.velocity(t));
  }
  hamilton::PoseOptions<double> linear;
  linear.position = hamilton::PositionInterpolation::linear;
  const hamilton::PoseTrajectory<double> by_line(key_t, key_q, key_p, linear), by_spline(key_t, key_q, key_p),
      by_hermite(key_t, key_q, key_p, key_v);
  double e_line = 0, e_spline = 0, e_hermite = 0;
  for (std::size_t n = 0; n < points.size(); n += 10) {
    const Vector3d p = m.position(points[n]);
    e_line = std::max(e_line, (by_line.position(points[n]) - p).norm());
    e_spline = std::max(e_spline, (by_spline.position(points[n]) - p).norm());
    e_hermite = std::max(e_hermite, (by_hermite.position(points[n]) - p).norm());
  }
  std::printf("  max position error: linear %.2e m, natural cubic %.2e m, Hermite with velocities %.2e m\n", e_line,
              e_spline, e_hermite);
  if (csv_dir) {
    const std::string path = std::string(csv_dir) + "/lidar_attitude_" + tag + ".csv";
    std::FILE* csv = std::fopen(path.c_str(), "w");
    if (csv) {
      std::fprintf(csv, "t,slerp_arcsec,nlerp_arcsec,angle_lerp_arcsec,spline_arcsec,rate_slerp_deg_s,rate_spline_deg_s\n");
      for (const auto& r : rows) {
        std::fprintf(csv, "%.7f,%.4e,%.4e,%.4e,%.4e,%.4e,%.4e\n", r[0], r[1] * to_arcsec, r[2] * to_arcsec, r[3] * to_arcsec,
                     r[4] * to_arcsec, r[5] * to_deg, r[6] * to_deg);
      }
      std::fclose(csv);
      std::printf("  every 100th point's errors: %s\n", path.c_str());
    } else {
      std::fprintf(stderr, "cannot write %s\n", path.c_str());
    }
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const char* csv_dir = argc > 1 ? argv[1] : nullptr;  // where to write the CSVs, if anywhere
  std::printf("Attitude for every LiDAR point, from a 200 Hz GNSS/INS stream\n\n");
  run({"car", car, car_position, car_velocity}, csv_dir, "car");
  run({"handheld scanner, tilted through pitch 90 deg", scanner, walk_position, walk_velocity}, csv_dir, "scanner");
  run({"spinning UAV gimbal, yaw 180 deg/s, 3 Hz nod", gimbal, uav_position, uav_velocity}, csv_dir, "gimbal");
  std::printf(
      "Between 200 Hz samples every method is second order, so on gentle motion they agree\n"
      "to within rounding of the motion model. Through pitch 90 deg heading and roll turn\n"
      "fast and flip by 180 deg; interpolating them is then many times worse, while SLERP\n"
      "follows the rotation itself. Component-wise lerp stays close at 200 Hz but leaves\n"
      "the unit sphere unless renormalised. The C2 spline is fourth order: its attitude\n"
      "error is orders of magnitude below SLERP's on smooth motion, and its angular rate is\n"
      "continuous where SLERP's is a staircase.\n");
  return 0;
}
