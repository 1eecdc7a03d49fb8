// What the test build's flags allow: under -ffast-math (GCC and Clang define __FAST_MATH__)
// the compiler may reassociate sums, replace divisions by multiplications with the
// reciprocal and flush denormals to zero, so tests that hold to the bit under IEEE
// arithmetic hold to a stated tolerance there. docs/input_policy.md lists every difference.
#pragma once

#include <cmath>
#include <limits>

namespace hamilton_test {

#ifdef __FAST_MATH__
inline constexpr bool fast_math = true;
#else
inline constexpr bool fast_math = false;
#endif

/// How far (in eps) a dispatched loop (hamilton/dispatch.hpp) may be from the build's own
/// scalar function: GCC compiles the clones without contracting multiply-adds, so ≤ 1 eps;
/// Clang contracts within expressions wherever the clone's target has FMA while the baseline
/// scalar code cannot, which moves SLERP by up to 2.5 eps (measured; 3 allowed).
#if defined(__clang__) && !defined(__AVX2__)
inline constexpr int dispatch_eps = 3;
#else
inline constexpr int dispatch_eps = 1;
#endif

/// Whether this is one of the -march builds (test_*_native, test_*_avx2), whose kernels
/// depend on the CPU that built them (tests/CMakeLists.txt defines HAMILTON_TEST_MARCH_BUILD).
#ifdef HAMILTON_TEST_MARCH_BUILD
inline constexpr bool native_build = true;
#else
inline constexpr bool native_build = false;
#endif

/// NaN propagation through the unchecked functions (arithmetic, conversions, SLERP, Euler
/// angles): IEEE arithmetic guarantees it; -ffinite-math-only lets the compiler assume no
/// NaN and fold it away (x·0 → 0, NaN constants as poison). The checks that throw read the
/// bits and hold under every flag; these do not, and are skipped there (docs/input_policy.md).
inline constexpr bool nan_propagates = !fast_math;

/// Denormal inputs: -ffast-math's start-up code sets flush-to-zero and denormals-are-zero,
/// under which they read as 0.
inline bool denormals_work() { return !fast_math; }

/// Equal, or under -ffast-math within `ulps` units in the last place of b.
template <typename T>
bool equal_or_within_ulps(T a, T b, int ulps = 1) {
  if (!fast_math) return a == b;
  const T spacing = std::abs(b) * std::numeric_limits<T>::epsilon();
  return std::abs(a - b) <= static_cast<T>(ulps) * (spacing > T(0) ? spacing : std::numeric_limits<T>::min());
}

/// Coefficient-wise equal_or_within_ulps for quaternions (or anything with operator[] over 4).
template <typename Q>
bool equal_or_within_ulps4(const Q& a, const Q& b, int ulps = 1) {
  for (int i = 0; i < 4; ++i) {
    if (!equal_or_within_ulps(a[i], b[i], ulps)) return false;
  }
  return true;
}

}  // namespace hamilton_test

/// CHECK(condition) where NaN propagation is guaranteed (not under -ffast-math).
#define CHECK_NAN_PROPAGATES(condition)              \
  do {                                               \
    if (::hamilton_test::nan_propagates) {           \
      CHECK(condition);                              \
    }                                                \
  } while (false)
