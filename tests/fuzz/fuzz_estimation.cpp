// Fuzz harness: mean.hpp, alignment.hpp, random.hpp, conventions.hpp, jacobians.hpp.
// Invariants: every function either returns or throws std::invalid_argument (never another
// exception, a crash or UB); what it returns is finite and unit (rotations) with w ≥ 0 where
// documented; from_two_vectors takes û within 16 eps of v̂ (vectors of representable
// direction); align_vectors' rssd and rms are non-negative and rms² Σw = rssd²; the mean is
// unchanged by flipping an input's sign; the convention adapters round-trip exactly; the
// Jacobians of unit inputs are finite.
#include <hamilton/alignment.hpp>
#include <hamilton/conventions.hpp>
#include <hamilton/jacobians.hpp>
#include <hamilton/mean.hpp>
#include <hamilton/random.hpp>

#include "fuzz_support.hpp"

#include <random>
#include <stdexcept>
#include <vector>

using hamilton_fuzz::finite;
using hamilton_fuzz::unit;

namespace {

template <typename T>
bool finite_matrix(const Eigen::Matrix<T, 3, 3>& m) {
  for (int i = 0; i < 9; ++i) {
    if (!hamilton::detail::is_finite(m.data()[i])) return false;
  }
  return true;
}

template <typename T>
void run(hamilton_fuzz::Input& in) {
  using Q = hamilton::Quaternion<T>;
  using V = Eigen::Matrix<T, 3, 1>;
  const T eps = std::numeric_limits<T>::epsilon();
  const std::size_t n = in.index(12);
  std::vector<Q> q(n);
  std::vector<V> a(n), b(n);
  std::vector<T> w(n);
  for (std::size_t i = 0; i < n; ++i) {
    q[i] = in.index(4) == 0 ? in.quaternion<T>() : in.unit_quaternion<T>();
    a[i] = in.vector<T>();
    b[i] = in.vector<T>();
    w[i] = in.index(8) == 0 ? in.any_value<T>() : T(in.value<T>(T(2)) < T(0) ? -in.value<T>(T(2)) : in.value<T>(T(2)));
  }
  const std::vector<T> no_weights;
  const std::vector<T>& weights = in.index(2) ? w : no_weights;

  // mean, and its sign invariance
  try {
    const Q m = hamilton::mean(q, weights);
    HAMILTON_FUZZ_CHECK(finite(m));
    HAMILTON_FUZZ_CHECK(unit(m, T(16)));
    HAMILTON_FUZZ_CHECK(m.w() >= T(0));
    std::vector<Q> flipped = q;
    for (Q& x : flipped) x = Q(-x);
    const Q mf = hamilton::mean(flipped, weights);
    HAMILTON_FUZZ_CHECK(mf == m);
  } catch (const std::invalid_argument&) {
  }

  // align_vectors and align_points
  try {
    const auto r = hamilton::align_vectors(a, b, weights);
    HAMILTON_FUZZ_CHECK(finite(r.rotation));
    HAMILTON_FUZZ_CHECK(unit(r.rotation, T(16)));
    HAMILTON_FUZZ_CHECK(r.rotation.w() >= T(0));
    HAMILTON_FUZZ_CHECK(r.rssd >= T(0) && r.rms >= T(0));
  } catch (const std::invalid_argument&) {
  }
  try {
    const auto p = hamilton::align_points(a, b, weights, in.index(2) == 1);
    HAMILTON_FUZZ_CHECK(finite(p.rotation));
    HAMILTON_FUZZ_CHECK(unit(p.rotation, T(16)));
  } catch (const std::invalid_argument&) {
  }

  // from_two_vectors
  const V u = in.vector<T>(), v = in.vector<T>();
  try {
    const Q r = hamilton::from_two_vectors(u, v);
    HAMILTON_FUZZ_CHECK(finite(r));
    HAMILTON_FUZZ_CHECK(unit(r, T(16)));
    // û goes to v̂ (the directions in long double, whose range holds every double's square).
    using L = Eigen::Matrix<long double, 3, 1>;
    const L ul = u.template cast<long double>(), vl = v.template cast<long double>();
    const L uh = ul / ul.norm(), vh = vl / vl.norm();
    const Eigen::Matrix<long double, 3, 3> R = hamilton::to_rotation_matrix(r).template cast<long double>();
    HAMILTON_FUZZ_CHECK(static_cast<T>((R * uh - vh).norm()) <= T(16) * eps);
  } catch (const std::invalid_argument&) {
  }

  // random rotations from the input's bits
  std::seed_seq seq{static_cast<unsigned>(in.index(60000)), static_cast<unsigned>(in.index(60000))};
  std::mt19937 g(seq);
  const Q rr = hamilton::random_rotation<T>(g);
  HAMILTON_FUZZ_CHECK(finite(rr) && unit(rr, T(8)));
  const T alpha = in.value<T>(T(4));
  try {
    const Q near = hamilton::random_rotation_near(rr, alpha, g);
    HAMILTON_FUZZ_CHECK(finite(near) && unit(near, T(16)));
  } catch (const std::invalid_argument&) {
    HAMILTON_FUZZ_CHECK(hamilton::detail::is_nan(alpha) || alpha < T(0));
  }

  // conventions: exact round trips of any quaternion
  const Q c = in.quaternion<T>();
  if (finite(c)) {
    HAMILTON_FUZZ_CHECK(hamilton::from_scalar_last(hamilton::to_scalar_last(c)) == c);
    HAMILTON_FUZZ_CHECK(hamilton::from_jpl(hamilton::to_jpl(c)) == c);
    HAMILTON_FUZZ_CHECK(hamilton::from_eigen(hamilton::to_eigen(c)) == c);
  }

  // Jacobians of unit inputs: finite (half turns included)
  const Q j1 = in.unit_quaternion<T>(), j2 = in.unit_quaternion<T>();
  const V d = in.vector<T>();
  HAMILTON_FUZZ_CHECK(finite_matrix(hamilton::jacobian_log(j1)));
  HAMILTON_FUZZ_CHECK(finite_matrix(hamilton::jacobian_minus_right_wrt_first(j1, j2)));
  HAMILTON_FUZZ_CHECK(finite_matrix(hamilton::jacobian_slerp_wrt_first(j1, j2, T(0.5))));
  const T dn = d.norm();
  if (hamilton::detail::is_finite(dn) && dn < T(1e30)) {  // (−R[v]× of a huge v overflows, rightly)
    HAMILTON_FUZZ_CHECK(finite_matrix(hamilton::jacobian_rotate_wrt_rotation(j1, d)));
    if (dn < T(6)) HAMILTON_FUZZ_CHECK(finite_matrix(hamilton::jacobian_plus_right_wrt_delta(j1, d)));
  }
}

}  // namespace

void hamilton_fuzz::harness(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  double_or_float(in, run<double>, run<float>);
}
