// The tolerance vocabulary of the tests (tests/support/tolerance.hpp) means what it says:
// each matcher accepts at its bound and rejects just beyond it, absolute where it says
// absolute, and never matches NaN.
#include "support/tolerance.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace hamilton_test;

namespace {
constexpr double eps = std::numeric_limits<double>::epsilon();
volatile double v_nan = std::numeric_limits<double>::quiet_NaN();
}  // namespace

TEST_CASE("tolerance: within_abs is absolute, with no relative slack", "[tolerance]") {
  CHECK(within_abs(1.0, 1e-15).match(1.0 + 4 * eps));  // 8.9e-16
  CHECK_FALSE(within_abs(1.0, 1e-15).match(1.0 + 1e-9));  // what Catch2's margin of 1e-15 accepts
  CHECK_FALSE(within_abs(1e6, 1e-3).match(1e6 + 2e-3));
  CHECK(within_abs(-2.0f, 0.5L).match(-1.5f));
  CHECK_FALSE(within_abs(-2.0f, 0.5L).match(-1.49f));
  CHECK_FALSE(within_abs(1.0, 1.0).match(static_cast<double>(v_nan)));
}

TEST_CASE("tolerance: within_rel scales with the expected value", "[tolerance]") {
  CHECK(within_rel(1e10, 1e-12).match(1e10 + 0.009));
  CHECK_FALSE(within_rel(1e10, 1e-12).match(1e10 + 0.011));
  CHECK_FALSE(within_rel(0.0, 1e-3).match(1e-300));  // relative to 0: only 0
  CHECK(within_rel(0.0, 1e-3).match(0.0));
}

TEST_CASE("tolerance: within_eps_of counts the type's epsilon at the given scale", "[tolerance]") {
  CHECK(within_eps_of(1.0, 2).match(1.0 + 2 * eps));
  CHECK_FALSE(within_eps_of(1.0, 2).match(1.0 + 3 * eps));
  CHECK(within_eps_of(1.0f, 1).match(1.0f + std::numeric_limits<float>::epsilon()));
  CHECK_FALSE(within_eps_of(1.0f, 1).match(1.0f + 2 * std::numeric_limits<float>::epsilon()));
  CHECK(within_eps_of(1e6, 2, 1e6).match(1e6 + 3e-10));         // 2 eps at 10^6: 4.4e-10
  CHECK_FALSE(within_eps_of(1e6, 2, 1e6).match(1e6 + 5e-10));
  CHECK_FALSE(within_eps_of(1e6, 2).match(1e6 + 3e-10));  // scale 1: absolute 2 eps
}

TEST_CASE("tolerance: within_ulps counts representable values, across zero", "[tolerance]") {
  CHECK(within_ulps(1.0, 1).match(std::nextafter(1.0, 2.0)));
  CHECK_FALSE(within_ulps(1.0, 1).match(std::nextafter(std::nextafter(1.0, 2.0), 2.0)));
  CHECK(within_ulps(0.0, 2).match(-std::numeric_limits<double>::denorm_min()));
  CHECK(within_ulps(-0.0, 0).match(0.0));
  CHECK_FALSE(within_ulps(1.0f, 3).match(-1.0f));
  CHECK(within_ulps(1.0f, 3).match(1.0f + 3 * std::numeric_limits<float>::epsilon()));
  CHECK_FALSE(within_ulps(1.0, 1000).match(static_cast<double>(v_nan)));
}
