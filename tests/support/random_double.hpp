// Random test inputs in double, shared by the tests of issues 12–13: a unit vector and a unit
// quaternion from normally distributed components (uniform on the sphere; the long-double
// references' equivalents are in reference.hpp).
#pragma once

#include <hamilton/quaternion.hpp>

#include <Eigen/Core>

#include <random>

namespace hamilton_test {

inline Eigen::Vector3d random_unit(std::mt19937_64& g) {
  std::normal_distribution<double> n;
  Eigen::Vector3d v(n(g), n(g), n(g));
  return v / v.norm();
}

inline hamilton::Quaterniond random_rotation(std::mt19937_64& g) {
  std::normal_distribution<double> n;
  return hamilton::Quaterniond(n(g), n(g), n(g), n(g)).normalized();
}

}  // namespace hamilton_test
