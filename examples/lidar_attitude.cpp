// The seed's use of SLERP: GNSS/INS attitude at 200 Hz interpolated to the timestamps
// of a LiDAR (10^6 points over five seconds).
//
// A smooth vehicle motion is simulated; its attitude is sampled at 200 Hz as an INS
// would report it (a quaternion, and the heading-pitch-roll angles). Every LiDAR point
// then gets an attitude by three methods, each compared with the true motion:
//   SLERP (hamilton::AttitudeTrajectory), component-wise linear interpolation of the
//   quaternions (normalised afterwards: "nlerp"), and linear interpolation of the
//   heading/pitch/roll angles (heading unwrapped, the best case for the angles).
// Two motions: a car (gentle pitch and roll) and a handheld scanner that tilts to
// within 0.5° of looking straight down, where heading-pitch-roll meet gimbal lock.
#include <hamilton/hamilton.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace {

using hamilton::Quaterniond;
using Eigen::Vector3d;

const double pi = 3.14159265358979323846;

struct Angles {
  double heading, pitch, roll;  // Z, then Y, then X: R = Rz(heading) Ry(pitch) Rx(roll)
};

Quaterniond from_heading_pitch_roll(const Angles& a) {
  return hamilton::from_axis_angle(Vector3d::UnitZ(), a.heading) *
         hamilton::from_axis_angle(Vector3d::UnitY(), a.pitch) * hamilton::from_axis_angle(Vector3d::UnitX(), a.roll);
}

// A motion: smooth angles as functions of time (radians).
struct Motion {
  const char* name;
  Angles (*angles)(double t);
};

Angles car(double t) {
  return {0.35 * t + 0.6 * std::sin(0.7 * t), 0.04 * std::sin(1.3 * t + 0.2), 0.06 * std::sin(2.1 * t)};
}

Angles scanner(double t) {
  // Pitch sweeps up to 89.5°, while heading and roll keep turning.
  return {1.1 * t + 0.4 * std::sin(1.9 * t), (pi / 2 - 0.0087) * std::sin(0.6 * t), 0.8 * std::sin(1.4 * t)};
}

double lerp(double a, double b, double s) { return a + s * (b - a); }

void run(const Motion& m) {
  // INS: 200 Hz for 5 s.
  const double rate = 200, duration = 5;
  std::vector<double> key_t;
  std::vector<Quaterniond> key_q;
  std::vector<Angles> key_a;
  for (int i = 0; i <= static_cast<int>(rate * duration); ++i) {
    const double t = i / rate;
    key_t.push_back(t);
    key_a.push_back(m.angles(t));
    key_q.push_back(from_heading_pitch_roll(key_a.back()));
  }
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
  for (std::size_t n = 0; n < points.size(); ++n) {
    const double t = points[n];
    const Quaterniond truth = from_heading_pitch_roll(m.angles(t));
    const std::size_t i = trajectory.segment_index(t);
    const double s = (t - key_t[i]) / (key_t[i + 1] - key_t[i]);
    const Quaterniond& qa = trajectory.attitudes()[i];
    const Quaterniond& qb = trajectory.attitudes()[i + 1];
    const Quaterniond lin = (1 - s) * qa + s * qb;
    worst_lerp_norm = std::max(worst_lerp_norm, std::abs(lin.norm() - 1));
    const Angles& a = key_a[i];
    const Angles& b = key_a[i + 1];
    const Angles e{lerp(a.heading, b.heading, s), lerp(a.pitch, b.pitch, s), lerp(a.roll, b.roll, s)};
    err_slerp = std::max(err_slerp, hamilton::angular_distance(slerped[n], truth));
    err_nlerp = std::max(err_nlerp, hamilton::angular_distance(lin.normalized(), truth));
    err_euler = std::max(err_euler, hamilton::angular_distance(from_heading_pitch_roll(e), truth));
  }
  const double to_arcsec = 180 / pi * 3600;
  std::printf("%s: %zu INS samples at %.0f Hz, %zu LiDAR points\n", m.name, key_t.size(), rate, points.size());
  std::printf("  max angular error against the true motion:\n");
  std::printf("    SLERP (hamilton::AttitudeTrajectory)  %10.4f arcsec\n", err_slerp * to_arcsec);
  std::printf("    component-wise lerp, normalised       %10.4f arcsec   (unnormalised: |q| off by %.1e)\n",
              err_nlerp * to_arcsec, worst_lerp_norm);
  std::printf("    heading/pitch/roll lerp               %10.4f arcsec\n", err_euler * to_arcsec);
  std::printf("  SLERP throughput: %.1f million points/s (%.1f ns per point)\n\n", static_cast<double>(points.size()) / seconds / 1e6,
              seconds / static_cast<double>(points.size()) * 1e9);
}

}  // namespace

int main() {
  std::printf("Attitude for every LiDAR point, from a 200 Hz GNSS/INS stream\n\n");
  run({"car", car});
  run({"handheld scanner, pitch to 89.5 deg", scanner});
  std::printf(
      "Between 200 Hz samples every method is second order, so on gentle motion they agree;\n"
      "near pitch 90 deg the angles turn fast and their interpolation wobbles, while SLERP\n"
      "follows the rotation itself. Component-wise lerp also leaves the unit sphere.\n");
  return 0;
}
