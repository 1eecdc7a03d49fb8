// Every return's uncertainty across an airborne LiDAR swath: the budget of docs/uncertainty.md
// (a survey-grade GNSS/INS, a calibrated scanner) propagated through the georeferencing
// equation's Jacobian (hamilton/uncertainty.hpp) for returns from nadir to 60° off nadir, 1000 m
// above flat ground, with THU95 and TVU95 and each input's share of the horizontal and vertical
// variance; then a Monte Carlo of 10⁵ draws at 0°, 30° and 60° against the linearisation.
// Given a directory (example_uncertainty DIR), writes the swath to DIR/uncertainty_swath.csv
// (docs/plots.py draws it).
#include <hamilton/hamilton.hpp>
#include <hamilton/uncertainty.hpp>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

const double pi = 3.14159265358979323846;
const double deg = pi / 180;

/// The inputs by group: position (0–2), attitude (3–5), boresight (6–8), lever arm (9–11),
/// time offset (12), range (13), scan angle (14).
const char* const group_names[] = {"position", "attitude", "boresight", "lever_arm", "time_offset", "range",
                                   "scan_angle"};
const int group_first[] = {0, 3, 6, 9, 12, 13, 14, 15};

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "";
  // The budget (1σ): docs/uncertainty.md's example.
  hamilton::UncertaintyBudget b;
  b.position_ned = Vector3d(0.05, 0.05, 0.10);
  b.attitude = Vector3d(0.0025, 0.0025, 0.003) * deg;
  b.boresight = Vector3d(0.001, 0.001, 0.004) * deg;
  b.lever_arm = Vector3d(0.02, 0.02, 0.02);
  b.range = 0.02;
  b.scan_angle = 0.001 * deg;
  const Eigen::Matrix<double, 15, 1> v = b.variances();
  // Level flight at 47° N, 11° E, heading 30°, 1000 m above the ellipsoid; the scanner along the
  // body axes; returns across track at angle θ, range 1000 m / cos θ to flat ground.
  const double lat = 47 * deg, lon = 11 * deg;
  hamilton::ReturnGeometry g;
  g.ned_to_ecef = hamilton::to_rotation_matrix(hamilton::ned_to_ecef(lat, lon));
  g.body_to_ecef = hamilton::ned_to_ecef(lat, lon) * hamilton::from_roll_pitch_heading(0.0, 0.0, 30 * deg);
  g.lever_arm = Vector3d(0.3, -0.1, 0.5);
  const Vector3d aircraft = hamilton::to_ecef(hamilton::Geodetic<double>{lat, lon, 1000});

  std::FILE* csv = dir.empty() ? nullptr : std::fopen((dir + "/uncertainty_swath.csv").c_str(), "w");
  if (csv) {
    std::fprintf(csv, "angle,thu95,tvu95");
    for (const char* name : group_names) std::fprintf(csv, ",h_%s,v_%s", name, name);
    std::fprintf(csv, "\n");
  }
  std::printf("THU95 and TVU95 across the swath, 1000 m above flat ground (budget of docs/uncertainty.md),\n"
              "and each input's share of the horizontal and vertical variance:\n\n");
  std::printf("| off nadir | THU95 | TVU95 | position | attitude | boresight | lever arm | range | scan angle |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (int a = 0; a <= 60; ++a) {
    const double theta = a * deg;
    g.sensor_point = (1000 / std::cos(theta)) * Vector3d(0, std::sin(theta), std::cos(theta));
    const Eigen::Matrix<double, 3, 15> J = hamilton::return_jacobian(g);
    const Vector3d x = aircraft + hamilton::rotate(g.body_to_ecef, Vector3d(g.sensor_point + g.lever_arm));
    const hamilton::Geodetic<double> at = hamilton::to_geodetic(x);
    const Matrix3d M = hamilton::to_rotation_matrix(hamilton::enu_to_ecef(at.latitude, at.longitude)).transpose();
    const Eigen::Matrix<double, 3, 15> L = M * J;  // columns in east, north, up
    const Matrix3d c = L * v.asDiagonal() * L.transpose();
    const hamilton::Uncertainty95 u = hamilton::uncertainty95(c);
    double h[7], w[7];
    for (int k = 0; k < 7; ++k) {
      h[k] = w[k] = 0;
      for (int j = group_first[k]; j < group_first[k + 1]; ++j) {
        h[k] += v(j) * (L(0, j) * L(0, j) + L(1, j) * L(1, j));
        w[k] += v(j) * L(2, j) * L(2, j);
      }
      h[k] /= c(0, 0) + c(1, 1);
      w[k] /= c(2, 2);
    }
    if (csv) {
      std::fprintf(csv, "%d,%.6f,%.6f", a, u.horizontal, u.vertical);
      for (int k = 0; k < 7; ++k) std::fprintf(csv, ",%.6f,%.6f", h[k], w[k]);
      std::fprintf(csv, "\n");
    }
    if (a % 15 == 0) {
      std::printf("| %d° | %.3f m | %.3f m |", a, u.horizontal, u.vertical);
      for (const int k : {0, 1, 2, 3, 5, 6}) std::printf(" %.0f / %.0f %% |", 100 * h[k], 100 * w[k]);
      std::printf("\n");
    }
  }
  if (csv) std::fclose(csv);

  // Monte Carlo: the inputs drawn from their σ, the return recomputed exactly.
  std::printf("\nMonte Carlo, 10^5 draws: σ east, north, up against the linearisation\n\n");
  std::printf("| off nadir | linearised σE, σN, σU | Monte Carlo σE, σN, σU | worst ratio − 1 |\n|---|---|---|---|\n");
  std::mt19937_64 rng(7);
  std::normal_distribution<double> N(0, 1);
  double worst = 0;
  for (const double angle : {0.0, 30.0, 60.0}) {
    const double theta = angle * deg;
    g.sensor_point = (1000 / std::cos(theta)) * Vector3d(0, std::sin(theta), std::cos(theta));
    const auto place = [&](const Eigen::Matrix<double, 15, 1>& e) {
      const hamilton::Quaterniond q =
          hamilton::ned_to_ecef(lat, lon) * hamilton::from_roll_pitch_heading(e(3), e(4), 30 * deg + e(5));
      const hamilton::Quaterniond bore = hamilton::from_roll_pitch_heading(e(6), e(7), e(8));
      const Vector3d p0 = g.sensor_point;
      const Vector3d p = hamilton::rotate(hamilton::from_axis_angle(Vector3d::UnitX(), e(14)),
                                          Vector3d(p0 * (1 + e(13) / p0.norm())));
      return Vector3d(aircraft + g.ned_to_ecef * e.segment<3>(0) +
                      hamilton::rotate(q, Vector3d(hamilton::rotate(bore, p) + g.lever_arm + e.segment<3>(9))));
    };
    const Vector3d x0 = place(Eigen::Matrix<double, 15, 1>::Zero());
    const hamilton::Geodetic<double> at = hamilton::to_geodetic(x0);
    const Matrix3d M = hamilton::to_rotation_matrix(hamilton::enu_to_ecef(at.latitude, at.longitude)).transpose();
    const Matrix3d linear = M * hamilton::return_covariance_ecef(g, b) * M.transpose();
    Matrix3d sum = Matrix3d::Zero();
    for (int i = 0; i < 100000; ++i) {
      Eigen::Matrix<double, 15, 1> e;
      for (int k = 0; k < 15; ++k) e(k) = std::sqrt(v(k)) * N(rng);
      const Vector3d d = M * (place(e) - x0);
      sum += d * d.transpose();
    }
    const Matrix3d mc = sum / 100000;
    double r = 0;
    for (int k = 0; k < 3; ++k) r = std::max(r, std::abs(std::sqrt(linear(k, k) / mc(k, k)) - 1));
    worst = std::max(worst, r);
    std::printf("| %.0f° | %.4f, %.4f, %.4f m | %.4f, %.4f, %.4f m | %.2f %% |\n", angle, std::sqrt(linear(0, 0)),
                std::sqrt(linear(1, 1)), std::sqrt(linear(2, 2)), std::sqrt(mc(0, 0)), std::sqrt(mc(1, 1)),
                std::sqrt(mc(2, 2)), 100 * r);
  }
  return worst <= 0.02 ? 0 : 1;
}
