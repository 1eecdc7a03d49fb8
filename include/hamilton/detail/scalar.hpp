// hamilton/detail/scalar.hpp — scalar helpers shared by the headers.
//
// Everything here works for float, double, long double and for non-builtin
// scalars (Boost.Multiprecision, autodiff types) whose math functions are
// found by argument-dependent lookup. No double literal reaches a generic T:
// constants are built from integers or from functions of T.
#pragma once

#include <cmath>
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

/// True when x is neither infinite nor NaN (ADL for non-builtin scalars).
template <typename T>
inline bool is_finite(const T& x) {
  using std::isfinite;
  return static_cast<bool>(isfinite(x));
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
