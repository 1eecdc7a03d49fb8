// The seed's job end to end: an airborne LiDAR survey georeferenced from a 200 Hz SBET.
//
// A synthetic flight in a projected mapping frame (UTM-like easting, northing, height;
// grid convergence 1.2°): 60 m/s north at 300 m over flat ground, from one flight line to
// a parallel one 150 m east through an S-turn (banking up to 13°, rolling at up to 7°/s), with gentle turbulence.
// A scanner sweeps ±30° across track at 100 lines/s, 500 000 points/s, for 20 s (10⁷
// points); each return is placed on the ground from the true motion (the truth), and its
// range and angle recorded in the scanner frame. The INS reports an SBET at 200 Hz:
// position, velocity and roll-pitch-heading (NED). Then:
//   1. every point georeferenced with the spline attitude + Hermite positions, and with
//      SLERP + linear positions, against the truth (RMS and max, millimetres);
//   2. what a 1 ms time offset, a 0.05° boresight error and a 10 cm lever-arm error do to
//      the ground coordinates;
//   3. the throughput of hamilton::to_mapping_frame;
// and, given a directory (example_georeference DIR), writes every 997th point (a prime:
// every scan angle and phase between INS samples comes up) with its errors to
// DIR/georeference_points.csv (docs/plots.py draws them).
#include <hamilton/hamilton.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using hamilton::Quaterniond;

const double pi = 3.14159265358979323846;
const double deg = pi / 180;

// The true flight (see the header); all in closed form.
struct Flight {
  double gamma = 1.2 * deg;                 // grid convergence: true azimuth of grid north
  double e0 = 512345.0, n0 = 5412345.0;     // where the survey starts (metres)
  double D = 150, tau = 5, tc = 10;         // the S-turn: 150 m east, centred at 10 s
  Vector3d position(double t) const {
    return Vector3d(e0 + D * (1 + std::tanh((t - tc) / tau)) / 2, n0 + 60 * t,
                    300 + 0.5 * std::sin(2 * pi * 0.2 * t));
  }
  Vector3d velocity(double t) const {
    const double c = 1 / std::cosh((t - tc) / tau);
    return Vector3d(D * c * c / (2 * tau), 60, 0.5 * 2 * pi * 0.2 * std::cos(2 * pi * 0.2 * t));
  }
  // Roll, pitch, true heading: the velocity's azimuth (+ convergence) and flight-path angle,
  // the bank of a coordinated turn, and turbulence.
  Vector3d roll_pitch_heading(double t) const {
    const Vector3d v = velocity(t);
    const double u = (t - tc) / tau, c = 1 / std::cosh(u);
    const double east_acceleration = -D * c * c * std::tanh(u) / (tau * tau);
    const double vh2 = v.x() * v.x() + v.y() * v.y();
    const double azimuth_rate = v.y() * east_acceleration / vh2;
    const double heading = std::atan2(v.x(), v.y()) + gamma + 0.2 * deg * std::sin(2 * pi * 0.5 * t);
    const double pitch = std::atan2(v.z(), std::sqrt(vh2)) + 2 * deg + 0.3 * deg * std::sin(2 * pi * 1.1 * t);
    const double roll = std::atan(std::sqrt(vh2) * azimuth_rate / 9.81) + 0.5 * deg * std::sin(2 * pi * 0.7 * t + 0.3) +
                        0.1 * deg * std::sin(2 * pi * 3.0 * t);
    return Vector3d(roll, pitch, heading);
  }
  // Body → mapping: (NED → ENU grid) · R_z(h) R_y(p) R_x(r), the matrices written out.
  Matrix3d body_to_mapping(double t) const {
    const Vector3d a = roll_pitch_heading(t);
    const auto rot = [](int axis, double angle) {
      const double c = std::cos(angle), s = std::sin(angle);
      Matrix3d m = Matrix3d::Identity();
      const int i = (axis + 1) % 3, j = (axis + 2) % 3;
      m(i, i) = c;
      m(j, j) = c;
      m(i, j) = -s;
      m(j, i) = s;
      return m;
    };
    Matrix3d swap;
    swap << 0, 1, 0, 1, 0, 0, 0, 0, -1;
    return swap * rot(2, -gamma) * rot(2, a.z()) * rot(1, a.y()) * rot(0, a.x());
  }
};

struct Stats {
  double sum2 = 0, worst = 0;
  std::size_t n = 0;
  void add(const Vector3d& e) {
    sum2 += e.squaredNorm();
    worst = std::max(worst, e.norm());
    ++n;
  }
  double rms() const { return std::sqrt(sum2 / static_cast<double>(n)); }
};

}  // namespace

int main(int argc, char** argv) {
  const char* csv_dir = argc > 1 ? argv[1] : nullptr;  // where to write the CSV, if anywhere
  const Flight f;
  // The scanner's mounting: boresight (scanner → body) a few hundredths of a degree,
  // lever arm from the INS to the scanner's origin.
  const Quaterniond boresight = hamilton::from_roll_pitch_heading(0.1 * deg, -0.05 * deg, 0.2 * deg);
  const Vector3d lever(0.3, -0.1, 0.5);
  const double duration = 20, line_rate = 100, point_rate = 500000;
  const int per_line = static_cast<int>(point_rate / line_rate);

  // The SBET: 200 Hz, half a second beyond the scanning at each end.
  std::vector<double> key_time;
  std::vector<Quaterniond> key_q;
  std::vector<Vector3d> key_p, key_v;
  for (int i = -100; i <= static_cast<int>(duration * 200) + 100; ++i) {
    const double t = i / 200.0;
    const Vector3d a = f.roll_pitch_heading(t);
    key_time.push_back(t);
    key_q.push_back(hamilton::from_roll_pitch_heading(a.x(), a.y(), a.z()));
    key_p.push_back(f.position(t));
    key_v.push_back(f.velocity(t));
  }
  const hamilton::PoseTrajectory<double> spline(key_time, key_q, key_p, key_v);  // spline + Hermite
  hamilton::PoseOptions<double> slerp_options;
  slerp_options.attitude = hamilton::AttitudeInterpolation::slerp;
  slerp_options.position = hamilton::PositionInterpolation::linear;
  const hamilton::PoseTrajectory<double> slerp(key_time, key_q, key_p, slerp_options);

  hamilton::GeoreferenceParameters<double> g;
  g.boresight = boresight;
  g.lever_arm = lever;
  g.navigation_to_mapping = hamilton::ned_to_grid_enu(f.gamma);
  g.origin = Vector3d(f.e0, f.n0, 0);  // results relative to it (a local origin)
  hamilton::GeoreferenceParameters<double> late = g, tilted = g, shifted = g;
  late.time_offset = 0.001;                                                       // 1 ms
  tilted.boresight = g.boresight * hamilton::from_roll_pitch_heading(0.05 * deg, 0.0, 0.0);  // 0.05° about x
  shifted.lever_arm = g.lever_arm + Vector3d(0.1, 0, 0);                          // 10 cm forward

  Stats e_spline, e_slerp, e_late, e_tilted, e_shifted;
  double seconds_spline = 0, seconds_slerp = 0;
  std::FILE* csv = csv_dir ? std::fopen((std::string(csv_dir) + "/georeference_points.csv").c_str(), "w") : nullptr;
  if (csv) std::fprintf(csv, "t,E,N,U,dE_spline,dN_spline,dU_spline,dE_slerp,dN_slerp,dU_slerp\n");

  // One second of scanning at a time: truth, then the georeferencing runs.
  const std::size_t block = static_cast<std::size_t>(point_rate);
  std::vector<double> t(block);
  std::vector<Vector3d> point(block), truth(block), out(block), out_slerp(block), other(block);
  const Matrix3d B = hamilton::to_rotation_matrix(boresight);
  for (int second = 0; second < static_cast<int>(duration); ++second) {
    for (std::size_t i = 0; i < block; ++i) {
      const std::size_t line = i / static_cast<std::size_t>(per_line), k = i % static_cast<std::size_t>(per_line);
      t[i] = second + static_cast<double>(line) / line_rate + static_cast<double>(k) / point_rate;
      const double alpha = (-30 + 60 * static_cast<double>(k) / (per_line - 1)) * deg;
      const Vector3d ray(0, std::sin(alpha), std::cos(alpha));  // the sweep, across track, z down
      const Matrix3d R = f.body_to_mapping(t[i]);
      const Vector3d o = f.position(t[i]) + R * lever;
      const Vector3d d = R * (B * ray);
      const double range = -o.z() / d.z();  // to the ground, U = 0
      point[i] = range * ray;
      truth[i] = o + range * d - g.origin;
    }
    auto start = std::chrono::steady_clock::now();
    hamilton::to_mapping_frame(spline, g, t.data(), point.data(), block, out.data());
    seconds_spline += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    start = std::chrono::steady_clock::now();
    hamilton::to_mapping_frame(slerp, g, t.data(), point.data(), block, out_slerp.data());
    seconds_slerp += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (std::size_t i = 0; i < block; ++i) {
      e_spline.add(out[i] - truth[i]);
      e_slerp.add(out_slerp[i] - truth[i]);
      if (csv && i % 997 == 0) {
        const Vector3d a = out[i] - truth[i], b = out_slerp[i] - truth[i];
        std::fprintf(csv, "%.6f,%.4f,%.4f,%.4f,%.3e,%.3e,%.3e,%.3e,%.3e,%.3e\n", t[i], truth[i].x() + g.origin.x(),
                     truth[i].y() + g.origin.y(), truth[i].z(), a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
      }
    }
    const std::pair<const hamilton::GeoreferenceParameters<double>*, Stats*> wrong[] = {
        {&late, &e_late}, {&tilted, &e_tilted}, {&shifted, &e_shifted}};
    for (const auto& w : wrong) {
      hamilton::to_mapping_frame(spline, *w.first, t.data(), point.data(), block, other.data());
      for (std::size_t i = 0; i < block; ++i) w.second->add(other[i] - truth[i]);
    }
  }
  if (csv) std::fclose(csv);

  const double n = static_cast<double>(e_spline.n);
  std::printf("Airborne LiDAR, %.0f s at 60 m/s and 300 m, %.0f points, SBET at 200 Hz; errors against the truth:\n\n",
              duration, n);
  std::printf("| georeferenced with | RMS | max |\n|---|---|---|\n");
  std::printf("| spline attitude + Hermite positions | %.2e mm | %.2e mm |\n", e_spline.rms() * 1e3, e_spline.worst * 1e3);
  std::printf("| SLERP attitude + linear positions | %.3f mm | %.3f mm |\n", e_slerp.rms() * 1e3, e_slerp.worst * 1e3);
  std::printf("| spline, time offset 1 ms wrong | %.1f mm | %.1f mm |\n", e_late.rms() * 1e3, e_late.worst * 1e3);
  std::printf("| spline, boresight 0.05° wrong (about x) | %.1f mm | %.1f mm |\n", e_tilted.rms() * 1e3,
              e_tilted.worst * 1e3);
  std::printf("| spline, lever arm 10 cm wrong | %.1f mm | %.1f mm |\n", e_shifted.rms() * 1e3, e_shifted.worst * 1e3);
  std::printf("\nthroughput of to_mapping_frame (this build): spline %.1f M points/s, SLERP %.1f M points/s\n",
              n / seconds_spline * 1e-6, n / seconds_slerp * 1e-6);
  if (csv_dir) std::printf("every 997th point and its errors: %s/georeference_points.csv\n", csv_dir);
  // The bar: interpolation error of the spline below a millimetre.
  return e_spline.rms() <= 1e-3 ? 0 : 1;
}
