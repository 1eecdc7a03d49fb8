// hamilton/trajectory_options.hpp — what every trajectory (AttitudeTrajectory,
// AttitudeSpline, PoseTrajectory) takes: the type of its times, its policy outside the span
// of its samples, and the tolerance of its attitudes' norms.
#pragma once

#include <type_traits>

namespace hamilton {

/// What a trajectory's at() does with a time outside [start_time(), end_time()].
enum class Extrapolation {
  none,               ///< throw std::out_of_range (the default)
  clamp,              ///< hold the first or last attitude
  constant_velocity,  ///< continue the first or last segment at its angular velocity
};

/// The default time type of a trajectory whose attitudes are T: double for float and
/// double attitudes (GPS seconds of week, ~3.5·10^5 s, or Unix time, ~1.7·10^9 s, keep
/// their sub-microsecond steps, which float's 0.03 s and 128 s spacing there do not), T
/// itself for wider scalars (long double, multiprecision), which double would narrow.
template <typename T>
using default_time_t = std::conditional_t<std::is_floating_point_v<T> && sizeof(T) <= sizeof(double), double, T>;

/// Options of an AttitudeTrajectory.
template <typename T>
struct TrajectoryOptions {
  Extrapolation extrapolation = Extrapolation::none;  ///< The policy outside the samples' span.
  /// Attitudes with |‖q‖ − 1| up to this are normalised; farther from unit they are
  /// rejected as not attitudes. 1e-3 admits quaternions printed with a few digits.
  T norm_tolerance = T(1) / T(1000);
};

}  // namespace hamilton
