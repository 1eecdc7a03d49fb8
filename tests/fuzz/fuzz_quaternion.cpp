// Fuzz harness: quaternion.hpp, product_matrices.hpp, rotation.hpp. Invariants: the product
// matrices agree with the product; the checked functions throw std::invalid_argument exactly for
// zero, non-finite or uninvertible input and otherwise return what they promise; rotations
// preserve length and agree with the matrix; axis-angle and rotation vectors round-trip.
#include <hamilton/product_matrices.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/rotation_matrix.hpp>

#include "fuzz_support.hpp"

#include <algorithm>
#include <stdexcept>

using hamilton_fuzz::finite;
using hamilton_fuzz::unit;

namespace {

template <typename T>
T largest(const hamilton::Quaternion<T>& q) {
  T m = 0;
  for (int i = 0; i < 4; ++i) m = std::max(m, std::abs(q[i]));
  return m;
}

template <typename T>
void run(hamilton_fuzz::Input& in) {
  using Q = hamilton::Quaternion<T>;
  using V = Eigen::Matrix<T, 3, 1>;
  const T eps = std::numeric_limits<T>::epsilon();
  const Q a = in.quaternion<T>(), b = in.quaternion<T>();

  // C_a b = a b = C̄_b a, for moderate finite inputs (the products stay finite).
  if (finite(a) && finite(b) && largest(a) <= T(1e15) && largest(b) <= T(1e15)) {
    const Q p = a * b;
    // Relative to the products' size, plus what denormal results round by.
    const T scale = largest(a) * largest(b) + std::numeric_limits<T>::denorm_min() / eps;
    const Eigen::Matrix<T, 4, 1> left = hamilton::left_matrix(a) * b.coeffs();
    const Eigen::Matrix<T, 4, 1> right = hamilton::right_matrix(b) * a.coeffs();
    for (int i = 0; i < 4; ++i) {
      HAMILTON_FUZZ_CHECK(std::abs(left(i) - p[i]) <= T(8) * eps * scale);
      HAMILTON_FUZZ_CHECK(std::abs(right(i) - p[i]) <= T(8) * eps * scale);
    }
    HAMILTON_FUZZ_CHECK(a.conjugate().conjugate() == a);
  }

  // NaN in, NaN out (docs/input_policy.md): every coefficient of a product, and the sum, the
  // conjugate, the dot product, the norm; the scale-invariant readings (axis-angle, rotation
  // vector) NaN for NaN and for ±∞ (no direction).
  if (hamilton_fuzz::has_nan(a)) {
    if (finite(b)) {
      const Q p = a * b, r = b * a;
      for (int i = 0; i < 4; ++i) HAMILTON_FUZZ_CHECK(hamilton::detail::is_nan(p[i]) && hamilton::detail::is_nan(r[i]));
    }
    HAMILTON_FUZZ_CHECK(hamilton_fuzz::has_nan(Q(a + b)) && hamilton_fuzz::has_nan(a.conjugate()));
    HAMILTON_FUZZ_CHECK(hamilton::detail::is_nan(hamilton::dot(a, b)) && hamilton::detail::is_nan(a.norm()));
  } else if (!finite(a)) {
    HAMILTON_FUZZ_CHECK(a.norm() == std::numeric_limits<T>::infinity());
  }
  if (!finite(a)) {
    HAMILTON_FUZZ_CHECK(hamilton::detail::is_nan(hamilton::to_axis_angle(a).angle));
    const V r = hamilton::to_rotation_vector(a);
    // (A NaN: the tiny-angle path keeps a NaN in the component it came in, the others exact.)
    HAMILTON_FUZZ_CHECK(hamilton::detail::is_nan(r.x()) || hamilton::detail::is_nan(r.y()) || hamilton::detail::is_nan(r.z()));
  }

  // checked_normalized / checked_inverse: std::invalid_argument or a valid result, nothing else.
  const bool zero_or_bad = !finite(a) || largest(a) == T(0);
  try {
    const Q n = a.checked_normalized();
    HAMILTON_FUZZ_CHECK(!zero_or_bad);
    HAMILTON_FUZZ_CHECK(unit(n));
  } catch (const std::invalid_argument&) {
    HAMILTON_FUZZ_CHECK(zero_or_bad);
  }
  try {
    const Q inv = a.checked_inverse();
    HAMILTON_FUZZ_CHECK(!zero_or_bad);
    HAMILTON_FUZZ_CHECK(finite(inv));
    const T m = largest(a);
    if (m >= std::numeric_limits<T>::min() * T(1e4) && m <= T(1) / (std::numeric_limits<T>::min() * T(1e4))) {
      const Q one = a * inv;  // a a⁻¹ = 1 to rounding (scaled, so even where |a|² overflows)
      HAMILTON_FUZZ_CHECK(std::abs(one.w() - T(1)) <= T(8) * eps);
      HAMILTON_FUZZ_CHECK(std::abs(one.x()) + std::abs(one.y()) + std::abs(one.z()) <= T(16) * eps);
    }
  } catch (const std::invalid_argument&) {
    // Zero, non-finite, or 1/|a| beyond the largest finite value.
    HAMILTON_FUZZ_CHECK(zero_or_bad || largest(a) < T(1) / std::numeric_limits<T>::max() * T(4));
  }

  // Rotations by unit quaternions.
  const Q u = in.unit_quaternion<T>(), w = in.unit_quaternion<T>();
  const V v = in.vector<T>();
  // (Vectors whose components may be denormal, or whose results may be, keep few digits.)
  if (v.allFinite() && v.norm() <= T(1e30) && v.stableNorm() >= std::numeric_limits<T>::min() / eps) {
    const V r = hamilton::rotate(u, v);
    const T len = v.stableNorm();  // (norm() loses digits where the squares underflow)
    HAMILTON_FUZZ_CHECK(std::abs(r.stableNorm() - len) <= T(8) * eps * len);
    HAMILTON_FUZZ_CHECK((hamilton::to_rotation_matrix(u) * v - r).cwiseAbs().maxCoeff() <= T(8) * eps * len);
    // Composition: rotate(u w, v) = rotate(u, rotate(w, v)).
    const Q uw = (u * w).checked_normalized();
    HAMILTON_FUZZ_CHECK((hamilton::rotate(uw, v) - hamilton::rotate(u, hamilton::rotate(w, v))).cwiseAbs().maxCoeff() <=
                        T(32) * eps * len);
  }
  const T d = hamilton::angular_distance(u, w);
  HAMILTON_FUZZ_CHECK(d >= T(0) && d <= hamilton::detail::pi<T>() * (T(1) + eps));
  HAMILTON_FUZZ_CHECK(hamilton::angular_distance(u, Q(-u)) <= T(8) * eps);

  // Axis-angle and rotation vector round trips.
  const hamilton::AxisAngle<T> aa = hamilton::to_axis_angle(u);
  HAMILTON_FUZZ_CHECK(aa.angle >= T(0) && aa.angle <= hamilton::detail::pi<T>() * (T(1) + eps));
  HAMILTON_FUZZ_CHECK(std::abs(aa.axis.norm() - T(1)) <= T(4) * eps);
  HAMILTON_FUZZ_CHECK(hamilton::angular_distance(hamilton::from_axis_angle(aa), u) <= T(16) * eps);
  const V rv = hamilton::to_rotation_vector(u);
  HAMILTON_FUZZ_CHECK(hamilton::angular_distance(hamilton::from_rotation_vector(rv), u) <= T(16) * eps);
}

}  // namespace

void hamilton_fuzz::harness(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  double_or_float(in, run<double>, run<float>);
}
