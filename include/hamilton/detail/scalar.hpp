// hamilton/detail/scalar.hpp — scalar helpers shared by the headers.
//
// Everything here works for float, double, long double and for non-builtin
// scalars (Boost.Multiprecision, autodiff types) whose math functions are
// found by argument-dependent lookup. No double literal reaches a generic T:
// constants are built from integers or from functions of T.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

/// Forces inlining of the small hot-path functions, so that loops over them vectorise
/// (GCC otherwise stops inlining slerp's ~100 operations into a caller's loop).
#if defined(__GNUC__) || defined(__clang__)
#define HAMILTON_ALWAYS_INLINE inline __attribute__((always_inline))
#elif defined(_MSC_VER)
#define HAMILTON_ALWAYS_INLINE __forceinline
#else
#define HAMILTON_ALWAYS_INLINE inline
#endif

/// Marks the arrays of hamilton's batch loops as not overlapping.
#if defined(__GNUC__) || defined(__clang__)
#define HAMILTON_RESTRICT __restrict__
#elif defined(_MSC_VER)
#define HAMILTON_RESTRICT __restrict
#else
#define HAMILTON_RESTRICT
#endif

namespace hamilton {
namespace detail {

/// Makes a template parameter non-deduced, so that Eigen expressions convert.
template <typename T>
struct type_identity {
  using type = T;
};
template <typename T>
using type_identity_t = typename type_identity<T>::type;

/// Machine epsilon of T (2^-52 for double).
template <typename T>
inline T epsilon() {
  return std::numeric_limits<T>::epsilon();
}

/// π in the precision of T.
template <typename T>
inline T pi() {
  if constexpr (std::is_floating_point_v<T>) {
    return static_cast<T>(3.141592653589793238462643383279502884197L);
  } else {
    using std::atan;
    return T(4) * T(atan(T(1)));
  }
}

/// The exponent field of an IEEE float or double, read from its bits: all ones for ±∞ and
/// NaN. Reading the bits keeps the checks working under -ffast-math (-ffinite-math-only),
/// where the compiler may assume that no value is NaN or infinite and folds isfinite(x),
/// isnan(x) and x != x to constants.
template <typename T>
inline bool ieee_exponent_all_ones(const T& x) {
  if constexpr (std::is_same_v<T, double>) {
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return (b & 0x7FF0000000000000ull) == 0x7FF0000000000000ull;
  } else {
    std::uint32_t b;
    std::memcpy(&b, &x, sizeof b);
    return (b & 0x7F800000u) == 0x7F800000u;
  }
}

/// True for float, double and x87 (64-bit mantissa) long double: the types whose NaN and
/// infinities hamilton recognises from their bits.
template <typename T>
inline constexpr bool has_inspectable_bits =
    std::is_same_v<T, float> || std::is_same_v<T, double> ||
    (std::is_same_v<T, long double> && std::numeric_limits<long double>::digits == 64 &&
     std::numeric_limits<long double>::max_exponent == 16384);

/// The 15-bit exponent of an x87 long double (bytes 8 and 9 of its storage, little endian).
inline unsigned x87_exponent(const long double& x) {
  unsigned char bytes[sizeof(long double)];
  std::memcpy(bytes, &x, sizeof x);
  return (static_cast<unsigned>(bytes[9] & 0x7F) << 8) | bytes[8];
}

/// True when x is neither infinite nor NaN. For float, double and x87 long double from the
/// bits, so that it holds under -ffast-math too; ADL isfinite for other scalars.
template <typename T>
inline bool is_finite(const T& x) {
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
    return !ieee_exponent_all_ones(x);
  } else if constexpr (has_inspectable_bits<T>) {
    return x87_exponent(x) != 0x7FFF;
  } else {
    using std::isfinite;
    return static_cast<bool>(isfinite(x));
  }
}

/// True when x is NaN; from the bits for float, double and x87 long double (see is_finite).
template <typename T>
inline bool is_nan(const T& x) {
  if constexpr (std::is_same_v<T, double>) {
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return (b & 0x7FFFFFFFFFFFFFFFull) > 0x7FF0000000000000ull;
  } else if constexpr (std::is_same_v<T, float>) {
    std::uint32_t b;
    std::memcpy(&b, &x, sizeof b);
    return (b & 0x7FFFFFFFu) > 0x7F800000u;
  } else if constexpr (has_inspectable_bits<T>) {
    // x87: exponent all ones and a mantissa other than the infinity's 0x8000000000000000.
    unsigned char bytes[sizeof(long double)];
    std::memcpy(bytes, &x, sizeof x);
    std::uint64_t mantissa;
    std::memcpy(&mantissa, bytes, sizeof mantissa);
    return x87_exponent(x) == 0x7FFF && mantissa != 0x8000000000000000ull;
  } else {
    using std::isnan;
    return static_cast<bool>(isnan(x));
  }
}

/// |x| through ADL.
template <typename T>
inline T abs_value(const T& x) {
  using std::abs;
  return T(abs(x));
}

/// √x through ADL.
template <typename T>
HAMILTON_ALWAYS_INLINE T square_root(const T& x) {
  using std::sqrt;
  return T(sqrt(x));
}

/// atan2(y, x) through ADL.
template <typename T>
inline T arc_tangent2(const T& y, const T& x) {
  using std::atan2;
  return T(atan2(y, x));
}

/// sin x and cos x through ADL.
template <typename T>
inline void sine_cosine(const T& x, T& s, T& c) {
  using std::cos;
  using std::sin;
  s = T(sin(x));
  c = T(cos(x));
}

/// Is |q|² within the tolerance that hamilton's unit-quaternion preconditions accept?
/// The asserts accept |‖q‖² − 1| ≤ √eps: far looser than rounding, tight enough
/// to catch a quaternion that was never normalised.
template <typename T>
inline bool is_unit_squared_norm(const T& n2) {
  const T tol = square_root(epsilon<T>());
  return abs_value(T(n2 - T(1))) <= tol;
}

}  // namespace detail
}  // namespace hamilton
