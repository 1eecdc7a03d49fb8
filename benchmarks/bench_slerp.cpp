// SLERP per element (hamilton, Eigen, GLM on the same pairs), Euler-angle extraction
// beside Eigen's eulerAngles, and the seed's LiDAR job: 10^6 sorted query times on a
// 200 Hz trajectory, hamilton's batch sampling beside the same job written with Eigen
// (binary search for the segment, then Eigen's slerp).
#include "libraries.hpp"

#include <hamilton/batch.hpp>

#include <algorithm>
#include <type_traits>

namespace {

// n pairs of ends a random turn of up to ~1 rad apart, either sign, and t uniform in [0, 1].
template <typename T>
struct SlerpInputs {
  bench::Array<hamilton::Quaternion<T>> a, b;
  bench::Array<T> t;
  explicit SlerpInputs(std::size_t n) : a(bench::random_quaternions<T>(n, 1)), t(n) {
    std::mt19937_64 g(4);
    std::uniform_real_distribution<double> u(0, 1);
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Matrix<T, 3, 1> w = (bench::random_vectors<double>(1, static_cast<unsigned>(i))[0]).cast<T>();
      const hamilton::Quaternion<T> q2 = a[i] * hamilton::from_rotation_vector(w);
      b.push_back(i % 2 ? -q2 : q2);
      t[i] = static_cast<T>(u(g));
    }
  }
};

// n pairs of independent random attitudes (four in five more than 90° apart) and t uniform in
// [-0.25, 1.25]: batch::slerp's general form, where its float kernel on AVX-512 does not apply.
template <typename T>
struct FarSlerpInputs {
  bench::Array<hamilton::Quaternion<T>> a, b;
  bench::Array<T> t;
  explicit FarSlerpInputs(std::size_t n) : a(bench::random_quaternions<T>(n, 6)), b(bench::random_quaternions<T>(n, 7)), t(n) {
    std::mt19937_64 g(8);
    std::uniform_real_distribution<double> u(-0.25, 1.25);
    for (std::size_t i = 0; i < n; ++i) t[i] = static_cast<T>(u(g));
  }
};

// A loop of each library's per-element SLERP on the pairs of Inputs (near ends by default;
// FarSlerpInputs: the random-ends rows).
template <typename Lib, typename T, template <typename> class Inputs = SlerpInputs>
void slerp(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& in = bench::cached<Inputs<T>>(n);
  bench::Array<typename Lib::template Quat<T>> a, b;
  for (std::size_t i = 0; i < n; ++i) {
    a.push_back(Lib::quat(in.a[i]));
    b.push_back(Lib::quat(in.b[i]));
  }
  auto out = bench::output<typename Lib::template Quat<T>>(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) out[i] = Lib::slerp(a[i], b[i], in.t[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// batch::slerp on the pairs of Inputs (SlerpInputs or FarSlerpInputs).
template <typename Inputs>
void batch_slerp(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& in = bench::cached<Inputs>(n);
  auto out = bench::output<typename std::decay_t<decltype(in.a)>::value_type>(n);
  for (auto _ : state) {
    hamilton::batch::slerp(in.a.data(), in.b.data(), in.t.data(), n, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

template <typename T>
struct EulerInputs {
  bench::Array<hamilton::Quaternion<T>> q;
  explicit EulerInputs(std::size_t n) : q(bench::random_quaternions<T>(n, 5)) {}
};

template <typename T>
void to_euler_hamilton(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& q = bench::cached<EulerInputs<T>>(n).q;
  auto out = bench::output<hamilton::EulerAngles<T>>(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) out[i] = hamilton::to_euler(hamilton::EulerSequence::ZYX, q[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// Eigen has no quaternion → Euler: its users go through the matrix.
template <typename T>
void to_euler_eigen(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& qh = bench::cached<EulerInputs<T>>(n).q;
  bench::Array<Eigen::Quaternion<T>> q;
  for (const auto& p : qh) q.emplace_back(p.w(), p.x(), p.y(), p.z());
  auto out = bench::output<Eigen::Matrix<T, 3, 1>>(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) out[i] = q[i].toRotationMatrix().eulerAngles(2, 1, 0);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// A 200 Hz INS trajectory over 5 s (smooth random motion) and 10^6 sorted LiDAR times,
// times in double whatever T (as the trajectory keeps them).
template <typename T>
struct LidarJob {
  using Time = hamilton::default_time_t<T>;
  std::vector<Time> key_t;
  std::vector<hamilton::Quaternion<T>> key_q;
  bench::Array<Time> query_t;
  explicit LidarJob(std::size_t queries) {
    std::mt19937_64 g(6);
    std::normal_distribution<double> d(0, 1);
    hamilton::Quaternion<double> q = hamilton::Quaternion<double>::identity();
    Eigen::Vector3d rate(0.2, -0.1, 0.5);
    for (int i = 0; i <= 1000; ++i) {
      key_t.push_back(static_cast<Time>(i / 200.0));
      key_q.push_back(q.cast<T>());
      rate += 0.05 * Eigen::Vector3d(d(g), d(g), d(g));
      q = (q * hamilton::from_rotation_vector(Eigen::Vector3d(rate / 200.0))).normalized();
    }
    std::uniform_real_distribution<double> u(0, 5);
    query_t.resize(queries);
    for (Time& t : query_t) t = static_cast<Time>(u(g));
    std::sort(query_t.begin(), query_t.end());
  }
};

template <typename T>
void lidar_hamilton(benchmark::State& state) {
  const auto& job = bench::cached<LidarJob<T>>(1000000);
  const hamilton::AttitudeTrajectory<T> traj(job.key_t, job.key_q);
  auto out = bench::output<hamilton::Quaternion<T>>(job.query_t.size());
  for (auto _ : state) {
    traj.sample(job.query_t.data(), job.query_t.size(), out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(job.query_t.size()));
}

template <typename T>
void lidar_eigen(benchmark::State& state) {
  const auto& job = bench::cached<LidarJob<T>>(1000000);
  bench::Array<Eigen::Quaternion<T>> keys;
  for (const auto& q : job.key_q) keys.emplace_back(q.w(), q.x(), q.y(), q.z());
  auto out = bench::output<Eigen::Quaternion<T>>(job.query_t.size());
  for (auto _ : state) {
    for (std::size_t n = 0; n < job.query_t.size(); ++n) {
      const auto t = job.query_t[n];
      const auto it = std::upper_bound(job.key_t.begin(), job.key_t.end(), t);
      std::size_t i = it == job.key_t.begin() ? 0 : static_cast<std::size_t>(it - job.key_t.begin()) - 1;
      i = std::min(i, job.key_t.size() - 2);
      const T s = static_cast<T>((t - job.key_t[i]) / (job.key_t[i + 1] - job.key_t[i]));
      out[n] = keys[i].slerp(s, keys[i + 1]);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(job.query_t.size()));
}

}  // namespace

#define HAMILTON_BENCH_SLERP(Lib, T) \
  BENCHMARK_TEMPLATE(slerp, Lib, T)->Name("slerp/" #T "/" + std::string(Lib::name))->Apply(bench::sizes)

HAMILTON_BENCH_SLERP(bench::Hamilton, double);
HAMILTON_BENCH_SLERP(bench::EigenLib, double);
HAMILTON_BENCH_SLERP(bench::Hamilton, float);
HAMILTON_BENCH_SLERP(bench::EigenLib, float);
#ifdef HAMILTON_BENCH_HAVE_GLM
HAMILTON_BENCH_SLERP(bench::Glm, double);
HAMILTON_BENCH_SLERP(bench::Glm, float);
#endif

#define HAMILTON_BENCH_SLERP_FAR(Lib, T) \
  BENCHMARK_TEMPLATE(slerp, Lib, T, FarSlerpInputs)->Name("slerp_far/" #T "/" + std::string(Lib::name))->Arg(1024)
HAMILTON_BENCH_SLERP_FAR(bench::Hamilton, double);
HAMILTON_BENCH_SLERP_FAR(bench::EigenLib, double);
HAMILTON_BENCH_SLERP_FAR(bench::Hamilton, float);
HAMILTON_BENCH_SLERP_FAR(bench::EigenLib, float);

BENCHMARK_TEMPLATE(batch_slerp, SlerpInputs<double>)->Name("batch_slerp/double/hamilton")->Apply(bench::sizes);
BENCHMARK_TEMPLATE(batch_slerp, SlerpInputs<float>)->Name("batch_slerp/float/hamilton")->Apply(bench::sizes);
BENCHMARK_TEMPLATE(batch_slerp, FarSlerpInputs<double>)->Name("batch_slerp_far/double/hamilton")->Arg(1024);
BENCHMARK_TEMPLATE(batch_slerp, FarSlerpInputs<float>)->Name("batch_slerp_far/float/hamilton")->Arg(1024);

BENCHMARK_TEMPLATE(to_euler_hamilton, double)->Name("to_euler/double/hamilton")->Apply(bench::sizes);
BENCHMARK_TEMPLATE(to_euler_eigen, double)->Name("to_euler/double/Eigen")->Apply(bench::sizes);
BENCHMARK_TEMPLATE(to_euler_hamilton, float)->Name("to_euler/float/hamilton")->Apply(bench::sizes);
BENCHMARK_TEMPLATE(to_euler_eigen, float)->Name("to_euler/float/Eigen")->Apply(bench::sizes);

BENCHMARK_TEMPLATE(lidar_hamilton, double)->Name("trajectory_sample/double/hamilton")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(lidar_eigen, double)->Name("trajectory_sample/double/Eigen")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(lidar_hamilton, float)->Name("trajectory_sample/float/hamilton")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(lidar_eigen, float)->Name("trajectory_sample/float/Eigen")->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
