// Microbenchmarks of the hot paths: product, rotating a vector, q → R, R → q and,
// for the seed's two claims, 3×3 matrix composition and matrix rotation of a vector.
// hamilton, Eigen and (when installed) GLM run the same loop on the same data.
#include "libraries.hpp"

#include <hamilton/batch.hpp>

#include <algorithm>
#include <type_traits>

namespace {

template <typename Lib, typename T>
struct Arrays {
  bench::Array<typename Lib::template Quat<T>> a, b;
  bench::Array<typename Lib::template Vec<T>> v;
  bench::Array<typename Lib::template Mat<T>> m, m2;
  explicit Arrays(std::size_t n) {
    const auto qa = bench::random_quaternions<T>(n, 1), qb = bench::random_quaternions<T>(n, 2);
    const auto vv = bench::random_vectors<T>(n, 3);
    for (std::size_t i = 0; i < n; ++i) {
      a.push_back(Lib::quat(qa[i]));
      b.push_back(Lib::quat(qb[i]));
      v.push_back(Lib::vec(vv[i]));
      m.push_back(Lib::to_matrix(a.back()));
      m2.push_back(Lib::to_matrix(b.back()));
    }
  }
};

template <typename Lib, typename T>
void product(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<Arrays<Lib, T>>(n);
  auto out = bench::output<typename Lib::template Quat<T>>(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) out[i] = Lib::mul(d.a[i], d.b[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// The product loop on arrays that start one element past a cache line (16 bytes for
// float, 32 for double: where glibc's malloc puts a large block), to show what the
// cache-line splits of misaligned 512-bit loads and stores cost each library.
template <typename Lib, typename T>
void product_offset(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<Arrays<Lib, T>>(n + 1);
  auto out = bench::output<typename Lib::template Quat<T>>(n + 1);
  const auto* a = d.a.data() + 1;
  const auto* b = d.b.data() + 1;
  auto* o = out.data() + 1;
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) o[i] = Lib::mul(a[i], b[i]);
    benchmark::DoNotOptimize(o);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

template <typename Lib, typename T>
void rotate(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<Arrays<Lib, T>>(n);
  auto out = bench::output<typename Lib::template Vec<T>>(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) out[i] = Lib::rotate(d.a[i], d.v[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

template <typename Lib, typename T>
void to_matrix(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<Arrays<Lib, T>>(n);
  auto out = bench::output<typename Lib::template Mat<T>>(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) out[i] = Lib::to_matrix(d.a[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

template <typename Lib, typename T>
void from_matrix(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<Arrays<Lib, T>>(n);
  auto out = bench::output<typename Lib::template Quat<T>>(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) out[i] = Lib::from_matrix(d.m[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// hamilton's plain-C++ R → q (the four-option choice, which GCC compiles into branches),
// beside Eigen's: what from_rotation_matrix runs where the AVX-512VL kernel is not built.
template <typename Lib, typename T>
void from_matrix_portable(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<Arrays<Lib, T>>(n);
  auto out = bench::output<typename Lib::template Quat<T>>(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) {
      if constexpr (std::is_same_v<Lib, bench::Hamilton>) {
        const auto& m = d.m[i];
        hamilton::detail::quaternion_from_entries<T>(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0),
                                                     m(2, 1), m(2, 2), out[i].w(), out[i].x(), out[i].y(),
                                                     out[i].z());
      } else {
        out[i] = Lib::from_matrix(d.m[i]);
      }
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// The seed: "quaternion multiplication requires fewer operations compared to
// multiplication of two rotation matrices" — compare with `product`.
template <typename Lib, typename T>
void matrix_product(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<Arrays<Lib, T>>(n);
  auto out = bench::output<typename Lib::template Mat<T>>(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) out[i] = Lib::mat_mul(d.m[i], d.m2[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// The seed: "quaternion-based rotation requires more operations when compared to
// traditional rotation of vectors" — compare with `rotate`.
template <typename Lib, typename T>
void matrix_rotate(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<Arrays<Lib, T>>(n);
  auto out = bench::output<typename Lib::template Vec<T>>(n);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) out[i] = Lib::mat_rotate(d.m[i], d.v[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// Latency: each product depends on the previous one.
template <typename Lib, typename T>
void product_latency(benchmark::State& state) {
  const auto& d = bench::cached<Arrays<Lib, T>>(64);
  auto q = d.a[0];
  for (auto _ : state) {
    for (std::size_t i = 0; i < 64; ++i) q = Lib::mul(q, d.b[i]);
    benchmark::DoNotOptimize(q);
  }
  state.SetItemsProcessed(state.iterations() * 64);
}

// Latency: each rotation takes the previous result.
template <typename Lib, typename T>
void rotate_latency(benchmark::State& state) {
  const auto& d = bench::cached<Arrays<Lib, T>>(64);
  auto v = d.v[0];
  for (auto _ : state) {
    for (std::size_t i = 0; i < 64; ++i) v = Lib::rotate(d.a[i], v);
    benchmark::DoNotOptimize(v);
  }
  state.SetItemsProcessed(state.iterations() * 64);
}

// The batch API (hamilton/batch.hpp): the same jobs as whole-array calls.
template <typename T>
void batch_product(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<Arrays<bench::Hamilton, T>>(n);
  auto out = bench::output<hamilton::Quaternion<T>>(n);
  for (auto _ : state) {
    hamilton::batch::multiply(d.a.data(), d.b.data(), n, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetBytesProcessed(state.iterations() * state.range(0) * static_cast<int64_t>(3 * sizeof(out[0])));
}

template <typename T>
void batch_rotate(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<Arrays<bench::Hamilton, T>>(n);
  auto out = bench::output<Eigen::Matrix<T, 3, 1>>(n);
  for (auto _ : state) {
    hamilton::batch::rotate(d.a.data(), d.v.data(), n, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetBytesProcessed(state.iterations() * state.range(0) *
                          static_cast<int64_t>(sizeof(d.a[0]) + 2 * sizeof(out[0])));
}

template <typename T>
void batch_rotate_one_quaternion(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<Arrays<bench::Hamilton, T>>(n);
  auto out = bench::output<Eigen::Matrix<T, 3, 1>>(n);
  for (auto _ : state) {
    hamilton::batch::rotate(d.a[0], d.v.data(), n, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetBytesProcessed(state.iterations() * state.range(0) * static_cast<int64_t>(2 * sizeof(out[0])));
}

// Eigen's loop rotating many vectors by one quaternion, for the batch form above.
template <typename T>
void rotate_one_quaternion_eigen(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<Arrays<bench::EigenLib, T>>(n);
  auto out = bench::output<Eigen::Matrix<T, 3, 1>>(n);
  for (auto _ : state) {
    // Eigen's advice for many points: convert to a matrix once.
    const Eigen::Matrix<T, 3, 3> R = d.a[0].toRotationMatrix();
    for (std::size_t i = 0; i < n; ++i) out[i] = R * d.v[i];
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

template <typename T>
void batch_to_matrix(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<Arrays<bench::Hamilton, T>>(n);
  auto out = bench::output<Eigen::Matrix<T, 3, 3>>(n);
  for (auto _ : state) {
    hamilton::batch::to_rotation_matrix(d.a.data(), n, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

template <typename T>
void batch_from_matrix(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<Arrays<bench::Hamilton, T>>(n);
  auto out = bench::output<hamilton::Quaternion<T>>(n);
  for (auto _ : state) {
    hamilton::batch::from_rotation_matrix(d.m.data(), n, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// The machine's copy bandwidth in the same binary: bytes read plus bytes written.
template <typename T>
void copy_bandwidth(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto& d = bench::cached<Arrays<bench::Hamilton, T>>(n);
  auto out = bench::output<hamilton::Quaternion<T>>(n);
  for (auto _ : state) {
    std::copy(d.a.begin(), d.a.end(), out.begin());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetBytesProcessed(state.iterations() * state.range(0) * static_cast<int64_t>(2 * sizeof(out[0])));
}

}  // namespace

#define HAMILTON_BENCH_BATCH(T)                                                                               \
  BENCHMARK_TEMPLATE(batch_product, T)->Name("batch_product/" #T "/hamilton")->Apply(bench::sizes);           \
  BENCHMARK_TEMPLATE(batch_rotate, T)->Name("batch_rotate/" #T "/hamilton")->Apply(bench::sizes);             \
  BENCHMARK_TEMPLATE(batch_rotate_one_quaternion, T)                                                          \
      ->Name("rotate_one_quaternion/" #T "/hamilton")                                                         \
      ->Apply(bench::sizes);                                                                                  \
  BENCHMARK_TEMPLATE(rotate_one_quaternion_eigen, T)->Name("rotate_one_quaternion/" #T "/Eigen")->Apply(bench::sizes); \
  BENCHMARK_TEMPLATE(batch_to_matrix, T)->Name("batch_to_matrix/" #T "/hamilton")->Apply(bench::sizes);       \
  BENCHMARK_TEMPLATE(batch_from_matrix, T)->Name("batch_from_matrix/" #T "/hamilton")->Apply(bench::sizes_with_unlearnt);   \
  BENCHMARK_TEMPLATE(copy_bandwidth, T)->Name("copy/" #T "/memcpy")->Apply(bench::sizes)

#define HAMILTON_BENCH_SIZED(fn, Lib, T) \
  BENCHMARK_TEMPLATE(fn, Lib, T)->Name(#fn "/" #T "/" + std::string(Lib::name))->Apply(bench::sizes)
#define HAMILTON_BENCH_LATENCY(fn, Lib, T) \
  BENCHMARK_TEMPLATE(fn, Lib, T)->Name(#fn "/" #T "/" + std::string(Lib::name))

#define HAMILTON_BENCH_ALL(Lib, T)                 \
  HAMILTON_BENCH_SIZED(product, Lib, T);           \
  HAMILTON_BENCH_SIZED(product_offset, Lib, T);    \
  HAMILTON_BENCH_SIZED(rotate, Lib, T);            \
  HAMILTON_BENCH_SIZED(to_matrix, Lib, T);         \
  BENCHMARK_TEMPLATE(from_matrix, Lib, T)                                                                \
      ->Name("from_matrix/" #T "/" + std::string(Lib::name))                                            \
      ->Apply(bench::sizes_with_unlearnt);                                                              \
  HAMILTON_BENCH_SIZED(matrix_product, Lib, T);    \
  HAMILTON_BENCH_SIZED(matrix_rotate, Lib, T);     \
  HAMILTON_BENCH_LATENCY(product_latency, Lib, T); \
  HAMILTON_BENCH_LATENCY(rotate_latency, Lib, T)

HAMILTON_BENCH_ALL(bench::Hamilton, double);
HAMILTON_BENCH_ALL(bench::EigenLib, double);
HAMILTON_BENCH_ALL(bench::Hamilton, float);
HAMILTON_BENCH_ALL(bench::EigenLib, float);
#define HAMILTON_BENCH_PORTABLE(Lib, T)                                                                        \
  BENCHMARK_TEMPLATE(from_matrix_portable, Lib, T)                                                           \
      ->Name("from_matrix_portable/" #T "/" + std::string(Lib::name))                                        \
      ->Apply(bench::sizes_with_unlearnt)
HAMILTON_BENCH_PORTABLE(bench::Hamilton, double);
HAMILTON_BENCH_PORTABLE(bench::EigenLib, double);
HAMILTON_BENCH_PORTABLE(bench::Hamilton, float);
HAMILTON_BENCH_PORTABLE(bench::EigenLib, float);
HAMILTON_BENCH_BATCH(double);
HAMILTON_BENCH_BATCH(float);
#ifdef HAMILTON_BENCH_HAVE_GLM
HAMILTON_BENCH_ALL(bench::Glm, double);
HAMILTON_BENCH_ALL(bench::Glm, float);
#endif

BENCHMARK_MAIN();
