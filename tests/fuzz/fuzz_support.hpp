// Shared by the fuzz harnesses: reading typed values from the fuzzer's bytes, and checking
// invariants. A failed check prints what failed and aborts, which libFuzzer (and the corpus
// replay that ctest runs) reports as a finding with the input that caused it.
#pragma once

#include <hamilton/quaternion.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace hamilton_fuzz {

/// How far (in eps) a batch or sampled result may be from the scalar function's: 2 (the loops
/// may contract multiply-adds differently); 4 under Clang in a baseline build, whose
/// dispatched AVX2 / AVX-512 clones contract within expressions where the scalar code cannot
/// (tests/support/build_flags.hpp, dispatch_eps).
#if defined(__clang__) && !defined(__AVX2__)
inline constexpr int batch_eps = 4;
#else
inline constexpr int batch_eps = 2;
#endif

/// Reads values from the front of the input; past its end every value is zero.
class Input {
 public:
  Input(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  bool empty() const { return pos_ >= size_; }

  template <typename U>
  U raw() {
    U v{};
    unsigned char bytes[sizeof(U)] = {};
    for (std::size_t i = 0; i < sizeof(U) && pos_ < size_; ++i) bytes[i] = data_[pos_++];
    std::memcpy(&v, bytes, sizeof(U));
    return v;
  }

  /// Any double or float bit pattern: NaN, ±∞, denormals, huge and tiny values included.
  template <typename T>
  T any_value() {
    if constexpr (std::is_same_v<T, float>) {
      return raw<float>();
    } else {
      return raw<double>();
    }
  }

  /// A value mostly in [−scale, scale]: a 32-bit fraction times scale, so that the fuzzer
  /// explores ordinary inputs as well as bit patterns; every 16th value is taken raw.
  template <typename T>
  T value(T scale = T(1)) {
    const std::uint8_t mode = raw<std::uint8_t>();
    if (mode % 16 == 15) return any_value<T>();
    const auto u = raw<std::uint32_t>();
    const double f = static_cast<double>(u) / 4294967295.0 * 2.0 - 1.0;  // [−1, 1]
    const int special = mode % 16;
    if (special == 14) return T(0);
    if (special == 13) return T(f > 0 ? 1 : -1);
    if (special == 12) return static_cast<T>(std::ldexp(f, -static_cast<int>(u % 60)));  // tiny
    return static_cast<T>(f * static_cast<double>(scale));
  }

  template <typename T>
  hamilton::Quaternion<T> quaternion() {
    const T w = value<T>(), x = value<T>(), y = value<T>(), z = value<T>();
    return hamilton::Quaternion<T>(w, x, y, z);
  }

  /// A unit quaternion: a finite non-zero one normalised, else the identity.
  template <typename T>
  hamilton::Quaternion<T> unit_quaternion() {
    const hamilton::Quaternion<T> q = quaternion<T>();
    try {
      return q.checked_normalized();
    } catch (const std::invalid_argument&) {
      return hamilton::Quaternion<T>::identity();
    }
  }

  template <typename T>
  Eigen::Matrix<T, 3, 1> vector() {
    const T x = value<T>(T(10)), y = value<T>(T(10)), z = value<T>(T(10));
    return Eigen::Matrix<T, 3, 1>(x, y, z);
  }

  /// An integer in [0, n).
  std::size_t index(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(raw<std::uint16_t>()) % n; }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

[[noreturn]] inline void fail(const char* what, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: invariant violated: %s\n", file, line, what);
  std::abort();
}

template <typename T>
bool finite(const hamilton::Quaternion<T>& q) {
  for (int i = 0; i < 4; ++i) {
    if (!hamilton::detail::is_finite(q[i])) return false;
  }
  return true;
}

/// Whether a coefficient is NaN: the documented outcome of NaN (and often ±∞) input.
template <typename T>
bool has_nan(const hamilton::Quaternion<T>& q) {
  for (int i = 0; i < 4; ++i) {
    if (hamilton::detail::is_nan(q[i])) return true;
  }
  return false;
}

template <typename T>
bool unit(const hamilton::Quaternion<T>& q, T tolerance_eps = T(8)) {
  return std::abs(q.squared_norm() - T(1)) <= tolerance_eps * std::numeric_limits<T>::epsilon();
}

/// The harness of one fuzz target, defined in its fuzz_<name>.cpp: reads its case from the
/// fuzzer's bytes and checks its invariants. fuzz_main.cpp, the one libFuzzer entry point,
/// calls it.
void harness(const std::uint8_t* data, std::size_t size);

/// The common harness shape: one byte picks double or float, then that instantiation runs.
inline void double_or_float(Input& in, void (*for_double)(Input&), void (*for_float)(Input&)) {
  if (in.raw<std::uint8_t>() % 2 == 0) {
    for_double(in);
  } else {
    for_float(in);
  }
}

}  // namespace hamilton_fuzz

/// Checks an invariant; aborts with the condition's text when it fails.
#define HAMILTON_FUZZ_CHECK(condition) \
  ((condition) ? static_cast<void>(0) : ::hamilton_fuzz::fail(#condition, __FILE__, __LINE__))
