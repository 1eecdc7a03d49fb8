// Tangent-space calculus, per element over 1024 rotations in L1: SO(3) Exp and Log
// (from_rotation_vector / to_rotation_vector) beside Eigen's AngleAxis round trip
// (Quaternion(AngleAxis(|θ|, θ/|θ|)) and AngleAxis(q)), the quaternion exp and log of any
// quaternion, and the right Jacobian and its inverse. Ratios: benchmarks/compare.py.
#include "libraries.hpp"

#include <hamilton/tangent.hpp>

#include <Eigen/Geometry>

namespace {

struct TangentData {
  std::vector<Eigen::Vector3d> theta;
  std::vector<hamilton::Quaterniond> q;
  std::vector<Eigen::Quaterniond> eq;
  explicit TangentData(std::size_t n) {
    std::mt19937_64 g(12);
    std::normal_distribution<double> d;
    std::uniform_real_distribution<double> a(0, 3.14);
    for (std::size_t i = 0; i < n; ++i) {
      Eigen::Vector3d u(d(g), d(g), d(g));
      theta.push_back(a(g) * u.normalized());
      q.push_back(hamilton::from_rotation_vector(theta.back()));
      eq.emplace_back(q.back().w(), q.back().x(), q.back().y(), q.back().z());
    }
  }
};

template <typename Lib>
void so3_exp(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<TangentData>(n);
  if constexpr (std::is_same_v<Lib, bench::Hamilton>) {
    auto out = bench::output<hamilton::Quaterniond>(n);
    for (auto _ : state) {
      for (std::size_t i = 0; i < n; ++i) out[i] = hamilton::from_rotation_vector(d.theta[i]);
      benchmark::DoNotOptimize(out.data());
      benchmark::ClobberMemory();
    }
  } else {
    auto out = bench::output<Eigen::Quaterniond>(n);
    for (auto _ : state) {
      for (std::size_t i = 0; i < n; ++i) {
        const double a = d.theta[i].norm();
        out[i] = Eigen::Quaterniond(Eigen::AngleAxisd(a, a > 0 ? Eigen::Vector3d(d.theta[i] / a) : Eigen::Vector3d::UnitX()));
      }
      benchmark::DoNotOptimize(out.data());
      benchmark::ClobberMemory();
    }
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

template <typename Lib>
void so3_log(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<TangentData>(n);
  auto out = bench::output<Eigen::Vector3d>(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) {
      if constexpr (std::is_same_v<Lib, bench::Hamilton>) {
        out[i] = hamilton::to_rotation_vector(d.q[i]);
      } else {
        const Eigen::AngleAxisd aa(d.eq[i]);
        out[i] = aa.angle() * aa.axis();
      }
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// The quaternion exp or log of each of the n quaternions.
template <bool logarithm>
void quaternion_exp_log(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<TangentData>(n);
  auto out = bench::output<hamilton::Quaterniond>(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) out[i] = logarithm ? hamilton::log(d.q[i]) : hamilton::exp(d.q[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

template <bool inverse>
void right_jacobian(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<TangentData>(n);
  auto out = bench::output<Eigen::Matrix3d>(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = inverse ? hamilton::right_jacobian_inverse(d.theta[i]) : hamilton::right_jacobian(d.theta[i]);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

}  // namespace

BENCHMARK_TEMPLATE(so3_exp, bench::Hamilton)->Name("so3_exp/double/hamilton")->Arg(1024);
BENCHMARK_TEMPLATE(so3_exp, bench::EigenLib)->Name("so3_exp/double/Eigen")->Arg(1024);
BENCHMARK_TEMPLATE(so3_log, bench::Hamilton)->Name("so3_log/double/hamilton")->Arg(1024);
BENCHMARK_TEMPLATE(so3_log, bench::EigenLib)->Name("so3_log/double/Eigen")->Arg(1024);
BENCHMARK_TEMPLATE(quaternion_exp_log, false)->Name("quaternion_exp/double/hamilton")->Arg(1024);
BENCHMARK_TEMPLATE(quaternion_exp_log, true)->Name("quaternion_log/double/hamilton")->Arg(1024);
BENCHMARK_TEMPLATE(right_jacobian, false)->Name("right_jacobian/double/hamilton")->Arg(1024);
BENCHMARK_TEMPLATE(right_jacobian, true)->Name("right_jacobian_inverse/double/hamilton")->Arg(1024);

BENCHMARK_MAIN();
