// The tests' one vocabulary of tolerances, each a Catch2 matcher for CHECK_THAT/REQUIRE_THAT,
// with what it compares spelt in its name (Catch2's Approx is not used in tests/: its
// margin still accepts 1.2e-5 relative unless .epsilon(0) is set, which
// "structure: no Approx in tests/" checks):
//
//   within_abs(expected, margin)        |actual − expected| ≤ margin (absolute)
//   within_rel(expected, r)             |actual − expected| ≤ r·|expected| (relative)
//   within_eps_of(expected, n [, s])    |actual − expected| ≤ n·ε_T·s, s = 1 by default
//                                       (absolute in units of the type's epsilon, at scale s)
//   within_ulps(expected, n)            at most n representable values apart (same sign)
//
// A NaN on either side never matches.
#pragma once

#include <hamilton/core/scalar.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>

namespace hamilton_test {

/// |actual − expected| ≤ bound, with a description of what the bound is.
template <typename T>
class WithinBound : public Catch::MatcherBase<T> {
 public:
  WithinBound(T expected, long double bound, std::string what)
      : expected_(expected), bound_(bound), what_(std::move(what)) {}
  bool match(const T& actual) const override {
    // (NaN tested by its bits: -ffast-math may fold a comparison with NaN.)
    if (hamilton::detail::is_nan(actual) || hamilton::detail::is_nan(expected_)) return false;
    const long double d = std::fabs(static_cast<long double>(actual) - static_cast<long double>(expected_));
    return d <= bound_;
  }
  std::string describe() const override {
    std::ostringstream s;
    s.precision(std::numeric_limits<T>::max_digits10);
    s << "is within " << what_ << " of " << expected_ << " (|difference| ≤ " << static_cast<double>(bound_) << ")";
    return s.str();
  }

 private:
  T expected_;
  long double bound_;
  std::string what_;
};

template <typename T, typename = std::enable_if_t<std::is_floating_point<T>::value>>
WithinBound<T> within_abs(T expected, long double margin) {
  std::ostringstream s;
  s << margin << " (absolute)";
  return WithinBound<T>(expected, margin, s.str());
}

template <typename T, typename = std::enable_if_t<std::is_floating_point<T>::value>>
WithinBound<T> within_rel(T expected, long double relative) {
  std::ostringstream s;
  s << relative << " relative";
  return WithinBound<T>(expected, relative * std::fabs(static_cast<long double>(expected)), s.str());
}

template <typename T, typename = std::enable_if_t<std::is_floating_point<T>::value>>
WithinBound<T> within_eps_of(T expected, double n, T scale = T(1)) {
  std::ostringstream s;
  s << n << " eps";
  if (scale != T(1)) s << " at scale " << scale;
  return WithinBound<T>(expected, static_cast<long double>(n) * std::numeric_limits<T>::epsilon() * scale, s.str());
}

/// Ordered integer image of a float or double: adjacent representable values differ by 1.
template <typename T>
long long ordered_bits(T x) {
  using U = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
  using S = std::conditional_t<sizeof(T) == 4, std::int32_t, std::int64_t>;
  U u;
  std::memcpy(&u, &x, sizeof u);
  const S s = static_cast<S>(u);
  return s < 0 ? static_cast<long long>(std::numeric_limits<S>::min()) - static_cast<long long>(s)
               : static_cast<long long>(s);
}

template <typename T>
class WithinUlps : public Catch::MatcherBase<T> {
 public:
  WithinUlps(T expected, long long n) : expected_(expected), n_(n) {}
  bool match(const T& actual) const override {
    if (hamilton::detail::is_nan(actual) || hamilton::detail::is_nan(expected_)) return false;
    const long long d = ordered_bits(actual) - ordered_bits(expected_);
    return (d < 0 ? -d : d) <= n_;
  }
  std::string describe() const override {
    std::ostringstream s;
    s.precision(std::numeric_limits<T>::max_digits10);
    s << "is within " << n_ << " ulp of " << expected_;
    return s.str();
  }

 private:
  T expected_;
  long long n_;
};

template <typename T, typename = std::enable_if_t<std::is_floating_point<T>::value && (sizeof(T) == 4 || sizeof(T) == 8)>>
WithinUlps<T> within_ulps(T expected, long long n) {
  return WithinUlps<T>(expected, n);
}

}  // namespace hamilton_test
