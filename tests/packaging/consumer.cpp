// A consumer that knows hamilton only through its package: builds and checks one rotation.
#include <hamilton/hamilton.hpp>

#include <cmath>
#include <iostream>

int main() {
  const hamilton::Quaterniond q = hamilton::from_axis_angle(Eigen::Vector3d::UnitZ(), std::acos(-1.0) / 2);
  const Eigen::Vector3d y = hamilton::rotate(q, Eigen::Vector3d::UnitX());
  const bool ok = (y - Eigen::Vector3d::UnitY()).norm() < 1e-15;
  std::cout << "consumer: " << (ok ? "ok" : "WRONG") << " (hamilton " << hamilton::version_string << ")\n";
  return ok ? 0 : 1;
}
