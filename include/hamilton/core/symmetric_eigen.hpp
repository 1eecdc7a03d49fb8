// hamilton/core/symmetric_eigen.hpp — the dominant eigenvector of a small
// symmetric matrix by the cyclic Jacobi method.
//
// Written here rather than taken from Eigen's SelfAdjointEigenSolver so that it
// works for every scalar hamilton supports (Eigen 3.4's solver needs
// NumTraits<T>::infinity(), which Boost 1.74's Eigen bindings lack) and so that
// eigenvectors come out orthonormal to rounding, which Jacobi guarantees.
#pragma once

#include <hamilton/core/scalar.hpp>

#include <Eigen/Core>

namespace hamilton {
namespace detail {

/// The unit eigenvector of the largest eigenvalue of the symmetric N×N matrix `a`.
/// Cyclic Jacobi rotations until the off-diagonal part is negligible against the
/// diagonal (quadratic convergence: about six sweeps in double).
template <typename T, int N>
Eigen::Matrix<T, N, 1> dominant_eigenvector(Eigen::Matrix<T, N, N> a) {
  Eigen::Matrix<T, N, N> v = Eigen::Matrix<T, N, N>::Identity();
  const T eps = epsilon<T>();
  for (int sweep = 0; sweep < 64; ++sweep) {
    T off = T(0), diag = T(0);
    for (int p = 0; p < N; ++p) {
      diag += a(p, p) * a(p, p);
      for (int q = p + 1; q < N; ++q) off += a(p, q) * a(p, q);
    }
    if (!(off > eps * eps * diag)) break;  // also ends on NaN
    for (int p = 0; p < N; ++p) {
      for (int q = p + 1; q < N; ++q) {
        const T apq = a(p, q);
        if (apq == T(0)) continue;
        // Annihilate a(p, q) with the rotation (c, s): t = tan of the angle, the
        // smaller root of t² + 2θt − 1 = 0 for θ = (a_qq − a_pp) / (2 a_pq).
        const T theta = T((a(q, q) - a(p, p)) / (T(2) * apq));
        const T at = abs_value(theta);
        T t;
        if (at > T(1) / eps) {
          t = T(T(1) / (T(2) * theta));
        } else {
          t = T(T(1) / (at + square_root(T(at * at + T(1)))));
          if (theta < T(0)) t = -t;
        }
        const T c = T(T(1) / square_root(T(t * t + T(1))));
        const T s = T(t * c);
        for (int k = 0; k < N; ++k) {  // columns p and q: A ← A J
          const T akp = a(k, p), akq = a(k, q);
          a(k, p) = T(c * akp - s * akq);
          a(k, q) = T(s * akp + c * akq);
        }
        for (int k = 0; k < N; ++k) {  // rows p and q: A ← Jᵀ A
          const T apk = a(p, k), aqk = a(q, k);
          a(p, k) = T(c * apk - s * aqk);
          a(q, k) = T(s * apk + c * aqk);
        }
        a(p, q) = a(q, p) = T(0);
        for (int k = 0; k < N; ++k) {  // V ← V J
          const T vkp = v(k, p), vkq = v(k, q);
          v(k, p) = T(c * vkp - s * vkq);
          v(k, q) = T(s * vkp + c * vkq);
        }
      }
    }
  }
  int best = 0;
  for (int p = 1; p < N; ++p) {
    if (a(p, p) > a(best, best)) best = p;
  }
  Eigen::Matrix<T, N, 1> e = v.col(best);
  return e / e.norm();
}

}  // namespace detail
}  // namespace hamilton
