// The libraries under comparison, behind one small interface each, so that every
// benchmark runs the same loop over each library's own types on the same data. The
// wrappers are force-inlined (all three libraries alike), so that the loop the compiler
// sees is the one a user writes calling the library directly.
#pragma once

#include <hamilton/hamilton.hpp>

#include <Eigen/Geometry>

#ifdef HAMILTON_BENCH_HAVE_GLM
#define GLM_FORCE_INTRINSICS
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#endif

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <map>
#include <memory>
#include <new>
#include <random>
#include <vector>

namespace bench {

/// HAMILTON_SIMD_LIMIT=baseline|avx2|avx512 in the environment caps the run-time dispatch
/// (hamilton::set_simd_limit) for the whole run, before any benchmark: the figures of a CPU
/// without AVX-512 (or without AVX2) on this one. Unset: the CPU's best.
inline const bool simd_limit_applied = [] {
  const char* v = std::getenv("HAMILTON_SIMD_LIMIT");
  if (v == nullptr) return false;
  const std::string level(v);
  if (level == "baseline") {
    hamilton::set_simd_limit(hamilton::SimdLevel::baseline);
  } else if (level == "avx2") {
    hamilton::set_simd_limit(hamilton::SimdLevel::avx2);
  } else if (level == "avx512") {
    hamilton::set_simd_limit(hamilton::SimdLevel::avx512);
  } else {
    std::fprintf(stderr, "HAMILTON_SIMD_LIMIT=%s: expected baseline, avx2 or avx512\n", v);
    std::exit(2);
  }
  return true;
}();

/// Allocates on cache-line (64-byte) boundaries. Every array in the benchmarks, for every
/// library, is allocated so: with 512-bit vectors a loop over 16-byte-aligned data (what
/// glibc's malloc returns) splits every other load and store across two cache lines,
/// which moves results by up to 1.6x depending on where the allocator put the arrays.
/// The `product_offset` rows show that cost.
template <typename V>
struct CacheLineAllocator {
  using value_type = V;
  static constexpr std::size_t alignment = 64;
  CacheLineAllocator() = default;
  template <typename U>
  CacheLineAllocator(const CacheLineAllocator<U>&) {}
  V* allocate(std::size_t n) {
    return static_cast<V*>(::operator new(n * sizeof(V), std::align_val_t(alignment)));
  }
  void deallocate(V* p, std::size_t) { ::operator delete(p, std::align_val_t(alignment)); }
  template <typename U>
  bool operator==(const CacheLineAllocator<U>&) const {
    return true;
  }
  template <typename U>
  bool operator!=(const CacheLineAllocator<U>&) const {
    return false;
  }
};

template <typename V>
using Array = std::vector<V, CacheLineAllocator<V>>;

/// Haar-random unit quaternions (w, x, y, z), reproducible.
template <typename T>
Array<hamilton::Quaternion<T>> random_quaternions(std::size_t n, unsigned seed) {
  std::mt19937_64 g(seed);
  std::normal_distribution<double> d(0, 1);
  Array<hamilton::Quaternion<T>> out(n);
  for (auto& q : out) {
    hamilton::Quaternion<double> p(d(g), d(g), d(g), d(g));
    q = p.normalized().cast<T>();
  }
  return out;
}

template <typename T>
Array<Eigen::Matrix<T, 3, 1>> random_vectors(std::size_t n, unsigned seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> d(-1, 1);
  Array<Eigen::Matrix<T, 3, 1>> out(n);
  for (auto& v : out) v = Eigen::Vector3d(d(g), d(g), d(g)).cast<T>();
  return out;
}

struct Hamilton {
  static constexpr const char* name = "hamilton";
  template <typename T>
  using Quat = hamilton::Quaternion<T>;
  template <typename T>
  using Vec = Eigen::Matrix<T, 3, 1>;
  template <typename T>
  using Mat = Eigen::Matrix<T, 3, 3>;
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Quat<T> quat(const hamilton::Quaternion<T>& q) { return q; }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Vec<T> vec(const Eigen::Matrix<T, 3, 1>& v) { return v; }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Quat<T> mul(const Quat<T>& a, const Quat<T>& b) { return a * b; }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Vec<T> rotate(const Quat<T>& q, const Vec<T>& v) { return hamilton::rotate(q, v); }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Mat<T> to_matrix(const Quat<T>& q) { return hamilton::to_rotation_matrix(q); }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Quat<T> from_matrix(const Mat<T>& m) { return hamilton::from_rotation_matrix(m); }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Mat<T> mat_mul(const Mat<T>& a, const Mat<T>& b) { return a * b; }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Vec<T> mat_rotate(const Mat<T>& m, const Vec<T>& v) { return m * v; }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Quat<T> slerp(const Quat<T>& a, const Quat<T>& b, T t) { return hamilton::slerp(a, b, t); }
};

struct EigenLib {
  static constexpr const char* name = "Eigen";
  template <typename T>
  using Quat = Eigen::Quaternion<T>;
  template <typename T>
  using Vec = Eigen::Matrix<T, 3, 1>;
  template <typename T>
  using Mat = Eigen::Matrix<T, 3, 3>;
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Quat<T> quat(const hamilton::Quaternion<T>& q) { return Quat<T>(q.w(), q.x(), q.y(), q.z()); }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Vec<T> vec(const Eigen::Matrix<T, 3, 1>& v) { return v; }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Quat<T> mul(const Quat<T>& a, const Quat<T>& b) { return a * b; }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Vec<T> rotate(const Quat<T>& q, const Vec<T>& v) { return q * v; }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Mat<T> to_matrix(const Quat<T>& q) { return q.toRotationMatrix(); }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Quat<T> from_matrix(const Mat<T>& m) { return Quat<T>(m); }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Mat<T> mat_mul(const Mat<T>& a, const Mat<T>& b) { return a * b; }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Vec<T> mat_rotate(const Mat<T>& m, const Vec<T>& v) { return m * v; }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Quat<T> slerp(const Quat<T>& a, const Quat<T>& b, T t) { return a.slerp(t, b); }
};

#ifdef HAMILTON_BENCH_HAVE_GLM
struct Glm {
  static constexpr const char* name = "GLM";
  template <typename T>
  using Quat = glm::qua<T, glm::defaultp>;
  template <typename T>
  using Vec = glm::vec<3, T, glm::defaultp>;
  template <typename T>
  using Mat = glm::mat<3, 3, T, glm::defaultp>;
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Quat<T> quat(const hamilton::Quaternion<T>& q) { return Quat<T>(q.w(), q.x(), q.y(), q.z()); }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Vec<T> vec(const Eigen::Matrix<T, 3, 1>& v) { return Vec<T>(v(0), v(1), v(2)); }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Quat<T> mul(const Quat<T>& a, const Quat<T>& b) { return a * b; }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Vec<T> rotate(const Quat<T>& q, const Vec<T>& v) { return q * v; }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Mat<T> to_matrix(const Quat<T>& q) { return glm::mat3_cast(q); }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Quat<T> from_matrix(const Mat<T>& m) { return glm::quat_cast(m); }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Mat<T> mat_mul(const Mat<T>& a, const Mat<T>& b) { return a * b; }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Vec<T> mat_rotate(const Mat<T>& m, const Vec<T>& v) { return m * v; }
  template <typename T>
  HAMILTON_ALWAYS_INLINE static Quat<T> slerp(const Quat<T>& a, const Quat<T>& b, T t) { return glm::slerp(a, b, t); }
};
#endif

/// An output array of n elements with every page touched before timing starts (Eigen's
/// types are left uninitialised by their default constructors, hamilton's are not: without
/// this the first timed pass would pay page faults for one library and not the other).
template <typename V>
Array<V> output(std::size_t n) {
  Array<V> v(n);
  std::memset(static_cast<void*>(v.data()), 0, n * sizeof(V));
  return v;
}

/// The input data of one kind and size, built once and shared by every run of every
/// benchmark that asks for it: compare.py repeats each benchmark and interleaves the runs,
/// and rebuilding 10^6-element inputs for each run would dominate the wall time.
template <typename Data>
const Data& cached(std::size_t n) {
  static std::map<std::size_t, std::unique_ptr<Data>> store;
  auto& slot = store[n];
  if (!slot) slot = std::make_unique<Data>(n);
  return *slot;
}

/// Sizes: 1024 elements stay in L1/L2; 2^20 elements are memory-resident.
inline void sizes(benchmark::internal::Benchmark* b) { b->Arg(1024)->Arg(1 << 20); }

/// For conversions that may branch on the data: also 65536 elements, still in cache but more
/// than the branch predictor learns when the same inputs come round again (it learns the
/// 1024-element rows' branches, which flatters branching code there).
inline void sizes_with_unlearnt(benchmark::internal::Benchmark* b) { b->Arg(1024)->Arg(1 << 16)->Arg(1 << 20); }

}  // namespace bench
