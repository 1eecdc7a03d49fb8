// Tests of hamilton/detail/fast_trig.hpp against long double: the kernels SLERP and the
// trajectory use for float and double.
#include <hamilton/detail/fast_trig.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

namespace {
constexpr long double eps = std::numeric_limits<double>::epsilon();
}

TEST_CASE("fast sin and cos: absolute error <= 1 eps up to |x| = 1e5, exact at 0", "[fast_trig]") {
  std::mt19937_64 g(81);
  std::uniform_real_distribution<double> u(-1, 1);
  long double worst = 0;
  for (int n = 0; n < 1000000; ++n) {
    const double scale = n % 3 == 0 ? 1.5707963267948966 : (n % 3 == 1 ? 10.0 : 1e5);
    const double x = n % 7 == 0 ? std::ldexp(u(g), -(n % 80)) : scale * u(g);
    double s, c;
    hamilton::detail::fast_sin_cos(x, s, c);
    worst = std::max({worst, std::abs(s - std::sin(static_cast<long double>(x))),
                      std::abs(c - std::cos(static_cast<long double>(x)))});
  }
  INFO("worst absolute error " << static_cast<double>(worst / eps) << " eps");
  CHECK(worst <= eps);
  double s, c;
  hamilton::detail::fast_sin_cos(0.0, s, c);
  CHECK(s == 0.0);
  CHECK(c == 1.0);
  hamilton::detail::fast_sin_cos(std::nan(""), s, c);
  CHECK(std::isnan(s));
  CHECK(std::isnan(c));
}

TEST_CASE("fast first-quadrant atan2: absolute error <= 1.1 eps", "[fast_trig]") {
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
  CHECK(worst <= 1.1 * eps);
  CHECK(hamilton::detail::fast_atan2_first_quadrant(0.0, 0.0) == 0.0);
  CHECK(hamilton::detail::fast_atan2_first_quadrant(0.0, 1.0) == 0.0);
  CHECK(hamilton::detail::fast_atan2_first_quadrant(1.0, 0.0) == Approx(1.5707963267948966).epsilon(1e-16));
  CHECK(hamilton::detail::atan2_first_quadrant(1.0f, 1.0f) == Approx(0.785398163f).epsilon(1e-7));
}
