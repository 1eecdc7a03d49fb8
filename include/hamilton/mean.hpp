// hamilton/mean.hpp — the mean of rotations.
//
// mean: the chordal L2 mean of Markley, Cheng, Crassidis & Oshman, "Averaging quaternions"
// (J. Guidance 30(4), 2007): the unit q maximising Σ wᵢ (qᵢ·q)², i.e. the eigenvector of the
// largest eigenvalue of M = Σ wᵢ qᵢ qᵢᵀ / |qᵢ|² — the rotation minimising the weighted sum of
// squared Frobenius distances Σ wᵢ ‖R(q) − R(qᵢ)‖², indifferent to each qᵢ's sign (qᵢ and −qᵢ
// give the same qᵢ qᵢᵀ), one pass over the data (the 10 sums of M) and a 4×4 eigenproblem.
// scipy's Rotation.mean is the same estimator.
//
// geodesic_mean: the Karcher (Riemannian L2) mean, minimising Σ wᵢ θ(q, qᵢ)², by the fixed-
// point iteration q ← q Exp(Σ wᵢ Log(q* qᵢ) / Σ wᵢ) from the chordal mean until the step is
// below rounding. For rotations within a quarter turn of each other the two means differ by
// O(spread³) and the iteration converges linearly.
#pragma once

#include <hamilton/quaternion.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/tangent.hpp>
#include <hamilton/core/symmetric_eigen.hpp>
#include <hamilton/dispatch.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace hamilton {

namespace detail {

template <typename T>
void check_mean_input(const Quaternion<T>* q, std::size_t n, const T* weights, const char* who) {
  if (n == 0) throw std::invalid_argument(std::string(who) + ": no rotations to average");
  if (q == nullptr) throw std::invalid_argument(std::string(who) + ": null rotations");
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) {
    const T wi = weights ? weights[i] : T(1);
    if (!is_finite(wi) || wi < T(0)) {
      std::ostringstream m;
      m << who << ": weight " << i << " is " << wi << " (weights must be finite and non-negative)";
      throw std::invalid_argument(m.str());
    }
    any = any || wi > T(0);
    bool finite = true;
    for (int k = 0; k < 4; ++k) finite = finite && is_finite(q[i][k]);
    if (!finite || !(q[i].squared_norm() > T(0))) {
      std::ostringstream m;
      m << who << ": rotation " << i << " is " << (finite ? "zero" : "not finite");
      throw std::invalid_argument(m.str());
    }
  }
  if (!any) throw std::invalid_argument(std::string(who) + ": all weights are zero");
}

/// The ten sums of M = Σ wᵢ qᵢ qᵢᵀ/|qᵢ|² (upper triangle, row by row), and the smallest weight.
/// Each term is Eigen's outer product of fixed-size 4-vectors (SIMD across the entries of M);
/// the weights' minimum in a pass of its own. With `robust`, each qᵢ is first scaled by its
/// largest component (for |qᵢ|² that would over- or underflow). Float and double take
/// mean_sums_lanes below unless robust.
template <typename T, bool Weighted, bool Robust>
void mean_sums(const Quaternion<T>* q, std::size_t n, const T* weights, T (&s)[10], T& smallest_weight) {
  using Vector4 = Eigen::Matrix<T, 4, 1>;
  using Matrix4 = Eigen::Matrix<T, 4, 4>;
  Matrix4 acc = Matrix4::Zero();
  T low = T(1);
  for (std::size_t i = 0; i < n; ++i) {
    Vector4 v(q[i].w(), q[i].x(), q[i].y(), q[i].z());
    if constexpr (Robust) {
      const T m = v.cwiseAbs().maxCoeff();
      if (m > T(0) && is_finite(m)) v /= m;
    }
    T wi = T(1);
    if constexpr (Weighted) wi = weights[i];
    const T k = T(wi / v.squaredNorm());
    acc.noalias() += (k * v) * v.transpose();
  }
  if constexpr (Weighted) {
    for (std::size_t i = 0; i < n; ++i) low = weights[i] < low ? weights[i] : low;
  }
  smallest_weight = low;
  int e = 0;
  for (int r = 0; r < 4; ++r)
    for (int c = r; c < 4; ++c) s[e++] = acc(r, c);
}

/// mean_sums for float and double: eight partial sums per entry (rotation i in lane i mod 8),
/// plain code that the compiler vectorises across rotations in each dispatched clone
/// (dispatch.hpp: AVX-512 8 lanes, AVX2 4, the build's own target otherwise), the sums'
/// order the same in every clone; 3–8× the per-rotation Eigen form, and memory-bound with AVX-512.
template <typename T, bool Weighted>
HAMILTON_ALWAYS_INLINE void mean_sums_lanes(const Quaternion<T>* q, std::size_t n, const T* weights, T (&s)[10],
                                            T& smallest_weight) {
  constexpr std::size_t L = 8;
  T acc[10][L] = {};
  T low[L];
  for (std::size_t j = 0; j < L; ++j) low[j] = T(1);
  const auto add = [&](std::size_t i, std::size_t j) HAMILTON_LAMBDA_INLINE {
    const T w = q[i].w(), x = q[i].x(), y = q[i].y(), z = q[i].z();
    T wi = T(1);
    if constexpr (Weighted) wi = weights[i];
    low[j] = wi < low[j] ? wi : low[j];
    const T k = T(wi / T(w * w + x * x + y * y + z * z));
    const T kw = T(k * w), kx = T(k * x), ky = T(k * y), kz = T(k * z);
    acc[0][j] += kw * w;
    acc[1][j] += kw * x;
    acc[2][j] += kw * y;
    acc[3][j] += kw * z;
    acc[4][j] += kx * x;
    acc[5][j] += kx * y;
    acc[6][j] += kx * z;
    acc[7][j] += ky * y;
    acc[8][j] += ky * z;
    acc[9][j] += kz * z;
  };
  std::size_t i = 0;
  for (; i + L <= n; i += L) {
    for (std::size_t j = 0; j < L; ++j) add(i + j, j);
  }
  for (std::size_t j = 0; i < n; ++i, ++j) add(i, j);
  for (int e = 0; e < 10; ++e) {
    T t = T(0);
    for (std::size_t j = 0; j < L; ++j) t += acc[e][j];
    s[e] = t;
  }
  smallest_weight = low[0];
  for (std::size_t j = 1; j < L; ++j) smallest_weight = low[j] < smallest_weight ? low[j] : smallest_weight;
}

template <typename T, bool Robust>
void mean_sums(const Quaternion<T>* q, std::size_t n, const T* weights, T (&s)[10], T& smallest_weight) {
  if constexpr (!Robust && (std::is_same_v<T, double> || std::is_same_v<T, float>)) {
    if (weights) {
      dispatched([&]() HAMILTON_LAMBDA_INLINE { mean_sums_lanes<T, true>(q, n, weights, s, smallest_weight); });
    } else {
      dispatched([&]() HAMILTON_LAMBDA_INLINE { mean_sums_lanes<T, false>(q, n, weights, s, smallest_weight); });
    }
    return;
  }
  if (weights) {
    mean_sums<T, true, Robust>(q, n, weights, s, smallest_weight);
  } else {
    mean_sums<T, false, Robust>(q, n, weights, s, smallest_weight);
  }
}

}  // namespace detail

/// The weighted chordal L2 mean of n rotations (see the top of this file), w ≥ 0. weights
/// may be null (all 1). The qᵢ need not be unit or on one hemisphere (each enters as qᵢ/|qᵢ|,
/// and its sign does not matter). For rotations spread so widely that M's two largest
/// eigenvalues coincide (e.g. two rotations a half turn apart, equally weighted) the mean is
/// not unique and one of the candidates is returned. Throws std::invalid_argument for n = 0,
/// negative or non-finite weights, all weights zero, or a zero or non-finite quaternion.
/// One pass over the data: the checks ride on the sums (a bad input makes them non-finite or
/// the smallest weight negative), and only then is the input examined for the message.
template <typename T>
Quaternion<T> mean(const Quaternion<T>* q, std::size_t n, const T* weights = nullptr) {
  const char* who = "hamilton::mean";
  if (n == 0) throw std::invalid_argument(std::string(who) + ": no rotations to average");
  if (q == nullptr) throw std::invalid_argument(std::string(who) + ": null rotations");
  T s[10];
  T smallest_weight;
  detail::mean_sums<T, false>(q, n, weights, s, smallest_weight);
  const auto sound = [&] {
    for (const T& x : s) {
      if (!detail::is_finite(x)) return false;
    }
    return smallest_weight >= T(0) && T(s[0] + s[4] + s[7] + s[9]) > T(0);
  };
  if (!sound()) {
    detail::check_mean_input(q, n, weights, who);  // throws for bad input
    // Sound input whose squares over- or underflowed: again with each q scaled first.
    detail::mean_sums<T, true>(q, n, weights, s, smallest_weight);
  }
  Eigen::Matrix<T, 4, 4> m;
  m << s[0], s[1], s[2], s[3], s[1], s[4], s[5], s[6], s[2], s[5], s[7], s[8], s[3], s[6], s[8], s[9];
  // (The sums are at most Σ wᵢ: scaled by their trace, the eigenproblem is clear of overflow.)
  const T scale = T(s[0] + s[4] + s[7] + s[9]);
  const Eigen::Matrix<T, 4, 1> v = detail::dominant_eigenvector<T, 4>(Eigen::Matrix<T, 4, 4>(m / scale));
  const Quaternion<T> r(v);
  return r.w() < T(0) ? Quaternion<T>(-r) : r;
}

/// mean() of a vector of rotations; weights empty (all 1) or one per rotation.
template <typename T>
Quaternion<T> mean(const std::vector<Quaternion<T>>& q, const std::vector<T>& weights = {}) {
  if (!weights.empty() && weights.size() != q.size()) {
    std::ostringstream m;
    m << "hamilton::mean: " << weights.size() << " weights for " << q.size() << " rotations";
    throw std::invalid_argument(m.str());
  }
  return mean(q.data(), q.size(), weights.empty() ? nullptr : weights.data());
}

/// The weighted geodesic (Karcher) mean: the minimiser of Σ wᵢ θ(q, qᵢ)², θ the rotation
/// angle between (see the top of this file), from the chordal mean by at most
/// `max_iterations` steps q ← q Exp(Σ wᵢ Log(q* qᵢ/|qᵢ|) / Σ wᵢ) (each Log on the shorter arc,
/// so signs do not matter), stopping when the step is below 4 eps (or stops shrinking below
/// 256 eps, the rounding of the sum for widely spread rotations). Well defined when the
/// rotations lie within a ball of radius π/2 (then unique); beyond, a local minimiser.
/// Throws as mean(), and std::runtime_error if it has not converged after max_iterations
/// (rotations too widely spread).
template <typename T>
Quaternion<T> geodesic_mean(const std::vector<Quaternion<T>>& q, const std::vector<T>& weights = {},
                            int max_iterations = 100) {
  Quaternion<T> m = mean(q, weights);
  T total = T(0);
  for (std::size_t i = 0; i < q.size(); ++i) total += weights.empty() ? T(1) : weights[i];
  std::vector<Quaternion<T>> unit(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) unit[i] = q[i].normalized();
  const T tol = T(4) * detail::epsilon<T>();
  T previous = std::numeric_limits<T>::infinity();
  for (int it = 0; it < max_iterations; ++it) {
    Eigen::Matrix<T, 3, 1> step = Eigen::Matrix<T, 3, 1>::Zero();
    for (std::size_t i = 0; i < q.size(); ++i) {
      step += (weights.empty() ? T(1) : weights[i]) * minus_right(unit[i], m);
    }
    step /= total;
    const T size = step.norm();
    // Converged: the step below 4 eps, or no longer shrinking once at the level of the
    // rounding of the sum (a step that grows from there is rounding, not descent).
    const bool stalled = size >= previous && size <= T(64) * tol;
    if (!stalled) m = plus_right(m, step).normalized();
    if (size <= tol || stalled) return m.w() < T(0) ? Quaternion<T>(-m) : m;
    previous = size;
  }
  throw std::runtime_error("hamilton::geodesic_mean: no convergence (the rotations are spread too widely)");
}

}  // namespace hamilton
