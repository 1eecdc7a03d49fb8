// Every template of hamilton instantiated for float, double, long double and
// boost::multiprecision::cpp_bin_float_50, with answers checked in each: genericity
// proven, not claimed (math through ADL, no double literal narrowing T).
#include <hamilton/hamilton.hpp>

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/eigen.hpp>
#include <catch2/catch.hpp>

#include <limits>
#include <vector>

using boost::multiprecision::cpp_bin_float_50;

// Explicit instantiation compiles every member of the class for each scalar.
template class hamilton::Quaternion<float>;
template class hamilton::Quaternion<double>;
template class hamilton::Quaternion<long double>;
template class hamilton::Quaternion<cpp_bin_float_50>;

namespace {

template <typename T>
T tolerance() {
  // A few dozen roundings at most in any check below.
  return T(64) * std::numeric_limits<T>::epsilon();
}

template <typename T>
void check_everything() {
  using Q = hamilton::Quaternion<T>;
  using V3 = Eigen::Matrix<T, 3, 1>;
  using M3 = Eigen::Matrix<T, 3, 3>;
  using std::abs;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T tol = tolerance<T>();

  // Algebra: exact on small integers, in every scalar.
  const Q a(T(1), T(2), T(3), T(4)), b(T(5), T(6), T(7), T(8));
  CHECK(a * b == Q(T(-60), T(12), T(30), T(24)));
  CHECK(a + b == Q(T(6), T(8), T(10), T(12)));
  CHECK(a - b == Q(T(-4), T(-4), T(-4), T(-4)));
  CHECK(T(2) * a == a + a);
  CHECK(a.conjugate() == Q(T(1), T(-2), T(-3), T(-4)));
  CHECK(hamilton::dot(a, b) == T(70));
  CHECK(a.squared_norm() == T(30));
  CHECK(abs(T(a.norm() - sqrt(T(30)))) <= tol);
  CHECK(hamilton::is_approx(a * a.inverse(), Q::identity(), tol));
  CHECK(hamilton::is_approx(a.checked_inverse(), a.inverse(), tol));
  CHECK(abs(T(a.normalized().norm() - T(1))) <= tol);
  CHECK(abs(T(a.checked_normalized().norm() - T(1))) <= tol);
  CHECK_THROWS(Q(T(0), T(0), T(0), T(0)).checked_inverse());
  CHECK(a.template cast<double>() == hamilton::Quaterniond(1, 2, 3, 4));

  // C-matrices.
  const Eigen::Matrix<T, 4, 1> ab = hamilton::left_matrix(a) * b.coeffs();
  CHECK(ab == (a * b).coeffs());
  const Eigen::Matrix<T, 4, 1> ab2 = hamilton::right_matrix(b) * a.coeffs();
  CHECK(ab2 == (a * b).coeffs());

  // Rotations: a third of a turn about (1, 1, 1) permutes the axes x → y → z → x.
  const T third = T(T(2) * hamilton::detail::pi<T>() / T(3));
  const Q q = hamilton::from_axis_angle(V3(T(1), T(1), T(1)), third);
  const V3 rx = hamilton::rotate(q, V3(T(1), T(0), T(0)));
  CHECK((rx - V3(T(0), T(1), T(0))).cwiseAbs().maxCoeff() <= tol);
  const M3 R = hamilton::to_rotation_matrix(q);
  M3 P;
  P << T(0), T(0), T(1), T(1), T(0), T(0), T(0), T(1), T(0);
  CHECK((R - P).cwiseAbs().maxCoeff() <= tol);
  CHECK(hamilton::is_same_rotation(hamilton::from_rotation_matrix(P), q, tol));
  CHECK(hamilton::is_same_rotation(hamilton::checked_from_rotation_matrix(P), q, tol));
  CHECK(hamilton::is_same_rotation(hamilton::nearest_rotation(P), q, T(1000) * tol));
  CHECK((hamilton::to_rotation_matrix_nonunit(T(3) * q) - P).cwiseAbs().maxCoeff() <= tol);
  const hamilton::AxisAngle<T> aa = hamilton::to_axis_angle(q);
  CHECK(abs(T(aa.angle - third)) <= tol);
  CHECK((aa.axis - V3(T(1), T(1), T(1)) / sqrt(T(3))).cwiseAbs().maxCoeff() <= tol);
  const V3 rv = hamilton::to_rotation_vector(q);
  CHECK(hamilton::is_same_rotation(hamilton::from_rotation_vector(rv), q, tol));
  CHECK(hamilton::angular_distance(q, Q::identity()) >= third - tol);
  CHECK(hamilton::orthonormality_error(R) <= tol);

  // SLERP: halfway through a third of a turn is a sixth of a turn.
  const Q half = hamilton::slerp(Q::identity(), q, T(1) / T(2));
  CHECK(hamilton::is_same_rotation(half, hamilton::from_axis_angle(V3(T(1), T(1), T(1)), T(third / T(2))), tol));
  CHECK(hamilton::slerp(Q::identity(), q, T(1)) == q);

  // Euler angles: a round trip in a Tait–Bryan and a proper sequence, and the seed's lock.
  for (const hamilton::EulerSequence seq : {hamilton::EulerSequence::ZYX, hamilton::EulerSequence::ZXZ}) {
    const Q e = hamilton::from_euler(seq, T(T(3) / T(10)), T(T(1) / T(5)), T(T(-7) / T(10)));
    const hamilton::EulerAngles<T> r = hamilton::to_euler(seq, e);
    CHECK(hamilton::is_same_rotation(hamilton::from_euler(seq, r[0], r[1], r[2]), e, T(8) * tol));
    CHECK_FALSE(r.gimbal_lock);
  }
  const T right = T(hamilton::detail::pi<T>() / T(2));
  const hamilton::EulerAngles<T> lock = hamilton::to_omega_phi_kappa(hamilton::from_omega_phi_kappa(right, right, right));
  CHECK(lock.gimbal_lock);
  CHECK(lock[2] == T(0));
  CHECK(abs(T(abs(lock[0]) - hamilton::detail::pi<T>())) <= T(8) * tol);  // ±π: one angle

  // Trajectory.
  const hamilton::AttitudeTrajectory<T> traj(std::vector<T>{T(0), T(1)}, std::vector<Q>{Q::identity(), q});
  CHECK(hamilton::is_same_rotation(traj.at(T(1) / T(2)), half, tol));
  CHECK(traj.sample(std::vector<T>{T(0), T(1)})[1] == traj.attitudes()[1]);

  // Tangent space: exp of the log, the factor 2, ⊕/⊖, a Jacobian times its inverse, and the
  // half power of a third of a turn (the sixth of a turn above).
  const Q g(T(1) / T(2), T(-1) / T(3), T(2), T(1) / T(5));
  const Q eg = hamilton::exp(hamilton::log(g));
  for (int i = 0; i < 4; ++i) CHECK(abs(T(eg[i] - g[i])) <= T(4) * tol);
  const V3 theta(T(3) / T(10), T(-1) / T(2), T(1));
  const Q lq = hamilton::log(hamilton::from_rotation_vector(theta));
  CHECK(abs(lq.w()) <= tol);
  CHECK(abs(T(lq.x() - theta.x() / T(2))) <= tol);
  CHECK((hamilton::minus_right(hamilton::plus_right(q, theta), q) - theta).cwiseAbs().maxCoeff() <= T(8) * tol);
  CHECK((hamilton::minus_left(hamilton::plus_left(q, theta), q) - theta).cwiseAbs().maxCoeff() <= T(8) * tol);
  CHECK((hamilton::right_jacobian(theta) * hamilton::right_jacobian_inverse(theta) - M3::Identity()).cwiseAbs().maxCoeff() <=
        T(8) * tol);
  CHECK((hamilton::left_jacobian(theta) - hamilton::right_jacobian(theta).transpose()).cwiseAbs().maxCoeff() <= tol);
  CHECK(hamilton::is_same_rotation(hamilton::pow(q, T(1) / T(2)), half, T(4) * tol));
}

}  // namespace

TEST_CASE("float", "[generic]") { check_everything<float>(); }
TEST_CASE("double", "[generic]") { check_everything<double>(); }
TEST_CASE("long double", "[generic]") { check_everything<long double>(); }
TEST_CASE("cpp_bin_float_50", "[generic]") {
  check_everything<cpp_bin_float_50>();
  // 50 digits really are carried: (1 + 1e-20 i)² = 1 − 1e-40 + 2e-20 i.
  using Q = hamilton::Quaternion<cpp_bin_float_50>;
  const cpp_bin_float_50 tiny("1e-20");
  const Q p = Q(1, tiny, 0, 0) * Q(1, tiny, 0, 0);
  CHECK(p.x() == 2 * tiny);
  CHECK(p.w() == 1 - tiny * tiny);
  CHECK(p.w() != 1);
}
