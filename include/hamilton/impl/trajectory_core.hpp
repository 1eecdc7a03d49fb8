// hamilton/impl/trajectory_core.hpp — what the trajectories (trajectory.hpp,
// attitude_spline.hpp, pose_trajectory.hpp) share: the checks of their samples, with their
// messages, and the policy outside the span of the samples, with its messages. Written once
// here; each class names itself in the messages.
#pragma once

#include <hamilton/core/scalar.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/trajectory_options.hpp>

#include <cstddef>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace hamilton {
namespace detail {

/// The checks of a trajectory's samples, with its messages (`who` names the class): sizes,
/// finite and strictly increasing times with representable intervals and reciprocals,
/// finite non-zero attitudes within the norm tolerance; then normalises the attitudes and
/// puts each on its predecessor's hemisphere. Throws std::invalid_argument.
template <typename T, typename Time>
void validate_and_normalise_samples(const char* who, const std::vector<Time>& times,
                                    std::vector<Quaternion<T>>& attitudes, const TrajectoryOptions<T>& options) {
  const auto fail = [who](const std::string& what) { throw std::invalid_argument(std::string(who) + ": " + what); };
  if (times.size() != attitudes.size()) {
    std::ostringstream os;
    os << times.size() << " times but " << attitudes.size() << " attitudes: the sizes must match";
    fail(os.str());
  }
  if (times.size() < 2) {
    std::ostringstream os;
    os << "needs at least 2 samples to interpolate, got " << times.size();
    fail(os.str());
  }
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (!detail::is_finite(times[i])) {
      std::ostringstream os;
      os << "time " << i << " is not finite (" << times[i] << ")";
      fail(os.str());
    }
    if (i > 0 && !(times[i] > times[i - 1])) {
      std::ostringstream os;
      os << "times must be strictly increasing, but time " << i << " (" << times[i] << ") follows "
         << times[i - 1];
      fail(os.str());
    }
    // τ = (t − t_i)·(1/Δt) needs a finite Δt and a finite 1/Δt: samples closer than
    // 1/max() or farther apart than max() would turn every τ into NaN.
    if (i > 0) {
      const Time dt = Time(times[i] - times[i - 1]);
      if (!detail::is_finite(dt) || !detail::is_finite(Time(Time(1) / dt))) {
        std::ostringstream os;
        os << "times " << i - 1 << " and " << i << " (" << times[i - 1] << ", " << times[i] << ") are " << dt
           << " apart: the interval or its reciprocal is not representable";
        fail(os.str());
      }
    }
  }
  if (detail::is_nan(options.norm_tolerance)) fail("the norm tolerance is NaN: no attitude would be accepted");
  for (std::size_t i = 0; i < attitudes.size(); ++i) {
    Quaternion<T>& q = attitudes[i];
    bool finite = true;
    T m = T(0);  // the largest |coefficient|
    for (int c = 0; c < 4; ++c) {
      finite = finite && detail::is_finite(q[c]);
      const T a = detail::abs_value(q[c]);
      if (a > m) m = a;
    }
    if (!finite) {
      std::ostringstream os;
      os << "attitude " << i << " " << q << " is not finite";
      fail(os.str());
    }
    if (!(m > T(0))) {
      std::ostringstream os;
      os << "attitude " << i << " is the zero quaternion";
      fail(os.str());
    }
    // For float, double and long double the norm of q scaled by the power of two of its
    // largest coefficient (exact: the same quotient for ordinary q), so that neither |q|²
    // nor the quotient under- or overflows, as checked_normalized() does; the norm itself
    // scaled back (infinite only beyond T's range, where it is far from 1). Wider scalars'
    // ranges need no scaling.
    Quaternion<T> s = q;
    T ns = q.norm();
    T n = ns;
    if constexpr (std::is_floating_point_v<T>) {
      const detail::PowerOfTwoScale<T> k(m);
      s = Quaternion<T>(k.down(q.w()), k.down(q.x()), k.down(q.y()), k.down(q.z()));
      ns = s.norm();
      n = k.up(ns);
    }
    if (!(detail::abs_value(T(n - T(1))) <= options.norm_tolerance)) {
      std::ostringstream os;
      os << "attitude " << i << " " << q << " has norm " << n << ", farther from 1 than the tolerance "
         << options.norm_tolerance << ": not a unit quaternion";
      fail(os.str());
    }
    q = s / ns;
    // The hemisphere by slerp's own arc decision (detail::arc_dot), so that the segment
    // evaluated at its end returns the stored attitude, not its negation, at a tie.
    if (i > 0 && detail::arc_dot(attitudes[i - 1], q) < T(0)) q = -q;
  }
}

/// A query time outside the span [start, end] by the policy e, for the function `where`
/// ("hamilton::AttitudeTrajectory::at", …): clamp(before) for Extrapolation::clamp;
/// extend(before) for constant_velocity, which returns nothing where the time is too far out
/// to extrapolate; std::out_of_range naming the time and the span for none and for a time
/// too far out. before: t precedes the span. Precondition: t is not NaN and outside the span.
template <typename Result, typename Time, typename Clamp, typename Extend>
Result extrapolate(Extrapolation e, const char* where, const Time& t, const Time& start, const Time& end,
                   const Clamp& clamp, const Extend& extend) {
  const bool before = t < start;
  const char* why = "and no extrapolation was chosen";
  switch (e) {
    case Extrapolation::clamp:
      return clamp(before);
    case Extrapolation::constant_velocity: {
      std::optional<Result> r = extend(before);
      if (r) return *r;
      why = "to extrapolate at constant velocity";
      break;
    }
    case Extrapolation::none:
      break;
  }
  std::ostringstream os;
  const bool too_far = e == Extrapolation::constant_velocity;
  os << where << ": time " << t << (too_far ? " is too far outside the span [" : " is outside the span [") << start
     << ", " << end << "] " << why;
  throw std::out_of_range(os.str());
}

}  // namespace detail
}  // namespace hamilton
