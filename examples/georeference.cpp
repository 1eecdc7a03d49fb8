// The seed's job end to end, from the file a GNSS/INS delivers: an airborne LiDAR survey
// georeferenced from a 200 Hz SBET into ECEF and UTM.
//
// A synthetic flight over the ellipsoid (the ground is its surface, h = 0), at 47° N and 11° E,
// 2° east of UTM zone 32's central meridian: 60 m/s north at 300 m, from one flight line to a
// parallel one 150 m east through an S-turn (banking up to 13°), with gentle turbulence. A
// scanner sweeps ±30° across track at 100 lines/s, 500 000 points/s, for 20 s (10⁷ points);
// each return is placed on the ground from the true motion (the truth, in closed form), and its
// range and angle recorded in the scanner frame. The INS's export is written as an SBET file as
// Applanix's software writes one: geodetic positions, velocities in the wander-azimuth frame,
// roll, pitch, platform heading and a drifting wander angle. Then, from that file:
//   1. read_sbet → ecef_pose_trajectory (spline attitude + Hermite positions, and SLERP +
//      linear positions) → to_mapping_frame into ECEF, every point against the truth; the same
//      returns in geodetic coordinates and in UTM (batch::utm_forward) against the truth's;
//   2. what a 1 ms time offset, a 0.05° boresight error and a 10 cm lever-arm error do;
//   3. the shortcut of treating the UTM grid as Cartesian with one convergence angle
//      (the trajectory projected, NED attitudes turned by ned_to_grid_enu(γ0)) against this
//      rigorous chain, for returns 0.35 to 3.5 km from the aircraft;
//   4. the throughput of to_mapping_frame and of the batch UTM projection;
// and, given a directory (example_georeference DIR), writes the SBET there and every 997th
// point (a prime: every scan angle and phase between INS samples comes up) with its errors
// (east, north, up at the point) to DIR/georeference_points.csv (docs/plots.py draws them).
#include <hamilton/hamilton.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using hamilton::Geodetic;

const double pi = 3.14159265358979323846;
const double deg = pi / 180;
const double a_wgs84 = 6378137, f_wgs84 = 1 / 298.257223563, e2 = f_wgs84 * (2 - f_wgs84);

/// The rotation about a coordinate axis (0 x, 1 y, 2 z) by angle, written out.
Matrix3d axis_rotation(int axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Matrix3d m = Matrix3d::Identity();
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  m(i, i) = c;
  m(j, j) = c;
  m(i, j) = -s;
  m(j, i) = s;
  return m;
}

// The true flight (see the header), in closed form: geodetic position, its rates, attitude.
struct Flight {
  double lat0 = 47 * deg, lon0 = 11 * deg;
  double D = 150, tau = 5, tc = 10;  // the S-turn: 150 m east, centred at 10 s
  double meridian_radius(double phi) const {
    const double w = 1 - e2 * std::sin(phi) * std::sin(phi);
    return a_wgs84 * (1 - e2) / (w * std::sqrt(w));
  }
  double normal_radius(double phi) const { return a_wgs84 / std::sqrt(1 - e2 * std::sin(phi) * std::sin(phi)); }
  double north_rate = 60 / (meridian_radius(lat0) + 300);               // rad/s of latitude
  double east_scale = 1 / ((normal_radius(lat0) + 300) * std::cos(lat0));  // rad of longitude per metre
  double lat(double t) const { return lat0 + north_rate * t; }
  double lon(double t) const { return lon0 + east_scale * D * (1 + std::tanh((t - tc) / tau)) / 2; }
  double height(double t) const { return 300 + 0.5 * std::sin(2 * pi * 0.2 * t); }
  Vector3d velocity_ned(double t) const {
    const double c = 1 / std::cosh((t - tc) / tau), phi = lat(t), h = height(t);
    const double dlon = east_scale * D * c * c / (2 * tau);
    return Vector3d((meridian_radius(phi) + h) * north_rate, (normal_radius(phi) + h) * std::cos(phi) * dlon,
                    -0.5 * 2 * pi * 0.2 * std::cos(2 * pi * 0.2 * t));
  }
  double azimuth(double t) const {
    const Vector3d v = velocity_ned(t);
    return std::atan2(v.y(), v.x());
  }
  // Roll, pitch, true heading: the velocity's azimuth and flight-path angle, the bank of a
  // coordinated turn (from the azimuth's rate), and turbulence.
  Vector3d roll_pitch_heading(double t) const {
    const Vector3d v = velocity_ned(t);
    const double speed = std::hypot(v.x(), v.y());
    const double azimuth_rate = (azimuth(t + 1e-3) - azimuth(t - 1e-3)) / 2e-3;
    const double heading = azimuth(t) + 0.2 * deg * std::sin(2 * pi * 0.5 * t);
    const double pitch = std::atan2(-v.z(), speed) + 2 * deg + 0.3 * deg * std::sin(2 * pi * 1.1 * t);
    const double roll = std::atan(speed * azimuth_rate / 9.81) + 0.5 * deg * std::sin(2 * pi * 0.7 * t + 0.3) +
                        0.1 * deg * std::sin(2 * pi * 3.0 * t);
    return Vector3d(roll, pitch, heading);
  }
  double wander(double t) const { return -0.02 + 0.004 * t; }  // drifting, as a wander azimuth does
  Vector3d position_ecef(double t) const {
    const double phi = lat(t), lam = lon(t), h = height(t), n = normal_radius(phi);
    return Vector3d((n + h) * std::cos(phi) * std::cos(lam), (n + h) * std::cos(phi) * std::sin(lam),
                    (n * (1 - e2) + h) * std::sin(phi));
  }
  // Body → ECEF: R_n^e(φ, λ) (columns north, east, down) · R_z(h) R_y(p) R_x(r).
  Matrix3d body_to_ecef(double t) const {
    const double sp = std::sin(lat(t)), cp = std::cos(lat(t)), sl = std::sin(lon(t)), cl = std::cos(lon(t));
    Matrix3d ned;
    ned << -sp * cl, -sl, -cp * cl, -sp * sl, cl, -cp * sl, cp, 0, -sp;
    const Vector3d a = roll_pitch_heading(t);
    return ned * axis_rotation(2, a.z()) * axis_rotation(1, a.y()) * axis_rotation(0, a.x());
  }
  // The SBET record at t, as an INS writes it: platform heading = true heading + α, velocity
  // in the wander-azimuth frame (x, y = north, east turned by α, y west; z up).
  std::vector<double> sbet_record(double t) const {
    const Vector3d v = velocity_ned(t), a = roll_pitch_heading(t);
    const double w = wander(t), c = std::cos(w), s = std::sin(w);
    return {345600 + t, lat(t), lon(t), height(t), c * v.x() - s * v.y(), -s * v.x() - c * v.y(), -v.z(),
            a.x(),      a.y(),  a.z() + w, w,      0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  }
};

/// The nearer intersection of the ray o + s d (s > 0) with the ellipsoid's surface.
double range_to_ellipsoid(const Vector3d& o, const Vector3d& d) {
  const double b = a_wgs84 * (1 - f_wgs84);
  const Vector3d so(o.x() / a_wgs84, o.y() / a_wgs84, o.z() / b), sd(d.x() / a_wgs84, d.y() / a_wgs84, d.z() / b);
  const double A = sd.squaredNorm(), B = so.dot(sd), C = so.squaredNorm() - 1;
  return (-B - std::sqrt(B * B - A * C)) / A;
}

struct Stats {
  double sum2 = 0, worst = 0;
  std::size_t n = 0;
  void add(double e) {
    sum2 += e * e;
    worst = std::max(worst, e);
    ++n;
  }
  double rms() const { return std::sqrt(sum2 / static_cast<double>(n)); }
};

/// Horizontal distance between two UTM grid points.
double horizontal(const hamilton::GridPoint<double>& a, double easting, double northing) {
  return std::hypot(a.easting - easting, a.northing - northing);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "";  // where to write the SBET and the CSV, if anywhere
  const Flight f;
  // The scanner's mounting: boresight (scanner → body) a few hundredths of a degree, lever arm
  // from the INS to the scanner's origin (body frame: x forward, y right, z down).
  const hamilton::Quaterniond boresight = hamilton::from_roll_pitch_heading(0.1 * deg, -0.05 * deg, 0.2 * deg);
  const Vector3d lever(0.3, -0.1, 0.5);
  const double duration = 20, line_rate = 100, point_rate = 500000;
  const int per_line = static_cast<int>(point_rate / line_rate);

  // The SBET file: 200 Hz, half a second beyond the scanning at each end, 17 doubles a record.
  const std::string sbet_path =
      dir.empty() ? (std::filesystem::temp_directory_path() / "hamilton_example_georeference.sbet").string()
                  : dir + "/example_georeference.sbet";
  {
    std::ofstream out(sbet_path, std::ios::binary);
    for (int i = -100; i <= static_cast<int>(duration * 200) + 100; ++i) {
      const std::vector<double> r = f.sbet_record(i / 200.0);
      out.write(reinterpret_cast<const char*>(r.data()), static_cast<std::streamsize>(r.size() * sizeof(double)));
    }
    if (!out) {
      std::fprintf(stderr, "example_georeference: cannot write %s\n", sbet_path.c_str());
      return 1;
    }
  }
  // From here on only the file: read, into a pose in ECEF (the wander angle by PDAL's convention,
  // true heading = platform heading − wander).
  const std::vector<hamilton::SbetRecord> records = hamilton::read_sbet(sbet_path);
  if (dir.empty()) std::remove(sbet_path.c_str());
  const hamilton::PoseTrajectory<double> spline = hamilton::ecef_pose_trajectory(records);  // spline + Hermite
  hamilton::PoseOptions<double> slerp_options;
  slerp_options.attitude = hamilton::AttitudeInterpolation::slerp;
  slerp_options.position = hamilton::PositionInterpolation::linear;
  const hamilton::PoseTrajectory<double> slerp = hamilton::ecef_pose_trajectory(records, slerp_options);

  hamilton::GeoreferenceParameters<double> g;  // the navigation frame is the mapping frame: ECEF
  g.boresight = boresight;
  g.lever_arm = lever;
  hamilton::GeoreferenceParameters<double> late = g, tilted = g, shifted = g;
  late.time_offset = 0.001;                                                                  // 1 ms
  tilted.boresight = g.boresight * hamilton::from_roll_pitch_heading(0.05 * deg, 0.0, 0.0);  // 0.05° about x
  shifted.lever_arm = g.lever_arm + Vector3d(0.1, 0, 0);                                     // 10 cm forward
  // ECEF → east, north, up at the survey (for the errors' components).
  Matrix3d to_enu;
  {
    const double sp = std::sin(f.lat0), cp = std::cos(f.lat0), sl = std::sin(f.lon0), cl = std::cos(f.lon0);
    to_enu << -sl, cl, 0, -sp * cl, -sp * sl, cp, cp * cl, cp * sl, sp;
  }

  Stats e_spline, e_slerp, e_late, e_tilted, e_shifted, utm_horizontal, geodetic_height;
  double seconds_spline = 0, seconds_slerp = 0, seconds_utm = 0;
  std::FILE* csv = dir.empty() ? nullptr : std::fopen((dir + "/georeference_points.csv").c_str(), "w");
  if (csv) std::fprintf(csv, "t,E,N,U,dE_spline,dN_spline,dU_spline,dE_slerp,dN_slerp,dU_slerp\n");

  // One second of scanning at a time: truth, then the georeferencing runs.
  const std::size_t block = static_cast<std::size_t>(point_rate);
  std::vector<double> t(block);
  std::vector<Vector3d> point(block), truth(block), out(block), out_slerp(block), other(block);
  std::vector<Geodetic<double>> geo(block / 10), geo_truth(block / 10);
  std::vector<hamilton::GridPoint<double>> grid(block / 10), grid_truth(block / 10);
  const Matrix3d B = hamilton::to_rotation_matrix(boresight);
  for (int second = 0; second < static_cast<int>(duration); ++second) {
    for (std::size_t i = 0; i < block; ++i) {
      const std::size_t line = i / static_cast<std::size_t>(per_line), k = i % static_cast<std::size_t>(per_line);
      t[i] = 345600 + second + static_cast<double>(line) / line_rate + static_cast<double>(k) / point_rate;
      const double alpha = (-30 + 60 * static_cast<double>(k) / (per_line - 1)) * deg;
      const Vector3d ray(0, std::sin(alpha), std::cos(alpha));  // the sweep, across track, z down
      const double ti = t[i] - 345600;
      const Matrix3d R = f.body_to_ecef(ti);
      const Vector3d o = f.position_ecef(ti) + R * lever;
      const Vector3d d = R * (B * ray);
      const double range = range_to_ellipsoid(o, d);  // to the ground, h = 0
      point[i] = range * ray;
      truth[i] = o + range * d;
    }
    auto start = std::chrono::steady_clock::now();
    hamilton::to_mapping_frame(spline, g, t.data(), point.data(), block, out.data());
    seconds_spline += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    start = std::chrono::steady_clock::now();
    hamilton::to_mapping_frame(slerp, g, t.data(), point.data(), block, out_slerp.data());
    seconds_slerp += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (std::size_t i = 0; i < block; ++i) {
      e_spline.add((out[i] - truth[i]).norm());
      e_slerp.add((out_slerp[i] - truth[i]).norm());
      if (csv && i % 997 == 0) {
        const Vector3d a = to_enu * (out[i] - truth[i]), b = to_enu * (out_slerp[i] - truth[i]);
        const Geodetic<double> p = hamilton::to_geodetic(truth[i]);
        const hamilton::GridPoint<double> u = hamilton::utm_forward(p, 32, true);
        std::fprintf(csv, "%.6f,%.4f,%.4f,%.4f,%.3e,%.3e,%.3e,%.3e,%.3e,%.3e\n", t[i] - 345600, u.easting, u.northing,
                     p.height, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
      }
    }
    // Every tenth return on to geodetic coordinates and UTM, beside the truth's.
    for (std::size_t j = 0; j < geo.size(); ++j) {
      geo[j] = hamilton::to_geodetic(out[10 * j]);
      geo_truth[j] = hamilton::to_geodetic(truth[10 * j]);
    }
    start = std::chrono::steady_clock::now();
    hamilton::batch::utm_forward(geo.data(), geo.size(), 32, true, grid.data());
    seconds_utm += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    hamilton::batch::utm_forward(geo_truth.data(), geo_truth.size(), 32, true, grid_truth.data());
    for (std::size_t j = 0; j < geo.size(); ++j) {
      utm_horizontal.add(horizontal(grid[j], grid_truth[j].easting, grid_truth[j].northing));
      geodetic_height.add(std::abs(geo[j].height - geo_truth[j].height));
    }
    const std::pair<const hamilton::GeoreferenceParameters<double>*, Stats*> wrong[] = {
        {&late, &e_late}, {&tilted, &e_tilted}, {&shifted, &e_shifted}};
    for (const auto& w : wrong) {
      hamilton::to_mapping_frame(spline, *w.first, t.data(), point.data(), block, other.data());
      for (std::size_t i = 0; i < block; ++i) w.second->add((other[i] - truth[i]).norm());
    }
  }
  if (csv) std::fclose(csv);

  const double n = static_cast<double>(e_spline.n);
  std::printf("Airborne LiDAR from an SBET file: %.0f s at 60 m/s and 300 m, 47° N 11° E (UTM 32N, 2° east of its\n"
              "central meridian), %.0f returns, 200 Hz, wander angle drifting; errors against the truth:\n\n",
              duration, n);
  std::printf("| georeferenced with | RMS | max |\n|---|---|---|\n");
  std::printf("| spline attitude + Hermite positions, ECEF | %.2e mm | %.2e mm |\n", e_spline.rms() * 1e3,
              e_spline.worst * 1e3);
  std::printf("| … then UTM 32N (batch::utm_forward), horizontal | %.2e mm | %.2e mm |\n", utm_horizontal.rms() * 1e3,
              utm_horizontal.worst * 1e3);
  std::printf("| … ellipsoidal height | %.2e mm | %.2e mm |\n", geodetic_height.rms() * 1e3, geodetic_height.worst * 1e3);
  std::printf("| SLERP attitude + linear positions, ECEF | %.3f mm | %.3f mm |\n", e_slerp.rms() * 1e3,
              e_slerp.worst * 1e3);
  std::printf("| spline, time offset 1 ms wrong | %.1f mm | %.1f mm |\n", e_late.rms() * 1e3, e_late.worst * 1e3);
  std::printf("| spline, boresight 0.05° wrong (about x) | %.1f mm | %.1f mm |\n", e_tilted.rms() * 1e3,
              e_tilted.worst * 1e3);
  std::printf("| spline, lever arm 10 cm wrong | %.1f mm | %.1f mm |\n", e_shifted.rms() * 1e3, e_shifted.worst * 1e3);

  // The grid shortcut: the trajectory projected to (easting, northing, height), its NED attitudes
  // turned into the grid by the first record's convergence, and the grid taken as Cartesian.
  std::vector<double> ts;
  std::vector<hamilton::Quaterniond> q_ned;
  std::vector<Vector3d> p_grid;
  for (const hamilton::SbetRecord& r : records) {
    ts.push_back(r.time);
    q_ned.push_back(hamilton::attitude_ned(r));
    const hamilton::GridPoint<double> u = hamilton::utm_forward(Geodetic<double>{r.latitude, r.longitude, 0}, 32, true);
    p_grid.emplace_back(u.easting, u.northing, r.height);
  }
  const hamilton::GridPoint<double> first =
      hamilton::utm_forward(Geodetic<double>{records.front().latitude, records.front().longitude, 0}, 32, true);
  const hamilton::PoseTrajectory<double> grid_trajectory(ts, q_ned, p_grid);
  hamilton::GeoreferenceParameters<double> shortcut = g;
  shortcut.navigation_to_mapping = hamilton::ned_to_grid_enu(first.convergence);
  std::printf("\nThe grid shortcut (UTM as Cartesian, one convergence %.3f°, point scale %.6f there) against the\n"
              "rigorous chain (ECEF, then geodetic, then UTM), returns in every direction below the aircraft:\n\n",
              first.convergence / deg, first.scale);
  std::printf("| distance from the aircraft | rigorous chain, max | shortcut, RMS | shortcut, max |\n|---|---|---|---|\n");
  bool shortcut_as_expected = true;
  for (const double distance : {350.0, 1000.0, 2500.0, 3500.0}) {
    const std::size_t m = 20000;
    std::vector<double> tm(m);
    std::vector<Vector3d> pm(m), rigorous(m), by_grid(m);
    std::vector<Geodetic<double>> gm(m), gt(m);
    std::vector<hamilton::GridPoint<double>> um(m), ut(m);
    for (std::size_t i = 0; i < m; ++i) {
      tm[i] = 345600 + 0.25 + 19.5 * static_cast<double>(i) / m;
      const double across = 60 * deg * std::sin(0.37 * static_cast<double>(i));
      const double along = 30 * deg * std::cos(0.53 * static_cast<double>(i));
      pm[i] = distance * Vector3d(std::sin(along), std::sin(across) * std::cos(along), std::cos(across) * std::cos(along));
      const double ti = tm[i] - 345600;
      const Matrix3d R = f.body_to_ecef(ti);
      gt[i] = hamilton::to_geodetic(Vector3d(f.position_ecef(ti) + R * (B * pm[i] + lever)));
    }
    hamilton::to_mapping_frame(spline, g, tm.data(), pm.data(), m, rigorous.data());
    hamilton::to_mapping_frame(grid_trajectory, shortcut, tm.data(), pm.data(), m, by_grid.data());
    for (std::size_t i = 0; i < m; ++i) gm[i] = hamilton::to_geodetic(rigorous[i]);
    hamilton::batch::utm_forward(gm.data(), m, 32, true, um.data());
    hamilton::batch::utm_forward(gt.data(), m, 32, true, ut.data());
    Stats exact, cut;
    for (std::size_t i = 0; i < m; ++i) {
      exact.add(horizontal(um[i], ut[i].easting, ut[i].northing));
      cut.add(std::hypot(by_grid[i].x() - ut[i].easting, by_grid[i].y() - ut[i].northing));
    }
    std::printf("| %.2f km | %.1e mm | %.2f m | %.2f m |\n", distance / 1000, exact.worst * 1e3, cut.rms(), cut.worst);
    shortcut_as_expected = shortcut_as_expected && exact.worst < 1e-3 && cut.worst > 100 * exact.worst;
  }
  std::printf("\nthroughput (this build): to_mapping_frame spline %.1f M returns/s, SLERP %.1f M returns/s;\n"
              "batch::utm_forward %.1f ns a return\n",
              n / seconds_spline * 1e-6, n / seconds_slerp * 1e-6,
              seconds_utm / static_cast<double>(utm_horizontal.n) * 1e9);
  if (csv) std::printf("the SBET and every 997th return with its errors: %s\n", dir.c_str());
  // The bars: the spline's error below a millimetre in ECEF, geodetic and UTM coordinates.
  const bool ok = e_spline.worst <= 1e-3 && utm_horizontal.worst <= 1e-3 && geodetic_height.worst <= 1e-3;
  return ok && shortcut_as_expected ? 0 : 1;
}
