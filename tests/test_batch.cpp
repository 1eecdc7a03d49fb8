// Tests of hamilton/batch.hpp: every batch function gives the scalar function's result
// element by element, to within 1 eps (the compiler may contract multiplies and adds into
// FMAs differently in a vectorised loop).
#include <hamilton/batch.hpp>

#include "support/reference.hpp"

#include <catch2/catch.hpp>

#include <limits>
#include <random>
#include <vector>

using namespace hamilton_test;

namespace {

template <typename T>
struct Data {
  std::vector<hamilton::Quaternion<T>> a, b;
  std::vector<Eigen::Matrix<T, 3, 1>> v;
  std::vector<Eigen::Matrix<T, 3, 3>> m;
  std::vector<T> t;
  explicit Data(std::size_t n) {
    std::mt19937_64 g(71);
    std::uniform_real_distribution<double> u(0, 1);
    for (std::size_t i = 0; i < n; ++i) {
      a.push_back(to<T>(haar_quaternion(g)));
      b.push_back(to<T>(haar_quaternion(g)));
      v.push_back(random_unit_vector(g).cast<T>());
      m.push_back(rodrigues(case_of(haar_quaternion(g))).cast<T>());
      t.push_back(i % 17 == 0 ? T(1) : (i % 19 == 0 ? T(0) : static_cast<T>(u(g))));
    }
  }
};

template <typename T>
void check_batches() {
  const T tol = std::numeric_limits<T>::epsilon();
  const std::size_t n = 1003;  // not a multiple of any vector width
  const Data<T> d(n);
  std::vector<hamilton::Quaternion<T>> q(n);
  std::vector<Eigen::Matrix<T, 3, 1>> v(n);
  std::vector<Eigen::Matrix<T, 3, 3>> m(n);

  hamilton::batch::multiply(d.a.data(), d.b.data(), q.data(), n);
  for (std::size_t i = 0; i < n; ++i) REQUIRE(hamilton::is_approx(q[i], d.a[i] * d.b[i], tol));

  hamilton::batch::rotate(d.a.data(), d.v.data(), v.data(), n);
  for (std::size_t i = 0; i < n; ++i)
    REQUIRE((v[i] - hamilton::rotate(d.a[i], d.v[i])).cwiseAbs().maxCoeff() <= 2 * tol);

  hamilton::batch::rotate(d.a[5], d.v.data(), v.data(), n);
  for (std::size_t i = 0; i < n; ++i)  // through R(q): within rotate's own 4 eps of it
    REQUIRE((v[i] - hamilton::rotate(d.a[5], d.v[i])).cwiseAbs().maxCoeff() <= 8 * tol);

  hamilton::batch::to_rotation_matrix(d.a.data(), m.data(), n);
  for (std::size_t i = 0; i < n; ++i)
    REQUIRE((m[i] - hamilton::to_rotation_matrix(d.a[i])).cwiseAbs().maxCoeff() <= tol);

  hamilton::batch::from_rotation_matrix(d.m.data(), q.data(), n);
  for (std::size_t i = 0; i < n; ++i) REQUIRE(hamilton::is_approx(q[i], hamilton::from_rotation_matrix(d.m[i]), tol));

  hamilton::batch::slerp(d.a.data(), d.b.data(), d.t.data(), q.data(), n);
  for (std::size_t i = 0; i < n; ++i) {
    REQUIRE(hamilton::is_approx(q[i], hamilton::slerp(d.a[i], d.b[i], d.t[i]), tol));
    if (d.t[i] == T(0)) REQUIRE(q[i] == d.a[i]);
    if (d.t[i] == T(1)) REQUIRE((q[i] == d.b[i] || q[i] == -d.b[i]));
  }

  hamilton::batch::slerp(d.a[3], d.b[3], d.t.data(), q.data(), n);
  for (std::size_t i = 0; i < n; ++i) REQUIRE(hamilton::is_approx(q[i], hamilton::slerp(d.a[3], d.b[3], d.t[i]), 2 * tol));
}

}  // namespace

TEST_CASE("batch functions equal the scalar ones (double)", "[batch]") { check_batches<double>(); }
TEST_CASE("batch functions equal the scalar ones (float)", "[batch]") { check_batches<float>(); }
