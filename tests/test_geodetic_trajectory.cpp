// Tests of hamilton/geodetic_trajectory.hpp on a synthetic 200 Hz flight with analytic truth: an
// S-turn (latitude swinging, longitude advancing, height undulating), banking into the turns, the
// wander angle drifting and the SBET's velocities written in the wander-azimuth frame; between the
// records, the ECEF pose against the truth, and returns 3.5 km below and beside the aircraft (through
// an SBET file, boresight, lever arm and time offset) against the truth in ECEF, geodetic
// coordinates and UTM.
#include <hamilton/geodetic_trajectory.hpp>
#include <hamilton/georeference.hpp>
#include <hamilton/transverse_mercator.hpp>

#include <catch2/catch.hpp>
#include <support/synthetic_flight.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

using Eigen::Vector3d;
using hamilton::Geodetic;
using hamilton::Quaterniond;

namespace {

const double pi = 3.14159265358979323846;
const double deg = pi / 180;
using hamilton_test::Flight;

}  // namespace

TEST_CASE("ecef_pose_trajectory: a synthetic S-turn flight, the pose between records against the truth",
          "[geodetic_trajectory]") {
  const Flight f;
  std::vector<hamilton::SbetRecord> records;
  for (int i = 0; i <= 24000; ++i) records.push_back(f.record(i / 200.0));
  // The records' own velocities and attitudes convert back to the truth.
  CHECK((hamilton::velocity_ned(records[1234]) - f.velocity_ned(1234 / 200.0)).norm() < 1e-9);
  const hamilton::PoseTrajectory<double> traj = hamilton::ecef_pose_trajectory(records);
  double worst_position = 0, worst_angle = 0;
  for (int i = 0; i < 24000; i += 7) {
    const double t = (i + 0.37) / 200.0;
    const hamilton::Pose<double> p = traj.pose(345600 + t);
    worst_position = std::max(worst_position, (p.position - f.position_ecef(t)).norm());
    worst_angle = std::max(worst_angle, hamilton::angular_distance(p.attitude, f.attitude_ecef(t)));
  }
  INFO("between records: position " << worst_position << " m, attitude " << worst_angle << " rad");
  CHECK(worst_position < 1e-6);
  CHECK(worst_angle < 1e-8);
}

TEST_CASE("ecef_pose_trajectory and to_mapping_frame: returns up to 3.5 km away within 1 mm of the truth in ECEF, "
          "geodetic and UTM",
          "[geodetic_trajectory]") {
  // The whole path a survey takes: the records written as an SBET file and read back, the
  // pose in ECEF with the spline attitude (the default), a scanner with boresight, lever arm
  // and time offset, the returns into ECEF, then to geodetic coordinates and UTM by the batch
  // projection; the truth analytic throughout.
  const Flight f;
  std::vector<double> file_values;
  for (int i = 0; i <= 24000; ++i) {
    const hamilton::SbetRecord r = f.record(i / 200.0);
    const double v[17] = {r.time,  r.latitude, r.longitude, r.height, r.velocity.x(), r.velocity.y(),
                          r.velocity.z(), r.roll, r.pitch, r.heading, r.wander, 0, 0, 0, 0, 0, 0};
    file_values.insert(file_values.end(), v, v + 17);
  }
  const std::string path = "hamilton_test_flight_" + std::to_string(std::random_device{}()) + ".sbet";
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(file_values.data()),
              static_cast<std::streamsize>(file_values.size() * sizeof(double)));
  }
  const std::vector<hamilton::SbetRecord> records = hamilton::read_sbet(path);
  std::remove(path.c_str());
  REQUIRE(records.size() == 24001);
  const hamilton::PoseTrajectory<double> traj = hamilton::ecef_pose_trajectory(records);
  hamilton::GeoreferenceParameters<double> g;  // navigation = mapping (ECEF)
  g.boresight = hamilton::from_roll_pitch_heading(0.3 * deg, -0.2 * deg, 0.9 * deg);
  g.lever_arm = Vector3d(0.42, -0.13, 0.27);
  g.time_offset = 0.0021;  // INS time = sensor time + δt
  std::vector<double> times;
  std::vector<Vector3d> scanner;  // returns in the sensor frame: below, ahead and to the side, 3.5 km away
  for (int i = 0; i < 20000; ++i) {
    times.push_back(345600 + 0.5 + i * 0.005);
    const double a = 0.9 * std::sin(0.37 * i), b = 0.9 * std::cos(0.53 * i);
    scanner.push_back(3500.0 * Vector3d(std::sin(a) * std::cos(b), std::sin(b), std::cos(a) * std::cos(b)));
  }
  std::vector<Vector3d> out(times.size());
  hamilton::to_mapping_frame(traj, g, times.data(), scanner.data(), times.size(), out.data());
  std::vector<Vector3d> truths(times.size());
  std::vector<Geodetic<double>> geodetic(times.size()), geodetic_truth(times.size());
  double worst_ecef = 0, worst_geodetic = 0, worst_utm = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t = times[i] + g.time_offset - 345600;
    truths[i] = f.position_ecef(t) + hamilton::rotate(f.attitude_ecef(t), hamilton::rotate(g.boresight, scanner[i]) + g.lever_arm);
    worst_ecef = std::max(worst_ecef, (out[i] - truths[i]).norm());
    const Geodetic<double> a = hamilton::to_geodetic(out[i]), b = hamilton::to_geodetic(truths[i]);
    geodetic[i] = a;
    geodetic_truth[i] = b;
    worst_geodetic = std::max({worst_geodetic, std::abs(a.latitude - b.latitude) * 6.4e6,
                               std::abs(a.longitude - b.longitude) * 6.4e6 * std::cos(b.latitude),
                               std::abs(a.height - b.height)});
  }
  std::vector<hamilton::GridPoint<double>> grid_out(times.size());
  hamilton::batch::utm_forward(geodetic.data(), geodetic.size(), 32, true, grid_out.data());
  for (std::size_t i = 0; i < times.size(); ++i) {
    const hamilton::GridPoint<double> ub = hamilton::utm_forward(geodetic_truth[i], 32, true);
    worst_utm = std::max({worst_utm, std::abs(grid_out[i].easting - ub.easting), std::abs(grid_out[i].northing - ub.northing)});
  }
  // The shortcut beside it: the trajectory in UTM (easting, northing, height) with NED attitudes,
  // the grid taken as Cartesian and one convergence, the first record's (ned_to_grid_enu).
  std::vector<double> ts;
  std::vector<Quaterniond> q_ned;
  std::vector<Vector3d> p_grid;
  for (const hamilton::SbetRecord& r : records) {
    ts.push_back(r.time);
    q_ned.push_back(hamilton::attitude_ned(r));
    const hamilton::GridPoint<double> u = hamilton::utm_forward(Geodetic<double>{r.latitude, r.longitude, 0}, 32, true);
    p_grid.emplace_back(u.easting, u.northing, r.height);
  }
  const double gamma0 = hamilton::utm_forward(Geodetic<double>{records[0].latitude, records[0].longitude, 0}, 32, true).convergence;
  const hamilton::PoseTrajectory<double> grid(ts, q_ned, p_grid);
  hamilton::GeoreferenceParameters<double> shortcut = g;
  shortcut.navigation_to_mapping = hamilton::ned_to_grid_enu(gamma0);
  std::vector<Vector3d> out_grid(times.size());
  hamilton::to_mapping_frame(grid, shortcut, times.data(), scanner.data(), times.size(), out_grid.data());
  double worst_shortcut = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const hamilton::GridPoint<double> u = hamilton::utm_forward(geodetic_truth[i], 32, true);
    const double horizontal = std::hypot(out_grid[i].x() - u.easting, out_grid[i].y() - u.northing);
    worst_shortcut = std::max(worst_shortcut, horizontal);
  }
  INFO("returns: ECEF " << worst_ecef << " m, geodetic " << worst_geodetic << " m, UTM " << worst_utm
                        << " m; the single-convergence shortcut in UTM: " << worst_shortcut << " m horizontally at 3.5 km");
  CHECK(worst_ecef < 1e-5);
  CHECK(worst_geodetic < 1e-5);
  CHECK(worst_utm < 1e-5);
  CHECK(worst_shortcut > 1);  // metres off (4.0 m measured) where the rigorous chain is within 1e-5 m
}
