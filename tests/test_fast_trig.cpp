// Tests of hamilton/core/fast_trig.hpp and core/fast_log.hpp against long double: the kernels
// SLERP, the trajectory and the batch transverse Mercator use for float and double.
#include <hamilton/core/fast_log.hpp>
#include <hamilton/core/fast_trig.hpp>

#include "support/build_flags.hpp"
#include "support/tolerance.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using hamilton_test::within_rel;

namespace {
constexpr long double eps = std::numeric_limits<double>::epsilon();
}

TEST_CASE("fast sin and cos: absolute error <= 1 eps up to |x| = 1e5, exact at 0", "[fast_trig]") {
  // Under -ffast-math the compiler may merge the three Cody–Waite steps into one product
  // with π/2 rounded to double: then the error grows as |x|·2^-52 (backward stable, as for
  // |x| > 2^20·π/2 in every build), and is within 1 eps for |x| ≤ π.
  std::mt19937_64 g(81);
  std::uniform_real_distribution<double> u(-1, 1);
  long double worst = 0, worst_excess = 0;
  for (int n = 0; n < 1000000; ++n) {
    const double scale = n % 3 == 0 ? 1.5707963267948966 : (n % 3 == 1 ? 10.0 : 1e5);
    const double x = n % 7 == 0 ? std::ldexp(u(g), -(n % 80)) : scale * u(g);
    double s, c;
    hamilton::detail::fast_sin_cos(x, s, c);
    const long double err = std::max(std::abs(s - std::sin(static_cast<long double>(x))),
                                     std::abs(c - std::cos(static_cast<long double>(x))));
    if (std::abs(x) <= 3.14) worst = std::max(worst, err);
    worst_excess = std::max(worst_excess, err - (hamilton_test::fast_math ? std::abs(x) * eps : 0));
  }
  INFO("worst absolute error " << static_cast<double>(worst / eps) << " eps for |x| <= 3.14, "
                               << static_cast<double>(worst_excess / eps) << " eps above the bound elsewhere");
  CHECK(worst <= eps);
  CHECK(worst_excess <= eps);
  double s, c;
  hamilton::detail::fast_sin_cos(0.0, s, c);
  CHECK(s == 0.0);
  CHECK(c == 1.0);
  // A NaN the compiler cannot see (under -ffinite-math-only a NaN constant is undefined
  // behaviour by the flag's own rules; NaN from data is what the check is for).
  volatile double opaque_nan = std::nan("");
  hamilton::detail::fast_sin_cos(opaque_nan, s, c);
  CHECK_NAN_PROPAGATES(hamilton::detail::is_nan(s));  // not guaranteed under -ffast-math
  CHECK_NAN_PROPAGATES(hamilton::detail::is_nan(c));
}

TEST_CASE("quarter- and half-turn sin and cos: as fast_sin_cos on [0, pi/2] and [0, pi], relative near pi", "[fast_trig]") {
  // The reduction-free kernels of Exp (θ/2 ≤ π/2) and of the SO(3) Jacobians (θ ≤ π):
  // quarter turn bit-identical to the general reduction on [0, π/2] (its documented
  // promise; not under -ffast-math, which may fold the Cody–Waite steps differently in the
  // two); half turn within 1 eps absolute, and near π (π − x down to 1e-17, where the
  // general reduction's absolute bound says nothing of the sine's relative error) within
  // 2 ulp relative: the reflection π − x loses nothing there. Under -ffast-math the steps
  // may fold into double(π) − x, which is off by π's rounding (0.55 eps): then only the
  // absolute bound holds, widened by that (measured 1.004 eps with Clang).
  std::mt19937_64 g(85);
  std::uniform_real_distribution<double> u(0, 1);
  constexpr double pi = 3.14159265358979323846;
  long double worst_abs = 0, worst_rel_near_pi = 0;
  int differ = 0;
  for (int n = 0; n < 1000000; ++n) {
    double x = n % 5 == 0 ? pi - std::ldexp(u(g), -(n % 56)) : pi * u(g);
    if (n == 1) x = pi;
    if (n == 2) x = pi / 2;
    if (n == 3) x = std::nextafter(pi / 2, 0.0);
    if (n == 4) x = 0;
    double s, c;
    hamilton::detail::sin_cos_half_turn(x, s, c);
    const long double sl = std::sin(static_cast<long double>(x)), cl = std::cos(static_cast<long double>(x));
    worst_abs = std::max(worst_abs, std::max(std::abs(s - sl), std::abs(c - cl)));
    if (x > 3.0) worst_rel_near_pi = std::max(worst_rel_near_pi, std::abs(s - sl) / (sl * eps));
    if (x <= pi / 2) {
      double sq, cq, sg, cg;
      hamilton::detail::sin_cos_quarter_turn(x, sq, cq);
      hamilton::detail::fast_sin_cos(x, sg, cg);
      differ += (sq != sg || cq != cg) ? 1 : 0;
    }
  }
  INFO("half turn: worst absolute " << static_cast<double>(worst_abs / eps) << " eps, sine near pi "
                                    << static_cast<double>(worst_rel_near_pi) << " eps relative; quarter turn differs from fast_sin_cos "
                                    << differ << " times");
  CHECK(worst_abs <= (hamilton_test::fast_math ? 1.5 : 1.0) * eps);
  if (!hamilton_test::fast_math) CHECK(worst_rel_near_pi <= 2);
  if (!hamilton_test::fast_math) CHECK(differ == 0);

  constexpr long double feps = std::numeric_limits<float>::epsilon();
  std::uniform_real_distribution<float> uf(0, 1);
  long double worst_f = 0, worst_f_rel = 0;
  for (int n = 0; n < 200000; ++n) {
    const float x = n % 5 == 0 ? 3.14159265f - std::ldexp(uf(g), -(n % 20)) : 3.14159265f * uf(g);
    float s, c;
    hamilton::detail::sin_cos_half_turn(x, s, c);
    const long double sl = std::sin(static_cast<long double>(x)), cl = std::cos(static_cast<long double>(x));
    worst_f = std::max(worst_f, std::max(std::abs(s - sl), std::abs(c - cl)));
    if (x > 3.0f) worst_f_rel = std::max(worst_f_rel, std::abs(s - sl) / (sl * feps));
  }
  INFO("float half turn: worst absolute " << static_cast<double>(worst_f / feps) << " eps, sine near pi "
                                          << static_cast<double>(worst_f_rel) << " eps relative");
  // (Under -ffast-math float(π) − x: π's rounding in float is 0.73 eps; GCC measured 1.82.)
  CHECK(worst_f <= (hamilton_test::fast_math ? 2.0 : 1.5) * feps);
  if (!hamilton_test::fast_math) CHECK(worst_f_rel <= 2);
}

TEST_CASE("fast first-quadrant atan2: absolute error <= 1.1 eps (1.25 under -ffast-math)", "[fast_trig]") {
  std::mt19937_64 g(82);
  std::uniform_real_distribution<double> u(0, 1);
  long double worst = 0;
  for (int n = 0; n < 1000000; ++n) {
    double y = u(g), x = u(g);
    if (n % 5 == 0) y *= 1e-12;
    if (n % 11 == 0) x *= 1e-9;
    const double a = hamilton::detail::fast_atan2_first_quadrant(y, x);
    worst = std::max(worst, std::abs(a - std::atan2(static_cast<long double>(y), static_cast<long double>(x))));
  }
  INFO("worst absolute error " << static_cast<double>(worst / eps) << " eps");
  // Under -ffast-math the compiler may add π/4's or π/2's low part (up to 0.28 eps) to its
  // high part first, where it rounds away: 1.12 eps measured there, hence 1.25.
  CHECK(worst <= (hamilton_test::fast_math ? 1.25 : 1.1) * eps);
  CHECK(hamilton::detail::fast_atan2_first_quadrant(0.0, 0.0) == 0.0);
  CHECK(hamilton::detail::fast_atan2_first_quadrant(0.0, 1.0) == 0.0);
  CHECK_THAT(hamilton::detail::fast_atan2_first_quadrant(1.0, 0.0), within_rel(1.5707963267948966, 1e-16));
  CHECK_THAT(hamilton::detail::atan2_first_quadrant(1.0f, 1.0f), within_rel(0.785398163f, 1e-7));
}

TEST_CASE("fast atan2 in every quadrant: absolute error <= 2.5 eps, the signs of zeros as atan2's", "[fast_trig]") {
  // π − a adds the first-quadrant kernel's error to π's rounding in two parts: 2.2 eps
  // measured (2.1 under -ffast-math), results up to π (whose ulp is 2 eps).
  std::mt19937_64 g(85);
  std::uniform_real_distribution<double> u(-1, 1);
  long double worst = 0;
  for (int n = 0; n < 1000000; ++n) {
    double y = u(g), x = u(g);
    if (n % 5 == 0) y *= 1e-10;
    if (n % 7 == 0) x *= 1e-10;
    if (n % 11 == 0) y = std::copysign(0.0, y);
    if (n % 13 == 0) x = std::copysign(0.0, x);
    const double a = hamilton::detail::fast_atan2(y, x);
    worst = std::max(worst, std::abs(a - std::atan2(static_cast<long double>(y), static_cast<long double>(x))));
  }
  INFO("worst absolute error " << static_cast<double>(worst / eps) << " eps");
  CHECK(worst <= 2.5 * eps);
  CHECK(hamilton::detail::fast_atan2(0.0, 0.0) == 0.0);
  if (!hamilton_test::fast_math) CHECK(std::signbit(hamilton::detail::fast_atan2(-0.0, 1.0)));  // (-fno-signed-zeros)
  CHECK_THAT(hamilton::detail::fast_atan2(0.0, -1.0), within_rel(3.141592653589793, 1e-16));
  CHECK_THAT(hamilton::detail::fast_atan2(-0.0, -1.0), within_rel(-3.141592653589793, 1e-16));
  CHECK_THAT(hamilton::detail::fast_atan2(-1.0, 0.0), within_rel(-1.5707963267948966, 1e-16));
  CHECK_THAT(hamilton::detail::fast_atan2(1.0, -1.0), within_rel(2.356194490192345, 1e-16));
}

TEST_CASE("fast log1p: within 1 ulp of log1p over every binade (2.5 ulp + 0.6 eps absolute under -ffast-math)",
          "[fast_trig]") {
  // Under -ffast-math the rounding of 1 + x, carried as a correction, may be folded away
  // (core/fast_log.hpp): then the error is that rounding, up to 0.5 eps absolutely; and the
  // final sum may be reassociated (Clang: 2.2 ulp beyond that, measured).
  std::mt19937_64 g(86);
  std::uniform_real_distribution<double> u(0.5, 1);
  long double worst_ulp = 0;
  for (int n = 0; n < 1000000; ++n) {
    double x;
    switch (n % 5) {
      case 0: x = std::ldexp(u(g), -(n % 61)); break;        // 2^-61 … 1
      case 1: x = std::ldexp(u(g), n % 64); break;           // 0.5 … 2^63
      case 2: x = -std::ldexp(u(g), -(n % 61) - 1); break;   // −0.5 … −2^-62
      case 3: x = 0.41421356237309503 + 1e-3 * (u(g) - 0.75); break;  // about the √2 boundary of m
      default: x = -0.999999 * u(g); break;                  // down to −0.999999
    }
    const double l = hamilton::detail::fast_log1p(x);
    const long double ref = std::log1p(static_cast<long double>(x));
    const double r = static_cast<double>(ref);
    const long double ulp = std::nextafter(std::abs(r), std::numeric_limits<double>::infinity()) - std::abs(r);
    const long double allowed_abs = hamilton_test::fast_math ? 0.6L * eps : 0.0L;
    worst_ulp = std::max(worst_ulp, (std::abs(l - ref) - allowed_abs) / ulp);
  }
  INFO("worst error " << static_cast<double>(worst_ulp) << " ulp beyond the absolute allowance");
  CHECK(worst_ulp <= (hamilton_test::fast_math ? 2.5 : 1.0));
  CHECK(hamilton::detail::fast_log1p(0.0) == 0.0);
  CHECK_THAT(hamilton::detail::fast_log1p(1.0), within_rel(0.6931471805599453, 1e-16));
  CHECK_THAT(hamilton::detail::fast_log1p(1e300), within_rel(690.7755278982137, hamilton_test::fast_math ? 4e-16 : 1e-16));
}

TEST_CASE("fast exp: within 1.5 ulp of exp on |x| <= 700 (0.98 measured), 2.5 ulp on |x| <= 3 under -ffast-math",
          "[fast_trig]") {
  // Under -ffast-math the compiler may join ln 2's two parts in the reduction, an error of
  // |k|·2^-53 ln 2 in r (up to ~240 ulp at |x| = 700, measured), and flush the ulps of the
  // smallest results to zero: there the bound is 2.5 ulp (2.1 measured, GCC and Clang) for
  // |x| ≤ 3, the transverse Mercator's range.
  std::mt19937_64 g(87);
  std::uniform_real_distribution<double> u(-1, 1);
  long double worst_ulp = 0;
  for (int n = 0; n < 1000000; ++n) {
    const double x = n % 3 == 0 ? (hamilton_test::fast_math ? 3 : 700) * u(g) : (n % 3 == 1 ? 3 * u(g) : std::ldexp(u(g), -(n % 60)));
    const double v = hamilton::detail::fast_exp(x);
    const long double ref = std::exp(static_cast<long double>(x));
    const double r = static_cast<double>(ref);
    const long double ulp = std::nextafter(r, std::numeric_limits<double>::infinity()) - r;
    worst_ulp = std::max(worst_ulp, std::abs(v - ref) / ulp);
  }
  INFO("worst error " << static_cast<double>(worst_ulp) << " ulp");
  CHECK(worst_ulp <= (hamilton_test::fast_math ? 2.5 : 1.5));
  CHECK(hamilton::detail::fast_exp(0.0) == 1.0);
  CHECK_THAT(hamilton::detail::fast_exp(1.0), within_rel(2.718281828459045, 2.3e-16));
  if (!hamilton_test::fast_math) CHECK_THAT(hamilton::detail::fast_exp(-700.0), within_rel(9.85967654375977e-305, 4e-16));
}

// sqrt_normal (core/scalar.hpp): √x without errno, for SLERP's |v|. Under -fmath-errno
// (this build's default) Newton's iteration; under -fno-math-errno std::sqrt itself. Against
// the correctly rounded std::sqrt on every binade of the normal range.
TEST_CASE("sqrt_normal: within 1 ulp of the correctly rounded root on 0 and normal numbers", "[fast_trig]") {
  std::mt19937_64 g(15);
  std::uniform_real_distribution<double> mantissa(1, 2);
  double worst = 0;
  for (int e = -1022; e <= 1023; ++e) {
    for (int k = 0; k < 64; ++k) {
      const double x = std::ldexp(k == 0 ? 1.0 : (k == 1 ? std::nextafter(2.0, 1.0) : mantissa(g)), e);
      const double r = hamilton::detail::sqrt_normal(x);
      const double exact = std::sqrt(x);
      const double ulp = std::nextafter(exact, 2 * exact + 1) - exact;
      worst = std::max(worst, std::abs(r - exact) / ulp);
    }
  }
  INFO("worst " << worst << " ulp");
  CHECK(worst <= 1);
  CHECK(hamilton::detail::sqrt_normal(0.0) == 0.0);
  CHECK(hamilton::detail::sqrt_normal(1.0) == 1.0);
  CHECK(hamilton::detail::sqrt_normal(4.0) == 2.0);
  CHECK_NAN_PROPAGATES(std::isnan(hamilton::detail::sqrt_normal(std::numeric_limits<double>::quiet_NaN())));
}

// The accurate kernel (to_rotation_vector's atan2), in ulps of the result, which is what a
// relative error bound on the rotation vector needs (the plain kernel's absolute bound above
// is up to 2.4 ulp for results just below a power of two, where u's binade is above theirs).
TEST_CASE("accurate first-quadrant atan2: <= 0.8 ulp of the result against long double", "[fast_trig]") {
  std::mt19937_64 g(84);
  std::uniform_real_distribution<double> u(0, 1);
  const auto ulps = [](double a, double y, double x) {
    const long double ref = std::atan2(static_cast<long double>(y), static_cast<long double>(x));
    if (ref == 0) return a == 0 ? 0.0 : 1e9;
    const long double ulp = std::ldexp(1.0L, std::ilogb(static_cast<double>(ref)) - 52);
    return static_cast<double>(std::abs(a - ref) / ulp);
  };
  double worst = 0, worst_plain = 0;
  for (int n = 0; n < 2000000; ++n) {
    double y = u(g), x = u(g);
    if (n % 3 == 1) y *= std::pow(10.0, -16 * u(g));
    if (n % 3 == 2) x *= std::pow(10.0, -16 * u(g));
    if (n % 7 == 0) y = x * (0.41421356237309503 + 1e-3 * (u(g) - 0.5));  // near the reduction's switch
    if (n % 13 == 0) y = x * (1 + 1e-6 * (u(g) - 0.5));                    // near π/4 (the swap)
    worst = std::max(worst, ulps(hamilton::detail::fast_atan2_first_quadrant_accurate(y, x), y, x));
    worst_plain = std::max(worst_plain, ulps(hamilton::detail::fast_atan2_first_quadrant(y, x), y, x));
  }
  INFO("accurate kernel " << worst << " ulp, plain kernel " << worst_plain << " ulp");
  // Under -ffast-math the recovered rounding errors may be folded away (reassociation): 2.93
  // ulp measured there, which is why atan2_first_quadrant_accurate takes libm's atan2 under
  // that flag. 0.78 measured otherwise: the final rounding and the polynomial's error.
  CHECK(worst <= (hamilton_test::fast_math ? 3.5 : 0.85));
  CHECK(worst_plain <= 3.0);
  CHECK(hamilton::detail::fast_atan2_first_quadrant_accurate(0.0, 0.0) == 0.0);
  CHECK(hamilton::detail::fast_atan2_first_quadrant_accurate(0.0, 1.0) == 0.0);
  CHECK(hamilton::detail::fast_atan2_first_quadrant_accurate(1.0, 0.0) == 1.5707963267948966);
  CHECK(hamilton::detail::fast_atan2_first_quadrant_accurate(1.0, 1.0) == 0.7853981633974483);
  CHECK(hamilton::detail::fast_atan2_first_quadrant_accurate(1e-300, 1.0) == 1e-300);
  CHECK(hamilton::detail::fast_atan2_first_quadrant_accurate(1.0, 1e-300) == 1.5707963267948966);
}

// The float kernels of SLERP's float path (fast_sin_cos_float, fast_atan2_first_quadrant_float,
// sqrt_normal(float)) against long double, absolute error in float eps (2^-23).
TEST_CASE("float kernels: sin and cos <= 1.5 eps to |x| = 1e4, atan2 <= 1.5 eps, sqrt <= 1 ulp", "[fast_trig]") {
  constexpr long double feps = std::numeric_limits<float>::epsilon();
  std::mt19937_64 g(83);
  std::uniform_real_distribution<float> u(-1, 1);
  long double worst_sc = 0, worst_excess = 0, worst_at = 0;
  for (int n = 0; n < 1000000; ++n) {
    const float scale = n % 3 == 0 ? 1.5707964f : (n % 3 == 1 ? 10.0f : 1e4f);
    const float x = n % 7 == 0 ? std::ldexp(u(g), -(n % 60)) : scale * u(g);
    float s, c;
    hamilton::detail::fast_sin_cos_float(x, s, c);
    const long double err = std::max(std::abs(s - std::sin(static_cast<long double>(x))),
                                     std::abs(c - std::cos(static_cast<long double>(x))));
    // Under -ffast-math the three Cody–Waite steps may merge into one product with π/2
    // rounded to float: backward stable, the error grows as |x|·2^-23 (as in the double test).
    if (std::abs(x) <= 3.14f || !hamilton_test::fast_math) worst_sc = std::max(worst_sc, err);
    worst_excess = std::max(worst_excess, err - (hamilton_test::fast_math ? std::abs(x) * feps : 0));
    float y = std::abs(u(g)), w = std::abs(u(g));
    if (n % 5 == 0) y *= 1e-6f;
    if (n % 11 == 0) w *= 1e-5f;
    const float a = hamilton::detail::fast_atan2_first_quadrant_float(y, w);
    worst_at = std::max(worst_at, std::abs(a - std::atan2(static_cast<long double>(y), static_cast<long double>(w))));
  }
  INFO("sin/cos worst " << static_cast<double>(worst_sc / feps) << " eps, atan2 " << static_cast<double>(worst_at / feps)
                        << " eps");
  CHECK(worst_sc <= 1.5 * feps);
  CHECK(worst_excess <= 1.5 * feps);
  CHECK(worst_at <= 1.5 * feps);
  float s, c;
  hamilton::detail::fast_sin_cos_float(0.0f, s, c);
  CHECK(s == 0.0f);
  CHECK(c == 1.0f);
  // Beyond 2^23·π/2 a float carries no angle (ulp ≥ 1 rad): sin 0 and cos 0; NaN and ±∞ give NaN.
  hamilton::detail::fast_sin_cos_float(1e8f, s, c);
  CHECK(s == 0.0f);
  CHECK(c == 1.0f);
  for (const float bad : {std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()}) {
    volatile float opaque = bad;
    hamilton::detail::fast_sin_cos_float(opaque, s, c);
    CHECK_NAN_PROPAGATES(std::isnan(s));
    CHECK_NAN_PROPAGATES(std::isnan(c));
  }
  CHECK(hamilton::detail::fast_atan2_first_quadrant_float(0.0f, 0.0f) == 0.0f);
  CHECK(hamilton::detail::fast_atan2_first_quadrant_float(0.0f, 1.0f) == 0.0f);

  std::uniform_real_distribution<float> mantissa(1, 2);
  double worst_sqrt = 0;
  for (int e = -126; e <= 127; ++e) {
    for (int k = 0; k < 256; ++k) {
      const float x = std::ldexp(k == 0 ? 1.0f : (k == 1 ? std::nextafter(2.0f, 1.0f) : mantissa(g)), e);
      const float r = hamilton::detail::sqrt_normal(x);
      const float exact = std::sqrt(x);
      const float ulp = std::nextafter(exact, 2 * exact + 1) - exact;
      worst_sqrt = std::max(worst_sqrt, static_cast<double>(std::abs(r - exact) / ulp));
    }
  }
  INFO("sqrt worst " << worst_sqrt << " ulp");
  CHECK(worst_sqrt <= 1);
  CHECK(hamilton::detail::sqrt_normal(0.0f) == 0.0f);
  CHECK(hamilton::detail::sqrt_normal(4.0f) == 2.0f);
}
