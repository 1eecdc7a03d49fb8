// hamilton/tangent.hpp — the exponential and logarithm, and calculus on the tangent space.
//
// Two exponentials, and the factor 2 between them stated once:
//  - of quaternions, for any quaternion: exp(w; v) = e^w (cos|v|; sin|v| v/|v|), and its
//    inverse log(q) = (ln|q|; atan2(|v|, w) v/|v|), the principal branch (|vector part| ≤ π);
//  - of SO(3), on rotation vectors θ = φu (angle φ about unit axis u): Exp(θ) =
//    from_rotation_vector(θ) = exp((0; θ/2)), and Log(q) = to_rotation_vector(q) = 2 vec(log q)
//    for unit q on the w ≥ 0 hemisphere (|θ| ≤ π, q and −q the same rotation).
// The tangent space is that of the rotation vectors, in the body frame on the right (q ⊕ δ =
// q Exp(δ): δ is a rotation in q's own frame, after q) or the world frame on the left (Exp(δ)
// q: before q's frame, in the frame q rotates into), each function named for its side. With
// Ad(q) = R(q), the adjoint, q Exp(δ) = Exp(Ad(q) δ) q.
//
// Jacobians (θ a rotation vector, φ = |θ|, K = [θ]× = hat(θ)), in the convention of Solà, Deray
// & Atchuthan, "A micro Lie theory for state estimation in robotics" (2018):
//     J_r(θ) = I − (1 − cos φ)/φ² K + (φ − sin φ)/φ³ K²,    J_l(θ) = J_r(−θ) = J_r(θ)ᵀ,
//     J_r(θ)⁻¹ = I + K/2 + (1/φ² − (1 + cos φ)/(2φ sin φ)) K²,  J_l⁻¹(θ) = J_r⁻¹(−θ),
// so that Exp(θ + δ) ≈ Exp(θ) Exp(J_r(θ) δ) ≈ Exp(J_l(θ) δ) Exp(θ). Written with K² = θθᵀ − φ² I,
// J_r = (sin φ/φ) I − k1 K + k2 θθᵀ and J_r⁻¹ = ((φ/2) cot(φ/2)) I + K/2 + k3 θθᵀ, so that no
// term cancels: below φ = 1/2 the coefficients from their Taylor series, above from closed
// forms in sin and cos of φ/2 (no division by sin φ: the inverse's (1 + cos φ)/(2φ sin φ) is
// cot(φ/2)/(2φ), finite up to and at π; J_r⁻¹ is singular at φ = 2π, beyond every Log).
#pragma once

#include <hamilton/core/fast_trig.hpp>
#include <hamilton/core/scalar.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/rotation_matrix.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace hamilton {

namespace detail {

/// The Taylor coefficients in x = θ² of So3JacobianCoefficients' series, formed once at
/// compile time in long double (for float and double: the loop below in the scalar type
/// itself, at -O2 neither unrolled nor folded, had cost 29 divisions per call).
struct So3SeriesCoefficients {
  long double k1[10], k2[10], c1[10], c2[10], k3[9];
};

constexpr So3SeriesCoefficients make_so3_series_coefficients() {
  So3SeriesCoefficients t{};
  long double f2 = 1.0L / 2, f3 = 1.0L / 6, f4 = 1.0L / 24, f5 = 1.0L / 120, sign = 1;
  for (int n = 0; n < 10; ++n) {
    t.k1[n] = sign * f2;
    t.k2[n] = sign * f3;
    t.c1[n] = sign * 2 * (n + 1) * f4;
    t.c2[n] = -sign * 2 * (n + 1) * f5;
    sign = -sign;
    f2 = f4;
    f3 = f5;
    f4 = f4 / ((2 * n + 5) * (2 * n + 6));
    f5 = f5 / ((2 * n + 6) * (2 * n + 7));
  }
  constexpr long double num[9] = {1, 1, 1, 1, 1, 691, 1, 3617, 43867};
  constexpr long double den[9] = {12.0L, 720.0L, 30240.0L, 1209600.0L, 47900160.0L, 1307674368000.0L,
                                  74724249600.0L, 10670622842880000.0L, 5109094217170944000.0L};
  for (int n = 0; n < 9; ++n) t.k3[n] = num[n] / den[n];
  return t;
}

/// Σ c[n] x^n by Horner's rule, in W.
template <typename W, std::size_t N>
constexpr W horner(const long double (&c)[N], const W& x) {
  W r = W(c[N - 1]);
  for (std::size_t n = N - 1; n-- > 0;) r = W(r * x + W(c[n]));
  return r;
}

/// The coefficients of the right Jacobian of SO(3), its inverse and its derivative at the
/// rotation angle θ (see the top of this file).
template <typename W>
struct So3JacobianCoefficients {
  W k1, k2, k3, c1, c2;
  W sinc;      ///< sin θ / θ = 1 − k2 θ² (the diagonal of J)
  W half_cot;  ///< (θ/2) cot(θ/2) = 1 − k3 θ² (the diagonal of J⁻¹)

  HAMILTON_ALWAYS_INLINE explicit So3JacobianCoefficients(const W& theta) {
    using std::cos;
    using std::sin;
    const W x = theta * theta;
    if constexpr (std::is_same_v<W, double> || std::is_same_v<W, float>) {
      if (theta < W(1) / W(2)) {
        constexpr So3SeriesCoefficients t = make_so3_series_coefficients();
        k1 = horner(t.k1, x);
        k2 = horner(t.k2, x);
        c1 = horner(t.c1, x);
        c2 = horner(t.c2, x);
        k3 = horner(t.k3, x);
        sinc = W(1) - k2 * x;
        half_cot = W(1) - k3 * x;
        return;
      }
    }
    if (theta < W(1) / W(2)) {
      // Taylor series in x = θ²: k1 = Σ (−x)^n/(2n+2)!, k2 = Σ (−x)^n/(2n+3)!,
      // c1 = Σ 2(n+1)(−x)^n/(2n+4)!, c2 = −Σ 2(n+1)(−x)^n/(2n+5)!, and
      // k3 = Σ |B_{2n}| x^{n−1}/(2n)! (Bernoulli numbers). Ten terms: the first neglected
      // is below 2^-64 of the sum at θ = 1/2.
      W f2 = W(1) / W(2);  // 1/(2n+2)! at n = 0, and so on
      W f3 = W(1) / W(6);
      W f4 = W(1) / W(24);
      W f5 = W(1) / W(120);
      W p = W(1);  // (−x)^n
      k1 = k2 = c1 = c2 = W(0);
      for (int n = 0; n < 10; ++n) {
        k1 += p * f2;
        k2 += p * f3;
        c1 += W(2 * (n + 1)) * p * f4;
        c2 -= W(2 * (n + 1)) * p * f5;
        p *= -x;
        f2 = f4;
        f3 = f5;
        f4 = f4 / W((2 * n + 5) * (2 * n + 6));
        f5 = f5 / W((2 * n + 6) * (2 * n + 7));
      }
      // |B_{2n}|/(2n)! for n = 1 … 9 as integer ratios.
      static constexpr std::uint64_t num[9] = {1, 1, 1, 1, 1, 691, 1, 3617, 43867};
      static constexpr std::uint64_t den[9] = {12,
                                               720,
                                               30240,
                                               1209600,
                                               47900160,
                                               1307674368000ull,
                                               74724249600ull,
                                               10670622842880000ull,
                                               5109094217170944000ull};
      k3 = W(0);
      W xp = W(1);
      for (int n = 0; n < 9; ++n) {
        k3 += xp * W(num[n]) / W(den[n]);
        xp *= x;
      }
      sinc = W(1) - k2 * x;
      half_cot = W(1) - k3 * x;
    } else {
      W s, c, sh, ch;
      if constexpr (std::is_same_v<W, double> || std::is_same_v<W, float>) {
        // The inline kernels (≤ 1 ulp) rather than libm's two sincos calls (41 % of J_r's
        // time at -O2), and for θ ≤ π the ones without a general reduction: θ ∈ [0, π] by
        // the half-turn reflection, θ/2 ∈ [0, π/2] by the quarter turn (the general
        // reduction's float-to-int conversions had taken J_r from 25 to 35 ns at -O3).
        if (theta <= W(3.14159265358979323846)) {
          sin_cos_half_turn(theta, s, c);
          sin_cos_quarter_turn(W(theta / W(2)), sh, ch);
        } else {
          sin_cos(theta, s, c);
          sin_cos(W(theta / W(2)), sh, ch);
        }
      } else {
        s = sin(theta);
        c = cos(theta);
        sh = sin(theta / W(2));
        ch = cos(theta / W(2));
      }
      const W one_minus_cos = W(2) * sh * sh;
      k1 = one_minus_cos / x;
      k2 = (theta - s) / (x * theta);
      c1 = (W(2) * one_minus_cos - theta * s) / (x * x);
      c2 = (W(3) * s - W(2) * theta - theta * c) / (x * x * theta);
      half_cot = (theta / W(2)) * ch / sh;
      k3 = (W(1) - half_cot) / x;
      sinc = s / theta;
    }
  }
};

/// |v| without over- or underflow of the squares: the largest component times the norm of
/// v scaled by it (Eigen's stableNorm prints a GCC 12 warning at -march=native).
template <typename W>
W scaled_norm(const Eigen::Matrix<W, 3, 1>& v) {
  const W m = v.cwiseAbs().maxCoeff();
  if constexpr (std::is_floating_point_v<W>) {
    // Where the squares can neither overflow nor underflow, the plain norm (≤ 1 ulp; the
    // scaled one rounds twice more).
    constexpr W hi = power_of_two<W>(std::numeric_limits<W>::max_exponent / 4);
    if (m <= hi && m >= W(1) / hi) return v.norm();
  }
  if (!(m > W(0) && is_finite(m))) return m;
  const PowerOfTwoScale<W> k(m);
  return k.up(Eigen::Matrix<W, 3, 1>(k.down(v.x()), k.down(v.y()), k.down(v.z())).norm());
}

/// a × b (without Eigen/Geometry, which hamilton does not otherwise need).
template <typename W>
Eigen::Matrix<W, 3, 1> cross(const Eigen::Matrix<W, 3, 1>& a, const Eigen::Matrix<W, 3, 1>& b) {
  return Eigen::Matrix<W, 3, 1>(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
                                a.x() * b.y() - a.y() * b.x());
}

/// ln|q| for any non-zero q: ½ ln|q|², and where |q|² is in [½, 2] ½ log1p(|q|² − 1) with
/// |q|² − 1 as (|w| − 1)(|w| + 1) + |v|² (|w| − 1 exact for |w| in [½, 2]), so that a unit quaternion's
/// rounding gives a scalar part of its own size, not of eps: log of a unit quaternion with a
/// tiny angle keeps its relative accuracy. Scaled by a power of two where |q|² would over- or
/// underflow. −∞ for q = 0.
template <typename T>
T log_norm(const Quaternion<T>& q) {
  using std::log;
  using std::log1p;
  using std::abs;
  T shift = T(0);
  Quaternion<T> s = q;
  if constexpr (std::is_floating_point_v<T>) {
    T m = T(0);
    for (int i = 0; i < 4; ++i) m = std::max(m, T(abs(q[i])));
    constexpr T hi = power_of_two<T>(std::numeric_limits<T>::max_exponent / 4);
    if (m > hi || (m < T(1) / hi && m > T(0))) {
      int e = 0;
      (void)std::frexp(m, &e);
      for (int i = 0; i < 4; ++i) s[i] = std::ldexp(q[i], -e);
      shift = T(T(e) * T(0.693147180559945309417232121458176568L));
    }
  }
  const T aw = T(abs(s.w()));
  const T v2 = T(s.x() * s.x() + s.y() * s.y() + s.z() * s.z());
  const T n2 = T(aw * aw + v2);
  if (!(n2 >= T(0.5) && n2 <= T(2))) return T(T(log(n2) / T(2)) + shift);
  // |q|² − 1: exact from n2 (Sterbenz) unless w carries it, when (|w| − 1)(|w| + 1) + |v|²
  // keeps the digits that n2's rounding would lose.
  const T n2m1 = (aw >= T(0.5) && aw <= T(2)) ? T(T(T(aw - T(1)) * T(aw + T(1))) + v2) : T(n2 - T(1));
  return T(T(log1p(n2m1) / T(2)) + shift);
}

/// |v| to within ½ ulp and a little (the squares summed in a wider type: long double where it
/// has more digits than double, double for float), for v whose squares neither overflow nor
/// underflow: exp and log move with the rounding of |v| (an ulp of |v| near π is 2 eps of
/// a unit result), which a plain norm leaves at up to 1 ulp. Other scalars: the norm.
template <typename T>
T norm_to_half_ulp(const Eigen::Matrix<T, 3, 1>& v) {
  using Wide = std::conditional_t<std::is_same_v<T, float>, double,
                                  std::conditional_t<std::is_same_v<T, double> &&
                                                         (std::numeric_limits<long double>::digits >
                                                          std::numeric_limits<double>::digits),
                                                     long double, void>>;
  if constexpr (!std::is_void_v<Wide>) {
    using std::sqrt;
    const Wide x = v.x(), y = v.y(), z = v.z();
    return static_cast<T>(sqrt(x * x + y * y + z * z));
  } else {
    return v.norm();
  }
}

/// The unit direction of v and |v| (no over- or underflow; within ½ ulp and a little where
/// the squares are safe); (x axis, 0) for v = 0; NaN for a NaN or infinite component.
template <typename T>
void direction_and_norm(const Eigen::Matrix<T, 3, 1>& v, Eigen::Matrix<T, 3, 1>& u, T& n) {
  if (is_nan(v.x()) || is_nan(v.y()) || is_nan(v.z())) {  // (Eigen's maxCoeff may skip NaN)
    n = v.x() + v.y() + v.z();
    u = v;
    return;
  }
  // The largest component decides once: the wide norm where the squares are safe (the
  // common case, one norm), else v scaled by it.
  const T m = v.cwiseAbs().maxCoeff();
  if constexpr (std::is_floating_point_v<T>) {
    constexpr T hi = power_of_two<T>(std::numeric_limits<T>::max_exponent / 4);
    if (m <= hi && m >= T(1) / hi) {
      n = norm_to_half_ulp(v);
      u = v / n;
      return;
    }
  }
  if (m > T(0) && is_finite(m)) {
    const PowerOfTwoScale<T> k(m);
    const Eigen::Matrix<T, 3, 1> vs(k.down(v.x()), k.down(v.y()), k.down(v.z()));
    const T ns = vs.norm();
    n = k.up(ns);
    u = vs / ns;
  } else if (m == T(0)) {
    n = T(0);
    u = Eigen::Matrix<T, 3, 1>::UnitX();
  } else {
    n = m;  // an infinite component: ∞, and NaN in the direction
    u = v / m;
  }
}

}  // namespace detail

/// [v]×, the skew-symmetric matrix with [v]× w = v × w (so(3) from ℝ³).
template <typename T>
Eigen::Matrix<T, 3, 3> hat(const Eigen::Matrix<T, 3, 1>& v) {
  Eigen::Matrix<T, 3, 3> m;
  m << T(0), T(-v.z()), v.y(), v.z(), T(0), T(-v.x()), T(-v.y()), v.x(), T(0);
  return m;
}

/// The vector of the skew part of M, ((M₂₁ − M₁₂)/2, (M₀₂ − M₂₀)/2, (M₁₀ − M₀₁)/2): the
/// inverse of hat (exactly, for a skew-symmetric M), and for any M the vee of its skew part.
template <typename T>
Eigen::Matrix<T, 3, 1> vee(const Eigen::Matrix<T, 3, 3>& m) {
  return Eigen::Matrix<T, 3, 1>(T(T(m(2, 1) - m(1, 2)) / T(2)), T(T(m(0, 2) - m(2, 0)) / T(2)),
                                T(T(m(1, 0) - m(0, 1)) / T(2)));
}

/// The quaternion exponential of any q = (w; v): e^w (cos|v|; sin|v|/|v| · v), with
/// sin|v|/|v| → 1 at v = 0. exp((0; θ/2)) = from_rotation_vector(θ).
template <typename T>
Quaternion<T> exp(const Quaternion<T>& q) {
  using std::exp;
  Eigen::Matrix<T, 3, 1> u;
  T a;
  detail::direction_and_norm(Eigen::Matrix<T, 3, 1>(q.vec()), u, a);
  T s;
  T c;
  detail::sine_cosine(a, s, c);
  const T e = T(exp(q.w()));
  const T es = T(e * s);
  return Quaternion<T>(T(e * c), T(es * u.x()), T(es * u.y()), T(es * u.z()));
}

/// The principal quaternion logarithm of q ≠ 0: (ln|q|; atan2(|v|, w) · v/|v|), the vector
/// part's length in [0, π]. For a negative real q (v = 0, w < 0) the axis is chosen as x:
/// (ln|w|; π, 0, 0). log(from_rotation_vector(θ)) = (0; θ/2) to rounding for |θ| < 2π.
/// Precondition: q ≠ 0 (log 0 is (−∞; 0, 0, 0)).
template <typename T>
Quaternion<T> log(const Quaternion<T>& q) {
  Eigen::Matrix<T, 3, 1> u;
  T n;
  detail::direction_and_norm(Eigen::Matrix<T, 3, 1>(q.vec()), u, n);
  const T phi = detail::arc_tangent2(n, q.w());
  const T r = detail::log_norm(q);
  return Quaternion<T>(r, T(phi * u.x()), T(phi * u.y()), T(phi * u.z()));
}

/// q^t for unit q = (cos φ; sin φ u), φ ∈ [0, π]: (cos tφ; sin tφ u) = exp(t log q), the
/// principal power (q and −q give different powers: put q on the w ≥ 0 hemisphere first for
/// the shorter rotation, as slerp does). pow(q, 0) = 1, pow(q, 1) = q to rounding. At q = −1 the
/// axis is x, as log's. Precondition: q is unit (assert, |‖q‖² − 1| ≤ √eps).
template <typename T>
Quaternion<T> pow(const Quaternion<T>& q, const type_identity_t<T>& t) {
  HAMILTON_ASSERT(detail::is_unit_squared_norm(q.squared_norm()), "hamilton::pow: q must be a unit quaternion");
  Eigen::Matrix<T, 3, 1> u;
  T n;
  detail::direction_and_norm(Eigen::Matrix<T, 3, 1>(q.vec()), u, n);
  T s;
  T c;
  if constexpr (std::is_same_v<T, double> && std::numeric_limits<long double>::digits > std::numeric_limits<double>::digits) {
    // tφ carries the rounding of φ times t and its own: in long double, so that q^t is
    // within ½ ulp and a little of its value rather than 2 eps (φ near π has 2-eps ulps).
    const long double x = static_cast<long double>(t) * std::atan2(static_cast<long double>(n), static_cast<long double>(q.w()));
    s = static_cast<double>(std::sin(x));
    c = static_cast<double>(std::cos(x));
  } else {
    detail::sine_cosine(T(t * detail::arc_tangent2(n, q.w())), s, c);
  }
  return Quaternion<T>(c, T(s * u.x()), T(s * u.y()), T(s * u.z()));
}

/// Ad(q) = R(q), the adjoint of unit q on rotation vectors: q Exp(δ) q* = Exp(Ad(q) δ), so
/// plus_right(q, δ) = plus_left(q, Ad(q) δ). Precondition: q is unit.
template <typename T>
Eigen::Matrix<T, 3, 3> adjoint(const Quaternion<T>& q) {
  return to_rotation_matrix(q);
}

/// q ⊕ δ = q Exp(δ): δ a rotation vector in q's body frame (right, local perturbation).
template <typename T>
Quaternion<T> plus_right(const Quaternion<T>& q, const Eigen::Matrix<T, 3, 1>& delta) {
  return q * from_rotation_vector(delta);
}

/// Exp(δ) q: δ a rotation vector in the world frame (left, global perturbation).
template <typename T>
Quaternion<T> plus_left(const Quaternion<T>& q, const Eigen::Matrix<T, 3, 1>& delta) {
  return from_rotation_vector(delta) * q;
}

/// q1 ⊖ q2 = Log(q2* q1), |result| ≤ π: the body-frame rotation vector from q2 to q1, so that
/// plus_right(q2, minus_right(q1, q2)) is q1 (as a rotation: up to sign) and
/// minus_right(plus_right(q, δ), q) = δ for |δ| < π. Unit q1, q2.
template <typename T>
Eigen::Matrix<T, 3, 1> minus_right(const Quaternion<T>& q1, const Quaternion<T>& q2) {
  return to_rotation_vector(q2.conjugate() * q1);
}

/// Log(q1 q2*), |result| ≤ π: the world-frame rotation vector from q2 to q1, so that
/// plus_left(q2, minus_left(q1, q2)) is q1 (up to sign). Unit q1, q2.
template <typename T>
Eigen::Matrix<T, 3, 1> minus_left(const Quaternion<T>& q1, const Quaternion<T>& q2) {
  return to_rotation_vector(q1 * q2.conjugate());
}

/// J_r(θ) = (sin φ/φ) I − (1 − cos φ)/φ² [θ]× + (φ − sin φ)/φ³ θθᵀ, φ = |θ|: Exp(θ + δ) =
/// Exp(θ) Exp(J_r(θ) δ + O(δ²)). Also the body angular velocity from θ̇ (ω = J_r θ̇).
template <typename T>
Eigen::Matrix<T, 3, 3> right_jacobian(const Eigen::Matrix<T, 3, 1>& theta) {
  const detail::So3JacobianCoefficients<T> k(detail::scaled_norm(theta));
  return Eigen::Matrix<T, 3, 3>(k.sinc * Eigen::Matrix<T, 3, 3>::Identity() - k.k1 * hat(theta) +
                                k.k2 * (theta * theta.transpose()));
}

/// J_l(θ) = J_r(−θ) = J_r(θ)ᵀ: Exp(θ + δ) = Exp(J_l(θ) δ + O(δ²)) Exp(θ).
template <typename T>
Eigen::Matrix<T, 3, 3> left_jacobian(const Eigen::Matrix<T, 3, 1>& theta) {
  return right_jacobian(Eigen::Matrix<T, 3, 1>(-theta));
}

/// J_r(θ)⁻¹ = ((φ/2) cot(φ/2)) I + [θ]×/2 + (1 − (φ/2) cot(φ/2))/φ² θθᵀ, finite for φ < 2π
/// (at φ = π its diagonal coefficient is 0, not a division by sin φ). Log(Exp(θ) Exp(δ)) =
/// θ + J_r(θ)⁻¹ δ + O(δ²). Precondition: |θ| < 2π.
template <typename T>
Eigen::Matrix<T, 3, 3> right_jacobian_inverse(const Eigen::Matrix<T, 3, 1>& theta) {
  const detail::So3JacobianCoefficients<T> k(detail::scaled_norm(theta));
  return Eigen::Matrix<T, 3, 3>(k.half_cot * Eigen::Matrix<T, 3, 3>::Identity() + hat(theta) / T(2) +
                                k.k3 * (theta * theta.transpose()));
}

/// J_l(θ)⁻¹ = J_r(−θ)⁻¹. Precondition: |θ| < 2π.
template <typename T>
Eigen::Matrix<T, 3, 3> left_jacobian_inverse(const Eigen::Matrix<T, 3, 1>& theta) {
  return right_jacobian_inverse(Eigen::Matrix<T, 3, 1>(-theta));
}

/// The attitude after turning at the constant body rate ω (rad per unit of time) for dt:
/// q Exp(ω dt), exact for a constant rate (no series truncation, any angle).
template <typename T>
Quaternion<T> integrate(const Quaternion<T>& q, const Eigen::Matrix<T, 3, 1>& omega_body,
                        const type_identity_t<T>& dt) {
  return q * from_rotation_vector(Eigen::Matrix<T, 3, 1>(omega_body * dt));
}

}  // namespace hamilton
