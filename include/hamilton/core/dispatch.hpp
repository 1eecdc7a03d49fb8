// hamilton/core/dispatch.hpp — the run-time choice of instruction set: the CPU asked once,
// the cap set_simd_limit sets, and dispatched(body), which runs a loop compiled for the level
// chosen. The public face is hamilton/dispatch.hpp (the account of what is dispatched);
// the macros are core/config.hpp's.
#pragma once

#include <hamilton/core/config.hpp>
#include <hamilton/core/scalar.hpp>

#include <atomic>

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

namespace detail {

/// Whether the hand-written AVX-512 kernels (HAMILTON_AVX512_KERNELS, core/config.hpp) run
/// now: always in an AVX-512 build, where the dispatch picks AVX-512 otherwise.
inline bool avx512_kernels_active() {
#if defined(__AVX512F__)
  return true;
#else
  return simd_level() == SimdLevel::avx512;
#endif
}

/// Whether the hand-written AVX2 kernels (HAMILTON_AVX2_KERNELS, core/config.hpp) are the ones
/// to run now: where the AVX-512 kernels are not active, always in an AVX2 build, where the
/// dispatch picks AVX2 or above otherwise.
inline bool avx2_kernels_active() {
#if defined(__AVX2__) && defined(__FMA__)
  return true;
#else
  return simd_level() >= SimdLevel::avx2;
#endif
}

}  // namespace detail

}  // namespace hamilton
