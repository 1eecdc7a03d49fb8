// hamilton/dispatch.hpp — which vector instructions the batch functions, trajectory
// sampling and mean() run on.
//
// A binary built for baseline x86-64 (a distribution package, CMake's Release without
// -march) still runs hamilton's hot loops with AVX2 + FMA or AVX-512 on CPUs that have them:
// each such loop is compiled once more inside a function with GCC/Clang's target attribute,
// and the first call asks the CPU (__builtin_cpu_supports) which one to run; the answer is
// cached. Header-only: nothing is linked but the compiler's own runtime (libgcc's or
// compiler-rt's CPU model). With GCC the clones round as the baseline code does (no FMA
// contraction): results within 1 eps of the build's own loop; Clang contracts inside them,
// within 3 eps (tests/test_batch.cpp, "every dispatch path …"). One kernel contracts by
// design: georeference.hpp's fused loop on AVX-512 (detail/georeference_avx512.hpp), within
// 2 eps of the plain loop (1.2 measured, tests/test_georeference.cpp).
//
// Compiled-in paths: those above what the build's own target already has (-march=native on
// an AVX-512 CPU leaves nothing to dispatch to), on x86-64 with GCC or Clang.
//
// Turning it off: define HAMILTON_DISABLE_DISPATCH before including hamilton (or as a
// compile definition: -DHAMILTON_DISABLE_DISPATCH) to compile only the build's own target;
// or, at run time, cap the level with hamilton::set_simd_limit (SimdLevel::baseline: the
// build's own target only), for instance to get the same bits on every machine of a fleet.
#pragma once

#include <hamilton/detail/scalar.hpp>

#include <atomic>

#if !defined(HAMILTON_DISABLE_DISPATCH) && (defined(__x86_64__) || defined(__i386__)) && \
    (defined(__GNUC__) || defined(__clang__))
#define HAMILTON_DISPATCH 1
#else
#define HAMILTON_DISPATCH 0
#endif

// The clones that can add something to the build's own target.
#if HAMILTON_DISPATCH && !defined(__AVX512F__)
#define HAMILTON_DISPATCH_AVX512 1
#else
#define HAMILTON_DISPATCH_AVX512 0
#endif
#if HAMILTON_DISPATCH && !(defined(__AVX2__) && defined(__FMA__)) && !defined(__AVX512F__)
#define HAMILTON_DISPATCH_AVX2 1
#else
#define HAMILTON_DISPATCH_AVX2 0
#endif

// The target attributes of the clones. GCC also gets, as optimize attributes: -fno-trapping-math
// (it changes no result of hamilton's code, which never tests the floating-point exception
// flags; with it GCC if-converts the selects of the loops for AVX2, which has no masked
// arithmetic), -ffp-contract=off (so that the clones round as a baseline build does: their
// results equal the build's own loop's to within 1 eps), and -O3's vectoriser (so that a
// -O2 build, whose cost model vectorises almost nothing, dispatches as well). Clang does
// not model traps in its vectoriser and vectorises at -O2.
#if defined(__clang__)
#define HAMILTON_TARGET_AVX2 __attribute__((target("avx2,fma")))
#define HAMILTON_TARGET_AVX512 __attribute__((target("avx512f,avx512vl,avx512dq,avx512bw,avx2,fma")))
#else
#define HAMILTON_CLONE_OPTIMIZE \
  optimize("no-trapping-math", "fp-contract=off", "tree-vectorize", "vect-cost-model=dynamic", "peel-loops")
#define HAMILTON_TARGET_AVX2 __attribute__((target("avx2,fma"), HAMILTON_CLONE_OPTIMIZE))
#define HAMILTON_TARGET_AVX512 \
  __attribute__((target("avx512f,avx512vl,avx512dq,avx512bw,avx2,fma"), HAMILTON_CLONE_OPTIMIZE))
#endif

/// For lambdas run inside the clones: inlined, so that they are compiled for the clone's
/// target rather than the build's.
#if defined(__GNUC__) || defined(__clang__)
#define HAMILTON_LAMBDA_INLINE __attribute__((always_inline))
#else
#define HAMILTON_LAMBDA_INLINE
#endif

namespace hamilton {

/// The instruction sets of hamilton's dispatched loops, in increasing order: the build's own
/// target; AVX2 with FMA (Haswell, Zen and later); AVX-512 F, VL, DQ and BW (Skylake-SP,
/// Ice Lake, Zen 4 and later).
enum class SimdLevel { baseline = 0, avx2 = 1, avx512 = 2 };

namespace detail {

/// The best level this CPU runs, of those compiled in; asked once.
inline SimdLevel detected_simd_level() {
#if HAMILTON_DISPATCH
  static const SimdLevel level = [] {
    __builtin_cpu_init();
#if HAMILTON_DISPATCH_AVX512
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
        __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw")) {
      return SimdLevel::avx512;
    }
#endif
#if HAMILTON_DISPATCH_AVX2
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return SimdLevel::avx2;
#endif
    return SimdLevel::baseline;
  }();
  return level;
#else
  return SimdLevel::baseline;
#endif
}

/// The cap set by set_simd_limit (initially none).
inline std::atomic<int>& simd_limit() {
  static std::atomic<int> limit{static_cast<int>(SimdLevel::avx512)};
  return limit;
}

#if HAMILTON_DISPATCH_AVX512
template <typename Body>
HAMILTON_TARGET_AVX512 __attribute__((noinline)) void run_avx512(Body& body) {
  body();
}
#endif
#if HAMILTON_DISPATCH_AVX2
template <typename Body>
HAMILTON_TARGET_AVX2 __attribute__((noinline)) void run_avx2(Body& body) {
  body();
}
#endif

}  // namespace detail

inline SimdLevel simd_level();

namespace detail {

/// Runs body() compiled for the level simd_level() picks. body is a lambda marked
/// HAMILTON_LAMBDA_INLINE whose whole call tree is inlined (hamilton's hot-path functions
/// are always_inline), so that it is compiled inside each clone for the clone's target.
template <typename Body>
HAMILTON_ALWAYS_INLINE void dispatched(Body&& body) {
#if HAMILTON_DISPATCH_AVX512 || HAMILTON_DISPATCH_AVX2
  switch (simd_level()) {
#if HAMILTON_DISPATCH_AVX512
    case SimdLevel::avx512:
      run_avx512(body);
      return;
#endif
#if HAMILTON_DISPATCH_AVX2
    case SimdLevel::avx2:
      run_avx2(body);
      return;
#endif
    default:
      break;
  }
#endif
  body();
}

}  // namespace detail

/// The level hamilton's batch functions and trajectory sampling run at now: the best of the
/// compiled-in clones that the CPU supports, capped by set_simd_limit. baseline means the
/// loops compiled for the build's own target (which may itself be AVX-512, with -march=native).
inline SimdLevel simd_level() {
  const int limit = detail::simd_limit().load(std::memory_order_relaxed);
  const int detected = static_cast<int>(detail::detected_simd_level());
  return static_cast<SimdLevel>(detected < limit ? detected : limit);
}

/// Caps the level of the dispatched loops (thread-safe; takes effect at the next call). A cap
/// above what the CPU supports, or above what was compiled in, is no cap: simd_level()
/// never exceeds either.
inline void set_simd_limit(SimdLevel limit) {
  detail::simd_limit().store(static_cast<int>(limit), std::memory_order_relaxed);
}

}  // namespace hamilton
