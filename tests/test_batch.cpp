// Tests of hamilton/batch.hpp: every batch function gives the scalar function's result
// element by element, to the bounds of docs/conventions.md ("Batch functions"), measured
// as the worst over every size and offset and asserted at the documented value. Built three times: as test_batch; as
// test_batch_streaming with HAMILTON_BATCH_STREAMING_BYTES = 0, so that every size takes
// the non-temporal-store path as well; and as test_batch_native_streaming, the same with
// -march=native, for the AVX-512 kernels where the machine has them.
#include <hamilton/batch.hpp>
#include <hamilton/dispatch.hpp>
#include <hamilton/random.hpp>
#include <hamilton/trajectory.hpp>

#include "support/build_flags.hpp"
#include "support/reference.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <new>
#include <type_traits>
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

/// Storage that starts on a 64-byte line, so that element offsets are offsets against the
/// cache line (std::vector's default allocation is only 16-byte aligned).
template <typename X>
struct LineAligned {
  using value_type = X;
  LineAligned() = default;
  template <typename Y>
  LineAligned(const LineAligned<Y>&) {}
  X* allocate(std::size_t n) { return static_cast<X*>(::operator new(n * sizeof(X), std::align_val_t{64})); }
  void deallocate(X* p, std::size_t) { ::operator delete(p, std::align_val_t{64}); }
  template <typename Y>
  bool operator==(const LineAligned<Y>&) const { return true; }
  template <typename Y>
  bool operator!=(const LineAligned<Y>&) const { return false; }
};
template <typename X>
using Lines = std::vector<X, LineAligned<X>>;

template <typename T>
struct Data {
  Lines<hamilton::Quaternion<T>> a, b;
  Lines<Eigen::Matrix<T, 3, 1>> v;
  Lines<Eigen::Matrix<T, 3, 3>> m;
  Lines<T> t;
  explicit Data(std::size_t n) {
    std::mt19937_64 g(71);
    std::uniform_real_distribution<double> u(0, 1);
    for (std::size_t i = 0; i < n; ++i) {
      a.push_back(to<T>(haar_quaternion(g)));
      b.push_back(to<T>(haar_quaternion(g)));
      v.push_back(random_unit_vector(g).cast<T>());
      m.push_back(rodrigues(case_of(haar_quaternion(g))).cast<T>());
      // Exact endpoints now and then, the rest uniform in [0, 1].
      t.push_back(i % 7 == 0 ? T(0) : (i % 7 == 1 ? T(1) : static_cast<T>(u(g))));
    }
  }
};

/// The worst difference of each batch function from its scalar function, in eps (absolute:
/// every value compared is at most 1 in magnitude), over all sizes and offsets.
struct Worst {
  double multiply = 0, rotate = 0, rotate_one = 0, to_matrix = 0, slerp = 0, slerp_one = 0;
  bool from_matrix_bits = true;  ///< batch::from_rotation_matrix bit-identical at every index
  double from_matrix = 0;
};

template <typename A, typename B>
double diff_eps(const A& x, const B& y) {
  using T = std::decay_t<decltype(x[0])>;
  double worst = 0;
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(x.size()); ++i)
    worst = std::max(worst, static_cast<double>(std::abs(x.data()[i] - y.data()[i]) / std::numeric_limits<T>::epsilon()));
  return worst;
}
template <typename T>
double diff_eps(const hamilton::Quaternion<T>& x, const hamilton::Quaternion<T>& y) {
  double worst = 0;
  for (int i = 0; i < 4; ++i)
    worst = std::max(worst, static_cast<double>(std::abs(x[i] - y[i]) / std::numeric_limits<T>::epsilon()));
  return worst;
}

// Every batch function on n elements, the output starting `out_offset` elements and the
// inputs `in_offset` elements into their arrays: so that the loops' parts (the elements
// before the output's first cache line, the blocks, the tail) all run, aligned or not.
template <typename T>
void check_batches(const Data<T>& d, std::size_t n, std::size_t in_offset, std::size_t out_offset, Worst& w) {
  REQUIRE(d.a.size() >= n + in_offset);
  const hamilton::Quaternion<T>* a = d.a.data() + in_offset;
  const hamilton::Quaternion<T>* b = d.b.data() + in_offset;
  const Eigen::Matrix<T, 3, 1>* u = d.v.data() + in_offset;
  const Eigen::Matrix<T, 3, 3>* r = d.m.data() + in_offset;
  const T* t = d.t.data() + in_offset;
  Lines<hamilton::Quaternion<T>> q_store(n + out_offset + 1, hamilton::Quaternion<T>(7, 7, 7, 7));
  Lines<Eigen::Matrix<T, 3, 1>> v_store(n + out_offset + 1, Eigen::Matrix<T, 3, 1>::Constant(7));
  Lines<Eigen::Matrix<T, 3, 3>> m_store(n + out_offset + 1, Eigen::Matrix<T, 3, 3>::Constant(7));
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
  for (std::size_t i = 0; i < n; ++i) w.multiply = std::max(w.multiply, diff_eps(q[i], a[i] * b[i]));

  hamilton::batch::rotate(a, u, n, v);
  for (std::size_t i = 0; i < n; ++i) w.rotate = std::max(w.rotate, diff_eps(v[i], hamilton::rotate(a[i], u[i])));

  hamilton::batch::rotate(d.a[5], u, n, v);  // through R(q), not the scalar rotate's formula
  for (std::size_t i = 0; i < n; ++i) w.rotate_one = std::max(w.rotate_one, diff_eps(v[i], hamilton::rotate(d.a[5], u[i])));

  hamilton::batch::to_rotation_matrix(a, n, m);
  for (std::size_t i = 0; i < n; ++i) w.to_matrix = std::max(w.to_matrix, diff_eps(m[i], hamilton::to_rotation_matrix(a[i])));

  hamilton::batch::from_rotation_matrix(r, n, q);
  for (std::size_t i = 0; i < n; ++i) {
    const hamilton::Quaternion<T> s = hamilton::from_rotation_matrix(r[i]);
    w.from_matrix_bits = w.from_matrix_bits && q[i] == s;
    w.from_matrix = std::max(w.from_matrix, diff_eps(q[i], s));
    REQUIRE(std::signbit(q[i].w()) == std::signbit(s.w()));  // the sign rule on every path
  }

  hamilton::batch::slerp(a, b, t, n, q);
  std::size_t by_chord = 0;
  for (std::size_t i = 0; i < n; ++i) {
    // Float on AVX-512 takes the chord polynomial where it applies (kernels/slerp_chord_avx512.hpp):
    // slerp_by_chord's result there, bit for bit where the build does not contract multiplies
    // and adds (test_batch_native_streaming does).
#if HAMILTON_AVX512_KERNELS
    if constexpr (std::is_same_v<T, float>) {
      hamilton::Quaternion<T> expected;
      if (hamilton::detail::avx512_kernels_active() && hamilton::detail::slerp_by_chord(a[i].data(), b[i].data(), t[i], expected.data())) {
        ++by_chord;
        if (chord_bit_exact) REQUIRE(q[i] == expected);
      }
    }
#endif
    w.slerp = std::max(w.slerp, diff_eps(q[i], hamilton::slerp(a[i], b[i], t[i])));
    if (t[i] == T(0)) REQUIRE(q[i] == a[i]);
    if (t[i] == T(1)) REQUIRE((q[i] == b[i] || q[i] == -b[i]));
  }
#if HAMILTON_AVX512_KERNELS
  // (The random pairs are within 90° about once in five.)
  if (std::is_same_v<T, float> && n >= 127 && hamilton::detail::avx512_kernels_active()) REQUIRE(by_chord > 0);
#endif

  hamilton::batch::slerp(d.a[3], d.b[3], t, n, q);
  for (std::size_t i = 0; i < n; ++i) w.slerp_one = std::max(w.slerp_one, diff_eps(q[i], hamilton::slerp(d.a[3], d.b[3], t[i])));
  untouched();
}

// The sizes (docs/testing.md): every n from 0 to 64 (each tail of every vector width and
// unrolling up to 4 × 16 lanes), both sides of 128 and 256, and 1003; each at every
// output offset 0–7 elements, with the input at the same offset and at the mirrored one.
// Against the 64-byte line that is every 8-byte offset for Vector3d (24 bytes) and Matrix3d
// (72 bytes), every 4-byte offset of Vector3f and Matrix3f in 0–28, and every offset a
// quaternion's alignment allows (double: 0 and 32 bytes; float: 0, 16, 32, 48).
std::vector<std::size_t> batch_sizes() {
  std::vector<std::size_t> sizes;
  for (std::size_t n = 0; n <= 64; ++n) sizes.push_back(n);
  for (const std::size_t n : {127u, 128u, 129u, 255u, 256u, 257u, 1003u}) sizes.push_back(n);
  return sizes;
}

/// The documented bounds (docs/conventions.md, "Batch functions"), in eps of T.
struct BatchBounds {
  double multiply, rotate, rotate_one, to_matrix, slerp;
};
template <typename T>
BatchBounds batch_bounds() {
  if (fast_math) return {4, 4, 8, 4, 4};  // docs/input_policy.md: 4 eps across paths
  // One rounding of each result coefficient may differ (contraction, the order of a sum);
  // rotate(q, v[]) goes through R(q), each within rotate's 4 eps of the exact result; SLERP's
  // batch takes |v| from an errno-free root and float on AVX-512 the chord polynomial (2.5
  // the worst measured, on 4·10^6 random pairs, either compiler). Clang's clones contract multiply-adds
  // where its baseline code does not (dispatch_eps > 1): the product 1.5 eps, rotate 3, and
  // SLERP 3.25 (double turns beyond 90° on AVX-512: the general form, contracted, against
  // slerp()'s far form).
  if (dispatch_eps > 1) return {2, 6, 8, 2, 4};
  return {1, 2, 8, 1, 3};
}

template <typename T>
void check_batches() {
  const Data<T> d(1003 + 8);
  Worst w;
  for (const std::size_t n : batch_sizes()) {
    for (std::size_t out_offset = 0; out_offset < 8; ++out_offset) {
      for (const std::size_t in_offset : {out_offset, std::size_t{7} - out_offset}) {
        INFO("n = " << n << ", output offset " << out_offset << ", input offset " << in_offset);
        check_batches<T>(d, n, in_offset, out_offset, w);
      }
    }
  }
  const BatchBounds bound = batch_bounds<T>();
  INFO("worst, in eps: multiply " << w.multiply << ", rotate " << w.rotate << ", rotate(q, v[]) " << w.rotate_one
                                  << ", to_rotation_matrix " << w.to_matrix << ", from_rotation_matrix " << w.from_matrix
                                  << ", slerp " << w.slerp << ", slerp(a, b, t[]) " << w.slerp_one);
  CHECK(w.multiply <= bound.multiply);
  CHECK(w.rotate <= bound.rotate);
  CHECK(w.rotate_one <= bound.rotate_one);
  CHECK(w.to_matrix <= bound.to_matrix);
  CHECK(w.slerp <= bound.slerp);
  CHECK(w.slerp_one <= bound.slerp);
  if (fast_math) {
    CHECK(w.from_matrix <= 4);
  } else {
    CHECK(w.from_matrix_bits);
  }
}

}  // namespace

namespace {
// 10^6 random pairs (independent attitudes, most SLERP ends more than 90° apart), one call
// each, at the same bounds: where the rare worst roundings show (2.5 eps for SLERP).
template <typename T>
void check_many() {
  const std::size_t n = 1000000;
  std::mt19937_64 g(73);
  std::uniform_real_distribution<double> u(0, 1);
  Lines<hamilton::Quaternion<T>> a(n), b(n), q(n);
  Lines<Eigen::Matrix<T, 3, 1>> v(n), out(n);
  Lines<T> t(n);
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = to<T>(haar_quaternion(g));
    b[i] = to<T>(haar_quaternion(g));
    v[i] = random_unit_vector(g).cast<T>();
    t[i] = static_cast<T>(u(g));
  }
  Worst w;
  hamilton::batch::multiply(a.data(), b.data(), n, q.data());
  for (std::size_t i = 0; i < n; ++i) w.multiply = std::max(w.multiply, diff_eps(q[i], a[i] * b[i]));
  hamilton::batch::rotate(a.data(), v.data(), n, out.data());
  for (std::size_t i = 0; i < n; ++i) w.rotate = std::max(w.rotate, diff_eps(out[i], hamilton::rotate(a[i], v[i])));
  hamilton::batch::slerp(a.data(), b.data(), t.data(), n, q.data());
  for (std::size_t i = 0; i < n; ++i) w.slerp = std::max(w.slerp, diff_eps(q[i], hamilton::slerp(a[i], b[i], t[i])));
  const BatchBounds bound = batch_bounds<T>();
  INFO("worst over 10^6 random pairs, in eps: multiply " << w.multiply << ", rotate " << w.rotate << ", slerp "
                                                          << w.slerp);
  CHECK(w.multiply <= bound.multiply);
  CHECK(w.rotate <= bound.rotate);
  CHECK(w.slerp <= bound.slerp);
}
}  // namespace

TEST_CASE("batch functions on 10^6 random pairs within the documented bounds", "[batch]") {
  check_many<double>();
  check_many<float>();
}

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

// The batch SLERP kernels perform slerp()'s baseline operations (kernels/slerp_sse2.hpp): in a
// baseline x86-64 build batch::slerp equals slerp() bit for bit at the baseline and AVX2 levels
// (the AVX2 far forms, double's and float's wide form, are slerp()'s), and on AVX-512 where its
// chord kernels apply (t ∈ [0, 1], ends within 90°; the others take the vectorised general form
// there, within the batch bound).
namespace {

template <typename T>
void check_slerp_bits(hamilton::SimdLevel level) {
  std::mt19937_64 g(91);
  std::uniform_real_distribution<double> U(-0.5, 1.5), coin(0, 1);
  const std::size_t n = 4099;
  std::vector<hamilton::Quaternion<T>> a(n), b(n), out(n);
  std::vector<T> t(n);
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = to<T>(haar_quaternion(g));
    // Near ends (up to 1.6 rad, either hemisphere), independent ends, equal ends, half turns.
    const double c = coin(g);
    b[i] = c < 0.5 ? hamilton::random_rotation_near(a[i], T(1.6), g)
         : c < 0.9 ? to<T>(haar_quaternion(g))
         : c < 0.95 ? a[i]
                    : a[i] * hamilton::Quaternion<T>(0, 0, 1, 0);
    if (coin(g) < 0.5) b[i] = -b[i];
    t[i] = i % 17 == 0 ? T(0) : i % 17 == 1 ? T(1) : static_cast<T>(coin(g) < 0.6 ? coin(g) : U(g));
  }
  hamilton::batch::slerp(a.data(), b.data(), t.data(), n, out.data());
  std::size_t compared = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const hamilton::Quaternion<T> s = hamilton::slerp(a[i], b[i], t[i]);
    const bool kernel_range = t[i] >= T(0) && t[i] <= T(1) && std::abs(static_cast<double>(hamilton::dot(a[i], b[i]))) >= 0.7072;
    // (The far elements take the general form on AVX-512.)
    const bool far_form_differs = level == hamilton::SimdLevel::avx512;
    if (far_form_differs && !kernel_range) continue;
    ++compared;
    INFO((std::is_same_v<T, float> ? "float" : "double") << " element " << i << ", t = " << t[i]);
    REQUIRE(std::memcmp(s.data(), out[i].data(), sizeof(s)) == 0);
  }
  CHECK(compared > n / 3);
}

}  // namespace

TEST_CASE("batch::slerp equals slerp() bit for bit on its kernels' paths (baseline builds)", "[batch][dispatch]") {
#if !HAMILTON_SSE_SLERP
  WARN("SKIPPED: slerp() takes its SSE2 kernels only in baseline x86-64 builds");
  return;
#else
  if (fast_math) {  // (the order of operations is the compiler's there)
    WARN("SKIPPED under -ffast-math: bit-identity across paths is not promised there");
    return;
  }
  const SimdLimitReset reset;
  const hamilton::SimdLevel best = hamilton::simd_level();
  for (const hamilton::SimdLevel level :
       {hamilton::SimdLevel::baseline, hamilton::SimdLevel::avx2, hamilton::SimdLevel::avx512}) {
    hamilton::set_simd_limit(level);
    if (hamilton::simd_level() != level) {
      WARN("level " << static_cast<int>(level) << " is not supported here: not run (best " << static_cast<int>(best) << ")");
      continue;
    }
    INFO("simd level " << static_cast<int>(level));
    check_slerp_bits<double>(level);
    check_slerp_bits<float>(level);
  }
#endif
}
