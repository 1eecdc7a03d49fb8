// hamilton/slerp.hpp — spherical linear interpolation of unit quaternions.
//
// The seed's "Spherical Linear Interpolation" slides, with the erratum corrected
// (docs/conventions.md): for q1·q2 = cos θ,
//     q(t) = sin((1 − t)θ)/sin θ · q1 + sin(tθ)/sin θ · q2,
// along the shorter arc (q2 negated when q1·q2 < 0), so θ ∈ [0, π/2] is half the
// rotation angle between the two attitudes and the rotation turns at constant rate.
#pragma once

#include <hamilton/core/fast_trig.hpp>
#include <hamilton/core/scalar.hpp>
#include <hamilton/kernels/slerp_sse2.hpp>
#include <hamilton/quaternion.hpp>

#include <cmath>
#include <limits>
#include <type_traits>

namespace hamilton {

namespace detail {

/// The power of two by which vectors whose squared norm would underflow are scaled (in
/// GreatCircle: attitudes closer than 2^-450 rad in double, 2^-50 in float), and its
/// inverse; not used for scalars whose range needs none.
template <typename T>
struct UnderflowScale {
  static constexpr bool applies = std::is_same_v<T, double> || std::is_same_v<T, float>;
  static T tiny() { return std::is_same_v<T, double> ? T(0x1p-900) : T(0x1p-100); }
  // Scaled, the smallest denormal's square is normal (double: 2^-1074 → 2^-474, float:
  // 2^-149 → 2^-49), and |v| just below the threshold squares to well below the maximum.
  static T up() { return std::is_same_v<T, double> ? T(0x1p+600) : T(0x1p+100); }
  static T down() { return std::is_same_v<T, double> ? T(0x1p-600) : T(0x1p-100); }
};

/// t·θ, except 0 where a finite t makes it overflow to ±∞: there sin_cos would give NaN,
/// while every |t·θ| beyond 2^52·π/2 carries no angle (sin_cos gives sin 0 and cos 0 for
/// those, the point q1), so 0 is the same answer. NaN and infinite t give NaN.
template <typename T>
HAMILTON_ALWAYS_INLINE T angle_at(const T& t, const T& theta) {
  const T x = T(t * theta);
  if constexpr (std::is_floating_point_v<T>) {
    // (is_finite reads the bits under -ffinite-math-only.) ±0 from x's sign rather than the
    // constant 0 (see core/fast_trig.hpp on selects).
    return (!is_finite(x) && is_finite(t)) ? T(std::copysign(T(0), x)) : x;
  } else {
    return x;
  }
}

/// q (0; x, y, z): the Hamilton product with a pure quaternion, written without the
/// products by its zero scalar part (which the compiler may not drop: 0·∞ is NaN). The same
/// value as q * Quaternion(0, x, y, z) but for the sign of zero components.
template <typename T>
HAMILTON_ALWAYS_INLINE Quaternion<T> times_pure(const Quaternion<T>& q, const T& x, const T& y, const T& z) {
  return Quaternion<T>(T(-(q.x() * x) - q.y() * y - q.z() * z), T(q.w() * x + q.y() * z - q.z() * y),
                       T(q.w() * y - q.x() * z + q.z() * x), T(q.w() * z + q.x() * y - q.y() * x));
}

/// Whether a per-element slerp is written for vectorised loops (|v| by sqrt_normal, which
/// lets a loop vectorise under -fmath-errno; no branch) rather than for scalar code
/// (std::sqrt; a predictable branch that spares t ∈ [0, 1] the angle reduction): vectorised
/// where GCC vectorises such loops at the default flags, AVX-512 targets. The batch
/// functions' loops always take the vectorised form (their dispatched clones vectorise).
#if defined(__AVX512F__)
inline constexpr bool vectorisable_sqrt_by_default = true;
#else
inline constexpr bool vectorisable_sqrt_by_default = false;
#endif

/// The great circle through unit q1 and the unit q2 on its hemisphere, in the form
/// q(t) = cos(tθ) q1 + sin(tθ) e with e ⊥ q1 unit: what slerp and the trajectory
/// segments evaluate. e is kept unnormalised as p = q1 (0; v), |p| = sin θ, where
/// (cos θ; v) = q1* q2 is the rotation from q1 to q2 (q1·q2 = its scalar part).
///
/// p is formed from the relative rotation rather than as q2 − (q1·q2) q1: for nearly equal or
/// antipodal ends the latter is a difference of nearly equal quaternions whose rounding
/// residue, for a q1 off unit by rounding, lies along q1 (no number of Gram–Schmidt passes
/// removes it reliably); the circle then leaves the unit sphere, slerp(a, a, t) ≈
/// (1 + t(1 − |a|²)) a. The vector part of q1* q2 has no such cancellation (for q2 = q1 it
/// is exactly 0), and q1 (0; v) is orthogonal to q1 to rounding of its own size whatever
/// |v|, so |q(t)| stays within rounding of |q1| for every t.
template <typename T, bool VectorisableSqrt = vectorisable_sqrt_by_default>
struct GreatCircle {
  Quaternion<T> start;  ///< q1
  Quaternion<T> end;    ///< ±q2, on q1's hemisphere
  Quaternion<T> perp;   ///< p = q1 (0; v) ⊥ q1 (v scaled by a power of two where |v|² underflows)
  T perp_norm;          ///< |v| as scaled for perp: p / perp_norm is e, unit to rounding
  T sin_theta;          ///< |v|
  T theta;              ///< atan2(|v|, q1·end) ∈ [0, π/2]

  HAMILTON_ALWAYS_INLINE GreatCircle(const Quaternion<T>& q1, const Quaternion<T>& q2) : start(q1) {
    // Written with selects rather than branches, so that loops over slerp vectorise; each
    // select chooses between values computed anyway, never a constant that folds what
    // follows (see core/fast_trig.hpp: that would put arithmetic under a branch).
    const Quaternion<T> r0 = product_by_components(q1.conjugate(), q2);  // vector part: v
    const T c = arc_dot(q1, q2);  // r0's scalar part, formed alike on every path
    const bool flip = c < T(0);
    // (Written out, not as loops over the four components: GCC's -O2 does not unroll those,
    // and a loop nest does not vectorise.)
    end = Quaternion<T>(flip ? T(-q2.w()) : q2.w(), flip ? T(-q2.x()) : q2.x(), flip ? T(-q2.y()) : q2.y(),
                        flip ? T(-q2.z()) : q2.z());
    const T d = flip ? T(-c) : c;
    const Quaternion<T> v(T(0), flip ? T(-r0.x()) : r0.x(), flip ? T(-r0.y()) : r0.y(),
                          flip ? T(-r0.z()) : r0.z());
    if constexpr (UnderflowScale<T>::applies) {
      // Ends closer than |v|² can hold: v scaled up first, so that p's direction keeps all
      // its digits (no denormal products) and p / |p| is unit.
      const bool small = v.squared_norm() < UnderflowScale<T>::tiny();
      const Quaternion<T> up = v * UnderflowScale<T>::up();
      const Quaternion<T> vs(small ? up.w() : v.w(), small ? up.x() : v.x(), small ? up.y() : v.y(),
                             small ? up.z() : v.z());
      perp = times_pure(q1, vs.x(), vs.y(), vs.z());
      perp_norm = norm_of(vs);
      const T down = T(perp_norm * UnderflowScale<T>::down());
      sin_theta = small ? down : perp_norm;
    } else {
      perp = times_pure(q1, v.x(), v.y(), v.z());
      perp_norm = norm_of(v);
      sin_theta = perp_norm;
    }
    // atan2 of |v| and d, not acos(d): accurate for θ near 0, where acos loses half
    // the digits, and near π/2.
    if constexpr (std::is_same_v<T, float>) {
      theta = fast_atan2_first_quadrant_float(sin_theta, d);
    } else {
      theta = atan2_first_quadrant(sin_theta, d);
    }
  }

  /// |v| through sqrt_normal (|v|² is 0 or normal here) where VectorisableSqrt, so that loops
  /// over slerp vectorise under -fmath-errno too; std::sqrt (correctly rounded, and faster in
  /// scalar code) otherwise. The two differ by up to 1 ulp, which moves the result by up to
  /// 2.5 eps (4·10⁶ random pairs, t in [0, 1]; 2.25 at t = 1.24): batch results are within that of
  /// a scalar build's slerp(), each within its own bound.
  static HAMILTON_ALWAYS_INLINE T norm_of(const Quaternion<T>& v) {
    if constexpr ((std::is_same_v<T, double> || std::is_same_v<T, float>) && VectorisableSqrt) {
      return sqrt_normal(v.squared_norm());
    } else {
      return v.norm();
    }
  }

  /// The point at parameter t (t = 0: start, t = 1: end), on the same circle for any
  /// finite t; NaN for NaN or infinite t.
  HAMILTON_ALWAYS_INLINE Quaternion<T> at(const T& t) const {
    T s;
    T c;
    if constexpr (!VectorisableSqrt && (std::is_same_v<T, float> || std::is_same_v<T, double>)) {
      // Scalar code (loops over it do not vectorise anyway): a branch, predictable in
      // practice, spares interpolation the reduction that extrapolation needs; the same
      // results either way.
      if (t >= T(0) && t <= T(1)) {
        sin_cos_quarter_turn(T(t * theta), s, c);
      } else if constexpr (std::is_same_v<T, float>) {
        fast_sin_cos_float(angle_at(t, theta), s, c);
      } else {
        sin_cos(angle_at(t, theta), s, c);
      }
    } else if constexpr (std::is_same_v<T, float>) {
      fast_sin_cos_float(angle_at(t, theta), s, c);
    } else {
      sin_cos(angle_at(t, theta), s, c);
    }
    if constexpr (!std::is_floating_point_v<T>) {
      // Equal ends for an autodiff scalar (Ceres' Jet): |v| = √0 carries an infinite
      // derivative, so the point is taken from the series cos(tθ) = 1 − t²|v|²/2 + …,
      // sin(tθ)/sin θ = t + …, whose derivatives there are the limits (values: q1, as below).
      if (perp_norm == T(0)) {
        const T c0 = T(T(1) - t * t * perp.squared_norm() / T(2));
        return c0 * start + t * perp;
      }
    }
    // sin(tθ)/sin θ, with p and |v| scaled alike. Where v = 0 (equal ends) θ = 0 and
    // sin(tθ) = 0, so dividing by 1 instead keeps k·p = 0, the right answer.
    const T k = T(s / T(perp_norm + (perp_norm > T(0) ? T(0) : T(1))));
    return c * start + k * perp;
  }
};

/// slerp on a great circle: exactly ±q2 at t = 1 (t = 0 needs no select: sin 0 = 0 and
/// cos 0 = 1 exactly, so q = q1 exactly). Float computes in float (in double it would be 0.5 eps
/// instead of 1.4, at half the vector width and twice the time).
template <typename T, bool V>
HAMILTON_ALWAYS_INLINE Quaternion<T> slerp_on(const GreatCircle<T, V>& arc, const T& t) {
  const Quaternion<T> q = arc.at(t);
  // (is_nan as well: under -ffinite-math-only t == 1 may hold for NaN.)
  const bool at_end = t == T(1) && !is_nan(t);
  return Quaternion<T>(at_end ? arc.end.w() : q.w(), at_end ? arc.end.x() : q.x(), at_end ? arc.end.y() : q.y(),
                       at_end ? arc.end.z() : q.z());
}

/// The general form, never inlined: slerp()'s rare case in baseline builds (t beyond [−1, 2],
/// non-finite input, double ends closer than 2^-300 rad with t outside [0, 1]) kept out of the
/// registers of loops over slerp(). Inlined beside the SSE2 kernels it made GCC spill theirs: a loop of
/// float slerp() took 7.8 ns per element on near ends instead of 6.6 (`bench_slerp`, -O3).
template <typename T>
HAMILTON_NOINLINE Quaternion<T> slerp_general(const Quaternion<T>& q1, const Quaternion<T>& q2, T t) {
  return slerp_on(GreatCircle<T>(q1, q2), t);
}

/// slerp() with |v| from sqrt_normal for double too: the body of the batch loops.
template <typename T>
HAMILTON_ALWAYS_INLINE Quaternion<T> slerp_vectorisable(const Quaternion<T>& q1, const Quaternion<T>& q2, const T& t) {
  return slerp_on(GreatCircle<T, true>(q1, q2), t);
}

}  // namespace detail

/// SLERP from q1 (t = 0) to q2 (t = 1) along the shorter arc.
///
/// - q2 is negated when q1·q2 < 0, so the result at t = 1 is exactly ±q2 (whichever is
///   on q1's hemisphere) and at t = 0 exactly q1.
/// - Stable for every angle: θ = atan2(|v|, q1·q2) for (q1·q2; v) = q1* q2, and the
///   coefficient sin(tθ)/sin θ never divides by a vanishing sin θ computed from cos θ.
/// - For t outside [0, 1] the result continues along the same great circle at the same
///   angular rate (extrapolation).
/// - Baseline x86-64 builds (SSE2 without AVX) take a shorter form for t ∈ [0, 1] and
///   attitudes within 90° of each other (kernels/slerp_sse2.hpp), and for t ∈ [−1, 2] otherwise
///   a third (kernels/slerp_far_sse2.hpp: larger turns and extrapolation; double's form in
///   kernels/slerp_far.hpp, float's in kernels/slerp_wide.hpp), within the same bounds.
/// Precondition: q1 and q2 are unit (the result is then unit to rounding).
template <typename T>
HAMILTON_ALWAYS_INLINE Quaternion<T> slerp(const Quaternion<T>& q1, const Quaternion<T>& q2, const type_identity_t<T>& t) {
#if HAMILTON_SSE_SLERP
  if constexpr (std::is_same_v<T, double> || std::is_same_v<T, float>) {
    // One result object for both forms: with two returns GCC splits the quaternion into its
    // scalars and packs the kernel's register again (9 shuffles a call; double 6% faster).
    Quaternion<T> r;
    if (!detail::slerp_sse2(q1.data(), q2.data(), t, r.data())) r = detail::slerp_general(q1, q2, t);
    return r;
  }
#endif
  return detail::slerp_on(detail::GreatCircle<T>(q1, q2), t);
}

namespace detail {

/// slerp() compiled for the build's own target and never inlined: the batch kernels' per-element
/// fallback, so that a dispatched clone returns slerp()'s own bits (inlined there, Clang would
/// contract its multiplies and adds into the clone's FMA; GCC's clones do not contract).
template <typename T>
HAMILTON_NOINLINE Quaternion<T> slerp_out_of_line(const Quaternion<T>& q1, const Quaternion<T>& q2, T t) {
  return hamilton::slerp(q1, q2, t);
}

}  // namespace detail

}  // namespace hamilton
