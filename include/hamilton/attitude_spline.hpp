// hamilton/attitude_spline.hpp — a C² attitude spline through time-stamped attitudes.
//
// The seed's GNSS/INS attitudes delivered to LiDAR points and camera rows with continuous
// angular velocity and acceleration (SLERP's rate jumps at every key). On the segment
// [t_i, t_{i+1}], with s = (t − t_i)/(t_{i+1} − t_i) ∈ [0, 1],
//     q(t) = q_i ⊗ exp(r_i(s)),   r_i(s) = A_i s³ + B_i s² + C_i s,
// a cubic in the rotation vector of the body-frame increment (body → world, active, as
// AttitudeTrajectory). r_i(0) = 0 and r_i(1) = log(q_i* q_{i+1}), so the spline passes
// through every key. The rates ω_i at the keys (body frame) make the angular velocity and
// acceleration continuous across keys: the acceleration condition at each interior key is
// linear in the rates but for one term, which is solved by iterating a block-tridiagonal
// (banded, O(n)) solve to rounding. End conditions by default as scipy's RotationSpline (so
// that the two agree): the rate at the first and last key is the chord rate of the first and
// last segment; SplineEnds::parabolic is the second-order choice. Two keys: constant rate,
// SLERP's motion. exp is summed as a series (no square root, division or branch: sampling
// vectorises) on segments that turn through less than 3.1 rad, by from_rotation_vector on
// the others.
//
// Kinematics used (θ = |r|, S = [r]×):
//     ω_body = J(r) ṙ,  J(r) = I − k1(θ) S + k2(θ) S²,  k1 = (1 − cos θ)/θ², k2 = (θ − sin θ)/θ³
//     α_body = J(r) r̈ + (r·ṙ)(c1 r×ṙ + c2 r×(r×ṙ)) + k2 ṙ×(r×ṙ)
//              c1 = (2(1 − cos θ) − θ sin θ)/θ⁴,  c2 = (3 sin θ − 2θ − θ cos θ)/θ⁵
//     J(r)⁻¹ = I + S/2 + k3 S²,  k3 = (1 − (θ/2) cot(θ/2))/θ²
// (the right Jacobian of SO(3) and its derivative; world-frame vectors are R(q(t)) times
// the body ones). Below θ = 1/2 the coefficients come from their Taylor series, above from
// the closed forms, whose cancellation there costs at most a few eps of a term that is
// itself multiplied by θ².
#pragma once

#include <hamilton/core/fast_trig.hpp>
#include <hamilton/core/scalar.hpp>
#include <hamilton/impl/sorted_queries.hpp>
#include <hamilton/impl/trajectory_core.hpp>
#include <hamilton/dispatch.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/tangent.hpp>
#include <hamilton/trajectory.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace hamilton {

/// The rates an AttitudeSpline takes at its first and last key.
enum class SplineEnds {
  /// The chord rate of the end segment, as scipy's RotationSpline (the default, so that the
  /// two agree). First-order accurate: the two end segments are only as good as SLERP.
  chord_rate,
  /// The derivative of the parabola through the three end keys (in the tangent space at
  /// the middle one): second order, which keeps the end segments near the accuracy of the
  /// interior (examples/lidar_attitude.cpp, the car: 0.0009 arcsec at worst, against 0.10
  /// with chord_rate and 0.25 with SLERP). Needs 3 keys (with two: the chord).
  parabolic,
};

/// Options of an AttitudeSpline: a trajectory's, and the end condition.
template <typename T>
struct SplineOptions : TrajectoryOptions<T> {
  SplineEnds ends = SplineEnds::chord_rate;  ///< The end condition (see SplineEnds).
};

/// One segment of an AttitudeSpline: on [t_i, t_{i+1}], with s = (t − t_i)·inverse_duration,
/// q(t) = q_i ⊗ exp(((a s + b) s + c) s). (For users who evaluate the spline elsewhere, a
/// GPU shader say.)
template <typename T, typename Time>
struct SplineSegment {
  Time inverse_duration;  ///< 1 / (t_{i+1} − t_i)
  Eigen::Matrix<T, 3, 1> a;  ///< the cubic's s³ coefficient (a rotation vector, rad)
  Eigen::Matrix<T, 3, 1> b;  ///< its s² coefficient
  Eigen::Matrix<T, 3, 1> c;  ///< its s coefficient (rate × duration)
};

namespace detail {

/// The inverse of a 3×3 matrix by its cofactors (the solver's diagonal blocks: a multiple
/// of I minus a small correction, far from singular).
template <typename W>
Eigen::Matrix<W, 3, 3> inverse3(const Eigen::Matrix<W, 3, 3>& m) {
  Eigen::Matrix<W, 3, 3> adj;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
      adj(i, j) = m(r0, c0) * m(r1, c1) - m(r0, c1) * m(r1, c0);
    }
  }
  const W det = m(0, 0) * adj(0, 0) + m(0, 1) * adj(1, 0) + m(0, 2) * adj(2, 0);
  return adj / det;
}

/// J(r) v: the right Jacobian of SO(3) at r applied to v (body rate from ṙ).
template <typename W>
Eigen::Matrix<W, 3, 1> right_jacobian_times(const Eigen::Matrix<W, 3, 1>& r, const So3JacobianCoefficients<W>& k,
                                            const Eigen::Matrix<W, 3, 1>& v) {
  const Eigen::Matrix<W, 3, 1> rv = cross(r, v);
  return v - k.k1 * rv + k.k2 * cross(r, rv);
}

/// J(r)⁻¹ v (ṙ from a body rate).
template <typename W>
Eigen::Matrix<W, 3, 1> inverse_right_jacobian_times(const Eigen::Matrix<W, 3, 1>& r,
                                                    const So3JacobianCoefficients<W>& k,
                                                    const Eigen::Matrix<W, 3, 1>& v) {
  const Eigen::Matrix<W, 3, 1> rv = cross(r, v);
  return v + rv / W(2) + k.k3 * cross(r, rv);
}

/// (dJ(r)/dt) ṙ: the part of the body angular acceleration that is not J(r) r̈.
template <typename W>
Eigen::Matrix<W, 3, 1> jacobian_rate_term(const Eigen::Matrix<W, 3, 1>& r, const So3JacobianCoefficients<W>& k,
                                          const Eigen::Matrix<W, 3, 1>& rdot) {
  const Eigen::Matrix<W, 3, 1> cp = cross(r, rdot);
  return r.dot(rdot) * (k.c1 * cp + k.c2 * cross(r, cp)) + k.k2 * cross(rdot, cp);
}

/// The largest |r| (radians) for exp_rotation_vector's short series.
constexpr double short_series_bound = 0.3;

/// The largest bound on a segment's |r(s)| (radians) for which exp_rotation_vector's series
/// holds: a half turn less a margin for the rounding of the bound.
constexpr double half_turn_series_bound = 3.1;

/// The largest bound on a segment's |r(s)| accepted, 2^50 rad: beyond it a rotation angle
/// is lost to rounding and the kinematics' squares overflow.
constexpr double max_segment_turn = 1125899906842624.0;

/// At most this many sweeps of the angular-rate equations (AttitudeSpline::solve).
constexpr int max_rate_iterations = 200;

/// exp(r) = (cos(θ/2); sin(θ/2)/θ · r) for a rotation vector r with θ = |r| ≤ π, without
/// square root, division or branch (so that loops over it vectorise): both factors are
/// even functions of θ, summed as their Taylor series in z = θ²/4 (x = θ/2 ≤ π/2: the first
/// neglected terms are below 2^-55, float 2^-28). Absolute error ≤ 2 eps (1.34, float 1.26,
/// measured against long double: tests/test_attitude_spline.cpp). Other scalars,
/// and any θ: from_rotation_vector.
///
/// short_range = true: the same series to n ≤ 5 (double) and n ≤ 3 (float), for θ ≤ 0.3 rad
/// (short_series_bound), where the first neglected term is below 2^-61 (float 2^-37): the
/// segments of any INS stream at 100–200 Hz, at less than half the cost.
template <typename T, bool short_range = false>
HAMILTON_ALWAYS_INLINE Quaternion<T> exp_rotation_vector(const T& x, const T& y, const T& z) {
  if constexpr (short_range && std::is_same_v<T, double>) {
    const double u = 0.25 * (x * x + y * y + z * z);
    double c = -1.0 / 3628800.0;
    c = c * u + 1.0 / 40320.0;
    c = c * u - 1.0 / 720.0;
    c = c * u + 1.0 / 24.0;
    c = c * u - 0.5;
    c = c * u + 1.0;
    double k = -1.0 / 39916800.0;
    k = k * u + 1.0 / 362880.0;
    k = k * u - 1.0 / 5040.0;
    k = k * u + 1.0 / 120.0;
    k = k * u - 1.0 / 6.0;
    k = (k * u + 1.0) * 0.5;
    return Quaternion<double>(c, k * x, k * y, k * z);
  } else if constexpr (short_range && std::is_same_v<T, float>) {
    const float u = 0.25f * (x * x + y * y + z * z);
    float c = -1.0f / 720.0f;
    c = c * u + 1.0f / 24.0f;
    c = c * u - 0.5f;
    c = c * u + 1.0f;
    float k = -1.0f / 5040.0f;
    k = k * u + 1.0f / 120.0f;
    k = k * u - 1.0f / 6.0f;
    k = (k * u + 1.0f) * 0.5f;
    return Quaternion<float>(c, k * x, k * y, k * z);
  } else if constexpr (std::is_same_v<T, double>) {
    const double u = 0.25 * (x * x + y * y + z * z);  // (θ/2)²
    // cos √u = Σ (−u)^n/(2n)!, n ≤ 10; sin(θ/2)/θ = ½ Σ (−u)^n/(2n+1)!, n ≤ 10.
    double c = 1.0 / 2432902008176640000.0;
    c = c * u - 1.0 / 6402373705728000.0;
    c = c * u + 1.0 / 20922789888000.0;
    c = c * u - 1.0 / 87178291200.0;
    c = c * u + 1.0 / 479001600.0;
    c = c * u - 1.0 / 3628800.0;
    c = c * u + 1.0 / 40320.0;
    c = c * u - 1.0 / 720.0;
    c = c * u + 1.0 / 24.0;
    c = c * u - 0.5;
    c = c * u + 1.0;
    double k = 1.0 / 51090942171709440000.0;
    k = k * u - 1.0 / 121645100408832000.0;
    k = k * u + 1.0 / 355687428096000.0;
    k = k * u - 1.0 / 1307674368000.0;
    k = k * u + 1.0 / 6227020800.0;
    k = k * u - 1.0 / 39916800.0;
    k = k * u + 1.0 / 362880.0;
    k = k * u - 1.0 / 5040.0;
    k = k * u + 1.0 / 120.0;
    k = k * u - 1.0 / 6.0;
    k = (k * u + 1.0) * 0.5;
    return Quaternion<double>(c, k * x, k * y, k * z);
  } else if constexpr (std::is_same_v<T, float>) {
    const float u = 0.25f * (x * x + y * y + z * z);
    float c = 1.0f / 87178291200.0f;
    c = c * u - 1.0f / 479001600.0f;
    c = c * u + 1.0f / 3628800.0f;
    c = c * u - 1.0f / 40320.0f;
    c = c * u + 1.0f / 720.0f;
    c = c * u - 1.0f / 24.0f;
    c = c * u + 0.5f;
    c = -(c * u) + 1.0f;
    float k = 1.0f / 1307674368000.0f;
    k = k * u - 1.0f / 6227020800.0f;
    k = k * u + 1.0f / 39916800.0f;
    k = k * u - 1.0f / 362880.0f;
    k = k * u + 1.0f / 5040.0f;
    k = k * u - 1.0f / 120.0f;
    k = k * u + 1.0f / 6.0f;
    k = (-(k * u) + 1.0f) * 0.5f;
    return Quaternion<float>(c, k * x, k * y, k * z);
  } else {
    return from_rotation_vector(Eigen::Matrix<T, 3, 1>(x, y, z));
  }
}

}  // namespace detail

/// Attitudes q_i at strictly increasing times t_i (body → world, active) joined by a C²
/// spline: continuous angular velocity and angular acceleration, exactly q_i at t_i
/// (attitudes() as stored: normalised, each on its predecessor's hemisphere).
///
/// T is the attitudes' scalar, Time the times' (default_time_t<T>: double for float).
/// The rate equations are solved in double for float attitudes (in T otherwise), to
/// rounding; the segment coefficients are then kept in T. Validation, messages and the
/// Extrapolation policies are AttitudeTrajectory's; constant_velocity continues each end
/// at its end rate (the chord rate of the end segment), clamp holds the end attitudes
/// (rate and acceleration 0 there).
template <typename T, typename Time = default_time_t<T>>
class AttitudeSpline {
 public:
  using Scalar = T;                         ///< The attitudes' scalar.
  using TimeType = Time;                    ///< The times' type (double for float and double T).
  using Vector3 = Eigen::Matrix<T, 3, 1>;  ///< Angular velocities and accelerations.

  /// Validates (throws std::invalid_argument as AttitudeTrajectory does; also if the rate
  /// equations do not converge in 200 iterations — keys nearly a half turn apart at very
  /// uneven spacing — or a segment's cubic would overflow T, turn beyond 2^50 rad or
  /// accelerate beyond the arithmetic's range) and solves for the key rates, O(n).
  AttitudeSpline(std::vector<Time> times, std::vector<Quaternion<T>> attitudes,
                 SplineOptions<T> options = SplineOptions<T>())
      : times_(std::move(times)), attitudes_(std::move(attitudes)), options_(options) {
    detail::validate_and_normalise_samples("hamilton::AttitudeSpline", times_, attitudes_, options_);
    solve();
  }

  /// With a trajectory's options (and the default end condition).
  AttitudeSpline(std::vector<Time> times, std::vector<Quaternion<T>> attitudes, const TrajectoryOptions<T>& options)
      : AttitudeSpline(std::move(times), std::move(attitudes), spline_options(options)) {}

  /// Convenience: the extrapolation policy alone.
  AttitudeSpline(std::vector<Time> times, std::vector<Quaternion<T>> attitudes, Extrapolation extrapolation)
      : AttitudeSpline(std::move(times), std::move(attitudes), options_with(extrapolation)) {}

  /// The number of keys.
  std::size_t size() const { return times_.size(); }
  /// The first key's time.
  const Time& start_time() const { return times_.front(); }
  /// The last key's time.
  const Time& end_time() const { return times_.back(); }
  /// The keys' times, strictly increasing, as given.
  const std::vector<Time>& times() const { return times_; }
  /// The key attitudes as stored: normalised, consecutive ones on the same hemisphere.
  const std::vector<Quaternion<T>>& attitudes() const { return attitudes_; }
  /// The policy outside [start_time(), end_time()].
  Extrapolation extrapolation() const { return options_.extrapolation; }
  /// The body-frame angular velocity at each key (rad per unit of Time), as solved.
  const std::vector<Vector3>& key_angular_velocities() const { return key_rates_; }
  /// How many passes of the banded solve the rate equations took (0 for two keys).
  int solver_iterations() const { return iterations_; }
  /// The cubic of segment i (0 ≤ i < size() − 1); see SplineSegment.
  const SplineSegment<T, Time>& segment(std::size_t i) const {
    if (i + 1 >= times_.size()) {
      std::ostringstream os;
      os << "hamilton::AttitudeSpline: segment " << i << " does not exist (" << times_.size() - 1 << " segments)";
      throw std::out_of_range(os.str());
    }
    return segments_[i];
  }

  /// The attitude at t; outside the span as the extrapolation policy says (std::out_of_range
  /// for none). A NaN time throws std::invalid_argument.
  Quaternion<T> at(const Time& t) const {
    if (detail::is_nan(t)) fail("query time is NaN");
    if (!(t >= start_time() && t <= end_time())) return outside(t).q;
    const std::size_t i = segment_index(t);
    if (t == times_[i + 1]) return attitudes_[i + 1];
    if (t == times_[i]) return attitudes_[i];
    return evaluate(i, t);
  }

  /// Angular velocity at t in the body frame (rad per unit of Time): J(r) ṙ.
  /// (Computed in double for float attitudes, then rounded: a value beyond T's range is ±∞.)
  Vector3 angular_velocity_body(const Time& t) const { return narrowed(kinematics(t, false).w); }
  /// Angular velocity at t in the world frame: R(q(t)) times the body one.
  Vector3 angular_velocity_world(const Time& t) const {
    const Kinematics k = kinematics(t, false);
    return narrowed(rotate(k.q.template cast<W>().normalized(), k.w));  // unit in W too
  }
  /// Angular acceleration at t in the body frame: J(r) r̈ + (dJ/dt) ṙ.
  Vector3 angular_acceleration_body(const Time& t) const { return narrowed(kinematics(t, true).a); }
  /// Angular acceleration at t in the world frame: R(q(t)) times the body one (the term
  /// ω × ω of the change of frame vanishes).
  Vector3 angular_acceleration_world(const Time& t) const {
    const Kinematics k = kinematics(t, true);
    return narrowed(rotate(k.q.template cast<W>().normalized(), k.a));
  }

  /// The attitudes at n times into out, as at() gives them to within 2 eps (a vectorised
  /// loop; exact at the keys). Sorted times take one forward pass over the segments,
  /// unsorted ones a binary search each. Throws as at() does, for the first offending
  /// time, before writing anything.
  void sample(const Time* query_times, std::size_t n, Quaternion<T>* out) const {
    if (n == 0) return;
    sample_checked(query_times, n, out, checked_queries(query_times, n));
  }

  /// sample() on up to threads.count threads (core/parallel.hpp): the same results bit for bit
  /// and the same exceptions (tests/test_parallel.cpp); below 16384 times per thread, fewer
  /// threads.
  void sample(Threads threads, const Time* query_times, std::size_t n, Quaternion<T>* out) const {
    detail::parallel_sample(
        threads, times_, query_times, n, [&](const Time* t, std::size_t m) { return checked_queries(t, m); },
        [&](std::size_t f, std::size_t m, const QueryScan& scan) { sample_checked(query_times + f, m, out + f, scan); });
  }

  /// As AttitudeTrajectory's: sample()'s one scan of the times, throwing as at() does.
  QueryScan checked_queries(const Time* query_times, std::size_t n) const {
    const auto refuse_nan = [] { fail("query time is NaN"); };
    return detail::checked_queries(query_times, n, start_time(), end_time(), refuse_nan,
                                   [&](const Time& t) { (void)outside(t); });
  }

  /// As AttitudeTrajectory's: sample() after checked_queries(), given what it found.
  void sample_checked(const Time* query_times, std::size_t n, Quaternion<T>* out, const QueryScan& scan) const {
    if (!scan.sorted) {
      for (std::size_t i = 0; i < n; ++i) out[i] = at(query_times[i]);
      return;
    }
    std::size_t i = 0;
    while (i < n && !(query_times[i] >= start_time())) {
      out[i] = outside(query_times[i]).q;
      ++i;
    }
    i = detail::for_each_segment_run(times_, query_times, i, n, [&](std::size_t k, std::size_t first, std::size_t m) {
      evaluate_run(k, query_times + first, out + first, m);
    });
    for (; i < n; ++i) out[i] = at(query_times[i]);  // the end time, and after it
  }

  /// Samples at every time of `query_times`; see the pointer form.
  std::vector<Quaternion<T>> sample(const std::vector<Time>& query_times) const {
    std::vector<Quaternion<T>> out(query_times.size());
    sample(query_times.data(), query_times.size(), out.data());
    return out;
  }

  /// The index i of the segment [t_i, t_{i+1}] used for time t (clamped to the first or
  /// last segment outside the span).
  std::size_t segment_index(const Time& t) const { return detail::segment_of(times_, t); }

 private:
  // The working type of the solve and of the rate formulas.
  using W = std::conditional_t<std::is_same_v<T, float>, double, T>;
  using Vec3W = Eigen::Matrix<W, 3, 1>;
  using Mat3W = Eigen::Matrix<W, 3, 3>;

  using Segment = SplineSegment<T, Time>;

  struct Kinematics {
    Quaternion<T> q;
    Vec3W w, a;  // body frame
  };

  static SplineOptions<T> options_with(Extrapolation e) {
    SplineOptions<T> o;
    o.extrapolation = e;
    return o;
  }

  static SplineOptions<T> spline_options(const TrajectoryOptions<T>& t) {
    SplineOptions<T> o;
    static_cast<TrajectoryOptions<T>&>(o) = t;
    return o;
  }

  // The body rate at the first (or last) key from the parabola through it, its neighbour
  // and the next, in the tangent space at the neighbour: q(t) = q_mid exp(a(t)), a(t_mid) = 0.
  Vec3W parabolic_end_rate(bool first) const {
    const std::size_t n = times_.size();
    const std::size_t e = first ? 0 : n - 1, mid = first ? 1 : n - 2, far = first ? 2 : n - 3;
    const Quaternion<W> qm = attitudes_[mid].template cast<W>();
    const Vec3W ae = to_rotation_vector(Quaternion<W>(qm.conjugate() * attitudes_[e].template cast<W>()));
    const Vec3W af = to_rotation_vector(Quaternion<W>(qm.conjugate() * attitudes_[far].template cast<W>()));
    // Lagrange's parabola through (t_e, a_e), (t_mid, 0), (t_far, a_f), differentiated at t_e;
    // h_near = |t_mid − t_e|, h_far = |t_far − t_mid|, signed by the direction of time.
    const W hn = W(Time(times_[mid] - times_[e])), hf = W(Time(times_[far] - times_[mid]));
    const W de = -(W(2) * hn + hf) / (hn * (hn + hf));  // d/dt of the e basis at t_e
    const W df = -hn / ((hn + hf) * hf);               // of the far basis
    const Vec3W slope = ae * de + af * df;
    return detail::right_jacobian_times(ae, detail::So3JacobianCoefficients<W>(ae.norm()), slope);
  }

  [[noreturn]] static void fail(const std::string& what) {
    throw std::invalid_argument("hamilton::AttitudeSpline: " + what);
  }

  static Vec3W wide(const Vector3& v) { return v.template cast<W>(); }

  // W to T, components beyond T's range to ±∞ explicitly (converting them is undefined
  // behaviour, which UBSan reports).
  static Vector3 narrowed(const Vec3W& v) {
    if constexpr (std::is_same_v<W, T>) {
      return v;
    } else {
      return Vector3(detail::narrow_to<T>(v(0)), detail::narrow_to<T>(v(1)), detail::narrow_to<T>(v(2)));
    }
  }

  // The rotation vector r_i(s) for the segment's constants, in T (the hot path).
  HAMILTON_ALWAYS_INLINE Quaternion<T> evaluate(std::size_t i, const Time& t) const {
    const Segment& g = segments_[i];
    const T s = T(Time((t - times_[i]) * g.inverse_duration));
    const T x = T(T(T(g.a.x() * s + g.b.x()) * s + g.c.x()) * s);
    const T y = T(T(T(g.a.y() * s + g.b.y()) * s + g.c.y()) * s);
    const T z = T(T(T(g.a.z() * s + g.b.z()) * s + g.c.z()) * s);
    if (beyond_half_turn_[i]) return attitudes_[i] * from_rotation_vector(Vector3(x, y, z));
    if (short_series_[i]) return attitudes_[i] * detail::exp_rotation_vector<T, true>(x, y, z);
    return attitudes_[i] * detail::exp_rotation_vector(x, y, z);
  }

  // evaluate() for m sorted times inside segment i: the segment's constants hoisted, a
  // loop that vectorises, on the instructions simd_level() picks.
  void evaluate_run(std::size_t i, const Time* HAMILTON_RESTRICT t, Quaternion<T>* HAMILTON_RESTRICT out,
                    std::size_t m) const {
    if (beyond_half_turn_[i]) {  // the series of exp_rotation_vector would not hold
      for (std::size_t j = 0; j < m; ++j) out[j] = evaluate(i, t[j]);
      return;
    }
    if (short_series_[i]) {
      evaluate_series_run<true>(i, t, out, m);
    } else {
      evaluate_series_run<false>(i, t, out, m);
    }
  }

  template <bool short_range>
  void evaluate_series_run(std::size_t i, const Time* HAMILTON_RESTRICT t, Quaternion<T>* HAMILTON_RESTRICT out,
                           std::size_t m) const {
    const Segment& g = segments_[i];
    const Time t0 = times_[i], inv = g.inverse_duration;
    const T ax = g.a.x(), ay = g.a.y(), az = g.a.z(), bx = g.b.x(), by = g.b.y(), bz = g.b.z();
    const T cx = g.c.x(), cy = g.c.y(), cz = g.c.z();
    const Quaternion<T> q0 = attitudes_[i];
    // The constants by value (by reference they would be loads that may alias out, too
    // many to version the loop for).
    detail::dispatched([&, t0, inv, ax, ay, az, bx, by, bz, cx, cy, cz, q0]() HAMILTON_LAMBDA_INLINE {
      for (std::size_t j = 0; j < m; ++j) {
        const T s = T(Time((t[j] - t0) * inv));
        const T x = T(T(T(ax * s + bx) * s + cx) * s);
        const T y = T(T(T(ay * s + by) * s + cy) * s);
        const T z = T(T(T(az * s + bz) * s + cz) * s);
        out[j] = detail::product_by_components(q0, detail::exp_rotation_vector<T, short_range>(x, y, z));
      }
    });
  }

  // Attitude, body rate and (if wanted) body acceleration at t, the formulas in W.
  Kinematics kinematics(const Time& t, bool acceleration) const {
    if (detail::is_nan(t)) fail("query time is NaN");
    if (!(t >= start_time() && t <= end_time())) return outside(t);
    const std::size_t i = segment_index(t);
    const Segment& g = segments_[i];
    const W inv = W(g.inverse_duration);
    const W s = W(Time((t - times_[i]) * g.inverse_duration));
    const Vec3W a = wide(g.a), b = wide(g.b), c = wide(g.c);
    const Vec3W r = ((a * s + b) * s + c) * s;
    // Derivatives in s, the time scale applied last (ω = J r_s / Δ, α = (J r_ss + N(r, r_s)) / Δ²,
    // N quadratic in its rate), so that a scale beyond W's range gives ±∞, never 0·∞.
    const Vec3W rs = (W(3) * a * s + W(2) * b) * s + c;
    const detail::So3JacobianCoefficients<W> k(r.norm());
    Kinematics out;
    out.q = t == times_[i + 1] ? attitudes_[i + 1] : evaluate(i, t);
    out.w = detail::right_jacobian_times(r, k, rs) * inv;
    if (acceleration) {
      const Vec3W rss = W(6) * a * s + W(2) * b;
      out.a = ((detail::right_jacobian_times(r, k, rss) + detail::jacobian_rate_term(r, k, rs)) * inv) * inv;
    } else {
      out.a = Vec3W::Zero();
    }
    return out;
  }

  // Outside the span: attitude and rates by the extrapolation policy (throws for none).
  Kinematics outside(const Time& t) const {
    if (detail::is_nan(t)) fail("query time is NaN");
    const auto clamp = [&](bool before) {
      Kinematics out;
      out.q = before ? attitudes_.front() : attitudes_.back();
      out.w = Vec3W::Zero();
      out.a = Vec3W::Zero();
      return out;
    };
    const auto extend = [&](bool before) -> std::optional<Kinematics> {
      const Vector3& w = before ? key_rates_.front() : key_rates_.back();
      const Time dt = Time(t - (before ? start_time() : end_time()));
      const bool fits = detail::is_finite(dt) && detail::abs_value(dt) <= Time(std::numeric_limits<T>::max());
      const Vector3 rv = fits ? Vector3(w * T(dt)) : Vector3::Zero();
      if (!fits || !detail::is_finite(rv.norm())) return std::nullopt;
      Kinematics out;
      out.q = (before ? attitudes_.front() : attitudes_.back()) * from_rotation_vector(rv);
      out.w = wide(w);
      out.a = Vec3W::Zero();
      return out;
    };
    return detail::extrapolate<Kinematics>(options_.extrapolation, "hamilton::AttitudeSpline::at", t, start_time(),
                                           end_time(), clamp, extend);
  }

  // The key rates ω_0 … ω_{n−1} (body frame), then each segment's cubic.
  //
  // With d_i = J(ρ_i)⁻¹ ω_{i+1} the end derivative of segment i (ρ_i = log(q_i* q_{i+1}),
  // Δ_i its duration), the Hermite cubic in time τ = t − t_i is
  //   r_i = ((−2ρ_i + Δ_i(ω_i + d_i)) τ³/Δ_i³ + (3ρ_i − Δ_i(2ω_i + d_i)) τ²/Δ_i² + ω_i τ,
  // and equal body accelerations at key j (end of segment j−1, start of segment j), using
  // J(ρ) ρ = ρ and J J⁻¹ = I, read
  //   (2/Δ_{j−1}) J(ρ_{j−1}) ω_{j−1} + 4 (1/Δ_{j−1} + 1/Δ_j) ω_j + (2/Δ_j) J(ρ_j)⁻¹ ω_{j+1}
  //     = 6 ρ_{j−1}/Δ_{j−1}² + 6 ρ_j/Δ_j² − (dJ/dt) d_{j−1}   (at ρ_{j−1}),
  // block tridiagonal in the interior rates; the last term depends on ω_j and is iterated.
  void solve() {
    const Chords chords = key_chords();
    std::vector<Vec3W> w = end_rates(chords);
    iterations_ = 0;
    if (times_.size() > 2) solve_interior_rates(chords, w);
    check_rates(w);
    key_rates_.resize(w.size());
    for (std::size_t i = 0; i < w.size(); ++i) key_rates_[i] = narrowed(w[i]);
    build_segments(chords, w);
  }

  // Per segment i: ρ_i = log(q_i* q_{i+1}), its duration Δ_i, and J(ρ_i)'s coefficients.
  struct Chords {
    std::vector<Vec3W> rho;
    std::vector<W> dt;
    std::vector<detail::So3JacobianCoefficients<W>> coef;
  };

  Chords key_chords() const {
    const std::size_t m = times_.size() - 1;
    Chords c;
    c.rho.resize(m);
    c.dt.resize(m);
    c.coef.reserve(m);
    for (std::size_t i = 0; i < m; ++i) {
      const Quaternion<W> qa = attitudes_[i].template cast<W>(), qb = attitudes_[i + 1].template cast<W>();
      c.rho[i] = to_rotation_vector(Quaternion<W>(qa.conjugate() * qb));
      c.dt[i] = W(Time(times_[i + 1] - times_[i]));
      c.coef.emplace_back(c.rho[i].norm());
    }
    return c;
  }

  // The rates at the two ends (the end chords', or the parabolic ends'); the interior ones 0.
  std::vector<Vec3W> end_rates(const Chords& c) const {
    const std::size_t n = times_.size(), m = n - 1;
    std::vector<Vec3W> w(n, Vec3W::Zero());
    w[0] = c.rho[0] / c.dt[0];
    w[n - 1] = c.rho[m - 1] / c.dt[m - 1];
    if (options_.ends == SplineEnds::parabolic && n > 2) {
      w[0] = parabolic_end_rate(true);
      w[n - 1] = parabolic_end_rate(false);
    }
    return w;
  }

  // J(ρ_i) and J(ρ_i)⁻¹ as matrices.
  static Mat3W jacobian_matrix(const Chords& c, std::size_t i) {
    Mat3W out;
    for (int col = 0; col < 3; ++col) {
      out.col(col) = detail::right_jacobian_times(c.rho[i], c.coef[i], Vec3W(Vec3W::Unit(col)));
    }
    return out;
  }
  static Mat3W inverse_jacobian_matrix(const Chords& c, std::size_t i) {
    Mat3W out;
    for (int col = 0; col < 3; ++col) {
      out.col(col) = detail::inverse_right_jacobian_times(c.rho[i], c.coef[i], Vec3W(Vec3W::Unit(col)));
    }
    return out;
  }

  // Block LU of the tridiagonal matrix over the interior keys j = 1 … n−2 (index j−1):
  // D'_j = D_j − L_j G_{j−1}, G_j = D'_j⁻¹ U_j; and the constant part of the right-hand side
  // with the known end rates moved over.
  struct InteriorSystem {
    std::vector<Mat3W> lower, dinv, g;
    std::vector<Vec3W> b0;
  };

  static InteriorSystem factor_interior(const Chords& c, const std::vector<Vec3W>& w) {
    const std::size_t n = w.size(), k = n - 2;
    const std::vector<W>& dt = c.dt;
    InteriorSystem sys;
    sys.lower.resize(k);
    sys.dinv.resize(k);
    sys.g.resize(k);
    for (std::size_t j = 0; j < k; ++j) {
      const std::size_t key = j + 1;
      Mat3W d = Mat3W::Identity() * (W(4) * (W(1) / dt[key - 1] + W(1) / dt[key]));
      sys.lower[j] = jacobian_matrix(c, key - 1) * (W(2) / dt[key - 1]);
      if (j > 0) d -= sys.lower[j] * sys.g[j - 1];
      sys.dinv[j] = detail::inverse3(d);
      if (j + 1 < k) sys.g[j] = sys.dinv[j] * (inverse_jacobian_matrix(c, key) * (W(2) / dt[key]));
    }
    sys.b0.resize(k);
    for (std::size_t j = 0; j < k; ++j) {
      const std::size_t key = j + 1;
      sys.b0[j] = W(6) * (c.rho[key - 1] / (dt[key - 1] * dt[key - 1]) + c.rho[key] / (dt[key] * dt[key]));
    }
    sys.b0[0] -= sys.lower[0] * w[0];
    sys.b0[k - 1] -= inverse_jacobian_matrix(c, n - 2) * (W(2) / dt[n - 2]) * w[n - 1];
    return sys;
  }

  // The interior rates: from the chord rates as the first guess, sweeps of the factored
  // system with the (dJ/dt) term of the current rates, until no rate moves by more than a
  // few ulps of the largest.
  void solve_interior_rates(const Chords& c, std::vector<Vec3W>& w) {
    const std::size_t n = w.size(), m = n - 1, k = n - 2;
    const InteriorSystem sys = factor_interior(c, w);
    for (std::size_t key = 1; key + 1 < n; ++key) {
      w[key] = (c.rho[key - 1] / c.dt[key - 1] + c.rho[key] / c.dt[key]) / W(2);
    }
    W scale = W(0);
    for (std::size_t i = 0; i < m; ++i) scale = std::max(scale, W(c.rho[i].norm() / c.dt[i]));
    const W tolerance = W(8) * std::numeric_limits<W>::epsilon() * (scale > W(0) ? scale : W(1));
    std::vector<Vec3W> y(k);
    bool converged = false;
    while (!converged && iterations_ < detail::max_rate_iterations) {
      ++iterations_;
      for (std::size_t j = 0; j < k; ++j) {
        const std::size_t key = j + 1;
        const Vec3W d = detail::inverse_right_jacobian_times(c.rho[key - 1], c.coef[key - 1], w[key]);
        Vec3W rhs = sys.b0[j] - detail::jacobian_rate_term(c.rho[key - 1], c.coef[key - 1], d);
        if (j > 0) rhs -= sys.lower[j] * y[j - 1];
        y[j] = sys.dinv[j] * rhs;
      }
      W change = W(0);
      Vec3W next = w[n - 1];  // ω_{j+1} for the back substitution (unused at the last key)
      for (std::size_t j = k; j-- > 0;) {
        const Vec3W v = j + 1 < k ? Vec3W(y[j] - sys.g[j] * next) : y[j];
        change = std::max(change, W((v - w[j + 1]).cwiseAbs().maxCoeff()));
        w[j + 1] = v;
        next = v;
      }
      if (!detail::is_finite(change)) break;
      converged = change <= tolerance;
    }
    if (!converged) {
      std::ostringstream os;
      os << "the angular-rate equations did not converge in " << detail::max_rate_iterations
         << " iterations (keys nearly a half turn apart at very uneven spacing?)";
      fail(os.str());
    }
  }

  void check_rates(const std::vector<Vec3W>& w) const {
    for (std::size_t i = 0; i < w.size(); ++i) {
      if (!detail::is_finite(W(w[i].norm())) || !(w[i].norm() <= W(std::numeric_limits<T>::max()))) {
        std::ostringstream os;
        os << "the angular rate at key " << i << " is not representable (keys too close in time for the turn between them)";
        fail(os.str());
      }
    }
  }

  // Each segment's cubic from its chord and end rates, with the checks that it can be
  // evaluated in T and which series its exp takes.
  void build_segments(const Chords& ch, const std::vector<Vec3W>& w) {
    const std::size_t m = ch.rho.size();
    segments_.resize(m);
    beyond_half_turn_.assign(m, 0);
    short_series_.assign(m, 0);
    for (std::size_t i = 0; i < m; ++i) {
      const Vec3W c = w[i] * ch.dt[i];  // Δ ω_i
      const Vec3W e = detail::inverse_right_jacobian_times(ch.rho[i], ch.coef[i], w[i + 1]) * ch.dt[i];  // Δ d_i
      const Vec3W a = W(-2) * ch.rho[i] + c + e;
      const Vec3W b = W(3) * ch.rho[i] - W(2) * c - e;
      segments_[i].inverse_duration = Time(Time(1) / Time(times_[i + 1] - times_[i]));
      segments_[i].a = narrowed(a);
      segments_[i].b = narrowed(b);
      segments_[i].c = narrowed(c);
      check_segment_cubic(i);
      // |r(s)| ≤ |A| + |B| + |C| on [0, 1]: where that may pass a half turn (less a margin
      // for rounding), evaluate exp by from_rotation_vector instead of the series.
      const W bound = detail::scaled_norm(a) + detail::scaled_norm(b) + detail::scaled_norm(c);
      beyond_half_turn_[i] = !(bound <= W(detail::half_turn_series_bound));
      short_series_[i] = bound <= W(detail::short_series_bound);
      check_segment_turn(i, bound, ch.dt[i]);
    }
  }

  void check_segment_cubic(std::size_t i) const {
    bool finite = true;
    for (int k = 0; k < 3; ++k) {
      finite = finite && detail::is_finite(segments_[i].a(k)) && detail::is_finite(segments_[i].b(k)) &&
               detail::is_finite(segments_[i].c(k));
    }
    if (!finite) {
      std::ostringstream os;
      os << "segment " << i << "'s cubic is not representable in the attitudes' scalar (a rate too large for "
         << "the segment's duration)";
      fail(os.str());
    }
  }

  void check_segment_turn(std::size_t i, const W& bound, const W& dt) const {
    // A segment that may turn through 2^50 rad (rate × duration) has attitudes whose angle
    // is lost to rounding, and kinematics whose squares overflow: refused.
    if (!(bound <= W(detail::max_segment_turn))) {
      std::ostringstream os;
      os << "segment " << i << " may turn through " << bound << " rad (its rates times its duration): "
         << "beyond 2^50 rad the attitudes carry no angle";
      fail(os.str());
    }
    // Its angular acceleration is at most of the order of bound (1 + bound) / Δ²: where
    // that overflows W (keys ~1e-150 s apart) the kinematics would be ∞ − ∞.
    const W inv_dt = W(1) / dt;
    if (!detail::is_finite(W(W(W(bound * inv_dt) * inv_dt) * W(W(8) + bound)))) {
      std::ostringstream os;
      os << "segment " << i << " (" << dt << " long, turning " << bound
         << " rad) has an angular acceleration beyond the range of the arithmetic";
      fail(os.str());
    }
  }

  std::vector<Time> times_;
  std::vector<Quaternion<T>> attitudes_;
  SplineOptions<T> options_;
  std::vector<Segment> segments_;
  std::vector<Vector3> key_rates_;
  std::vector<unsigned char> beyond_half_turn_;  // per segment: |r(s)| may exceed half_turn_series_bound
  std::vector<unsigned char> short_series_;      // per segment: |r(s)| ≤ short_series_bound
  int iterations_ = 0;
};

}  // namespace hamilton
