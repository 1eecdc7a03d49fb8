// hamilton/trajectory.hpp — time-stamped attitudes, interpolated by SLERP.
//
// The seed's use of SLERP: a GNSS/INS unit gives attitude at 100–200 Hz, a LiDAR or
// line camera needs one for every point or scan line (10^5–10^6 per second).
// AttitudeTrajectory keeps the samples, precomputes each segment's great circle once,
// and answers single queries by binary search and batches of sorted queries in one
// forward pass.
#pragma once

#include <hamilton/core/fast_trig.hpp>
#include <hamilton/core/scalar.hpp>
#include <hamilton/impl/sorted_queries.hpp>
#include <hamilton/impl/trajectory_core.hpp>
#include <hamilton/dispatch.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/slerp.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace hamilton {

/// Attitudes q_i at strictly increasing times t_i (body → world, active: v_world = q v_body q*),
/// interpolated by SLERP between the bracketing samples.
///
/// T is the attitudes' scalar, Time the times' (default_time_t<T>: double for float
/// attitudes). The interpolation parameter τ = (t − t_i)·(1/(t_{i+1} − t_i)) is formed in
/// Time and only then rounded to T, so an epoch of 1.7·10^9 s loses nothing that Time can
/// resolve.
///
/// On construction the attitudes are normalised and each is put on the hemisphere of its
/// predecessor (q_{i+1} → −q_{i+1} when q_i·q_{i+1} < 0), so every segment takes the
/// shorter arc; attitudes() returns them so. at(t_i) returns attitudes()[i] exactly.
template <typename T, typename Time = default_time_t<T>>
class AttitudeTrajectory {
 public:
  using Scalar = T;                         ///< The attitudes' scalar.
  using TimeType = Time;                    ///< The times' type (double for float and double T).
  using Vector3 = Eigen::Matrix<T, 3, 1>;  ///< Angular velocities.

  /// Validates and precomputes. Throws std::invalid_argument, naming the sample, for:
  /// fewer than 2 samples, different numbers of times and attitudes, a non-finite time,
  /// times not strictly increasing, two consecutive times whose difference or its
  /// reciprocal is not finite (closer than 1/max() or farther apart than max()), a zero
  /// or non-finite attitude, or an attitude whose norm is farther than
  /// options.norm_tolerance from 1.
  AttitudeTrajectory(std::vector<Time> times, std::vector<Quaternion<T>> attitudes,
                     TrajectoryOptions<T> options = TrajectoryOptions<T>())
      : times_(std::move(times)), attitudes_(std::move(attitudes)), options_(options) {
    validate_and_normalise();
    segments_.reserve(times_.size() - 1);
    for (std::size_t i = 0; i + 1 < times_.size(); ++i) {
      segments_.push_back(Segment(times_[i], times_[i + 1], attitudes_[i], attitudes_[i + 1]));
    }
  }

  /// Convenience: the extrapolation policy alone.
  AttitudeTrajectory(std::vector<Time> times, std::vector<Quaternion<T>> attitudes, Extrapolation extrapolation)
      : AttitudeTrajectory(std::move(times), std::move(attitudes), options_with(extrapolation)) {}

  /// Times given in the attitudes' scalar where Time is another type (as when the two were
  /// one type): converted to Time, exactly when Time is the wider type. (A template, so
  /// that a braced list of times picks the constructors above.)
  template <typename U, std::enable_if_t<std::is_same_v<U, T> && !std::is_same_v<U, Time>, int> = 0>
  AttitudeTrajectory(const std::vector<U>& times, std::vector<Quaternion<T>> attitudes,
                     TrajectoryOptions<T> options = TrajectoryOptions<T>())
      : AttitudeTrajectory(std::vector<Time>(times.begin(), times.end()), std::move(attitudes), options) {}
  /// The same, with the extrapolation policy alone.
  template <typename U, std::enable_if_t<std::is_same_v<U, T> && !std::is_same_v<U, Time>, int> = 0>
  AttitudeTrajectory(const std::vector<U>& times, std::vector<Quaternion<T>> attitudes, Extrapolation extrapolation)
      : AttitudeTrajectory(std::vector<Time>(times.begin(), times.end()), std::move(attitudes),
                           options_with(extrapolation)) {}

  /// The number of samples.
  std::size_t size() const { return times_.size(); }
  /// The first sample's time.
  const Time& start_time() const { return times_.front(); }
  /// The last sample's time.
  const Time& end_time() const { return times_.back(); }
  /// The samples' times, strictly increasing, as given.
  const std::vector<Time>& times() const { return times_; }
  /// The attitudes as stored: normalised, consecutive ones on the same hemisphere.
  const std::vector<Quaternion<T>>& attitudes() const { return attitudes_; }
  /// The policy outside [start_time(), end_time()].
  Extrapolation extrapolation() const { return options_.extrapolation; }

  /// The attitude at time t: SLERP between the samples that bracket t.
  /// Outside the span: std::out_of_range naming t and the span, unless the options chose
  /// an extrapolation (clamp holds the end attitudes out to ±∞; constant_velocity throws
  /// std::out_of_range for ±∞ and for times so far out that the rotation angle overflows). A NaN
  /// time throws std::invalid_argument.
  Quaternion<T> at(const Time& t) const {
    if (detail::is_nan(t)) fail("query time is NaN");
    if (!(t >= start_time() && t <= end_time())) return outside(t);
    return segments_[segment_index(t)].at(t);
  }

  /// Samples the trajectory at n times into out[0 … n−1]. Sorted (non-decreasing) times
  /// take one forward pass over the segments (jumping by binary search over segments with
  /// no query); unsorted ones are still answered correctly, by a binary search each. The
  /// results are at()'s, element by element, to within 1 eps (a vectorised loop may contract
  /// multiply-adds differently), and exact at the sample times. Throws as at() does, for the
  /// first offending time, before writing anything.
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

  /// The check of sample(): scans the n times once (span, NaN, order) and throws as at()
  /// does for the first time it refuses; what it found, for sample_checked().
  QueryScan checked_queries(const Time* query_times, std::size_t n) const {
    return detail::checked_queries(
        query_times, n, start_time(), end_time(), [&] { fail("query time is NaN"); },
        [&](const Time& t) { (void)outside(t); });
  }

  /// sample() for times that checked_queries() has passed, given what it found (so that
  /// PoseTrajectory and georeferencing scan a batch once).
  void sample_checked(const Time* query_times, std::size_t n, Quaternion<T>* out, const QueryScan& scan) const {
    if (!scan.sorted) {
      for (std::size_t i = 0; i < n; ++i) out[i] = at(query_times[i]);
      return;
    }
    // Sorted: one forward pass over the segments. Each run of queries inside one segment
    // is evaluated by a tight loop with that segment's constants hoisted, which
    // vectorises (no gathers, no branches).
    std::size_t i = 0;
    while (i < n && !(query_times[i] >= start_time())) {  // before the span: extrapolate
      out[i] = outside(query_times[i]);
      ++i;
    }
    i = detail::for_each_segment_run(times_, query_times, i, n, [&](std::size_t k, std::size_t first, std::size_t m) {
      segments_[k].evaluate(query_times + first, out + first, m);
    });
    for (; i < n; ++i) out[i] = at_or_outside(query_times[i]);  // the end time, and after it
  }

  /// Samples at every time of `query_times`; see the pointer form.
  std::vector<Quaternion<T>> sample(const std::vector<Time>& query_times) const {
    std::vector<Quaternion<T>> out(query_times.size());
    sample(query_times.data(), query_times.size(), out.data());
    return out;
  }

  /// Query times in the attitudes' scalar where Time is another type: converted to Time
  /// first (a copy; pass Time to avoid it).
  template <typename U, std::enable_if_t<std::is_same_v<U, T> && !std::is_same_v<U, Time>, int> = 0>
  void sample(const U* query_times, std::size_t n, Quaternion<T>* out) const {
    const std::vector<Time> converted(query_times, query_times + n);
    sample(converted.data(), n, out);
  }
  /// The vector form of the same.
  template <typename U, std::enable_if_t<std::is_same_v<U, T> && !std::is_same_v<U, Time>, int> = 0>
  std::vector<Quaternion<T>> sample(const std::vector<U>& query_times) const {
    return sample(std::vector<Time>(query_times.begin(), query_times.end()));
  }

  /// The index i of the segment [t_i, t_{i+1}] used for time t (clamped to the first or
  /// last segment outside the span); a time equal to t_i uses segment i (i < size − 1).
  std::size_t segment_index(const Time& t) const { return detail::segment_of(times_, t); }

  /// The constant angular velocity (rad per unit of time) of segment i (the segment's index,
  /// not a time: segment_index(t) gives it), in the world frame: q_{i+1} q_i* is the rotation
  /// by |ω|·Δt about ω/|ω|.
  Vector3 segment_angular_velocity_world(std::size_t i) const {
    check_segment(i);
    return per_time(to_rotation_vector(attitudes_[i + 1] * attitudes_[i].conjugate()), i);
  }

  /// The same angular velocity of segment i in the body frame of the segment: q_i* q_{i+1}.
  Vector3 segment_angular_velocity_body(std::size_t i) const {
    check_segment(i);
    return per_time(to_rotation_vector(attitudes_[i].conjugate() * attitudes_[i + 1]), i);
  }

  /// Deprecated: takes a segment index, where AttitudeSpline::angular_velocity_world takes a
  /// time. Use segment_angular_velocity_world.
  [[deprecated("takes a segment index; use segment_angular_velocity_world(i)")]] Vector3 angular_velocity_world(
      std::size_t i) const {
    return segment_angular_velocity_world(i);
  }
  /// Deprecated: use segment_angular_velocity_body.
  [[deprecated("takes a segment index; use segment_angular_velocity_body(i)")]] Vector3 angular_velocity_body(
      std::size_t i) const {
    return segment_angular_velocity_body(i);
  }

 private:
  // One segment's great circle, precomputed: q(τ) = cos(τθ) q_i + sin(τθ) e, e = p/|p|,
  // with τ = (t − t_i)/(t_{i+1} − t_i) formed in Time.
  struct Segment {
    Time t0, t1, inverse_duration;
    T theta;
    Quaternion<T> start, end, unit_perp;

    Segment(const Time& a, const Time& b, const Quaternion<T>& qa, const Quaternion<T>& qb)
        : t0(a), t1(b), inverse_duration(Time(1) / Time(b - a)) {
      const detail::GreatCircle<T> arc(qa, qb);
      theta = arc.theta;
      start = arc.start;
      end = arc.end;
      // e = p/|p| (both scaled alike where |p|² would underflow); for equal ends p = 0 and
      // e = 0 keeps q = q_i.
      unit_perp = arc.perp_norm > T(0) ? Quaternion<T>(arc.perp / arc.perp_norm) : Quaternion<T>(T(0), T(0), T(0), T(0));
    }

    /// q(τ) for t in the segment, branch-free so that a loop over queries vectorises.
    /// Exact at t = t0 (τ = 0 gives cos = 1, sin = 0 exactly); at t = t1 use at().
    HAMILTON_ALWAYS_INLINE Quaternion<T> evaluate(const Time& t) const {
      const T tau = T(Time((t - t0) * inverse_duration));
      T s;
      T c;
      detail::sin_cos(T(tau * theta), s, c);
      return c * start + s * unit_perp;
    }

    /// evaluate() for m times in [t0, t1), into out: the loop the batch sampling runs.
    /// Runs on the vector instructions simd_level() picks (hamilton/dispatch.hpp).
    void evaluate(const Time* HAMILTON_RESTRICT t, Quaternion<T>* HAMILTON_RESTRICT out, std::size_t m) const {
      const Time a = t0, inv = inverse_duration;
      const T th = theta;
      const Quaternion<T> q0 = start, e = unit_perp;
      detail::dispatched([&]() HAMILTON_LAMBDA_INLINE {
        for (std::size_t i = 0; i < m; ++i) {
          T s;
          T c;
          detail::sin_cos(T(T(Time((t[i] - a) * inv)) * th), s, c);
          out[i] = c * q0 + s * e;
        }
      });
    }

    /// q(τ), exact at both ends.
    Quaternion<T> at(const Time& t) const { return t == t1 ? end : evaluate(t); }
  };

  // A rotation vector over segment i's duration, formed in Time (1/Δt may lie beyond T's
  // range where Time is wider); components beyond T's range become ±∞ explicitly.
  Vector3 per_time(const Vector3& rv, std::size_t i) const {
    if constexpr (std::is_same_v<T, Time>) {
      return rv * segments_[i].inverse_duration;
    } else {
      Vector3 out;
      for (int c = 0; c < 3; ++c) out(c) = detail::narrow_to<T>(Time(Time(rv(c)) * segments_[i].inverse_duration));
      return out;
    }
  }

  static TrajectoryOptions<T> options_with(Extrapolation e) {
    TrajectoryOptions<T> o;
    o.extrapolation = e;
    return o;
  }

  void check_segment(std::size_t i) const {
    if (i >= segments_.size()) {
      std::ostringstream os;
      os << "hamilton::AttitudeTrajectory: segment " << i << " does not exist (" << segments_.size()
         << " segments)";
      throw std::out_of_range(os.str());
    }
  }

  [[noreturn]] static void fail(const std::string& what) {
    throw std::invalid_argument("hamilton::AttitudeTrajectory: " + what);
  }

  void validate_and_normalise() {
    detail::validate_and_normalise_samples("hamilton::AttitudeTrajectory", times_, attitudes_, options_);
  }

  Quaternion<T> at_or_outside(const Time& t) const {
    return t >= start_time() && t <= end_time() ? segments_[segment_index(t)].at(t) : outside(t);
  }

  Quaternion<T> outside(const Time& t) const {
    if (detail::is_nan(t)) fail("query time is NaN");
    const auto clamp = [&](bool before) { return before ? attitudes_.front() : attitudes_.back(); };
    const auto extend = [&](bool before) -> std::optional<Quaternion<T>> {
      const Segment& s = before ? segments_.front() : segments_.back();
      // τ in Time, then in T: checked to fit before the conversion (converting a value
      // beyond T's range is undefined behaviour).
      const Time tau_wide = Time((t - s.t0) * s.inverse_duration);
      const bool fits =
          detail::is_finite(tau_wide) && detail::abs_value(tau_wide) <= Time(std::numeric_limits<T>::max());
      const T tau = fits ? T(tau_wide) : T(0);
      const T angle = T(tau * s.theta);
      if (!fits || !detail::is_finite(angle)) return std::nullopt;
      T sn;
      T cs;
      detail::sine_cosine(angle, sn, cs);
      return Quaternion<T>(cs * s.start + sn * s.unit_perp);
    };
    return detail::extrapolate<Quaternion<T>>(options_.extrapolation, "hamilton::AttitudeTrajectory::at", t,
                                              start_time(), end_time(), clamp, extend);
  }

  std::vector<Time> times_;
  std::vector<Quaternion<T>> attitudes_;
  TrajectoryOptions<T> options_;
  std::vector<Segment> segments_;
};

}  // namespace hamilton
