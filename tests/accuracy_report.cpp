// Prints the worst errors of hamilton and of Eigen's Geometry module on the same
// inputs as the tests (10^5 random + ~10^5 adversarial rotations), as docs/accuracy.md's
// Markdown table. Errors in units of the type's epsilon.
#include <hamilton/hamilton.hpp>

#include "support/accuracy.hpp"
#include "support/euler_reference.hpp"
#include "support/slerp_reference.hpp"

#include <Eigen/Geometry>

#include <cstdio>

using namespace hamilton_test;

namespace {

template <typename T>
Eigen::Quaternion<T> eig(const hamilton::Quaternion<T>& q) {
  return Eigen::Quaternion<T>(q.w(), q.x(), q.y(), q.z());
}
template <typename T>
hamilton::Quaternion<T> ham(const Eigen::Quaternion<T>& q) {
  return hamilton::Quaternion<T>(q.w(), q.x(), q.y(), q.z());
}

template <typename T>
void rows(const char* type, const std::vector<RotationCase>& cases) {
  using Q = hamilton::Quaternion<T>;
  using M = Mat3<T>;
  using V = Vec3<T>;
  auto h_to = [](const Q& q) { return hamilton::to_rotation_matrix(q); };
  auto e_to = [](const Q& q) { return M(eig(q).toRotationMatrix()); };
  auto h_from = [](const M& R) { return hamilton::from_rotation_matrix(R); };
  auto e_from = [](const M& R) { return ham(Eigen::Quaternion<T>(R)); };
  auto h_rot = [](const Q& q, const V& v) { return hamilton::rotate(q, v); };
  auto e_rot = [](const Q& q, const V& v) { return V(eig(q) * v); };

  std::printf("| q → R, max abs entry error (%s) | %.2f | %.2f | 3 |\n", type, to_matrix_error<T>(cases, h_to),
              to_matrix_error<T>(cases, e_to));
  const FromMatrixError hf = from_matrix_error<T>(cases, h_from), ef = from_matrix_error<T>(cases, e_from);
  std::printf("| R → q, ‖q − q_ref‖∞ (%s) | %.2f | %.2f | 2 |\n", type, hf.coefficients, ef.coefficients);
  std::printf("| R → q, abs(‖q‖ − 1) (%s) | %.2f | %.2f | 2 |\n", type, hf.norm, ef.norm);
  std::printf("| rotate, ‖v' − v'_ref‖∞ / ‖v‖ (%s) | %.2f | %.2f | 4 |\n", type, rotate_error<T>(cases, h_rot),
              rotate_error<T>(cases, e_rot));
  const FromMatrixError hq = quaternion_round_trip_error<T>(cases, h_to, h_from);
  const FromMatrixError eq = quaternion_round_trip_error<T>(cases, e_to, e_from);
  std::printf("| q → R → q (%s) | %.2f | %.2f | 2 |\n", type, hq.coefficients, eq.coefficients);
  std::printf("| R → q → R (%s) | %.2f | %.2f | 3 |\n", type, matrix_round_trip_error<T>(cases, h_to, h_from),
              matrix_round_trip_error<T>(cases, e_to, e_from));
}

// Euler angles: worst |R(angles) − R| over rotations near and at gimbal lock (where no lock
// is reported, and where one is: there the split rule drops the vanishing pair, so the row
// is the excess over lock_distance), and over random rotations, all twelve sequences;
// Eigen's R.eulerAngles on the same rotations.
void euler_rows() {
  double h_near = 0, e_near = 0, h_locked = 0, e_locked = 0, h_rand = 0, e_rand = 0;
  std::mt19937_64 g(5);
  for (const hamilton::EulerSequence s : all_sequences()) {
    const auto l = letters(s);
    auto measure = [&](const hamilton::Quaterniond& q, double& h, double& e, double* h_lock, double* e_lock) {
      const Mat3L ref = reference_matrix(q);
      const hamilton::EulerAngles<double> r = hamilton::to_euler(s, q);
      const double err = in_eps<double>(max_abs_diff(product_of_elementary(s, r[0], r[1], r[2]), ref));
      const Eigen::Vector3d a = hamilton::to_rotation_matrix(q).eulerAngles(l[0], l[1], l[2]);
      const double eigen_err = in_eps<double>(max_abs_diff(product_of_elementary(s, a(0), a(1), a(2)), ref));
      if (r.gimbal_lock && h_lock != nullptr) {
        *h_lock = std::max(*h_lock, err - in_eps<double>(r.lock_distance));
        *e_lock = std::max(*e_lock, eigen_err);
      } else {
        h = std::max(h, err);
        e = std::max(e, eigen_err);
      }
    };
    for (const hamilton::Quaterniond& q : near_lock_rotations(s, 400, 63)) measure(q, h_near, e_near, &h_locked, &e_locked);
    for (int n = 0; n < 20000; ++n) measure(to<double>(haar_quaternion(g)), h_rand, e_rand, nullptr, nullptr);
  }
  std::printf("| Euler angles → R, abs(R(angles) − R), near lock, no lock reported, 12 sequences (double) | %.2f | %.2f | 4 |\n",
              h_near, e_near);
  std::printf("| Euler angles → R, abs(R(angles) − R) − lock_distance, lock reported, 12 sequences (double) | %.2f | %.2f (no split) | 3 |\n",
              h_locked, e_locked);
  std::printf("| Euler angles → R, abs(R(angles) − R), random rotations, 12 sequences (double) | %.2f | %.2f | 4 |\n",
              h_rand, e_rand);
}

// SLERP: worst ‖q − q_ref‖∞ over the pairs (t uniform in [0, 1], exact endpoints), and the
// norm error; Eigen's Quaternion::slerp on the same pairs.
template <typename T>
void slerp_rows(const char* type) {
  const std::vector<Pair> ps = slerp_pairs(100000, 41);
  std::mt19937_64 g(42);
  std::uniform_real_distribution<double> U(0, 1);
  LD h = 0, e = 0, hn = 0, en = 0;
  for (std::size_t n = 0; n < ps.size(); ++n) {
    const hamilton::Quaternion<T> a = to<T>(ps[n].a), b = to<T>(ps[n].b);
    const T t = n % 64 == 0 ? T(0) : (n % 64 == 1 ? T(1) : static_cast<T>(U(g)));
    const hamilton::Quaternion<T> qh = hamilton::slerp(a, b, t);
    const hamilton::Quaternion<T> qe = ham(eig(a).slerp(t, eig(b)));
    const QuatL A = a.template cast<LD>(), B = b.template cast<LD>();
    h = std::max(h, quaternion_error(qh, reference_slerp(A, B, t, qh.template cast<LD>())));
    e = std::max(e, quaternion_error(qe, reference_slerp(A, B, t, qe.template cast<LD>())));
    hn = std::max(hn, norm_error(qh));
    en = std::max(en, norm_error(qe));
  }
  std::printf("| slerp, ‖q − q_ref‖∞, angles 1e-12 … π (%s) | %.2f | %.2f | 2 |\n", type, in_eps<T>(h), in_eps<T>(e));
  std::printf("| slerp, abs(‖q‖ − 1) (%s) | %.2f | %.2f | 2 |\n", type, in_eps<T>(hn), in_eps<T>(en));
}

}  // namespace

int main() {
  const std::vector<RotationCase> cases = rotation_cases(100000);
  std::printf("| worst error, in eps | hamilton | Eigen %d.%d.%d | bound (tests) |\n|---|---|---|---|\n",
              EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION);
  rows<double>("double", cases);
  rows<float>("float", cases);
  slerp_rows<double>("double");
  slerp_rows<float>("float");
  euler_rows();
  std::printf("\n%zu rotations.\n", cases.size());
  return 0;
}
