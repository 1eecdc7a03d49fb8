// Tests of hamilton/batch.hpp: every batch function gives the scalar function's result
// element by element, to within 1 eps (the compiler may contract multiplies and adds into
// FMAs differently in a vectorised loop). Built three times: as test_batch; as
// test_batch_streaming with HAMILTON_BATCH_STREAMING_BYTES = 0, so that every size takes
// the non-temporal-store path as well; and as test_batch_native_streaming, the same with
// -march=native, for the AVX-512 kernels where the machine has them.
#include <hamilton/batch.hpp>
#include <hamilton/dispatch.hpp>
#include <hamilton/trajectory.hpp>

#include "support/build_flags.hpp"
#include "support/reference.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <initializer_list>
#include <limits>
#include <random>
#include <vector>

using namespace hamilton_test;

namespace {

// Whether plain C++ here rounds as the hand-written kernels do: not where the compiler may
// contract multiplies and adds (an FMA target) or reorder them (-ffast-math).
#if defined(__FMA__)
constexpr bool chord_bit_exact = false;
#else
constexpr bool chord_bit_exact = !fast_math;
#endif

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

// Every batch function on n elements, the output starting `out_offset` elements and the
// inputs `in_offset` elements into their arrays: so that the loops' parts (the elements
// before the output's first cache line, the blocks, the tail) all run, aligned or not.
template <typename T>
void check_batches(const Data<T>& d, std::size_t n, std::size_t in_offset, std::size_t out_offset) {
  // -ffast-math lets the compiler sum the products of a component in any order, and in
  // another order in the vectorised loop than in the scalar function.
  const T tol = std::numeric_limits<T>::epsilon() * T(fast_math ? 4 : dispatch_eps);
  REQUIRE(d.a.size() >= n + in_offset);
  const hamilton::Quaternion<T>* a = d.a.data() + in_offset;
  const hamilton::Quaternion<T>* b = d.b.data() + in_offset;
  const Eigen::Matrix<T, 3, 1>* u = d.v.data() + in_offset;
  const Eigen::Matrix<T, 3, 3>* r = d.m.data() + in_offset;
  const T* t = d.t.data() + in_offset;
  std::vector<hamilton::Quaternion<T>> q_store(n + out_offset + 1, hamilton::Quaternion<T>(7, 7, 7, 7));
  std::vector<Eigen::Matrix<T, 3, 1>> v_store(n + out_offset + 1, Eigen::Matrix<T, 3, 1>::Constant(7));
  std::vector<Eigen::Matrix<T, 3, 3>> m_store(n + out_offset + 1, Eigen::Matrix<T, 3, 3>::Constant(7));
  hamilton::Quaternion<T>* q = q_store.data() + out_offset;
  Eigen::Matrix<T, 3, 1>* v = v_store.data() + out_offset;
  Eigen::Matrix<T, 3, 3>* m = m_store.data() + out_offset;
  // Nothing is written outside [0, n) of the output.
  const auto untouched = [&] {
    for (std::size_t i = 0; i < out_offset; ++i) {
      REQUIRE(q_store[i] == hamilton::Quaternion<T>(7, 7, 7, 7));
      REQUIRE(v_store[i] == Eigen::Matrix<T, 3, 1>::Constant(7));
      REQUIRE(m_store[i] == Eigen::Matrix<T, 3, 3>::Constant(7));
    }
    REQUIRE(q_store.back() == hamilton::Quaternion<T>(7, 7, 7, 7));
    REQUIRE(v_store.back() == Eigen::Matrix<T, 3, 1>::Constant(7));
    REQUIRE(m_store.back() == Eigen::Matrix<T, 3, 3>::Constant(7));
  };

  hamilton::batch::multiply(a, b, n, q);
  for (std::size_t i = 0; i < n; ++i) REQUIRE(hamilton::is_approx(q[i], a[i] * b[i], tol));

  hamilton::batch::rotate(a, u, n, v);
  for (std::size_t i = 0; i < n; ++i) REQUIRE((v[i] - hamilton::rotate(a[i], u[i])).cwiseAbs().maxCoeff() <= 2 * tol);

  hamilton::batch::rotate(d.a[5], u, n, v);
  for (std::size_t i = 0; i < n; ++i)  // through R(q): within rotate's own 4 eps of it
    REQUIRE((v[i] - hamilton::rotate(d.a[5], u[i])).cwiseAbs().maxCoeff() <= 8 * tol);

  hamilton::batch::to_rotation_matrix(a, n, m);
  for (std::size_t i = 0; i < n; ++i) REQUIRE((m[i] - hamilton::to_rotation_matrix(a[i])).cwiseAbs().maxCoeff() <= tol);

  hamilton::batch::from_rotation_matrix(r, n, q);
  for (std::size_t i = 0; i < n; ++i) REQUIRE(hamilton::is_approx(q[i], hamilton::from_rotation_matrix(r[i]), tol));

  hamilton::batch::slerp(a, b, t, n, q);
  std::size_t by_chord = 0;
  for (std::size_t i = 0; i < n; ++i) {
    // The batch takes |v| from the errno-free root, as slerp_vectorisable does; slerp() in a
    // scalar build from std::sqrt, up to 1 ulp apart, which moves the result by up to 2.25
    // eps (tests/test_edge_cases.cpp, "batch::slerp with one pair gives the scalar slerp's results"). Float on AVX-512 takes the chord
    // polynomial where it applies (kernels/slerp_chord_avx512.hpp): slerp_by_chord's result there,
    // bit for bit where the build does not contract multiplies and adds (test_batch_native_streaming does).
    hamilton::Quaternion<T> expected = hamilton::detail::slerp_vectorisable(a[i], b[i], t[i]);
#if HAMILTON_AVX512_KERNELS
    if constexpr (std::is_same_v<T, float>) {
      if (hamilton::detail::avx512_kernels_active() && hamilton::detail::slerp_by_chord(a[i].data(), b[i].data(), t[i], expected.data())) {
        ++by_chord;
        if (chord_bit_exact) REQUIRE(q[i] == expected);
      }
    }
#endif
    REQUIRE(hamilton::is_approx(q[i], expected, tol));
    REQUIRE(hamilton::is_approx(q[i], hamilton::slerp(a[i], b[i], t[i]), tol + 2 * std::numeric_limits<T>::epsilon()));
    if (t[i] == T(0)) REQUIRE(q[i] == a[i]);
    if (t[i] == T(1)) REQUIRE((q[i] == b[i] || q[i] == -b[i]));
  }
#if HAMILTON_AVX512_KERNELS
  // (The random pairs are within 90° about once in five.)
  if (std::is_same_v<T, float> && n >= 127 && hamilton::detail::avx512_kernels_active()) REQUIRE(by_chord > 0);
#endif

  hamilton::batch::slerp(d.a[3], d.b[3], t, n, q);
  for (std::size_t i = 0; i < n; ++i)
    REQUIRE(hamilton::is_approx(q[i], hamilton::detail::slerp_vectorisable(d.a[3], d.b[3], t[i]), 2 * tol));
  untouched();
}

template <typename T>
void check_batches() {
  const Data<T> d(1003 + 4);
  for (const std::size_t n : std::initializer_list<std::size_t>{0, 1, 2, 3, 5, 16, 17, 127, 128, 129, 257, 1003}) {
    for (std::size_t out_offset = 0; out_offset < 4; ++out_offset) {
      for (const std::size_t in_offset : {out_offset, std::size_t{3} - out_offset}) {
        INFO("n = " << n << ", output offset " << out_offset << ", input offset " << in_offset);
        check_batches<T>(d, n, in_offset, out_offset);
      }
    }
  }
}

}  // namespace

TEST_CASE("batch functions equal the scalar ones (double)", "[batch]") { check_batches<double>(); }
TEST_CASE("batch functions equal the scalar ones (float)", "[batch]") { check_batches<float>(); }

// Every dispatch path (hamilton/dispatch.hpp) that this build compiled in and this CPU runs,
// forced in turn with set_simd_limit: the batch functions and trajectory sampling equal the
// scalar functions there too. In a -march=native build there is nothing above the build's
// own target, and every level runs it.
namespace {

template <typename T>
void check_trajectory_sampling() {
  using Time = typename hamilton::AttitudeTrajectory<T>::TimeType;
  std::mt19937_64 g(72);
  std::vector<Time> times;
  std::vector<hamilton::Quaternion<T>> keys;
  for (int i = 0; i < 40; ++i) {
    times.push_back(static_cast<Time>(0.005 * i));
    // Neighbours from equal to nearly antipodal, either sign.
    keys.push_back(i % 5 == 0 && i > 0 ? -keys.back() : to<T>(haar_quaternion(g)));
  }
  const hamilton::AttitudeTrajectory<T> trajectory(times, keys);
  std::vector<Time> query;
  std::uniform_real_distribution<double> u(0, 0.195);
  for (int i = 0; i < 2000; ++i) query.push_back(static_cast<Time>(u(g)));
  for (const Time& t : times) query.push_back(t);
  std::sort(query.begin(), query.end());
  std::vector<hamilton::Quaternion<T>> out(query.size());
  trajectory.sample(query.data(), query.size(), out.data());
  const T tol = std::numeric_limits<T>::epsilon() * T(fast_math ? 4 : dispatch_eps);
  for (std::size_t i = 0; i < query.size(); ++i) {
    INFO("query " << i << " at t = " << query[i]);
    REQUIRE(hamilton::is_approx(out[i], trajectory.at(query[i]), tol));
  }
}

struct SimdLimitReset {
  ~SimdLimitReset() { hamilton::set_simd_limit(hamilton::SimdLevel::avx512); }
};

}  // namespace

TEST_CASE("every dispatch path equals the scalar functions", "[batch][dispatch]") {
  const SimdLimitReset reset;
  const hamilton::SimdLevel best = hamilton::simd_level();
  for (const hamilton::SimdLevel level :
       {hamilton::SimdLevel::baseline, hamilton::SimdLevel::avx2, hamilton::SimdLevel::avx512}) {
    hamilton::set_simd_limit(level);
    const hamilton::SimdLevel expected = static_cast<int>(level) < static_cast<int>(best) ? level : best;
    REQUIRE(hamilton::simd_level() == expected);
    if (expected != level) {
      WARN("level " << static_cast<int>(level) << " is not compiled in or not supported here: ran level "
                    << static_cast<int>(expected));
      continue;
    }
    INFO("simd level " << static_cast<int>(level));
    check_batches<double>();
    check_batches<float>();
    check_trajectory_sampling<double>();
    check_trajectory_sampling<float>();
  }
}
