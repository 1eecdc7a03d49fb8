// Documented preconditions checked by assert: each case violates one, and ctest (through
// expect_assert.cmake) requires the program to stop with that assert's message. Built with
// asserts on whatever the build type.
#include <hamilton/hamilton.hpp>

#include <cstdio>
#include <cstring>
#include <limits>

int main(int argc, char** argv) {
  using hamilton::Quaterniond;
  if (argc != 2) return 2;
  const char* c = argv[1];
  volatile double sink = 0;
  const Quaterniond two(2, 0, 0, 0), one = Quaterniond::identity(), zero(0, 0, 0, 0);
  if (std::strcmp(c, "angular_distance") == 0) {
    sink = hamilton::angular_distance(two, one);  // was 1.939 rad, silently
  } else if (std::strcmp(c, "is_same_rotation") == 0) {
    sink = hamilton::is_same_rotation(one, two, 1e-9) ? 1 : 0;
  } else if (std::strcmp(c, "rotate") == 0) {
    sink = hamilton::rotate(two, Eigen::Vector3d(1, 0, 0))(0);
  } else if (std::strcmp(c, "to_rotation_matrix") == 0) {
    sink = hamilton::to_rotation_matrix(two)(0, 0);
  } else if (std::strcmp(c, "normalized") == 0) {
    sink = zero.normalized().w();
  } else if (std::strcmp(c, "inverse") == 0) {
    sink = zero.inverse().w();
  } else if (std::strcmp(c, "from_axis_angle") == 0) {
    sink = hamilton::from_axis_angle(Eigen::Vector3d::Zero(), 1.0).w();
  } else if (std::strcmp(c, "normalized_nan") == 0) {
    volatile double opaque_nan = std::numeric_limits<double>::quiet_NaN();
    const double nan = opaque_nan;
    sink = Quaterniond(nan, 0, 0, 0).normalized().w();  // NaN compares false with 0
  } else if (std::strcmp(c, "pow") == 0) {
    sink = hamilton::pow(two, 0.5).w();
  } else if (std::strcmp(c, "to_rotation_matrix_nonunit") == 0) {
    sink = hamilton::to_rotation_matrix_nonunit(zero)(0, 0);
  } else {
    return 2;
  }
  std::printf("no assert fired (%g)\n", static_cast<double>(sink));
  return 0;
}
