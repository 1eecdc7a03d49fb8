// The seed's use of SLERP: GNSS/INS attitude at 200 Hz interpolated to the timestamps
// of a LiDAR (10^6 points over five seconds).
//
// A smooth motion is simulated; its attitude is sampled at 200 Hz as an INS reports it:
// a quaternion, and heading-pitch-roll (ZYX: R = Rz(heading) Ry(pitch) Rx(roll)). Every
// LiDAR point then gets an attitude by three methods, each compared with the true motion:
//   SLERP (hamilton::AttitudeTrajectory); component-wise linear interpolation of the
//   quaternions, normalised afterwards ("nlerp"); and linear interpolation of heading,
//   pitch and roll (unwrapped across ±180°, the best case for the angles).
// Two motions: a car (gentle pitch and roll), and a handheld scanner tilted through
// "looking straight down", where heading-pitch-roll pass gimbal lock.
#include <hamilton/hamilton.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace {

using hamilton::EulerSequence;
using hamilton::Quaterniond;
using Eigen::Vector3d;

const double pi = 3.14159265358979323846;

// A motion: the true attitude as a smooth rotation-vector path, q(t) = exp(r(t)).
struct Motion {
  const char* name;
  Vector3d (*rotation_vector)(double t);
};

Vector3d car(double t) {
  return Vector3d(0.06 * std::sin(2.1 * t), 0.04 * std::sin(1.3 * t + 0.2), 0.35 * t + 0.6 * std::sin(0.7 * t));
}

Vector3d scanner(double t) {
  // Mostly a steady tilt about y (pitch through ±90°), with wobble about x and z.
  return Vector3d(0.3 * std::sin(1.3 * t), 0.9 * t - 2.2 + 0.05 * std::sin(4.0 * t), 0.2 * std::cos(0.9 * t));
}

Quaterniond truth(const Motion& m, double t) { return hamilton::from_rotation_vector(m.rotation_vector(t)); }

double lerp(double a, double b, double s) { return a + s * (b - a); }

// Removes jumps of more than π between consecutive samples of an angle.
void unwrap(std::vector<double>& a) {
  for (std::size_t i = 1; i < a.size(); ++i) {
    while (a[i] - a[i - 1] > pi) a[i] -= 2 * pi;
    while (a[i] - a[i - 1] < -pi) a[i] += 2 * pi;
  }
}

void run(const Motion& m) {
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
  }
  const double to_arcsec = 180 / pi * 3600;
  std::printf("%s: %zu INS samples at %.0f Hz, %zu LiDAR points\n", m.name, key_t.size(), rate, points.size());
  std::printf("  max angular error against the true motion:\n");
  std::printf("    SLERP (hamilton::AttitudeTrajectory)  %10.4f arcsec\n", err_slerp * to_arcsec);
  std::printf("    component-wise lerp, normalised       %10.4f arcsec   (unnormalised: |q| off by %.1e)\n",
              err_nlerp * to_arcsec, worst_lerp_norm);
  std::printf("    heading/pitch/roll lerp               %10.4f arcsec   (%.1f x SLERP's)\n", err_euler * to_arcsec,
              err_euler / err_slerp);
  std::printf("  SLERP throughput: %.1f million points/s (%.1f ns per point)\n\n", static_cast<double>(points.size()) / seconds / 1e6,
              seconds / static_cast<double>(points.size()) * 1e9);
}

}  // namespace

int main() {
  std::printf("Attitude for every LiDAR point, from a 200 Hz GNSS/INS stream\n\n");
  run({"car", car});
  run({"handheld scanner, tilted through pitch 90 deg", scanner});
  std::printf(
      "Between 200 Hz samples every method is second order, so on gentle motion they agree\n"
      "to within rounding of the motion model. Through pitch 90 deg heading and roll turn\n"
      "fast and flip by 180 deg; interpolating them is then many times worse, while SLERP\n"
      "follows the rotation itself. Component-wise lerp stays close at 200 Hz but leaves\n"
      "the unit sphere unless renormalised.\n");
  return 0;
}
