// The Threads forms (core/parallel.hpp) on 10⁷ elements, one thread and two (this machine's
// cores): batch::slerp (double, ends within 1 rad, t in [0, 1]), AttitudeTrajectory::sample
// and to_mapping_frame on sorted times (a scanner's: 10⁷ returns over 100 s of a 200 Hz
// trajectory). Real time, not CPU time: the speed-up is time(threads:1) / time(threads:2),
// which benchmarks/README.md gives. Memory-bound at this size: 10⁷ slerps move 1 GB.
#include "libraries.hpp"

#include <hamilton/batch.hpp>
#include <hamilton/georeference.hpp>
#include <hamilton/navigation_frames.hpp>
#include <hamilton/random.hpp>
#include <hamilton/trajectory.hpp>

#include <algorithm>
#include <cstdint>

namespace {

constexpr std::size_t n_points = 10000000;

struct Flight {
  std::vector<double> t;
  std::vector<hamilton::Quaterniond> q;
  std::vector<Eigen::Vector3d> p;
  std::vector<double> query;
  std::vector<Eigen::Vector3d> points;
  Flight() {
    std::mt19937_64 g(5);
    hamilton::Quaterniond a = hamilton::random_rotation(g);
    for (int i = 0; i <= 200 * 100; ++i) {
      t.push_back(i / 200.0);
      q.push_back(a);
      p.push_back(Eigen::Vector3d(500000 + i * 0.3, 4000000, 1000));
      a = hamilton::random_rotation_near(a, 0.01, g);
    }
    std::uniform_real_distribution<double> U(0, 99.9);
    query.resize(n_points);
    for (double& x : query) x = U(g);
    std::sort(query.begin(), query.end());
    points.resize(n_points);
    for (Eigen::Vector3d& x : points) x = Eigen::Vector3d(0, U(g) - 50, 300);
  }
};

const Flight& flight() {
  static const Flight f;
  return f;
}

void parallel_slerp(benchmark::State& state) {
  const hamilton::Threads threads{static_cast<unsigned>(state.range(0))};
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> U(0, 1);
  bench::Array<hamilton::Quaterniond> a(n_points), b(n_points);
  bench::Array<double> t(n_points);
  for (std::size_t i = 0; i < n_points; ++i) {
    a[i] = hamilton::random_rotation(g);
    b[i] = hamilton::random_rotation_near(a[i], 1.0, g);
    t[i] = U(g);
  }
  auto out = bench::output<hamilton::Quaterniond>(n_points);
  for (auto _ : state) {
    hamilton::batch::slerp(threads, a.data(), b.data(), t.data(), n_points, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(n_points));
}

void parallel_sample(benchmark::State& state) {
  const hamilton::Threads threads{static_cast<unsigned>(state.range(0))};
  const Flight& f = flight();
  const hamilton::AttitudeTrajectory<double> trajectory(f.t, f.q);
  auto out = bench::output<hamilton::Quaterniond>(n_points);
  for (auto _ : state) {
    trajectory.sample(threads, f.query.data(), n_points, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(n_points));
}

void parallel_to_mapping_frame(benchmark::State& state) {
  const hamilton::Threads threads{static_cast<unsigned>(state.range(0))};
  const Flight& f = flight();
  const hamilton::PoseTrajectory<double> trajectory(f.t, f.q, f.p);
  hamilton::GeoreferenceParameters<double> g;
  g.lever_arm = Eigen::Vector3d(0.3, -0.1, 0.5);
  g.navigation_to_mapping = hamilton::ned_to_grid_enu(0.01);
  g.origin = Eigen::Vector3d(500000, 4000000, 0);
  auto out = bench::output<Eigen::Vector3d>(n_points);
  for (auto _ : state) {
    hamilton::to_mapping_frame(threads, trajectory, g, f.query.data(), f.points.data(), n_points, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(n_points));
}

}  // namespace

BENCHMARK(parallel_slerp)->Name("parallel/batch_slerp/double")->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(parallel_sample)->Name("parallel/trajectory_sample/double")->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(parallel_to_mapping_frame)->Name("parallel/to_mapping_frame/double")->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
