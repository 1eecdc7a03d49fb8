// hamilton/product_matrices.hpp — the seed's 4×4 product matrices C_q and C̄_q.
//
// Both act on coefficient vectors in hamilton's order (w, x, y, z).
#pragma once

#include <hamilton/quaternion.hpp>

#include <Eigen/Core>

namespace hamilton {

/// C_q, the left-multiplication matrix of the seed: coeffs(q p) = C_q · coeffs(p).
///
///        [ w  −x  −y  −z ]
///  C_q = [ x   w  −z   y ]
///        [ y   z   w  −x ]
///        [ z  −y   x   w ]
///
/// Identities (tested): C_q C_qᵀ = |q|² I₄ (orthonormal for unit q); C_{q*} = C_qᵀ;
/// C_{ab} = C_a C_b; C_q and C̄_p commute; C̄_qᵀ C_q = diag(|q|², |q|² R(q)).
template <typename T>
Eigen::Matrix<T, 4, 4> left_matrix(const Quaternion<T>& q) {
  const T& w = q.w();
  const T& x = q.x();
  const T& y = q.y();
  const T& z = q.z();
  Eigen::Matrix<T, 4, 4> m;
  m << w, T(-x), T(-y), T(-z),
       x, w, T(-z), y,
       y, z, w, T(-x),
       z, T(-y), x, w;
  return m;
}

/// C̄_q, the right-multiplication matrix of the seed: coeffs(p q) = C̄_q · coeffs(p).
///
///        [ w  −x  −y  −z ]
///  C̄_q = [ x   w   z  −y ]
///        [ y  −z   w   x ]
///        [ z   y  −x   w ]
///
/// Identities (tested): C̄_q C̄_qᵀ = |q|² I₄; C̄_{q*} = C̄_qᵀ; C̄_{ab} = C̄_b C̄_a;
/// and, with the seed's erratum corrected, q v q* = C̄_qᵀ C_q v for a pure v.
template <typename T>
Eigen::Matrix<T, 4, 4> right_matrix(const Quaternion<T>& q) {
  const T& w = q.w();
  const T& x = q.x();
  const T& y = q.y();
  const T& z = q.z();
  Eigen::Matrix<T, 4, 4> m;
  m << w, T(-x), T(-y), T(-z),
       x, w, z, T(-y),
       y, T(-z), w, x,
       z, y, T(-x), w;
  return m;
}

}  // namespace hamilton
