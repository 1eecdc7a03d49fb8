// hamilton/alignment.hpp — rotations from vector data: the rotation taking one direction to
// another, Wahba's problem (align_vectors) and point-set registration (align_points).
//
// Convention: every result maps the second set onto the first, a ≈ R b (scipy's
// Rotation.align_vectors(a, b)), R = R(rotation) an active rotation.
//
// align_vectors minimises L(R) = ½ Σ wᵢ |aᵢ − R bᵢ|² = const − tr(Bᵀ R) with the attitude
// profile matrix B = Σ wᵢ aᵢ bᵢᵀ. Where det B > 0 and B is well conditioned (the common case)
// the optimum is B's orthogonal polar factor, found by Higham's Newton iteration
// (detail::polar_rotation); otherwise by Davenport's q-method: tr(Bᵀ R(q)) = qᵀ K q for a
// symmetric 4×4 K, q its dominant eigenvector, the computation of nearest_rotation(B)
// (rotation_matrix.hpp), which needs no SVD and no det-sign fix. Either is followed by one
// Newton step on tr(Bᵀ R) (detail::refine_wahba). align_points adds the weighted centroids and
// an optional scale (Umeyama 1991).
#pragma once

#include <hamilton/quaternion.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/rotation_matrix.hpp>
#include <hamilton/tangent.hpp>

#include <Eigen/Core>
#include <Eigen/LU>

#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace hamilton {

namespace detail {

/// The unit vector of v, or std::invalid_argument naming `what` for a zero or non-finite v.
template <typename T>
Eigen::Matrix<T, 3, 1> checked_direction(const Eigen::Matrix<T, 3, 1>& v, const char* what) {
  if (!is_finite(v.x()) || !is_finite(v.y()) || !is_finite(v.z())) {
    throw std::invalid_argument(std::string(what) + " has a non-finite component");
  }
  const T m = v.cwiseAbs().maxCoeff();
  if (!(m > T(0))) throw std::invalid_argument(std::string(what) + " is the zero vector: it has no direction");
  if constexpr (std::is_floating_point_v<T>) {
    constexpr T hi = power_of_two<T>(std::numeric_limits<T>::max_exponent / 4);
    if (m <= hi && m >= T(1) / hi) return v / v.norm();  // the squares are safe
  }
  // Else scaled by the power of two of m (PowerOfTwoScale: exact, and no denormal factor
  // under -ffast-math).
  const PowerOfTwoScale<T> k(m);
  const Eigen::Matrix<T, 3, 1> u(k.down(v.x()), k.down(v.y()), k.down(v.z()));
  return u / u.norm();
}

/// A unit vector perpendicular to unit u, chosen deterministically: u × e for the coordinate
/// axis e along which u is smallest (the first such axis on ties), normalised.
template <typename T>
Eigen::Matrix<T, 3, 1> perpendicular(const Eigen::Matrix<T, 3, 1>& u) {
  int k = 0;
  for (int i = 1; i < 3; ++i) {
    if (abs_value(u(i)) < abs_value(u(k))) k = i;
  }
  const Eigen::Matrix<T, 3, 1> p = cross(u, Eigen::Matrix<T, 3, 1>(Eigen::Matrix<T, 3, 1>::Unit(k)));
  return p / p.norm();
}

}  // namespace detail

/// The smallest rotation taking the direction of u to that of v: angle θ = the angle between
/// them, axis u × v. Stable everywhere: cos(θ/2) and sin(θ/2) from |û + v̂| and |û − v̂| (no
/// acos and no 1 + û·v̂; accurate at 0 and π); the axis made exactly perpendicular to û (near
/// the half turn, where u × v is tiny and rounded, it decides where û goes); for antipodal
/// u, v (u × v = 0) a half turn about detail::perpendicular(û), deterministic, w = 0. Any
/// finite non-zero u, v (scaled where their squares would over- or underflow). Throws
/// std::invalid_argument for a zero or non-finite u or v.
template <typename DerivedU, typename DerivedV>
Quaternion<typename DerivedU::Scalar> from_two_vectors(const Eigen::MatrixBase<DerivedU>& u,
                                                       const Eigen::MatrixBase<DerivedV>& v) {
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(DerivedU, 3)
  EIGEN_STATIC_ASSERT_VECTOR_SPECIFIC_SIZE(DerivedV, 3)
  using T = typename DerivedU::Scalar;
  static_assert(std::is_same_v<T, typename DerivedV::Scalar>, "hamilton::from_two_vectors: u and v of one scalar type");
  const Eigen::Matrix<T, 3, 1> a = detail::checked_direction(Eigen::Matrix<T, 3, 1>(u), "hamilton::from_two_vectors: u");
  const Eigen::Matrix<T, 3, 1> b = detail::checked_direction(Eigen::Matrix<T, 3, 1>(v), "hamilton::from_two_vectors: v");
  // |û + v̂| = 2 cos(θ/2) and |û − v̂| = 2 sin(θ/2), each to a few ulp absolutely (no acos, no
  // 1 + û·v̂ that cancels near the half turn): the half-angle cosine and sine without trig.
  const T c = (a + b).norm(), s = (a - b).norm();
  Eigen::Matrix<T, 3, 1> axis = detail::cross(a, b);
  axis -= axis.dot(a) * a;
  // (Near the half turn or for nearly parallel û, v̂ the axis can be tiny, its squares denormal:
  // scaled by its largest component first.)
  // Below 2 eps the cross product is rounding (with FMA contraction exactly antipodal inputs
  // leave a residue of any direction): û and v̂ are parallel or antipodal to within ~3.5 eps.
  const T m = axis.cwiseAbs().maxCoeff();
  if (m > T(2) * detail::epsilon<T>()) {
    axis /= m;
    axis /= axis.norm();
  } else if (s > c) {  // antipodal to rounding: a half turn about a perpendicular
    const Eigen::Matrix<T, 3, 1> p = detail::perpendicular(a);
    return Quaternion<T>(T(0), p.x(), p.y(), p.z());
  } else {  // parallel: the identity
    return Quaternion<T>::identity();
  }
  using std::sqrt;
  const T h = T(sqrt(T(c * c + s * s)));  // 2 to rounding
  const T sh = T(s / h);
  return Quaternion<T>(T(c / h), T(sh * axis.x()), T(sh * axis.y()), T(sh * axis.z()));
}

/// The result of align_vectors: rotation (a ≈ R b), the weighted residuals and the
/// sensitivity of the estimate.
template <typename T>
struct VectorAlignment {
  Quaternion<T> rotation;  ///< q with R(q) the optimal rotation, w ≥ 0
  /// √(Σ wᵢ |aᵢ − R bᵢ|²) (scipy's "rssd", √(2 L_min)), summed from the residuals themselves.
  T rssd;
  /// √(Σ wᵢ |aᵢ − R bᵢ|² / Σ wᵢ), the weighted RMS residual (over the finite weights).
  T rms;
  /// The sensitivity matrix (scipy's): mean(w) H⁻¹ for H the Hessian of L in a rotation
  /// vector error in frame A (a ≈ Exp(φ) R b). With independent errors of variance σᵢ² ∝ 1/wᵢ
  /// in the aᵢ, the covariance of φ is this times the harmonic mean of the σᵢ². Infinite for a
  /// single pair (the rotation about it is not determined; all vectors on one line give huge
  /// entries); NaN with an infinite weight (not computed).
  Eigen::Matrix<T, 3, 3> covariance;
};

namespace detail {

/// Throws std::invalid_argument, with a message naming what and where, for sizes that differ,
/// no pairs, a non-finite component (of pairs of weight 0 too unless examine_unweighted is
/// false: align_vectors leaves them out), or a NaN or negative weight.
template <typename T>
void check_alignment_input(const std::vector<Eigen::Matrix<T, 3, 1>>& a, const std::vector<Eigen::Matrix<T, 3, 1>>& b,
                           const std::vector<T>& weights, const char* who, bool examine_unweighted = true) {
  if (a.size() != b.size()) {
    std::ostringstream m;
    m << who << ": a has " << a.size() << " vectors and b " << b.size();
    throw std::invalid_argument(m.str());
  }
  if (a.empty()) throw std::invalid_argument(std::string(who) + ": no vectors to align");
  if (!weights.empty() && weights.size() != a.size()) {
    std::ostringstream m;
    m << who << ": " << weights.size() << " weights for " << a.size() << " vector pairs";
    throw std::invalid_argument(m.str());
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    const bool examined = examine_unweighted || weights.empty() || weights[i] > T(0);
    for (int k = 0; k < 3 && examined; ++k) {
      if (!is_finite(a[i](k)) || !is_finite(b[i](k))) {
        std::ostringstream m;
        m << who << ": vector pair " << i << " has a non-finite component";
        throw std::invalid_argument(m.str());
      }
    }
    if (!weights.empty() && (is_nan(weights[i]) || weights[i] < T(0))) {
      std::ostringstream m;
      m << who << ": weight " << i << " is " << weights[i] << " (weights must be non-negative)";
      throw std::invalid_argument(m.str());
    }
  }
}

/// The rotation about unit n maximising Σ wᵢ aᵢ · R cᵢ: angle atan2(Σ w a·(n × c), Σ w (a·c −
/// (n·a)(n·c))) (the weighted sum is A cos α + B sin α + const).
template <typename T>
Quaternion<T> best_rotation_about(const Eigen::Matrix<T, 3, 1>& n, const std::vector<Eigen::Matrix<T, 3, 1>>& a,
                                  const std::vector<Eigen::Matrix<T, 3, 1>>& c, const std::vector<T>& w,
                                  std::size_t skip) {
  T sc = T(0), ss = T(0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const T wi = w.empty() ? T(1) : w[i];
    if (i == skip || !(wi > T(0))) continue;  // (pairs of weight 0 are left out, components unexamined)
    ss += wi * a[i].dot(cross(n, c[i]));
    sc += wi * (a[i].dot(c[i]) - n.dot(a[i]) * n.dot(c[i]));
  }
  if (ss == T(0) && sc == T(0)) return Quaternion<T>::identity();
  return from_axis_angle(n, arc_tangent2(ss, sc));
}

/// The rotation maximising tr(Bᵀ R) when det B > 0: then it is B's orthogonal polar factor
/// U Vᵀ, found by Higham's scaled Newton iteration X ← (ζ X + X⁻ᵀ/ζ)/2 (quadratic convergence;
/// a handful of 3×3 cofactor inverses rather than the 4×4 eigenproblem). Returns
/// false, leaving the q-method to nearest_rotation, where B is far from well conditioned
/// (det B ≤ 10⁻⁶ ‖B‖³: planar or nearly collinear sets, a reflection-like B from very noisy
/// data) or the iteration has not settled in 12 steps. The result is then refined by
/// refine_wahba as the q-method's is.
template <typename T>
bool polar_rotation(const Eigen::Matrix<T, 3, 3>& B, Quaternion<T>& q) {
  using Matrix3 = Eigen::Matrix<T, 3, 3>;
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  using std::abs;
  using std::cbrt;
  const T size = B.norm();
  if (!(size > T(0)) || !is_finite(size)) return false;
  Matrix3 X = B / size;
  for (int it = 0; it < 12; ++it) {
    // X⁻ᵀ = cof(X)/det X, the cofactor rows the cross products of X's rows.
    const Vector3 r0 = X.row(0).transpose(), r1 = X.row(1).transpose(), r2 = X.row(2).transpose();
    Matrix3 cof;
    cof.row(0) = cross(r1, r2).transpose();
    cof.row(1) = cross(r2, r0).transpose();
    cof.row(2) = cross(r0, r1).transpose();
    const T det = r0.dot(cof.row(0).transpose());
    if (it == 0 && !(det > T(1e-6))) return false;  // (‖X‖ = 1: det ≤ 10⁻⁶ ill-conditioned or det < 0)
    // Determinant scaling ζ = |det X|^(−1/3) while far from converged (Higham 1986).
    const T zeta = it < 2 ? T(T(1) / cbrt(abs(det))) : T(1);
    const Matrix3 next = (zeta * X + cof / (zeta * det)) / T(2);
    const T change = (next - X).cwiseAbs().maxCoeff();
    X = next;
    // Quadratic convergence: after a change of 10⁻⁵ X is within ~10⁻¹⁰ of the polar factor,
    // which refine_wahba's Newton step then takes to rounding.
    if (change <= T(1e-5)) {
      const Quaternion<T> r = from_rotation_matrix(X);  // (X orthogonal to ~10⁻¹⁰: r unit after scaling)
      q = r / r.norm();
      return true;
    }
  }
  return false;
}

/// One Newton step for max tr(Bᵀ R) from the q-method's R = R(q): with M = Rᵀ B and
/// S = sym(M), tr(Bᵀ R Exp(δ)) ≈ tr(M) + 2 vee(M)·δ − ½ δᵀ (tr(S) I − S) δ, so δ = H⁻¹ 2 vee(M).
/// The eigenvector of K carries a rounding error of eps ‖K‖ over K's eigen-gap, several times
/// the SVD's for poorly conditioned data (nearly collinear vectors: 7·10⁻¹¹ rad against the
/// SVD's 1.4·10⁻¹¹); the step takes it to that of the gradient, 2·10⁻¹² there. Skipped where H
/// is not positive definite (a rotation not determined about some axis) or the step is not a
/// rounding-sized correction.
template <typename T>
Quaternion<T> refine_wahba(const Quaternion<T>& q, const Eigen::Matrix<T, 3, 3>& B) {
  using Matrix3 = Eigen::Matrix<T, 3, 3>;
  const Matrix3 M = to_rotation_matrix(q).transpose() * B;
  const Matrix3 S = (M + M.transpose()) / T(2);
  const Matrix3 H = S.trace() * Matrix3::Identity() - S;
  // Positive definite: the leading minors (Sylvester), relative to H's scale.
  const T scale = H.cwiseAbs().maxCoeff();
  const T m1 = H(0, 0), m2 = H(0, 0) * H(1, 1) - H(0, 1) * H(1, 0), m3 = H.determinant();
  if (!(scale > T(0)) || !(m1 > T(0) && m2 > T(0) && m3 > T(0))) return q;
  const Eigen::Matrix<T, 3, 1> delta = H.inverse() * (T(2) * vee(M));
  using std::sqrt;
  if (!(delta.norm() <= sqrt(epsilon<T>()))) return q;
  const Quaternion<T> r = plus_right(q, delta);
  return r / r.norm();
}

}  // namespace detail

/// The rotation R minimising Σ wᵢ |aᵢ − R bᵢ|² (Wahba's problem): B's polar factor or
/// Davenport's q-method, then a Newton step (see the top of this file).
///
/// - weights empty: all 1. Weights must be non-negative; the vectors need not be unit (a
///   vector's length weighs it as well, as in scipy). Pairs of weight 0 are left out entirely
///   (their components are not examined).
/// - One pair, or a single pair of non-zero weight: the smallest rotation taking bᵢ to aᵢ's
///   direction (from_two_vectors).
/// - One infinite weight (the "primary" pair, scipy ≥ 1.11): that pair aligned exactly in
///   direction, the rest best-fit by the rotation about it.
/// Throws std::invalid_argument for no pairs, sizes that differ, negative, NaN or all-zero
/// weights, more than one infinite weight, non-finite components, or a zero primary vector.
template <typename T>
VectorAlignment<T> align_vectors(const std::vector<Eigen::Matrix<T, 3, 1>>& a, const std::vector<Eigen::Matrix<T, 3, 1>>& b,
                                 const std::vector<T>& weights = {}) {
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  using Matrix3 = Eigen::Matrix<T, 3, 3>;
  const char* who = "hamilton::align_vectors";
  // The sizes here; the components' finiteness rides on the sums below (a non-finite component
  // makes B or the residual non-finite, and only then is the input examined for the message).
  if (a.size() != b.size() || a.empty() || (!weights.empty() && weights.size() != a.size())) {
    detail::check_alignment_input(a, b, weights, who);
  }
  const std::size_t n = a.size();
  const auto w = [&](std::size_t i) { return weights.empty() ? T(1) : weights[i]; };
  // One pass for B = Σ wᵢ aᵢ bᵢᵀ and the weights' sum, minimum and non-zero count (no call in
  // the loop: the sums stay in registers). An infinite, NaN or negative weight, or a non-finite
  // component, shows in them; only then are the weights scanned one by one.
  Matrix3 B = Matrix3::Zero();
  std::size_t infinite = n, nonzero = 0, last_nonzero = 0;
  T total = T(0), low = T(1);
  for (std::size_t i = 0; i < n; ++i) {
    const T wi = w(i);
    if (wi > T(0)) B.noalias() += wi * (a[i] * b[i].transpose());  // (zero weights: ignored, even if a bᵀ overflows)
    total += wi;
    low = wi < low ? wi : low;
    nonzero += wi > T(0) ? 1 : 0;
    last_nonzero = wi > T(0) ? i : last_nonzero;
  }
  if (!detail::is_finite(total) || !detail::is_finite(B.sum()) || low < T(0)) {
    std::size_t infinities = 0;
    bool bad = false;
    total = T(0);
    for (std::size_t i = 0; i < n; ++i) {
      const T wi = w(i);
      bad = bad || detail::is_nan(wi) || wi < T(0);
      if (!detail::is_finite(wi)) {
        ++infinities;
        infinite = i;
      } else {
        total += wi;
      }
    }
    if (bad) detail::check_alignment_input(a, b, weights, who, false);
    if (infinities > 1) throw std::invalid_argument(std::string(who) + ": more than one infinite weight");
    if (infinite == n) {
      detail::check_alignment_input(a, b, weights, who, false);  // a non-finite component throws
      throw std::invalid_argument(std::string(who) + ": the products w a bᵀ overflow (scale the vectors down)");
    }
    B.setZero();  // (not used with an infinite weight: no covariance)
  }
  if (nonzero == 0) throw std::invalid_argument(std::string(who) + ": all weights are zero");

  VectorAlignment<T> out;
  if (infinite != n) {
    const Quaternion<T> q0 = from_two_vectors(b[infinite], a[infinite]);
    std::vector<Vector3> c(n);
    for (std::size_t i = 0; i < n; ++i) c[i] = rotate(q0, b[i]);
    const Vector3 axis = detail::checked_direction(a[infinite], who);
    out.rotation = detail::best_rotation_about(axis, a, c, weights, infinite) * q0;
    // (B was not formed here, so a non-finite component of a weighted pair, or sums that
    // overflow, first show in the rotation.)
    if (!detail::is_finite(out.rotation.w() + out.rotation.x() + out.rotation.y() + out.rotation.z())) {
      detail::check_alignment_input(a, b, weights, who, false);
      throw std::invalid_argument(std::string(who) + ": the weighted sums about the primary vector overflow (scale the vectors or weights down)");
    }
  } else if (nonzero == 1) {
    out.rotation = from_two_vectors(b[last_nonzero], a[last_nonzero]);
  } else {
    Quaternion<T> q0;
    if (!detail::polar_rotation(B, q0)) q0 = nearest_rotation(B);
    out.rotation = detail::refine_wahba(q0, B);
  }
  if (out.rotation.w() < T(0)) out.rotation = -out.rotation;

  // Residuals from the vectors (not Σ w(|a|² + |b|²) − 2 tr(Bᵀ R), which cancels for good fits),
  // and the Hessian of L at the optimum in a frame-A rotation vector: Σ wᵢ ((aᵢ·cᵢ) I −
  // (aᵢ cᵢᵀ + cᵢ aᵢᵀ)/2), cᵢ = R bᵢ, i.e. tr(S) I − S for S = sym(B Rᵀ).
  const Matrix3 R = to_rotation_matrix(out.rotation);
  T sum = T(0);
  for (std::size_t i = 0; i < n; ++i) {
    if (i != infinite && w(i) > T(0)) sum += w(i) * (a[i] - R * b[i]).squaredNorm();
  }
  if (!detail::is_finite(sum)) detail::check_alignment_input(a, b, weights, who, false);
  const Matrix3 M = B * R.transpose();  // Σ wᵢ aᵢ (R bᵢ)ᵀ
  using std::sqrt;
  out.rssd = sqrt(sum);
  out.rms = total > T(0) ? T(sqrt(sum / total)) : T(0);
  const Matrix3 S = (M + M.transpose()) / T(2);
  const Matrix3 H = S.trace() * Matrix3::Identity() - S;
  const T mean_weight = T(total / T(n));
  const T det = H.determinant();
  if (infinite != n) {
    out.covariance = Matrix3::Constant(std::numeric_limits<T>::quiet_NaN());
  } else if (nonzero > 1 && detail::abs_value(det) > T(0)) {
    out.covariance = mean_weight * H.inverse();
  } else {
    out.covariance = Matrix3::Constant(std::numeric_limits<T>::infinity());
  }
  return out;
}

/// The result of align_points: a ≈ scale R b + translation.
template <typename T>
struct PointAlignment {
  Quaternion<T> rotation;             ///< w ≥ 0
  Eigen::Matrix<T, 3, 1> translation;  ///< in a's frame
  T scale;                            ///< 1 unless asked for
  T rms;                              ///< √(Σ wᵢ |aᵢ − (s R bᵢ + t)|² / Σ wᵢ)
};

/// The similarity (or rigid motion, scale = false) minimising Σ wᵢ |aᵢ − (s R bᵢ + t)|²
/// (Kabsch; Umeyama 1991 with the scale): the weighted centroids ā, b̄, R the optimal
/// rotation of the centred sets (computed as align_vectors'), s = Σ wᵢ (aᵢ − ā)·R(bᵢ − b̄) / Σ wᵢ |bᵢ − b̄|²
/// (the best scale for that R; positive for any sensible data), t = ā − s R b̄. At least
/// three points not on one line fix the rotation (else one of the optimal ones is returned).
/// Throws std::invalid_argument as align_vectors does; weights must be finite.
template <typename T>
PointAlignment<T> align_points(const std::vector<Eigen::Matrix<T, 3, 1>>& a, const std::vector<Eigen::Matrix<T, 3, 1>>& b,
                               const std::vector<T>& weights = {}, bool scale = false) {
  using Vector3 = Eigen::Matrix<T, 3, 1>;
  using Matrix3 = Eigen::Matrix<T, 3, 3>;
  const char* who = "hamilton::align_points";
  detail::check_alignment_input(a, b, weights, who);
  const std::size_t n = a.size();
  const auto w = [&](std::size_t i) { return weights.empty() ? T(1) : weights[i]; };
  T total = T(0);
  Vector3 ca = Vector3::Zero(), cb = Vector3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    if (!detail::is_finite(w(i))) throw std::invalid_argument(std::string(who) + ": weights must be finite");
    total += w(i);
    ca += w(i) * a[i];
    cb += w(i) * b[i];
  }
  if (!(total > T(0))) throw std::invalid_argument(std::string(who) + ": all weights are zero");
  ca /= total;
  cb /= total;
  Matrix3 B = Matrix3::Zero();
  T sb = T(0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vector3 da = a[i] - ca, db = b[i] - cb;
    B.noalias() += w(i) * (da * db.transpose());
    sb += w(i) * db.squaredNorm();
  }
  PointAlignment<T> out;
  Quaternion<T> q0;
  if (!detail::polar_rotation(B, q0)) q0 = nearest_rotation(B);
  out.rotation = detail::refine_wahba(q0, B);
  if (out.rotation.w() < T(0)) out.rotation = -out.rotation;
  const Matrix3 R = to_rotation_matrix(out.rotation);
  out.scale = T(1);
  if (scale && sb > T(0)) out.scale = T((B.transpose() * R).trace() / sb);  // Σ w da·R db = tr(Bᵀ R)
  out.translation = ca - out.scale * (R * cb);
  T sum = T(0);
  for (std::size_t i = 0; i < n; ++i) sum += w(i) * (a[i] - (out.scale * (R * b[i]) + out.translation)).squaredNorm();
  using std::sqrt;
  out.rms = sqrt(sum / total);
  return out;
}

}  // namespace hamilton
