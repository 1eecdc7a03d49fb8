// Direct georeferencing: 10⁶ LiDAR points in sorted scan lines (5000 points per
// line, 100 lines/s) from a 200 Hz INS trajectory, hamilton::to_mapping_frame on the spline
// and on the SLERP trajectory, beside the same job written plainly with Eigen (per point a
// binary search, Eigen's slerp, linear position, Matrix3d · vector), and beside the memory
// floor: a loop that only reads the times and points and writes the results (with ordinary
// stores, and with non-temporal ones). The float rows: float points into float outputs, and
// their floor.
#include "libraries.hpp"

#include <hamilton/georeference.hpp>
#include <hamilton/navigation_frames.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace {

struct Survey {
  std::vector<double> key_t;
  std::vector<hamilton::Quaterniond> key_q;
  std::vector<Eigen::Vector3d> key_p, key_v;
  std::vector<double> t;
  std::vector<Eigen::Vector3d> points;
  hamilton::GeoreferenceParameters<double> g;
  Survey() {
    std::mt19937_64 rng(8);
    std::normal_distribution<double> d(0, 1);
    Eigen::Vector3d rph(0, 0.03, 0.4), p(512345, 5412345, 300);
    for (int i = 0; i <= 2 * 200 + 20; ++i) {  // 2.1 s of keys
      key_t.push_back(i / 200.0);
      key_q.push_back(hamilton::from_roll_pitch_heading(rph.x(), rph.y(), rph.z()));
      const Eigen::Vector3d v(60 * std::sin(rph.z()), 60 * std::cos(rph.z()), 0.1 * d(rng));
      key_p.push_back(p);
      key_v.push_back(v);
      p += v / 200.0;
      rph += 0.0005 * Eigen::Vector3d(d(rng), d(rng), d(rng));
    }
    for (int line = 0; line < 200; ++line) {  // 2 s at 100 lines/s
      for (int k = 0; k < 5000; ++k) {
        t.push_back(0.02 + line / 100.0 + k / 500000.0);
        const double a = (-30 + 60 * k / 4999.0) * 3.14159265358979323846 / 180;
        const double range = 300 / std::cos(a);
        points.emplace_back(0, range * std::sin(a), range * std::cos(a));
      }
    }
    g.boresight = hamilton::from_roll_pitch_heading(0.001, -0.0008, 0.003);
    g.lever_arm = Eigen::Vector3d(0.3, -0.1, 0.5);
    g.navigation_to_mapping = hamilton::ned_to_grid_enu(0.02);
    g.origin = Eigen::Vector3d(512000, 5412000, 0);
  }
};

const Survey& survey() {
  static const Survey s;
  return s;
}

// The survey's trajectory: the spline with Hermite positions, or SLERP with linear ones.
hamilton::PoseTrajectory<double> trajectory(const Survey& s, hamilton::AttitudeInterpolation attitude) {
  hamilton::PoseOptions<double> o;
  o.attitude = attitude;
  if (attitude == hamilton::AttitudeInterpolation::slerp) o.position = hamilton::PositionInterpolation::linear;
  return hamilton::PoseTrajectory<double>(s.key_t, s.key_q, s.key_p, s.key_v, o);
}

void georeference(benchmark::State& state, hamilton::AttitudeInterpolation attitude) {
  const Survey& s = survey();
  const hamilton::PoseTrajectory<double> traj = trajectory(s, attitude);
  auto out = bench::output<Eigen::Vector3d>(s.t.size());
  for (auto _ : state) {
    hamilton::to_mapping_frame(traj, s.g, s.t.data(), s.points.data(), s.t.size(), out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(s.t.size()));
}

// The same call on 512 points that stay in L1 (one scan line's first 512, the same 512
// outputs): the arithmetic's own time per point, without the memory traffic, i.e. the floor
// that to_mapping_frame's computation sets whatever the bandwidth.
void georeference_in_cache(benchmark::State& state, hamilton::AttitudeInterpolation attitude) {
  const Survey& s = survey();
  const hamilton::PoseTrajectory<double> traj = trajectory(s, attitude);
  constexpr std::size_t m = 512;
  auto out = bench::output<Eigen::Vector3d>(m);
  for (auto _ : state) {
    hamilton::to_mapping_frame(traj, s.g, s.t.data(), s.points.data(), m, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(m));
}

// Float points into float outputs (with the survey's local origin: millimetres kept), the
// arithmetic in double: the same call on 10⁶ points, and the floor for its 32 bytes a point.
void georeference_float(benchmark::State& state) {
  const Survey& s = survey();
  const hamilton::PoseTrajectory<double> traj = trajectory(s, hamilton::AttitudeInterpolation::spline);
  bench::Array<Eigen::Vector3f> points(s.points.size());
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = s.points[i].cast<float>();
  auto out = bench::output<Eigen::Vector3f>(s.t.size());
  for (auto _ : state) {
    hamilton::to_mapping_frame(traj, s.g, s.t.data(), points.data(), s.t.size(), out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(s.t.size()));
}

void memory_floor_float(benchmark::State& state) {
  const Survey& s = survey();
  bench::Array<Eigen::Vector3f> points(s.points.size());
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = s.points[i].cast<float>();
  auto out = bench::output<Eigen::Vector3f>(s.t.size());
  for (auto _ : state) {
    const double* HAMILTON_RESTRICT t = s.t.data();
    const Eigen::Vector3f* HAMILTON_RESTRICT p = points.data();
    Eigen::Vector3f* HAMILTON_RESTRICT o = out.data();
    for (std::size_t n = 0; n < s.t.size(); ++n) o[n] = p[n] + Eigen::Vector3f::Constant(static_cast<float>(t[n]));
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(s.t.size()));
}

void georeference_spline(benchmark::State& state) { georeference(state, hamilton::AttitudeInterpolation::spline); }
void georeference_spline_in_cache(benchmark::State& state) { georeference_in_cache(state, hamilton::AttitudeInterpolation::spline); }
void georeference_slerp(benchmark::State& state) { georeference(state, hamilton::AttitudeInterpolation::slerp); }

// The plain loop: binary search, Eigen's slerp, linear position, the matrices.
void georeference_eigen(benchmark::State& state) {
  const Survey& s = survey();
  std::vector<Eigen::Quaterniond> q;
  for (const auto& k : s.key_q) q.emplace_back(k.w(), k.x(), k.y(), k.z());
  const Eigen::Matrix3d B = hamilton::to_rotation_matrix(s.g.boresight);
  const Eigen::Matrix3d N = hamilton::to_rotation_matrix(s.g.navigation_to_mapping);
  auto out = bench::output<Eigen::Vector3d>(s.t.size());
  for (auto _ : state) {
    for (std::size_t n = 0; n < s.t.size(); ++n) {
      const double t = s.t[n];
      const auto it = std::upper_bound(s.key_t.begin(), s.key_t.end(), t);
      std::size_t i = it == s.key_t.begin() ? 0 : static_cast<std::size_t>(it - s.key_t.begin()) - 1;
      i = std::min(i, s.key_t.size() - 2);
      const double tau = (t - s.key_t[i]) / (s.key_t[i + 1] - s.key_t[i]);
      const Eigen::Matrix3d R = q[i].slerp(tau, q[i + 1]).toRotationMatrix();
      const Eigen::Vector3d p = s.key_p[i] + tau * (s.key_p[i + 1] - s.key_p[i]);
      out[n] = p + N * (R * (B * s.points[n] + s.g.lever_arm)) - s.g.origin;
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(s.t.size()));
}

// The memory floor: read each time and point, write a result.
void memory_floor(benchmark::State& state) {
  const Survey& s = survey();
  auto out = bench::output<Eigen::Vector3d>(s.t.size());
  for (auto _ : state) {
    const double* HAMILTON_RESTRICT t = s.t.data();
    const Eigen::Vector3d* HAMILTON_RESTRICT p = s.points.data();
    Eigen::Vector3d* HAMILTON_RESTRICT o = out.data();
    for (std::size_t n = 0; n < s.t.size(); ++n) o[n] = p[n] + Eigen::Vector3d::Constant(t[n]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(s.t.size()));
}

#if defined(__SSE2__)
// The same with the results written by non-temporal stores (SSE2's movntpd, two points in
// three stores), which do not read the outputs' cache lines first: the floor of a loop that
// streams its results out. to_mapping_frame does not: streaming them from its AVX-512 kernel
// was within the noise (1.81–1.88 against 1.87–1.90 ms, interleaved runs, 2026-12-22), and
// would leave the results out of the cache for the caller.
void memory_floor_streaming(benchmark::State& state) {
  const Survey& s = survey();
  auto out = bench::output<Eigen::Vector3d>(s.t.size());
  if (reinterpret_cast<std::uintptr_t>(out.data()) % 16 != 0) {
    state.SkipWithError("outputs not 16-byte aligned");
    return;
  }
  for (auto _ : state) {
    const double* HAMILTON_RESTRICT t = s.t.data();
    const double* HAMILTON_RESTRICT p = s.points.data()->data();
    double* HAMILTON_RESTRICT o = out.data()->data();
    const std::size_t pairs = s.t.size() / 2;
    for (std::size_t k = 0; k < pairs; ++k) {
      const __m128d t0 = _mm_set1_pd(t[2 * k]), t1 = _mm_set1_pd(t[2 * k + 1]);
      const __m128d a = _mm_add_pd(_mm_loadu_pd(p + 6 * k), t0);
      const __m128d b = _mm_add_pd(_mm_loadu_pd(p + 6 * k + 2), _mm_unpacklo_pd(t0, t1));
      const __m128d c = _mm_add_pd(_mm_loadu_pd(p + 6 * k + 4), t1);
      _mm_stream_pd(o + 6 * k, a);
      _mm_stream_pd(o + 6 * k + 2, b);
      _mm_stream_pd(o + 6 * k + 4, c);
    }
    _mm_sfence();
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(s.t.size()));
}
#endif

}  // namespace

BENCHMARK(georeference_spline)->Name("georeference/double/hamilton_spline")->Unit(benchmark::kMillisecond);
BENCHMARK(georeference_slerp)->Name("georeference/double/hamilton_slerp")->Unit(benchmark::kMillisecond);
BENCHMARK(georeference_eigen)->Name("georeference/double/Eigen")->Unit(benchmark::kMillisecond);
BENCHMARK(georeference_spline_in_cache)->Name("georeference/double/hamilton_spline_512_in_cache");
BENCHMARK(memory_floor)->Name("georeference/double/memory_floor")->Unit(benchmark::kMillisecond);
BENCHMARK(georeference_float)->Name("georeference/float/hamilton_spline")->Unit(benchmark::kMillisecond);
BENCHMARK(memory_floor_float)->Name("georeference/float/memory_floor")->Unit(benchmark::kMillisecond);
#if defined(__SSE2__)
BENCHMARK(memory_floor_streaming)->Name("georeference/double/memory_floor_streaming")->Unit(benchmark::kMillisecond);
#endif

BENCHMARK_MAIN();
