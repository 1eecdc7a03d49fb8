// The C² attitude spline on the seed's LiDAR job: 10^6 sorted query times on a
// 200 Hz INS trajectory over 5 s. AttitudeSpline::sample beside AttitudeTrajectory::sample
// (SLERP) on the same times, and beside the same spline evaluated plainly with Eigen
// (binary search for the segment, the cubic, Eigen's AngleAxis → Quaternion, the product);
// and building the spline from 10^6 keys (O(n): one banded solve per iteration).
#include "libraries.hpp"

#include <hamilton/attitude_spline.hpp>
#include <hamilton/trajectory.hpp>

#include <Eigen/Geometry>

#include <algorithm>

namespace {

template <typename T>
struct SplineJob {
  using Time = hamilton::default_time_t<T>;
  std::vector<Time> key_t;
  std::vector<hamilton::Quaternion<T>> key_q;
  std::vector<Time> query_t;
  SplineJob(std::size_t keys, std::size_t queries) {
    std::mt19937_64 g(6);
    std::normal_distribution<double> d(0, 1);
    hamilton::Quaternion<double> q = hamilton::Quaternion<double>::identity();
    Eigen::Vector3d rate(0.2, -0.1, 0.5);
    for (std::size_t i = 0; i < keys; ++i) {
      key_t.push_back(static_cast<Time>(static_cast<double>(i) / 200.0));
      key_q.push_back(q.cast<T>());
      rate += 0.05 * Eigen::Vector3d(d(g), d(g), d(g));
      q = (q * hamilton::from_rotation_vector(Eigen::Vector3d(rate / 200.0))).normalized();
    }
    std::uniform_real_distribution<double> u(0, static_cast<double>(keys - 1) / 200.0);
    query_t.resize(queries);
    for (Time& t : query_t) t = static_cast<Time>(u(g));
    std::sort(query_t.begin(), query_t.end());
  }
};

template <typename T>
const SplineJob<T>& lidar_job() {
  static const SplineJob<T> job(1001, 1000000);
  return job;
}

template <typename T>
void spline_sample(benchmark::State& state) {
  const auto& job = lidar_job<T>();
  const hamilton::AttitudeSpline<T> spline(job.key_t, job.key_q);
  auto out = bench::output<hamilton::Quaternion<T>>(job.query_t.size());
  for (auto _ : state) {
    spline.sample(job.query_t.data(), job.query_t.size(), out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(job.query_t.size()));
}

template <typename T>
void slerp_sample(benchmark::State& state) {
  const auto& job = lidar_job<T>();
  const hamilton::AttitudeTrajectory<T> trajectory(job.key_t, job.key_q);
  auto out = bench::output<hamilton::Quaternion<T>>(job.query_t.size());
  for (auto _ : state) {
    trajectory.sample(job.query_t.data(), job.query_t.size(), out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(job.query_t.size()));
}

// The same spline, written plainly: per query a binary search, the cubic, exp by
// Eigen::AngleAxis, the product with the key.
template <typename T>
void spline_sample_eigen(benchmark::State& state) {
  const auto& job = lidar_job<T>();
  const hamilton::AttitudeSpline<T> spline(job.key_t, job.key_q);
  std::vector<Eigen::Quaternion<T>> keys;
  for (const auto& q : spline.attitudes()) keys.emplace_back(q.w(), q.x(), q.y(), q.z());
  std::vector<hamilton::SplineSegment<T, typename SplineJob<T>::Time>> segments;
  for (std::size_t i = 0; i + 1 < spline.size(); ++i) segments.push_back(spline.segment(i));
  auto out = bench::output<Eigen::Quaternion<T>>(job.query_t.size());
  for (auto _ : state) {
    for (std::size_t n = 0; n < job.query_t.size(); ++n) {
      const auto t = job.query_t[n];
      const auto it = std::upper_bound(job.key_t.begin(), job.key_t.end(), t);
      std::size_t i = it == job.key_t.begin() ? 0 : static_cast<std::size_t>(it - job.key_t.begin()) - 1;
      i = std::min(i, job.key_t.size() - 2);
      const auto& g = segments[i];
      const T s = static_cast<T>((t - job.key_t[i]) * g.inverse_duration);
      const Eigen::Matrix<T, 3, 1> r = ((g.a * s + g.b) * s + g.c) * s;
      const T angle = r.norm();
      const Eigen::Quaternion<T> e =
          angle > T(0) ? Eigen::Quaternion<T>(Eigen::AngleAxis<T>(angle, r / angle)) : Eigen::Quaternion<T>::Identity();
      out[n] = keys[i] * e;
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(job.query_t.size()));
}

template <typename T>
void spline_build(benchmark::State& state) {
  static const SplineJob<T> job(1000000, 1);
  for (auto _ : state) {
    const hamilton::AttitudeSpline<T> spline(job.key_t, job.key_q);
    benchmark::DoNotOptimize(spline.segment(0).a.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(job.key_t.size()));
}

}  // namespace

BENCHMARK_TEMPLATE(spline_sample, double)->Name("spline_sample/double/hamilton")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(spline_sample_eigen, double)->Name("spline_sample/double/Eigen")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(slerp_sample, double)->Name("spline_vs_slerp/double/hamilton")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(spline_sample, float)->Name("spline_sample/float/hamilton")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(spline_sample_eigen, float)->Name("spline_sample/float/Eigen")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(slerp_sample, float)->Name("spline_vs_slerp/float/hamilton")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(spline_build, double)->Name("spline_build/double/hamilton")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(spline_build, float)->Name("spline_build/float/hamilton")->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
