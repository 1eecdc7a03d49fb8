// hamilton/core/scalar.hpp — scalar helpers shared by the headers.
//
// Everything here works for float, double, long double and for non-builtin
// scalars (Boost.Multiprecision, autodiff types) whose math functions are
// found by argument-dependent lookup. No double literal reaches a generic T:
// constants are built from integers or from functions of T.
#pragma once

#include <hamilton/core/config.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

namespace hamilton {

/// T itself, as a non-deduced context (C++20's std::type_identity): a parameter of type
/// type_identity_t<T> takes its T from the other arguments, so that Eigen expressions and
/// literals of another type convert (slerp(q1, q2, 0.5) for float quaternions).
template <typename T>
struct type_identity {
  using type = T;  ///< T
};
/// typename type_identity<T>::type.
template <typename T>
using type_identity_t = typename type_identity<T>::type;

namespace detail {

using hamilton::type_identity_t;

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

/// True when x is neither infinite nor NaN. For float and double a floating-point compare
/// (which vectorises on every x86-64, SSE2 included) where the build honours NaN, the bits
/// under -ffinite-math-only; x87 long double from its bits; ADL isfinite for other scalars.
template <typename T>
HAMILTON_ALWAYS_INLINE bool is_finite(const T& x) {
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
#if HAMILTON_FINITE_MATH_ONLY
    return !ieee_exponent_all_ones(x);
#else
    return (x < T(0) ? -x : x) <= std::numeric_limits<T>::max();  // false for NaN
#endif
  } else if constexpr (has_inspectable_bits<T>) {
    return x87_exponent(x) != 0x7FFF;
  } else {
    using std::isfinite;
    return static_cast<bool>(isfinite(x));
  }
}

/// True when x is NaN: x != x for float and double where the build honours NaN, the bits
/// under -ffinite-math-only and for x87 long double (see is_finite).
template <typename T>
HAMILTON_ALWAYS_INLINE bool is_nan(const T& x) {
  if constexpr (std::is_same_v<T, double>) {
#if HAMILTON_FINITE_MATH_ONLY
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return (b & 0x7FFFFFFFFFFFFFFFull) > 0x7FF0000000000000ull;
#else
    return x != x;
#endif
  } else if constexpr (std::is_same_v<T, float>) {
#if HAMILTON_FINITE_MATH_ONLY
    std::uint32_t b;
    std::memcpy(&b, &x, sizeof b);
    return (b & 0x7FFFFFFFu) > 0x7F800000u;
#else
    return x != x;
#endif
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

/// √x for x = 0 or a normal double x ≥ 0, without touching errno, so that loops containing it
/// vectorise whatever the math flags: std::sqrt where it cannot set errno, otherwise
/// Newton's iteration on 1/√x from a seed read off the exponent bits (relative error
/// ≤ 3.5 %; three iterations take it to 4·10^-11), then one Newton step on √x itself, which
/// squares that error (below 10^-20).
/// Within 1 ulp of the correctly rounded root (tests/test_fast_trig.cpp); NaN gives NaN.
/// Precondition: x is 0, NaN or a normal number ≥ 0 (not denormal: the seed would be off
/// by more than the iterations correct; not +∞).
HAMILTON_ALWAYS_INLINE double sqrt_normal(double x) {
#if HAMILTON_SQRT_SETS_ERRNO
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  const std::uint64_t seed_bits = 0x5FE6EB50C7B537A9ull - (b >> 1);
  double r;
  std::memcpy(&r, &seed_bits, sizeof r);
  const double hx = 0.5 * x;
  r = r * (1.5 - hx * r * r);
  r = r * (1.5 - hx * r * r);
  r = r * (1.5 - hx * r * r);
  const double s = x * r;  // x = 0: r is finite (≈ 2^511) and s = 0
  return s + (0.5 * r) * (x - s * s);
#else
  using std::sqrt;
  return sqrt(x);
#endif
}

/// sqrt_normal for float: the same method in float, two iterations from the float seed
/// (3.5 % → 5·10^-6), then the step on √x (→ 10^-11); within 1 ulp of std::sqrt
/// (tests/test_fast_trig.cpp); std::sqrt where it cannot set errno. SLERP's float code takes
/// this root on every path (a 1-ulp difference in |v| would move its result by 2 eps). Same
/// precondition.
HAMILTON_ALWAYS_INLINE float sqrt_normal(float x) {
#if !HAMILTON_SQRT_SETS_ERRNO
  using std::sqrt;
  return sqrt(x);
#else
  std::uint32_t b;
  std::memcpy(&b, &x, sizeof b);
  const std::uint32_t seed_bits = 0x5F375A86u - (b >> 1);
  float r;
  std::memcpy(&r, &seed_bits, sizeof r);
  const float hx = 0.5f * x;
  r = r * (1.5f - hx * r * r);
  r = r * (1.5f - hx * r * r);
  const float s = x * r;  // x = 0: r is finite (≈ 2^63) and s = 0
  return s + (0.5f * r) * (x - s * s);
#endif
}

/// The rounding error of p = fl(a·b), a·b − p, exactly (barring underflow): by an FMA where
/// the target has one, otherwise Dekker's product (Veltkamp's splitting by 2^27 + 1; no FMA
/// instruction exists there to contract it). Under -ffast-math reassociation may fold it to
/// 0. Precondition: p = fl(a·b), |a|, |b| ≤ 2^995 (the splitting must not overflow).
HAMILTON_ALWAYS_INLINE double product_error(double a, double b, double p) {
#if defined(__FMA__)
  return std::fma(a, b, -p);
#else
  constexpr double splitter = 134217729.0;
  const double ac = splitter * a, bc = splitter * b;
  const double ah = ac - (ac - a), bh = bc - (bc - b);
  const double al = a - ah, bl = b - bh;
  return (((ah * bh - p) + ah * bl) + al * bh) + al * bl;
#endif
}

/// The rounding error of s = fl(a + b), a + b − s, exactly (Knuth's TwoSum: any order of
/// magnitudes). Under -ffast-math reassociation may fold it to 0. Precondition: s = fl(a + b).
HAMILTON_ALWAYS_INLINE double sum_error(double a, double b, double s) {
  const double bb = s - a;
  return (a - (s - bb)) + (b - bb);
}

/// x rounded to the narrower floating type T, values beyond T's range to ±∞ explicitly
/// (converting them is undefined behaviour, which UBSan reports); NaN stays NaN.
template <typename T, typename W>
inline T narrow_to(const W& x) {
  const W big = W(std::numeric_limits<T>::max());
  return x > big ? std::numeric_limits<T>::infinity() : x < -big ? -std::numeric_limits<T>::infinity() : T(x);
}

/// Scaling by the power of two of m (m = f·2^e, f ∈ [½, 1), as frexp): down(x) = x·2^-e and
/// up(x) = x·2^e, exact, by ldexp for IEEE scalars. Not x / m: -ffast-math compiles that as
/// x·(1/m), and for m beyond 2^(max_exponent − 2) (4.5e307 in double) 1/m is denormal and
/// flushed to zero. Other scalars divide and multiply by m. Precondition: m finite, > 0.
template <typename T>
class PowerOfTwoScale {
 public:
  explicit PowerOfTwoScale(const T& m) : m_(m) {
    if constexpr (std::is_floating_point_v<T>) (void)std::frexp(m, &e_);
  }
  T down(const T& x) const {
    if constexpr (std::is_floating_point_v<T>) {
      return std::ldexp(x, -e_);
    } else {
      return T(x / m_);
    }
  }
  T up(const T& x) const {
    if constexpr (std::is_floating_point_v<T>) {
      return std::ldexp(x, e_);
    } else {
      return T(x * m_);
    }
  }

 private:
  T m_;
  int e_ = 0;
};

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
