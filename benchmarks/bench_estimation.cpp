// Rotations from data: the chordal mean of 2²⁰ quaternions (memory-resident, 32 MB)
// beside the copy bandwidth in the same binary and an Eigen-written loop (Σ q qᵀ into a
// Matrix4d, SelfAdjointEigenSolver); align_vectors for 100 pairs beside an Eigen JacobiSVD
// Kabsch on the same data; from_two_vectors beside Eigen's setFromTwoVectors (1024 in L1).
#include "libraries.hpp"

#include <hamilton/alignment.hpp>
#include <hamilton/mean.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>

namespace {

struct MeanData {
  bench::Array<hamilton::Quaterniond> q;
  std::vector<double> w;
  explicit MeanData(std::size_t n) : q(bench::random_quaternions<double>(n, 3)), w(n) {
    std::mt19937_64 g(4);
    std::uniform_real_distribution<double> u(0.5, 1.5);
    for (auto& x : w) x = u(g);
    // a cluster, so that the mean is well defined: each q pulled towards the first
    for (std::size_t i = 0; i < n; ++i) {
      q[i] = hamilton::Quaterniond(q[i].w() * 0.2 + 1, q[i].x() * 0.2, q[i].y() * 0.2, q[i].z() * 0.2).normalized();
    }
  }
};

void mean_hamilton(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<MeanData>(n);
  for (auto _ : state) {
    hamilton::Quaterniond m = hamilton::mean(d.q.data(), n, d.w.data());
    benchmark::DoNotOptimize(m);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetBytesProcessed(state.iterations() * state.range(0) * static_cast<int64_t>(sizeof(hamilton::Quaterniond)));
}

void mean_eigen(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<MeanData>(n);
  for (auto _ : state) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector4d v(d.q[i].w(), d.q[i].x(), d.q[i].y(), d.q[i].z());
      m.noalias() += (d.w[i] / v.squaredNorm()) * (v * v.transpose());
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(m);
    Eigen::Vector4d e = es.eigenvectors().col(3);
    benchmark::DoNotOptimize(e);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetBytesProcessed(state.iterations() * state.range(0) * static_cast<int64_t>(sizeof(hamilton::Quaterniond)));
}

// The copy bandwidth of the same array: bytes read plus bytes written.
void copy_bandwidth(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<MeanData>(n);
  auto out = bench::output<hamilton::Quaterniond>(n);
  for (auto _ : state) {
    std::copy(d.q.begin(), d.q.end(), out.begin());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetBytesProcessed(state.iterations() * state.range(0) * static_cast<int64_t>(2 * sizeof(hamilton::Quaterniond)));
}

struct AlignData {
  std::vector<Eigen::Vector3d> a, b;
  std::vector<double> w;
  explicit AlignData(std::size_t n) {
    std::mt19937_64 g(5);
    std::normal_distribution<double> nd;
    const hamilton::Quaterniond q = hamilton::Quaterniond(0.3, -0.5, 0.2, 0.8).normalized();
    for (std::size_t i = 0; i < n; ++i) {
      b.emplace_back(nd(g), nd(g), nd(g));
      a.push_back(hamilton::rotate(q, b.back()) + 0.01 * Eigen::Vector3d(nd(g), nd(g), nd(g)));
      w.push_back(0.5 + 0.1 * static_cast<double>(i % 10));
    }
  }
};

void align_hamilton(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<AlignData>(n);
  for (auto _ : state) {
    auto r = hamilton::align_vectors(d.a, d.b, d.w);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
}

// Kabsch by Eigen's SVD: B = Σ w a bᵀ, R = U diag(1, 1, det(U Vᵀ)) Vᵀ (the rotation only).
void align_eigen_svd(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<AlignData>(n);
  for (auto _ : state) {
    Eigen::Matrix3d B = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < n; ++i) B.noalias() += d.w[i] * (d.a[i] * d.b[i].transpose());
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(B, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d s = Eigen::Matrix3d::Identity();
    s(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
    Eigen::Matrix3d R = svd.matrixU() * s * svd.matrixV().transpose();
    benchmark::DoNotOptimize(R);
  }
  state.SetItemsProcessed(state.iterations());
}

struct TwoVectorData {
  std::vector<Eigen::Vector3d> u, v;
  explicit TwoVectorData(std::size_t n) {
    std::mt19937_64 g(6);
    std::normal_distribution<double> nd;
    for (std::size_t i = 0; i < n; ++i) {
      u.emplace_back(nd(g), nd(g), nd(g));
      v.emplace_back(nd(g), nd(g), nd(g));
    }
  }
};

void two_vectors_hamilton(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<TwoVectorData>(n);
  auto out = bench::output<hamilton::Quaterniond>(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) out[i] = hamilton::from_two_vectors(d.u[i], d.v[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void two_vectors_eigen(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<TwoVectorData>(n);
  auto out = bench::output<Eigen::Quaterniond>(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) out[i].setFromTwoVectors(d.u[i], d.v[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

}  // namespace

BENCHMARK(mean_hamilton)->Name("mean/double/hamilton")->Arg(1024)->Arg(1 << 20);
BENCHMARK(mean_eigen)->Name("mean/double/Eigen")->Arg(1024)->Arg(1 << 20);
BENCHMARK(copy_bandwidth)->Name("copy/double/memcpy")->Arg(1 << 20);
BENCHMARK(align_hamilton)->Name("align_vectors/double/hamilton")->Arg(100);
BENCHMARK(align_eigen_svd)->Name("align_vectors/double/Eigen")->Arg(100);
BENCHMARK(two_vectors_hamilton)->Name("from_two_vectors/double/hamilton")->Arg(1024);
BENCHMARK(two_vectors_eigen)->Name("from_two_vectors/double/Eigen")->Arg(1024);

BENCHMARK_MAIN();
