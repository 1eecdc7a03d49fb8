// hamilton/jacobians.hpp — the Jacobians of the operations on rotations: rotating a vector,
// the product, the inverse, Log, SLERP, ⊕ and ⊖.
//
// Convention (that of Solà, Deray & Atchuthan, "A micro Lie theory for state estimation in
// robotics", 2018, in tangent.hpp's notation). A rotation argument q is perturbed on the
// right, in its own (body) frame, q ⊕ δ = q Exp(δ); a rotation result f is differenced on the
// right, f(q ⊕ δ) ⊖ f(q) = Log(f(q)* f(q ⊕ δ)); vectors and times are perturbed and differenced
// as usual. So for every function below
//     J = ∂/∂δ [ f(x ⊕ δ) ⊖ f(x) ] at δ = 0,
// a 3×3 matrix (3×1 for a time, 3×4 for the raw components of a quaternion). The exceptions are
// named for it: the Jacobians of plus_left and minus_left perturb and difference on the left
// (Exp(δ) q, world frame), as those functions do.
//
// For another convention: a left-perturbed Jacobian is Ad(f(x)) J Ad(x)ᵀ with Ad(q) = R(q)
// (drop Ad(f(x)) when the result is a vector, Ad(x)ᵀ when the argument is one). E.g. for
// rotate, −R[v]× on the right is −R[v]×Rᵀ = −[Rv]× on the left.
//
// Every rotation argument is a unit quaternion (precondition, as for the functions themselves);
// q and −q give the same Jacobians except where a function itself depends on the sign (none
// of these: Log, SLERP and ⊖ take the shorter arc).
#pragma once

#include <hamilton/core/scalar.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/rotation_matrix.hpp>
#include <hamilton/tangent.hpp>

#include <Eigen/Core>

namespace hamilton {

/// ∂(R(q) v)/∂δ = −R(q) [v]× (q perturbed on the right): R(q Exp(δ)) v ≈ R v − R [v]× δ.
template <typename T>
Eigen::Matrix<T, 3, 3> jacobian_rotate_wrt_rotation(const Quaternion<T>& q, const Eigen::Matrix<T, 3, 1>& v) {
  return Eigen::Matrix<T, 3, 3>(-(to_rotation_matrix(q) * hat(v)));
}

/// ∂(R(q) v)/∂v = R(q).
template <typename T>
Eigen::Matrix<T, 3, 3> jacobian_rotate_wrt_vector(const Quaternion<T>& q) {
  return to_rotation_matrix(q);
}

/// ∂(q1 q2)/∂δ1 = R(q2)ᵀ: (q1 Exp(δ)) q2 = q1 q2 Exp(R(q2)ᵀ δ).
template <typename T>
Eigen::Matrix<T, 3, 3> jacobian_product_wrt_first(const Quaternion<T>& /*q1*/, const Quaternion<T>& q2) {
  return Eigen::Matrix<T, 3, 3>(to_rotation_matrix(q2).transpose());
}

/// ∂(q1 q2)/∂δ2 = I: q1 (q2 Exp(δ)) = (q1 q2) Exp(δ).
template <typename T>
Eigen::Matrix<T, 3, 3> jacobian_product_wrt_second(const Quaternion<T>& /*q1*/, const Quaternion<T>& /*q2*/) {
  return Eigen::Matrix<T, 3, 3>::Identity();
}

/// ∂(q⁻¹)/∂δ = −R(q): (q Exp(δ))⁻¹ = q* Exp(−R(q) δ).
template <typename T>
Eigen::Matrix<T, 3, 3> jacobian_inverse(const Quaternion<T>& q) {
  return Eigen::Matrix<T, 3, 3>(-to_rotation_matrix(q));
}

/// ∂Log(q)/∂δ = J_r(θ)⁻¹ with θ = Log(q) = to_rotation_vector(q): Log(q Exp(δ)) ≈ θ + J_r⁻¹(θ) δ.
/// Finite for every q (|θ| ≤ π, and J_r⁻¹ is finite to 2π): near the half turn it does not
/// vanish or grow. (The Jacobian of Exp is right_jacobian(θ).)
template <typename T>
Eigen::Matrix<T, 3, 3> jacobian_log(const Quaternion<T>& q) {
  return right_jacobian_inverse(to_rotation_vector(q));
}

/// ∂θ/∂(w, x, y, z), the 3×4 derivative of θ = to_rotation_vector(q) by the raw components,
/// for autodiff chains and constraint-free parametrisations: with q on the w ≥ 0 hemisphere
/// (else of −q, negated), φ = atan2(|v|, w), u = v/|v| and s² = w² + |v|²,
///     ∂θ/∂w = −2 v/s²,   ∂θ/∂v = 2 [ (φ/|v|) I + (w/s² − φ/|v|) u uᵀ ],
/// which is (0, 2/w I) at v = 0 (the limit, no division by |v|) and (−2 v/|v|², (π/|v|)(I − u uᵀ))
/// at the half turn w = 0: finite on the whole sphere. θ does not change with |q|, so the
/// result times q is 0.
/// Precondition: q ≠ 0. For w = 0 exactly the result is that of the w ≥ 0 side.
template <typename T>
Eigen::Matrix<T, 3, 4> jacobian_log_wrt_components(const Quaternion<T>& q) {
  const bool flip = q.w() < T(0);
  const T w = flip ? T(-q.w()) : q.w();
  const Eigen::Matrix<T, 3, 1> v = flip ? Eigen::Matrix<T, 3, 1>(-q.vec()) : Eigen::Matrix<T, 3, 1>(q.vec());
  Eigen::Matrix<T, 3, 1> u;
  T n;
  detail::direction_and_norm(v, u, n);
  const T s2 = T(w * w + n * n);
  const T a = T(w / s2);
  const T b = n > T(0) ? T(detail::arc_tangent2(n, w) / n) : T(T(1) / w);
  Eigen::Matrix<T, 3, 4> j;
  j.col(0) = (T(-2) / s2) * v;
  j.template rightCols<3>() = T(2) * (b * Eigen::Matrix<T, 3, 3>::Identity() + T(a - b) * (u * u.transpose()));
  if (flip) j = -j;
  return j;
}

namespace detail {

/// τ = Log(q1* q2), the rotation vector of the shorter arc from q1 to q2 (slerp's).
template <typename T>
Eigen::Matrix<T, 3, 1> arc_rotation_vector(const Quaternion<T>& q1, const Quaternion<T>& q2) {
  return to_rotation_vector(Quaternion<T>(q1.conjugate() * q2));
}

}  // namespace detail

/// ∂slerp(q1, q2, t)/∂t = τ = Log(q1* q2) (right tangent of the result, constant along the arc).
template <typename T>
Eigen::Matrix<T, 3, 1> jacobian_slerp_wrt_time(const Quaternion<T>& q1, const Quaternion<T>& q2,
                                               const type_identity_t<T>& /*t*/) {
  return detail::arc_rotation_vector(q1, q2);
}

/// ∂slerp(q1, q2, t)/∂δ2 = t J_r(tτ) J_r(τ)⁻¹, τ = Log(q1* q2): slerp = q1 Exp(tτ).
/// Precondition: q1 and q2 not antipodal (at q1·q2 = 0 slerp's arc, and so its derivative,
/// is discontinuous).
template <typename T>
Eigen::Matrix<T, 3, 3> jacobian_slerp_wrt_second(const Quaternion<T>& q1, const Quaternion<T>& q2,
                                                 const type_identity_t<T>& t) {
  const Eigen::Matrix<T, 3, 1> tau = detail::arc_rotation_vector(q1, q2);
  return Eigen::Matrix<T, 3, 3>(t * (right_jacobian(Eigen::Matrix<T, 3, 1>(t * tau)) * right_jacobian_inverse(tau)));
}

/// ∂slerp(q1, q2, t)/∂δ1 = R(Exp(tτ))ᵀ − t J_r(tτ) J_l(τ)⁻¹, τ = Log(q1* q2): the first term
/// moves q1 with the arc held, the second the arc's change (∂τ/∂δ1 = −J_l(τ)⁻¹). (1 − t) I for
/// τ → 0; 0 at t = 1. Precondition: q1 and q2 not antipodal.
template <typename T>
Eigen::Matrix<T, 3, 3> jacobian_slerp_wrt_first(const Quaternion<T>& q1, const Quaternion<T>& q2,
                                                const type_identity_t<T>& t) {
  const Eigen::Matrix<T, 3, 1> tau = detail::arc_rotation_vector(q1, q2);
  const Eigen::Matrix<T, 3, 1> t_tau = t * tau;
  return Eigen::Matrix<T, 3, 3>(to_rotation_matrix(from_rotation_vector(t_tau)).transpose() -
                                t * (right_jacobian(t_tau) * left_jacobian_inverse(tau)));
}

/// ∂(q ⊕ δ)/∂q = R(Exp(δ))ᵀ for q ⊕ δ = plus_right(q, δ) = q Exp(δ).
template <typename T>
Eigen::Matrix<T, 3, 3> jacobian_plus_right_wrt_rotation(const Quaternion<T>& /*q*/, const Eigen::Matrix<T, 3, 1>& delta) {
  return Eigen::Matrix<T, 3, 3>(to_rotation_matrix(from_rotation_vector(delta)).transpose());
}

/// ∂(q ⊕ δ)/∂δ = J_r(δ) for plus_right(q, δ) = q Exp(δ).
template <typename T>
Eigen::Matrix<T, 3, 3> jacobian_plus_right_wrt_delta(const Quaternion<T>& /*q*/, const Eigen::Matrix<T, 3, 1>& delta) {
  return right_jacobian(delta);
}

/// ∂(q1 ⊖ q2)/∂q1 = J_r(τ)⁻¹ for τ = minus_right(q1, q2) = Log(q2* q1). Precondition: q1 and q2
/// not a half turn apart (where the shorter arc, and Log, change side).
template <typename T>
Eigen::Matrix<T, 3, 3> jacobian_minus_right_wrt_first(const Quaternion<T>& q1, const Quaternion<T>& q2) {
  return right_jacobian_inverse(minus_right(q1, q2));
}

/// ∂(q1 ⊖ q2)/∂q2 = −J_l(τ)⁻¹ for τ = minus_right(q1, q2) = Log(q2* q1). Precondition: as
/// jacobian_minus_right_wrt_first.
template <typename T>
Eigen::Matrix<T, 3, 3> jacobian_minus_right_wrt_second(const Quaternion<T>& q1, const Quaternion<T>& q2) {
  return Eigen::Matrix<T, 3, 3>(-left_jacobian_inverse(minus_right(q1, q2)));
}

/// ∂(Exp(δ) q)/∂q = R(Exp(δ)) for plus_left, q and the result perturbed on the left
/// (Exp(ε) q, world frame): Exp(δ) Exp(ε) q = Exp(R(Exp(δ)) ε) Exp(δ) q.
template <typename T>
Eigen::Matrix<T, 3, 3> jacobian_plus_left_wrt_rotation(const Quaternion<T>& /*q*/, const Eigen::Matrix<T, 3, 1>& delta) {
  return to_rotation_matrix(from_rotation_vector(delta));
}

/// ∂(Exp(δ) q)/∂δ = J_l(δ) for plus_left, the result differenced on the left.
template <typename T>
Eigen::Matrix<T, 3, 3> jacobian_plus_left_wrt_delta(const Quaternion<T>& /*q*/, const Eigen::Matrix<T, 3, 1>& delta) {
  return left_jacobian(delta);
}

/// ∂σ/∂q1 = J_l(σ)⁻¹ for σ = minus_left(q1, q2) = Log(q1 q2*), q1 perturbed on the left.
/// Precondition: q1 and q2 not a half turn apart.
template <typename T>
Eigen::Matrix<T, 3, 3> jacobian_minus_left_wrt_first(const Quaternion<T>& q1, const Quaternion<T>& q2) {
  return left_jacobian_inverse(minus_left(q1, q2));
}

/// ∂σ/∂q2 = −J_r(σ)⁻¹ for σ = minus_left(q1, q2) = Log(q1 q2*), q2 perturbed on the left.
/// Precondition: q1 and q2 not a half turn apart.
template <typename T>
Eigen::Matrix<T, 3, 3> jacobian_minus_left_wrt_second(const Quaternion<T>& q1, const Quaternion<T>& q2) {
  return Eigen::Matrix<T, 3, 3>(-right_jacobian_inverse(minus_left(q1, q2)));
}

}  // namespace hamilton
