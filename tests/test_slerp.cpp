// Tests of hamilton/slerp.hpp against a long-double reference by a different formula,
// q1 (q1* q2)^t, and the seed's properties of SLERP.
#include <hamilton/batch.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/kernels/slerp_chord.hpp>
#include <hamilton/kernels/slerp_far.hpp>
#include <hamilton/kernels/slerp_wide.hpp>
#include <hamilton/slerp.hpp>

#include "support/build_flags.hpp"
#include "support/slerp_reference.hpp"
#include "support/tolerance.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <cstring>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

using hamilton::Quaterniond;
using hamilton::Quaternionf;
using namespace hamilton_test;

namespace {

template <typename T>
void check_accuracy() {
  // The measurement accuracy_report prints in docs/accuracy.md's SLERP rows.
  const SlerpErrors e = slerp_errors<T>([](const auto& a, const auto& b, T t) { return hamilton::slerp(a, b, t); });
  INFO("slerp: worst " << e.worst << " eps, norm " << e.norm << " eps, |t| <= 2: " << e.extrapolation << " eps");
  // Under -ffast-math the float reduction's three Cody–Waite steps may merge into one product
  // with π/2 rounded to float (0.37 eps at t·θ near π/2): 2.15 eps seen with Clang
  // (docs/input_policy.md, "-ffast-math").
  CHECK(e.worst <= (fast_math && std::is_same_v<T, float> ? 2.5 : 2));
  CHECK(e.norm <= 2);
  CHECK(e.extrapolation <= 5);
}

}  // namespace

TEST_CASE("slerp accuracy <= 2 eps, unit to 2 eps, extrapolation <= 5 eps (double)", "[slerp]") {
  check_accuracy<double>();
}

TEST_CASE("slerp accuracy <= 2 eps, unit to 2 eps, extrapolation <= 5 eps (float)", "[slerp]") {
  check_accuracy<float>();
}

TEST_CASE("slerp: exact endpoints, shorter arc", "[slerp]") {
  std::mt19937_64 g(43);
  for (int n = 0; n < 1000; ++n) {
    const Quaterniond a = to<double>(haar_quaternion(g)), b = to<double>(haar_quaternion(g));
    REQUIRE(hamilton::slerp(a, b, 0.0) == a);
    const Quaterniond end = hamilton::slerp(a, b, 1.0);
    REQUIRE((end == b || end == -b));
    REQUIRE(hamilton::dot(a, end) >= 0);  // the end on a's hemisphere
    // The midpoint lies on the shorter arc: half the angle from each end.
    const Quaterniond m = hamilton::slerp(a, b, 0.5);
    REQUIRE_THAT(hamilton::angular_distance(a, m), within_abs(hamilton::angular_distance(a, b) / 2, 1e-14));
    REQUIRE_THAT(hamilton::angular_distance(m, b), within_abs(hamilton::angular_distance(a, b) / 2, 1e-14));
  }
}

TEST_CASE("slerp: constant angular velocity, equal steps give equal angles", "[slerp]") {
  const Quaterniond a = hamilton::from_axis_angle(Eigen::Vector3d(1, 2, 3), 0.3);
  const Quaterniond b = hamilton::from_axis_angle(Eigen::Vector3d(-1, 0, 2), 2.9);
  const int steps = 100;
  const double total = hamilton::angular_distance(a, b);
  Quaterniond prev = a;
  for (int k = 1; k <= steps; ++k) {
    const Quaterniond q = hamilton::slerp(a, b, static_cast<double>(k) / steps);
    REQUIRE_THAT(hamilton::angular_distance(prev, q), within_abs(total / steps, 1e-14));
    // Equal cosines: q(t_k)·q(t_{k+1}) is the same for every step.
    REQUIRE_THAT(hamilton::dot(prev, q), within_abs(std::cos(total / steps / 2), 1e-15));
    prev = q;
  }
}

TEST_CASE("slerp: the double-angle relation q(2t).q1 = 2 (q(t).q1)^2 - 1", "[slerp]") {
  std::mt19937_64 g(44);
  std::uniform_real_distribution<double> U(0, 0.5);
  for (int n = 0; n < 10000; ++n) {
    const Quaterniond a = to<double>(haar_quaternion(g)), b = to<double>(haar_quaternion(g));
    const double t = U(g);
    const double c1 = hamilton::dot(hamilton::slerp(a, b, t), a);
    const double c2 = hamilton::dot(hamilton::slerp(a, b, 2 * t), a);
    REQUIRE_THAT(c2, within_abs(2 * c1 * c1 - 1, 1e-14));
  }
}

TEST_CASE("slerp: near-identical and nearly antipodal ends", "[slerp]") {
  const Quaterniond a = hamilton::from_axis_angle(Eigen::Vector3d(0.2, -0.4, 0.9), 1.1);
  for (int k = 4; k <= 300; k += 4) {
    const double e = std::pow(10.0, -k);
    const Quaterniond b = a * Quaterniond(std::cos(e), std::sin(e), 0, 0);
    for (const Quaterniond& end : {b, Quaterniond(-b)}) {
      const Quaterniond m = hamilton::slerp(a, end, 0.25);
      REQUIRE(std::isfinite(m.w()));
      REQUIRE(std::abs(m.norm() - 1) <= 2 * std::numeric_limits<double>::epsilon());
      // A quarter of the way: the rotation by 2e·0.25 about the same axis.
      REQUIRE(hamilton::is_approx(m, a * Quaterniond(std::cos(e / 4), std::sin(e / 4), 0, 0), 4e-16));
    }
  }
  // Identical and exactly antipodal ends: the same rotation throughout.
  CHECK(hamilton::slerp(a, a, 0.3) == a);
  CHECK(hamilton::slerp(a, Quaterniond(-a), 0.3) == a);
}

TEST_CASE("slerp agrees with Eigen's slerp", "[slerp]") {
  std::mt19937_64 g(45);
  std::uniform_real_distribution<double> U(0, 1);
  for (int n = 0; n < 10000; ++n) {
    const Quaterniond a = to<double>(haar_quaternion(g)), b = to<double>(haar_quaternion(g));
    const double t = U(g);
    const Eigen::Quaterniond e = Eigen::Quaterniond(a.w(), a.x(), a.y(), a.z()).slerp(t, Eigen::Quaterniond(b.w(), b.x(), b.y(), b.z()));
    REQUIRE(hamilton::is_same_rotation(hamilton::slerp(a, b, t), Quaterniond(e.w(), e.x(), e.y(), e.z()), 1e-13));
  }
}

TEST_CASE("slerp in float: t·θ beyond 2^23·π/2 (no angle in float) gives q1, and stays unit below", "[slerp]") {
  const Quaternionf a = Quaternionf(0.9f, 0.1f, -0.3f, 0.2f).normalized();
  const Quaternionf b = Quaternionf(0.8f, 0.3f, -0.2f, 0.4f).normalized();
  for (const float t : {1e9f, -1e9f, 3e38f}) {
    INFO("t = " << t);
    CHECK(hamilton::slerp(a, b, t) == a);
  }
  for (const float t : {1e3f, 1e5f, 1e7f, -1e6f}) {
    INFO("t = " << t);
    CHECK(std::abs(hamilton::slerp(a, b, t).norm() - 1) <= 2 * std::numeric_limits<float>::epsilon());
  }
}

namespace {

// The ends and t of case n of the adversarial SLERP inputs: a tenth of the pairs within
// 10^-4 rad of a 90° turn (the baseline forms' limit), the rest log-uniform from 10^-300 rad
// (double; 10^-40 float) to π; q2 negated in every other case; t at and next to 0 and 1 in
// six cases of seven, uniform in [0, 1] in the seventh.
template <typename T>
struct AdversarialSlerpCase {
  hamilton::Quaternion<T> a, b;
  T t;
  bool near_90;
};

template <typename T>
AdversarialSlerpCase<T> adversarial_slerp_case(std::mt19937_64& g, std::size_t n) {
  std::uniform_real_distribution<double> U(0, 1);
  const T tiny_t = std::numeric_limits<T>::epsilon() / 4;  // 1 − t rounds to 1
  const T ts[] = {T(0), tiny_t, std::numeric_limits<T>::epsilon(), T(0.5), T(1) - std::numeric_limits<T>::epsilon() / 2,
                  T(1)};
  const QuatL a = haar_quaternion(g);
  const Vec3L u = random_unit_vector(g);
  const bool boundary = n % 10 == 0;
  const double lo = std::is_same_v<T, double> ? -300 : -40;
  const LD angle = boundary ? pi_ld() / 2 + static_cast<LD>((U(g) - 0.5) * 2e-4)
                            : std::pow(10.0L, static_cast<LD>(lo + (std::log10(3.14159) - lo) * U(g)));
  QuatL b = a * QuatL(std::cos(angle / 2), std::sin(angle / 2) * u(0), std::sin(angle / 2) * u(1),
                      std::sin(angle / 2) * u(2));
  if (n % 2) b = -b;
  const T t = n % 7 < 6 ? ts[n % 7] : static_cast<T>(U(g));
  return {to<T>(a), to<T>(b), t, boundary};
}

// slerp() beside the general form (GreatCircle, the only form off baseline x86-64) on the
// inputs where the baseline SSE2 form (kernels/slerp_sse2.hpp) is taken or just refused:
// rotations on both sides of its 90° limit, angles from 10^-300 up, t at and next to 0 and 1.
template <typename T>
void check_baseline_form() {
  std::mt19937_64 g(46);
  LD worst = 0, worst_general = 0, worst_norm = 0, worst_boundary = 0;
  for (std::size_t n = 0; n < 20000; ++n) {
    const AdversarialSlerpCase<T> c = adversarial_slerp_case<T>(g, n);
    const hamilton::Quaternion<T>& qa = c.a;
    const hamilton::Quaternion<T>& qb = c.b;
    const T t = c.t;
    const bool boundary = c.near_90;
    const hamilton::Quaternion<T> r = hamilton::slerp(qa, qb, t);
    const hamilton::Quaternion<T> r_general = hamilton::detail::slerp_on(hamilton::detail::GreatCircle<T>(qa, qb), t);
    const LD e = quaternion_error(r, reference_slerp(qa.template cast<LD>(), qb.template cast<LD>(), t, r.template cast<LD>()));
    worst = std::max(worst, e);
    if (boundary) worst_boundary = std::max(worst_boundary, e);
    worst_general = std::max(worst_general, quaternion_error(r_general, reference_slerp(qa.template cast<LD>(), qb.template cast<LD>(), t,
                                                                                       r_general.template cast<LD>())));
    worst_norm = std::max(worst_norm, norm_error(r));
    if (t == T(0)) REQUIRE(r == qa);
    if (t == T(1)) REQUIRE((r == qb || r == -qb));
    REQUIRE(hamilton::dot(qa, r) >= T(0));  // on q1's side: the shorter arc
  }
  INFO("baseline SSE2 form compiled: " << HAMILTON_SSE_SLERP << "; slerp() " << in_eps<T>(worst) << " eps (near 90°: "
                                       << in_eps<T>(worst_boundary) << "), norm " << in_eps<T>(worst_norm)
                                       << " eps; general form " << in_eps<T>(worst_general) << " eps");
  CHECK(in_eps<T>(worst) <= (fast_math && std::is_same_v<T, float> ? 2.5 : 2));
  CHECK(in_eps<T>(worst_norm) <= 2);
  CHECK(in_eps<T>(worst_general) <= (fast_math && std::is_same_v<T, float> ? 2.5 : 2));
}

}  // namespace

// The chord polynomial (kernels/slerp_chord.hpp: the float formula of the SSE2 kernel and of
// batch::slerp's AVX-512 kernel, in plain C++ here, so checked in every build) and batch::slerp
// over the adversarial inputs above (angles from 10^-40 rad), against long double.
TEST_CASE("float slerp by the chord polynomial and batch::slerp, within 2 eps: tiny angles, 90° turns, t next to 0 and 1",
          "[slerp][batch]") {
  std::mt19937_64 g(47);
  const std::size_t n = 30011;
  std::vector<hamilton::Quaternion<float>> qa(n), qb(n), out(n);
  std::vector<float> t(n);
  for (std::size_t i = 0; i < n; ++i) {
    const AdversarialSlerpCase<float> c = adversarial_slerp_case<float>(g, i);
    qa[i] = c.a;
    qb[i] = c.b;
    t[i] = c.t;
  }
  hamilton::batch::slerp(qa.data(), qb.data(), t.data(), n, out.data());
  LD worst_chord = 0, worst_batch = 0, worst_norm = 0;
  std::size_t taken = 0;
  for (std::size_t i = 0; i < n; ++i) {
    INFO("pair " << i << ", t = " << t[i]);
    const auto reference = [&](const hamilton::Quaternion<float>& r) {
      return quaternion_error(r, reference_slerp(qa[i].cast<LD>(), qb[i].cast<LD>(), t[i], r.cast<LD>()));
    };
    hamilton::Quaternion<float> r;
    if (hamilton::detail::slerp_by_chord(qa[i].data(), qb[i].data(), t[i], r.data())) {
      ++taken;
      worst_chord = std::max(worst_chord, reference(r));
      worst_norm = std::max(worst_norm, norm_error(r));
      if (t[i] == 0.0f) REQUIRE(r == qa[i]);
      if (t[i] == 1.0f) REQUIRE((r == qb[i] || r == -qb[i]));
      REQUIRE(hamilton::dot(qa[i], r) >= 0.0f);
    }
    worst_batch = std::max(worst_batch, reference(out[i]));
    if (t[i] == 0.0f) REQUIRE(out[i] == qa[i]);
    if (t[i] == 1.0f) REQUIRE((out[i] == qb[i] || out[i] == -qb[i]));
  }
  INFO("chord polynomial on " << taken << " of " << n << " pairs: " << in_eps<float>(worst_chord) << " eps, norm "
                              << in_eps<float>(worst_norm) << " eps; batch::slerp " << in_eps<float>(worst_batch) << " eps");
  CHECK(taken > n / 2);
  CHECK(in_eps<float>(worst_chord) <= (fast_math ? 2.5 : 2));
  CHECK(in_eps<float>(worst_norm) <= 2);
  CHECK(in_eps<float>(worst_batch) <= (fast_math ? 2.5 : 2));
}

// slerp() where float's chord kernel does not reach (kernels/slerp_far_sse2.hpp's wide form in
// baseline x86-64 builds, the general form elsewhere): the adversarial pairs above with t over
// [−1, 2] — the ends, just outside [0, 1], uniform — and equal and opposite ends.
TEST_CASE("float slerp for turns beyond 90° and t in [-1, 2]: 2 eps on [0, 1], 5 beyond, exact ends, equal ends give q1",
          "[slerp]") {
  std::mt19937_64 g(48);
  std::uniform_real_distribution<double> U(-1, 2);
  const float ts[] = {-1.0f, -0.5f, -std::numeric_limits<float>::denorm_min(), 0.0f, 1.0f, std::nextafter(1.0f, 2.0f),
                      1.5f, 2.0f};
  LD worst_inside = 0, worst_outside = 0, worst_norm = 0, worst_wide = 0;
  std::size_t far = 0, wide = 0;
  for (std::size_t n = 0; n < 40000; ++n) {
    const AdversarialSlerpCase<float> c = adversarial_slerp_case<float>(g, n);
    const float t = n % 3 == 0 ? ts[(n / 3) % 8] : static_cast<float>(U(g));
    INFO("pair " << n << ", t = " << t);
    const Quaternionf r = hamilton::slerp(c.a, c.b, t);
    const LD e = quaternion_error(r, reference_slerp(c.a.cast<LD>(), c.b.cast<LD>(), t, r.cast<LD>()));
    // The wide form in plain C++ (kernels/slerp_wide.hpp), in every build; slerp()'s own bits where
    // the baseline form takes it (beyond the chord polynomial's range), as the kernel's operations.
    Quaternionf chord, w;
    REQUIRE(hamilton::detail::slerp_wide_float(c.a.data(), c.b.data(), t, w.data()));
    worst_wide = std::max(worst_wide, quaternion_error(w, reference_slerp(c.a.cast<LD>(), c.b.cast<LD>(), t, w.cast<LD>())));
    if (HAMILTON_SSE_SLERP && !fast_math && !hamilton::detail::slerp_by_chord(c.a.data(), c.b.data(), t, chord.data())) {
      ++wide;
      REQUIRE(std::memcmp(r.data(), w.data(), sizeof(r)) == 0);
    }
    const bool inside = t >= 0.0f && t <= 1.0f;
    (inside ? worst_inside : worst_outside) = std::max(inside ? worst_inside : worst_outside, e);
    if (inside) worst_norm = std::max(worst_norm, norm_error(r));
    if (hamilton::dot(c.a, c.b) * hamilton::dot(c.a, c.b) < 0.5f) ++far;
    if (t == 0.0f) REQUIRE(r == c.a);
    if (t == 1.0f) REQUIRE((r == c.b || r == -c.b));
    if (inside) REQUIRE(hamilton::dot(c.a, r) >= 0.0f);
    // Equal and opposite ends: q1 for every t — exactly where the baseline form serves; to rounding
    // in the general form where the product q1* q1 contracts into FMA (its vector part a residue).
    for (const Quaternionf& b : {c.a, Quaternionf(-c.a)}) {
      const Quaternionf same = hamilton::slerp(c.a, b, t);
      if (HAMILTON_SSE_SLERP) REQUIRE(same == c.a);
      REQUIRE(in_eps<float>(quaternion_error(same, c.a.cast<LD>())) <= 1);
    }
  }
  INFO("baseline SSE2 form compiled: " << HAMILTON_SSE_SLERP << "; " << far << " turns beyond 90°; t in [0, 1] "
                                       << in_eps<float>(worst_inside) << " eps (norm " << in_eps<float>(worst_norm)
                                       << "), t outside " << in_eps<float>(worst_outside) << " eps; the wide form "
                                       << in_eps<float>(worst_wide) << " eps, slerp()'s bits on " << wide << " pairs");
  CHECK(far > 1000);
  CHECK(in_eps<float>(worst_wide) <= 5);
  if (HAMILTON_SSE_SLERP && !fast_math) CHECK(wide > 10000);
  CHECK(in_eps<float>(worst_inside) <= (fast_math ? 2.5 : 2));
  CHECK(in_eps<float>(worst_norm) <= 2);
  CHECK(in_eps<float>(worst_outside) <= 5);
}

// The double far form (kernels/slerp_far.hpp, in plain C++ here, so checked in every build), and
// slerp() where the baseline form takes it (turns beyond 90°, t outside [0, 1]: its bits there, as the
// SSE2 kernel's operations): the adversarial pairs above (angles from 10^-300), independent random
// attitudes (four in five more than 90° apart), and ends whose |q1·q2| lies within 10^-9 of where the
// forms change (0.7: slerp() stops forming A to decide; √½: the Gram–Schmidt branch ends), with t
// over [−1, 2].
TEST_CASE("double slerp's far form: 2 eps on [0, 1] and 5 beyond for turns beyond 90° and t in [-1, 2], exact ends, slerp()'s bits",
          "[slerp]") {
  std::mt19937_64 g(49);
  std::uniform_real_distribution<double> U(-1, 2);
  const double ts[] = {-1.0, -0.5, -std::numeric_limits<double>::denorm_min(), 0.0, 0.5, std::nextafter(0.5, 1.0),
                       1.0, std::nextafter(1.0, 2.0), 1.5, 2.0};
  LD worst_inside = 0, worst_outside = 0, worst_norm = 0, worst_slerp = 0;
  std::size_t taken = 0, far_inside = 0, compared = 0, gram_schmidt = 0;
  for (std::size_t n = 0; n < 40000; ++n) {
    AdversarialSlerpCase<double> c = adversarial_slerp_case<double>(g, n);
    if (n % 2) c = {to<double>(haar_quaternion(g)), to<double>(haar_quaternion(g)), 0.0, false};  // mostly beyond 90°
    if (n % 8 == 3) {  // q1·q2 = ±(0.7 or √½)(1 + δ), |δ| ≤ 10^-9
      const QuatL a = haar_quaternion(g);
      const Vec3L u = random_unit_vector(g);
      const LD d = (n % 16 == 3 ? 0.7L : std::sqrt(0.5L)) * (1 + static_cast<LD>((U(g) - 0.5) / 1.5) * 1e-9L);
      const LD h = std::sqrt(1 - d * d);  // a (d; h u): a turn of 2 acos d
      const QuatL b = a * QuatL(d, h * u(0), h * u(1), h * u(2));
      c = {to<double>(a), to<double>(n % 32 < 16 ? b : QuatL(-b)), 0.0, false};
    }
    const double t = n % 3 == 0 ? ts[(n / 3) % 10] : U(g);
    INFO("pair " << n << ", t = " << t);
    const hamilton::Quaterniond r = hamilton::slerp(c.a, c.b, t);
    worst_slerp = std::max(worst_slerp, quaternion_error(r, reference_slerp(c.a.cast<LD>(), c.b.cast<LD>(), t, r.cast<LD>())));
    hamilton::Quaterniond f;
    if (!hamilton::detail::slerp_far_double(c.a.data(), c.b.data(), t, f.data())) continue;
    ++taken;
    const LD e = quaternion_error(f, reference_slerp(c.a.cast<LD>(), c.b.cast<LD>(), t, f.cast<LD>()));
    const bool inside = t >= 0.0 && t <= 1.0;
    (inside ? worst_inside : worst_outside) = std::max(inside ? worst_inside : worst_outside, e);
    if (inside) {
      worst_norm = std::max(worst_norm, norm_error(f));
      REQUIRE(hamilton::dot(c.a, f) >= 0.0);
    }
    if (t == 0.0) REQUIRE(f == c.a);
    if (t == 1.0) REQUIRE((f == c.b || f == -c.b));
    const bool chord = inside && hamilton::detail::slerp_chord2(c.a.data(), c.b.data()) <=
                                     hamilton::detail::SlerpFarDouble::max_chord2;
    if (inside && !chord) ++far_inside;
    const double dot = hamilton::dot(c.a, c.b);
    if (hamilton::detail::slerp_far_gram_schmidt(dot * dot)) ++gram_schmidt;
    if (HAMILTON_SSE_SLERP && !fast_math && !chord) {
      ++compared;
      REQUIRE(std::memcmp(r.data(), f.data(), sizeof(r)) == 0);
    }
  }
  INFO("the far form on " << taken << " pairs (" << far_inside << " beyond 90° with t in [0, 1], " << gram_schmidt
                          << " by Gram–Schmidt): " << in_eps<double>(worst_inside)
                          << " eps (norm " << in_eps<double>(worst_norm) << "), t outside " << in_eps<double>(worst_outside)
                          << " eps; slerp()'s bits on " << compared << " pairs; slerp() " << in_eps<double>(worst_slerp) << " eps");
  CHECK(far_inside > 1000);
  CHECK(gram_schmidt > 10000);
  CHECK(in_eps<double>(worst_inside) <= 2);
  CHECK(in_eps<double>(worst_norm) <= 2);
  CHECK(in_eps<double>(worst_outside) <= 5);
  CHECK(in_eps<double>(worst_slerp) <= 5);
  if (HAMILTON_SSE_SLERP && !fast_math) CHECK(compared > 10000);
}

TEST_CASE("slerp's baseline form and the general form, both within 2 eps: tiny angles, 90° turns, t next to 0 and 1 (double)",
          "[slerp]") {
  check_baseline_form<double>();
}

TEST_CASE("slerp's baseline form and the general form, both within 2 eps: tiny angles, 90° turns, t next to 0 and 1 (float)",
          "[slerp]") {
  check_baseline_form<float>();
}
