// Test support for SLERP: a long-double reference by a different formula, q1 (q1* q2)^t,
// and pairs of ends from identical to a half turn apart, on both hemispheres.
#pragma once

#include "support/build_flags.hpp"
#include "support/reference.hpp"

#include <hamilton/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace hamilton_test {

// q1 (q1* q2)^t on the shorter arc, the power through axis and angle; inputs normalised
// in long double.
inline QuatL reference_slerp_unambiguous(QuatL a, QuatL b, LD t, bool other_arc = false) {
  a = a / a.norm();
  b = b / b.norm();
  QuatL r = a.conjugate() * b;
  if ((r.w() < 0) != other_arc) r = -r;
  const Vec3L v(r.x(), r.y(), r.z());
  const LD s = v.norm();
  const LD phi = 2 * std::atan2(s, r.w());
  const Vec3L axis = s > 0 ? Vec3L(v / s) : Vec3L(1, 0, 0);
  const LD h = t * phi / 2;
  return a * QuatL(std::cos(h), std::sin(h) * axis(0), std::sin(h) * axis(1), std::sin(h) * axis(2));
}

/// The reference, with the one ambiguity of "the shorter arc" handled: ends a half turn apart
/// (a·b = 0, up to rounding) have two arcs of equal length, and which one the code under
/// test takes depends on the sign rounding gives a·b. `candidate` picks the nearer of the two.
inline QuatL reference_slerp(const QuatL& a, const QuatL& b, LD t, const QuatL& candidate) {
  const QuatL r1 = reference_slerp_unambiguous(a, b, t);
  const LD d = a.w() * b.w() + a.x() * b.x() + a.y() * b.y() + a.z() * b.z();
  if (std::abs(d) > 1e-12L * a.norm() * b.norm()) return r1;
  // The other arc: the reference's own shorter-arc choice, made the other way.
  const QuatL r2 = reference_slerp_unambiguous(a, b, t, true);
  auto dist = [&](const QuatL& r) {
    LD m = 0;
    for (int i = 0; i < 4; ++i) m = std::max(m, std::min(std::abs(candidate[i] - r[i]), std::abs(candidate[i] + r[i])));
    return m;
  };
  return dist(r1) <= dist(r2) ? r1 : r2;
}

struct Pair {
  QuatL a, b;
};

// q1 Haar-random; q2 = ±q1 · (rotation by 10^u, u uniform in [−12, log10 π]) about a random axis.
inline std::vector<Pair> slerp_pairs(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> expo(-12, std::log10(3.141592653589793));
  std::uniform_real_distribution<double> coin(0, 1);
  std::vector<Pair> out;
  for (std::size_t i = 0; i < n; ++i) {
    const QuatL a = haar_quaternion(g);
    const LD angle = std::pow(10.0L, static_cast<LD>(expo(g)));
    const Vec3L u = random_unit_vector(g);
    QuatL b = a * QuatL(std::cos(angle / 2), std::sin(angle / 2) * u(0), std::sin(angle / 2) * u(1),
                        std::sin(angle / 2) * u(2));
    if (coin(g) < 0.5) b = -b;  // both hemispheres
    out.push_back({a, b});
  }
  // Nearly antipodal quaternions are nearly the same rotation: q2 = −q1 · tiny turn.
  for (int k = 1; k <= 17; ++k) {
    const LD e = std::pow(10.0L, -static_cast<LD>(k));
    const QuatL a = haar_quaternion(g);
    out.push_back({a, -(a * QuatL(std::cos(e), std::sin(e), 0, 0))});
    out.push_back({a, a});   // identical
    out.push_back({a, -a});  // exactly antipodal: the same rotation
  }
  // The largest rotation between the two: a half turn (θ = π/2).
  const QuatL a = haar_quaternion(g);
  out.push_back({a, a * QuatL(0, 0, 1, 0)});
  return out;
}

/// Worst errors of a SLERP function, in eps of T: ‖q − q_ref‖∞ for t uniform in [0, 1] (exact
/// 0 and 1 now and then), |‖q‖ − 1| there, and ‖q − q_ref‖∞ for |t| ≤ 2 (extrapolation).
struct SlerpErrors {
  double worst, norm, extrapolation;
};

/// The measurement behind test_slerp's accuracy test and accuracy_report's SLERP rows (the
/// same pairs and t for hamilton and Eigen): slerp(a, b, t) on slerp_pairs(n, 41), n = 10^5.
template <typename T, typename F>
SlerpErrors slerp_errors(F&& slerp, std::size_t n_pairs = 100000) {
  const std::vector<Pair> ps = slerp_pairs(n_pairs, 41);
  std::mt19937_64 g(42);
  std::uniform_real_distribution<double> U(0, 1);
  LD worst = 0, worst_norm = 0, worst_extra = 0;
  for (std::size_t n = 0; n < ps.size(); ++n) {
    const hamilton::Quaternion<T> a = to<T>(ps[n].a), b = to<T>(ps[n].b);
    T t = static_cast<T>(U(g));
    if (n % 64 == 0) t = 0;
    if (n % 64 == 1) t = 1;
    // Ends a half turn apart have two shortest arcs; the long-double reference picks the one
    // nearer the result, a choice its own comparisons make unreliably when it is built with
    // -ffast-math (they may be reordered), so those pairs are left out there.
    if (fast_math && std::abs(static_cast<double>(hamilton::dot(a, b))) < 1e-6) continue;
    const QuatL A = a.template cast<LD>(), B = b.template cast<LD>();
    const hamilton::Quaternion<T> r = slerp(a, b, t);
    worst = std::max(worst, quaternion_error(r, reference_slerp(A, B, t, r.template cast<LD>())));
    worst_norm = std::max(worst_norm, norm_error(r));
    const T tx = static_cast<T>(4 * U(g) - 2);  // |t| ≤ 2
    const hamilton::Quaternion<T> x = slerp(a, b, tx);
    worst_extra = std::max(worst_extra, quaternion_error(x, reference_slerp(A, B, tx, x.template cast<LD>())));
  }
  return {in_eps<T>(worst), in_eps<T>(worst_norm), in_eps<T>(worst_extra)};
}

}  // namespace hamilton_test
