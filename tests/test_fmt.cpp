// <hamilton/fmt.hpp>: {fmt} output of quaternions and Euler angles, against literal strings
// and against operator<< (which the default format matches).
#include <hamilton/euler.hpp>
#include <hamilton/fmt.hpp>
#include <hamilton/rotation.hpp>

#include <catch2/catch.hpp>

#include <sstream>
#include <string>

TEST_CASE("fmt: quaternions as (w, x, y, z), the spec applied to each coefficient", "[fmt]") {
  const hamilton::Quaterniond q(1, 0.5, -0.25, 0);
  CHECK(fmt::format("{}", q) == "(1; 0.5, -0.25, 0)");
  std::ostringstream os;
  os << q;
  CHECK(fmt::format("{}", q) == os.str());
  CHECK(fmt::format("{:.3f}", q) == "(1.000; 0.500, -0.250, 0.000)");
  CHECK(fmt::format("{:>6.1f}", q) == "(   1.0;    0.5,   -0.2,    0.0)");
  CHECK(fmt::format("{:+.1e}", hamilton::Quaternionf(1, 0, 0, -2)) == "(+1.0e+00; +0.0e+00, +0.0e+00, -2.0e+00)");
  CHECK(fmt::format("q = {:.2f} and again {:.0f}", q, q) == "q = (1.00; 0.50, -0.25, 0.00) and again (1; 0, -0, 0)");
  // A spec that double refuses is refused here too (at run time for a runtime string).
  CHECK_THROWS_AS(fmt::format(fmt::runtime("{:d}"), q), fmt::format_error);
}

TEST_CASE("fmt: Euler angles in sequence order, and the gimbal lock marked", "[fmt]") {
  const auto e = hamilton::to_euler(hamilton::EulerSequence::ZYX, hamilton::from_euler(hamilton::EulerSequence::ZYX, 0.25, -0.5, 1.0));
  CHECK(fmt::format("{:.6f}", e) == "(0.250000, -0.500000, 1.000000)");
  const auto locked = hamilton::to_euler(hamilton::EulerSequence::ZYX,
                                         hamilton::from_euler(hamilton::EulerSequence::ZYX, 0.25, 1.5707963267948966, 0.5));
  REQUIRE(locked.gimbal_lock);
  CHECK(fmt::format("{:.4f}", locked) == "(-0.2500, 1.5708, 0.0000) gimbal lock");
}
