// Each return's uncertainty (hamilton/uncertainty.hpp): 10⁵ returns of an airborne scan (±30°,
// 1000 m above the ellipsoid, 100 lines/s) from a 200 Hz ECEF pose trajectory at 47° N;
// return_covariance_enu (the Jacobian's 15 columns, the covariance in ECEF, turned into the
// local frame at each return) beside to_mapping_frame on the same returns (the georeferencing
// it accompanies), and return_covariance_ecef per return from return_geometry (the scalar path).
#include <hamilton/geodetic_trajectory.hpp>
#include <hamilton/uncertainty.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

namespace {

using Eigen::Vector3d;

const double deg = 3.14159265358979323846 / 180;

struct Scan {
  hamilton::PoseTrajectory<double> trajectory;
  hamilton::GeoreferenceParameters<double> g;
  hamilton::UncertaintyBudget b;
  std::vector<double> t;
  std::vector<Vector3d> p, x;
  static hamilton::PoseTrajectory<double> flight() {
    std::vector<hamilton::SbetRecord> records;
    for (int i = 0; i <= 400; ++i) {
      hamilton::SbetRecord r;
      r.time = 345600 + i / 200.0;
      r.latitude = 47 * deg + 1e-5 * r.time - 1e-5 * 345600;
      r.longitude = 11 * deg;
      r.height = 1000;
      r.velocity = Vector3d(70, 0, 0);
      r.roll = 0.01 * std::sin(i * 0.01);
      r.pitch = 0.02;
      r.heading = 0.3;
      records.push_back(r);
    }
    return hamilton::ecef_pose_trajectory(records);
  }
  Scan() : trajectory(flight()) {
    g.boresight = hamilton::from_roll_pitch_heading(0.001, -0.0008, 0.003);
    g.lever_arm = Vector3d(0.3, -0.1, 0.5);
    b.position_ned = Vector3d(0.05, 0.05, 0.10);
    b.attitude = Vector3d(0.0025, 0.0025, 0.003) * deg;
    b.boresight = Vector3d(0.001, 0.001, 0.004) * deg;
    b.lever_arm = Vector3d(0.02, 0.02, 0.02);
    b.range = 0.02;
    b.scan_angle = 0.001 * deg;
    for (int i = 0; i < 100000; ++i) {
      t.push_back(345600.1 + i / 60000.0);
      const double a = (-30 + 60 * (i % 1000) / 999.0) * deg;
      p.push_back((1000 / std::cos(a)) * Vector3d(0, std::sin(a), std::cos(a)));
    }
    x.resize(t.size());
    hamilton::to_mapping_frame(trajectory, g, t.data(), p.data(), t.size(), x.data());
  }
};

const Scan& scan() {
  static const Scan s;
  return s;
}

void covariance_enu_batch(benchmark::State& state) {
  const Scan& s = scan();
  std::vector<Eigen::Matrix3d> out(s.t.size());
  for (auto _ : state) {
    hamilton::return_covariance_enu(s.trajectory, s.g, s.b, s.t.data(), s.p.data(), s.x.data(), s.t.size(), out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(s.t.size()));
}

void to_mapping_frame_alone(benchmark::State& state) {
  const Scan& s = scan();
  std::vector<Vector3d> out(s.t.size());
  for (auto _ : state) {
    hamilton::to_mapping_frame(s.trajectory, s.g, s.t.data(), s.p.data(), s.t.size(), out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(s.t.size()));
}

void covariance_per_return(benchmark::State& state) {
  const Scan& s = scan();
  std::size_t i = 0;
  for (auto _ : state) {
    const hamilton::ReturnGeometry r = hamilton::return_geometry(s.trajectory, s.g, s.t[i], s.p[i]);
    benchmark::DoNotOptimize(hamilton::return_covariance_ecef(r, s.b));
    i = (i + 1) % s.t.size();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

}  // namespace

BENCHMARK(covariance_enu_batch)->Name("return_covariance_enu/batch")->Unit(benchmark::kMillisecond);
BENCHMARK(to_mapping_frame_alone)->Name("to_mapping_frame/same returns")->Unit(benchmark::kMillisecond);
BENCHMARK(covariance_per_return)->Name("return_covariance_ecef/per return, return_geometry");

BENCHMARK_MAIN();
