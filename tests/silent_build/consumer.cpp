// A user's translation unit: everything of <hamilton/hamilton.hpp> instantiated for float and
// double, the per-element functions and the batch and trajectory ones (whose dispatched
// clones are compiled here too). tests/silent_build/check_silent.cmake compiles it at the
// user's flag sets and fails on any line the compiler prints.
#include <hamilton/hamilton.hpp>

#include <cstddef>
#include <vector>

namespace {

template <typename T>
T use_everything(std::size_t n) {
  using Q = hamilton::Quaternion<T>;
  using V = Eigen::Matrix<T, 3, 1>;
  using M = Eigen::Matrix<T, 3, 3>;
  const Q a = hamilton::from_axis_angle(V(T(1), T(2), T(3)), T(0.5));
  const Q b = hamilton::from_rotation_vector(V(T(0.1), T(-0.2), T(0.3)));
  const Q c = (a * b + a - b * T(2)) / T(3);
  const Q s = hamilton::slerp(a, b, T(0.25));
  const M r = hamilton::to_rotation_matrix(s);
  const Q f = hamilton::from_rotation_matrix(r);
  const hamilton::EulerAngles<T> e = hamilton::to_euler(hamilton::EulerSequence::ZYX, f);
  const Q g = hamilton::from_euler(hamilton::EulerSequence::ZYX, e.angles[0], e.angles[1], e.angles[2]) *
              hamilton::from_omega_phi_kappa(T(0.1), T(0.2), T(0.3));
  const V v = hamilton::rotate(g, V(T(1), T(0), T(0)));
  const Eigen::Matrix<T, 4, 4> L = hamilton::left_matrix(c) * hamilton::right_matrix(c);

  std::vector<Q> qa(n, a), qb(n, b), qo(n);
  std::vector<T> t(n, T(0.5));
  std::vector<V> vi(n, v), vo(n);
  std::vector<M> mo(n);
  hamilton::batch::multiply(qa.data(), qb.data(), n, qo.data());
  hamilton::batch::rotate(a, vi.data(), n, vo.data());
  hamilton::batch::rotate(qa.data(), vi.data(), n, vo.data());
  hamilton::batch::to_rotation_matrix(qa.data(), n, mo.data());
  hamilton::batch::from_rotation_matrix(mo.data(), n, qo.data());
  hamilton::batch::slerp(qa.data(), qb.data(), t.data(), n, qo.data());
  hamilton::batch::slerp(a, b, t.data(), n, qo.data());

  const hamilton::AttitudeTrajectory<T> trajectory(std::vector<T>{T(0), T(1), T(2)}, std::vector<Q>{a, b, a});
  trajectory.sample(t.data(), n, qo.data());
  const std::vector<double> td(n, 0.5);
  const hamilton::AttitudeSpline<T> spline(std::vector<double>{0, 1, 2, 3}, std::vector<Q>{a, b, a, b});
  spline.sample(td.data(), n, qo.data());
  return qo[0].w() + vo[0].x() + mo[0](0, 0) + L(0, 0) + trajectory.at(T(1.5)).x() +
         spline.angular_acceleration_world(0.7).x() +
         hamilton::angular_distance(a, b);
}

}  // namespace

double consumer_result(std::size_t n) { return use_everything<double>(n) + double(use_everything<float>(n)); }
