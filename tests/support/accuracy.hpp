// Accuracy measurements shared by the tests (which assert bounds) and by
// benchmarks/accuracy_report.cpp (which prints hamilton beside Eigen on the same
// inputs). Each returns the worst error in units of T's epsilon.
#pragma once

#include "support/reference.hpp"

#include <hamilton/quaternion.hpp>

#include <algorithm>
#include <random>
#include <vector>

namespace hamilton_test {

template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Mat3 = Eigen::Matrix<T, 3, 3>;

/// Worst max |R − R_ref| over the cases, for q rounded from the case to T; R_ref is
/// Rodrigues' matrix of q/|q| in long double.
template <typename T, typename F>
double to_matrix_error(const std::vector<RotationCase>& cases, F&& to_matrix) {
  LD worst = 0;
  for (const RotationCase& c : cases) {
    const hamilton::Quaternion<T> q = to<T>(quaternion_of(c));
    const Mat3<T> R = to_matrix(q);
    worst = std::max(worst, max_abs_diff(R, reference_matrix(q)));
  }
  return in_eps<T>(worst);
}

struct FromMatrixError {
  double coefficients;  ///< worst ‖q − q_ref‖∞ over the better sign, in eps
  double norm;          ///< worst |‖q‖ − 1|, in eps
};

/// The rotation's matrix, rounded to T, converted back: error against the case's exact
/// quaternion (long double) for the better of ±q, and the norm error.
template <typename T, typename F>
FromMatrixError from_matrix_error(const std::vector<RotationCase>& cases, F&& from_matrix) {
  LD worst = 0, worst_norm = 0;
  for (const RotationCase& c : cases) {
    const Mat3<T> R = rodrigues(c).template cast<T>();
    const hamilton::Quaternion<T> q = from_matrix(R);
    worst = std::max(worst, quaternion_error(q, quaternion_of(c)));
    worst_norm = std::max(worst_norm, norm_error(q));
  }
  return {in_eps<T>(worst), in_eps<T>(worst_norm)};
}

/// Worst ‖v' − R_ref v‖∞ / ‖v‖₂ for v with entries uniform in [−1, 1].
template <typename T, typename F>
double rotate_error(const std::vector<RotationCase>& cases, F&& rotate) {
  std::mt19937_64 g(99);
  std::uniform_real_distribution<double> u(-1, 1);
  LD worst = 0;
  for (const RotationCase& c : cases) {
    const hamilton::Quaternion<T> q = to<T>(quaternion_of(c));
    const Vec3<T> v(static_cast<T>(u(g)), static_cast<T>(u(g)), static_cast<T>(u(g)));
    const Vec3<T> r = rotate(q, v);
    const Vec3L ref = reference_matrix(q) * v.template cast<LD>();
    worst = std::max(worst, max_abs_diff(r, ref) / v.template cast<LD>().norm());
  }
  return in_eps<T>(worst);
}

/// q → R → q: worst ‖q' − q/|q|‖∞ over the better sign, and the norm error.
template <typename T, typename To, typename From>
FromMatrixError quaternion_round_trip_error(const std::vector<RotationCase>& cases, To&& to_matrix,
                                            From&& from_matrix) {
  LD worst = 0, worst_norm = 0;
  for (const RotationCase& c : cases) {
    const hamilton::Quaternion<T> q = to<T>(quaternion_of(c));
    const hamilton::Quaternion<T> back = from_matrix(to_matrix(q));
    const QuatL exact = q.template cast<LD>() / q.template cast<LD>().norm();
    worst = std::max(worst, quaternion_error(back, exact));
    worst_norm = std::max(worst_norm, norm_error(back));
  }
  return {in_eps<T>(worst), in_eps<T>(worst_norm)};
}

/// R → q → R: worst max |R' − R_exact| for R the exact rotation rounded to T.
template <typename T, typename To, typename From>
double matrix_round_trip_error(const std::vector<RotationCase>& cases, To&& to_matrix, From&& from_matrix) {
  LD worst = 0;
  for (const RotationCase& c : cases) {
    const Mat3L exact = rodrigues(c);
    const Mat3<T> R = exact.template cast<T>();
    const Mat3<T> back = to_matrix(from_matrix(R));
    worst = std::max(worst, max_abs_diff(back, exact));
  }
  return in_eps<T>(worst);
}

}  // namespace hamilton_test
