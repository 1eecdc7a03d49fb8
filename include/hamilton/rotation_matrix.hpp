// hamilton/rotation_matrix.hpp — unit quaternions ↔ 3×3 rotation matrices.
//
// Convention: active rotations; to_rotation_matrix(q) is the R with R v = q v q*,
// so R(q1 q2) = R(q1) R(q2). Matrices are Eigen::Matrix<T, 3, 3>. The seed's
// "Rotation to Quaternion Transformation" options 1–4 are used in their corrected
// form (docs/conventions.md, errata): q_i = ½·√(1 + t_i), the option chosen by the
// largest t_i of t0 = r11+r22+r33, t1 = r11−r22−r33, t2 = r22−r11−r33, t3 = r33−r11−r22.
#pragma once

#include <hamilton/kernels/from_rotation_matrix_avx2.hpp>
#include <hamilton/kernels/from_rotation_matrix_avx512.hpp>
#include <hamilton/core/symmetric_eigen.hpp>
#include <hamilton/kernels/rotation_matrix_sse2.hpp>
#include <hamilton/quaternion.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace hamilton {

namespace detail {
/// |q|² R(q/|q|) by the seed's formulas as printed: r11 = (w² + x²) − (y² + z²),
/// r12 = 2(xy − wz), … The diagonal in this form is measurably more accurate than
/// 1 − 2(y² + z²) (1.4 eps worst against 2.4 eps on the test suite's inputs), since it
/// inherits the rounding of |q|² ≈ 1 instead of adding to it.
template <typename T>
HAMILTON_ALWAYS_INLINE Eigen::Matrix<T, 3, 3> scaled_rotation_matrix(const Quaternion<T>& q) {
  const T& w = q.w();
  const T& x = q.x();
  const T& y = q.y();
  const T& z = q.z();
  const T ww = T(w * w), xx = T(x * x), yy = T(y * y), zz = T(z * z);
  // Off-diagonal 2(xy − wz) etc., with the 2 folded into one factor of each product
  // (exact, so the results are those of 2·(xy − wz) bit for bit).
  const T x2 = T(x + x), y2 = T(y + y), z2 = T(z + z);
  const T xy = T(x2 * y), wz = T(z2 * w), xz = T(x2 * z), wy = T(y2 * w), yz = T(y2 * z), wx = T(x2 * w);
  const T a = T(ww + xx), b = T(yy + zz), c = T(ww - xx), d = T(yy - zz);
  Eigen::Matrix<T, 3, 3> r;
  r(0, 0) = T(a - b);
  r(0, 1) = T(xy - wz);
  r(0, 2) = T(xz + wy);
  r(1, 0) = T(xy + wz);
  r(1, 1) = T(c + d);
  r(1, 2) = T(yz - wx);
  r(2, 0) = T(xz - wy);
  r(2, 1) = T(yz + wx);
  r(2, 2) = T(c - d);
  return r;
}

#if HAMILTON_SSE_PRODUCT
/// scaled_rotation_matrix for one double quaternion in baseline x86-64 builds, in pairs of
/// lanes (kernels/rotation_matrix_sse2.hpp): bit for bit the same matrix.
HAMILTON_ALWAYS_INLINE Eigen::Matrix<double, 3, 3> scaled_rotation_matrix_sse2(const Quaternion<double>& q) {
  Eigen::Matrix<double, 3, 3> r;
  scaled_rotation_matrix_sse2(q.data(), r.data());
  return r;
}
#endif
}  // namespace detail

/// The rotation matrix R of the unit quaternion q, so that R v = q v q*: the seed's
/// "Quaternion to Rotation Transformation" r11 … r33, as printed there.
/// Precondition: q is unit (assert, |‖q‖² − 1| ≤ √eps); for any non-zero q use
/// to_rotation_matrix_nonunit(). q and −q give the same matrix.
template <typename T>
HAMILTON_ALWAYS_INLINE Eigen::Matrix<T, 3, 3> to_rotation_matrix(const Quaternion<T>& q) {
  HAMILTON_ASSERT(detail::is_unit_squared_norm(q.squared_norm()),
                  "hamilton::to_rotation_matrix: q must be a unit quaternion");
#if HAMILTON_SSE_PRODUCT
  if constexpr (std::is_same_v<T, double>) return detail::scaled_rotation_matrix_sse2(q);
#endif
  return detail::scaled_rotation_matrix(q);
}

/// The rotation matrix of q/|q| for any non-zero q, without a square root: the seed's
/// formulas (which give |q|² R) times 1/|q|². Precondition: q ≠ 0 (assert).
template <typename T>
Eigen::Matrix<T, 3, 3> to_rotation_matrix_nonunit(const Quaternion<T>& q) {
  const T n2 = q.squared_norm();
  HAMILTON_ASSERT(n2 > T(0), "hamilton::to_rotation_matrix_nonunit: q must not be zero");
  const T s = T(T(1) / n2);
  return detail::scaled_rotation_matrix(q) * s;
}

namespace detail {
/// The four-branch extraction on the nine entries r_ij (0-based), writing (w, x, y, z).
/// The option is chosen by selects, so loops over it vectorise (the selects become
/// blends); in scalar code GCC turns them into branches.
///
/// Every path of from_rotation_matrix (this one, the AVX2 and AVX-512 kernels, and
/// batch::from_rotation_matrix's blocks, head and tail) performs the same IEEE operations in
/// the same order, so equal matrices give bit-identical quaternions on every path:
///  - t_i = (±r00 ± r11) ± r22 with the signs of the file comment, summed in that order
///    (t3 = (−r00 − r11) + r22), compared without the + 1;
///  - ties: the first of w, x, y, z among the largest t_i;
///  - q_k = √(1 + t_k) / 2, the others (sum or difference) · 1/(2√(1 + t_k));
///  - the sign rule: the first non-zero of w, x, y, z is positive (w > 0, or at a half turn,
///    w = ±0, the first non-zero of x, y, z). It does not depend on the option taken, so
///    even a build that rounds the t_i differently (-ffast-math may reorder their sums)
///    and breaks a tie the other way gives the same sign.
/// No multiply is followed by an add, so FMA contraction cannot change the results either.
template <typename T>
HAMILTON_ALWAYS_INLINE void quaternion_from_entries(const T& r00, const T& r01, const T& r02, const T& r10,
                                                    const T& r11, const T& r12, const T& r20, const T& r21,
                                                    const T& r22, T& w, T& x, T& y, T& z) {
  // t_i = 4 q_i² − 1 for q_i = w, x, y, z.
  const T t0 = T(T(r00 + r11) + r22);
  const T t1 = T(T(r00 - r11) - r22);
  const T t2 = T(T(r11 - r00) - r22);
  const T t3 = T(T(-r00 - r11) + r22);
  const bool b01 = t1 > t0;
  const T t01 = b01 ? t1 : t0;
  const bool b23 = t3 > t2;
  const T t23 = b23 ? t3 : t2;
  const bool hi = t23 > t01;
  const int k = hi ? (b23 ? 3 : 2) : (b01 ? 1 : 0);
  const T tk = hi ? t23 : t01;

  const T root = square_root(T(T(1) + tk));  // 2 |q_k|, in [1, 2]
  const T qk = T(root / T(2));
  const T f = T(T(1) / (T(2) * root));  // 1 / (4 q_k)

  // 4·(products of two components) from the off-diagonal entries.
  const T wx4 = T(r21 - r12), wy4 = T(r02 - r20), wz4 = T(r10 - r01);
  const T xy4 = T(r01 + r10), xz4 = T(r02 + r20), yz4 = T(r12 + r21);

  const T w0 = k == 0 ? qk : T(f * (k == 1 ? wx4 : k == 2 ? wy4 : wz4));
  const T x0 = k == 1 ? qk : T(f * (k == 0 ? wx4 : k == 2 ? xy4 : xz4));
  const T y0 = k == 2 ? qk : T(f * (k == 0 ? wy4 : k == 1 ? xy4 : yz4));
  const T z0 = k == 3 ? qk : T(f * (k == 0 ? wz4 : k == 1 ? xz4 : yz4));
  // The sign rule: the first non-zero component positive (w ≥ 0; at w = ±0, x, then y).
  const T lead = w0 != T(0) ? w0 : x0 != T(0) ? x0 : y0 != T(0) ? y0 : z0;
  const T sign = lead < T(0) ? T(-1) : T(1);
  w = T(sign * w0);
  x = T(sign * x0);
  y = T(sign * y0);
  z = T(sign * z0);
}
}  // namespace detail

/// The unit quaternion of the rotation matrix R, by the seed's four options with the
/// errata corrected: the option i with the largest t_i (t_i = 4 q_i² − 1, see the file
/// comment) gives q_i = ½√(1 + t_i) ≥ ½, and the other three come from sums and
/// differences of opposite off-diagonal entries divided by 4 q_i. On AVX-512VL or AVX2+FMA
/// targets (-march=native on such a CPU) plain double and float matrices go through a
/// branch-free kernel, 4 ns whatever the order of the inputs; elsewhere the choice is written as
/// selects, which GCC compiles into branches (fast on smoothly varying attitudes, slow to
/// mispredict on rotations in no particular order; batch::from_rotation_matrix's
/// vectorised loop has no branches).
///
/// Sign rule: the first non-zero of w, x, y, z is positive, so w ≥ 0, and at a half turn
/// (w = 0) x ≥ 0, and so on. Ties between options go to the first of w, x, y, z among the
/// largest t_i (the sign rule does not depend on the option). Every path (plain code, AVX2 and AVX-512 kernels,
/// batch::from_rotation_matrix at any index and alignment) gives bit-identical results
/// for equal matrices.
/// Precondition: R is a rotation matrix to rounding (orthonormal, det +1). Nothing is
/// checked: for data that may not be a rotation use checked_from_rotation_matrix(),
/// and for noisy measured matrices nearest_rotation().
template <typename Derived>
HAMILTON_ALWAYS_INLINE Quaternion<typename Derived::Scalar> from_rotation_matrix(const Eigen::MatrixBase<Derived>& R) {
  EIGEN_STATIC_ASSERT_MATRIX_SPECIFIC_SIZE(Derived, 3, 3)
  using T = typename Derived::Scalar;
  Quaternion<T> q;
#if HAMILTON_HAVE_AVX512VL_KERNELS || HAMILTON_HAVE_AVX2_KERNELS
  // A plain column-major 3×3 of double or float: the branch-free kernel
  // (kernels/from_rotation_matrix_avx512.hpp, or kernels/from_rotation_matrix_avx2.hpp without AVX-512VL). GCC compiles
  // the selects below into branches, which mispredict on rotations in no particular order.
  constexpr bool contiguous = (int(Derived::Flags) & Eigen::DirectAccessBit) &&
                              !(int(Derived::Flags) & Eigen::RowMajorBit) && Derived::InnerStrideAtCompileTime == 1 &&
                              Derived::OuterStrideAtCompileTime == 3;
  if constexpr (contiguous && (std::is_same_v<T, double> || std::is_same_v<T, float>)) {
#if HAMILTON_HAVE_AVX512VL_KERNELS
    detail::avx512::quaternion_from_matrix(R.derived().data(), q.data());
#else
    detail::avx2::quaternion_from_matrix(R.derived().data(), q.data());
#endif
  } else
#endif
  {
    detail::quaternion_from_entries<T>(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                                       R(2, 2), q.w(), q.x(), q.y(), q.z());
  }
  return q;
}

/// max |RᵀR − I|, entrywise: how far R is from orthonormal.
template <typename Derived>
typename Derived::Scalar orthonormality_error(const Eigen::MatrixBase<Derived>& R) {
  EIGEN_STATIC_ASSERT_MATRIX_SPECIFIC_SIZE(Derived, 3, 3)
  using T = typename Derived::Scalar;
  const Eigen::Matrix<T, 3, 3> m = R;
  const Eigen::Matrix<T, 3, 3> e = m.transpose() * m - Eigen::Matrix<T, 3, 3>::Identity();
  return e.cwiseAbs().maxCoeff();
}

/// The tolerance checked_from_rotation_matrix() uses unless told otherwise: √eps
/// (1.5e-8 for double, 3.5e-4 for float) on max |RᵀR − I|. Far above rounding; a
/// matrix that fails it is not a rotation, or is measured data for nearest_rotation().
template <typename T>
T default_orthonormality_tolerance() {
  return detail::square_root(detail::epsilon<T>());
}

/// from_rotation_matrix(R) after checking that R is a rotation: every entry finite,
/// max |RᵀR − I| ≤ tolerance and det R > 0. Throws std::invalid_argument naming
/// what failed and by how much. The result is normalised (a matrix off orthonormal by
/// up to the tolerance would give a quaternion up to about the tolerance off unit, past
/// the √eps precondition of rotate() and to_rotation_matrix()); w ≥ 0.
template <typename Derived>
Quaternion<typename Derived::Scalar> checked_from_rotation_matrix(
    const Eigen::MatrixBase<Derived>& R,
    const typename Derived::Scalar& tolerance = default_orthonormality_tolerance<typename Derived::Scalar>()) {
  EIGEN_STATIC_ASSERT_MATRIX_SPECIFIC_SIZE(Derived, 3, 3)
  using T = typename Derived::Scalar;
  const Eigen::Matrix<T, 3, 3> m = R;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (!detail::is_finite(m(i, j))) {
        std::ostringstream os;
        os << "hamilton::checked_from_rotation_matrix: entry (" << i << ", " << j << ") is not finite ("
           << m(i, j) << ")";
        throw std::invalid_argument(os.str());
      }
    }
  }
  const T err = orthonormality_error(m);
  if (detail::is_nan(tolerance) || !(err <= tolerance)) {  // a NaN tolerance accepts nothing
    std::ostringstream os;
    os << "hamilton::checked_from_rotation_matrix: matrix is not orthonormal: max |R^T R - I| = " << err
       << " exceeds the tolerance " << tolerance << " (use nearest_rotation() for noisy data)";
    throw std::invalid_argument(os.str());
  }
  const T det = T(m.col(0).dot(m.col(1).cross(m.col(2))));
  if (!(det > T(0))) {
    std::ostringstream os;
    os << "hamilton::checked_from_rotation_matrix: det R = " << det
       << ": the matrix is a reflection, not a rotation";
    throw std::invalid_argument(os.str());
  }
  const Quaternion<T> q = from_rotation_matrix(m);
  return q / q.norm();
}

/// The unit quaternion of the rotation nearest to M in the Frobenius norm, i.e. the
/// maximiser of trace(Mᵀ R(q)) over SO(3) — the same rotation as the SVD projection
/// U·diag(1, 1, det UVᵀ)·Vᵀ, without the SVD. After Bar-Itzhack (J. Guidance 23(6),
/// 2000): trace(Mᵀ R(q)) = qᵀ K q for the symmetric 4×4 K below, so q is the
/// eigenvector of K's largest eigenvalue (found by Jacobi rotations). For measured or
/// rounded matrices.
/// Sign rule: w ≥ 0 (the first non-zero component positive, as from_rotation_matrix).
/// Throws std::invalid_argument for a non-finite entry. For a
/// matrix of rank ≤ 1 the nearest rotation is not unique and one of them is returned
/// (the identity for the zero matrix). Scale invariant: M is first scaled so that its
/// largest entry is in [½, 1) (by a power of two for float, double and long double, so
/// exactly), which keeps the eigenproblem clear of overflow and underflow for every finite M.
template <typename Derived>
Quaternion<typename Derived::Scalar> nearest_rotation(const Eigen::MatrixBase<Derived>& M) {
  EIGEN_STATIC_ASSERT_MATRIX_SPECIFIC_SIZE(Derived, 3, 3)
  using T = typename Derived::Scalar;
  Eigen::Matrix<T, 3, 3> m = M;
  T largest = T(0);
  for (int i = 0; i < 9; ++i) {
    if (!detail::is_finite(m.data()[i])) {
      throw std::invalid_argument("hamilton::nearest_rotation: the matrix has a non-finite entry");
    }
    const T a = detail::abs_value(m.data()[i]);
    if (a > largest) largest = a;
  }
  if (!(largest > T(0))) return Quaternion<T>::identity();
  if constexpr (std::is_floating_point_v<T>) {
    int e = 0;
    (void)std::frexp(largest, &e);  // largest = f·2^e, f ∈ [½, 1)
    for (int i = 0; i < 9; ++i) m.data()[i] = std::ldexp(m.data()[i], -e);
  } else {
    m /= largest;
  }
  // qᵀ K q = Σ M_ij R_ij(q), written out from the seed's r11 … r33; (w, x, y, z) order.
  Eigen::Matrix<T, 4, 4> K;
  K(0, 0) = T(m(0, 0) + m(1, 1) + m(2, 2));
  K(1, 1) = T(m(0, 0) - m(1, 1) - m(2, 2));
  K(2, 2) = T(m(1, 1) - m(0, 0) - m(2, 2));
  K(3, 3) = T(m(2, 2) - m(0, 0) - m(1, 1));
  K(0, 1) = K(1, 0) = T(m(2, 1) - m(1, 2));
  K(0, 2) = K(2, 0) = T(m(0, 2) - m(2, 0));
  K(0, 3) = K(3, 0) = T(m(1, 0) - m(0, 1));
  K(1, 2) = K(2, 1) = T(m(0, 1) + m(1, 0));
  K(1, 3) = K(3, 1) = T(m(0, 2) + m(2, 0));
  K(2, 3) = K(3, 2) = T(m(1, 2) + m(2, 1));
  const Eigen::Matrix<T, 4, 1> v = detail::dominant_eigenvector<T, 4>(K);
  // The sign rule of from_rotation_matrix: the first non-zero component positive.
  const T lead = v(0) != T(0) ? v(0) : v(1) != T(0) ? v(1) : v(2) != T(0) ? v(2) : v(3);
  return Quaternion<T>(lead < T(0) ? Eigen::Matrix<T, 4, 1>(-v) : v);
}

}  // namespace hamilton
