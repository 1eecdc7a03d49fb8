// Fuzz harness: trajectory.hpp. Invariants: construction either throws std::invalid_argument
// or gives a trajectory whose attitudes are unit and consecutive ones on one hemisphere; at()
// returns a finite unit quaternion, attitudes()[i] exactly at t_i, or throws
// std::out_of_range / std::invalid_argument as documented; sample() agrees with at() element
// by element and throws (before writing) exactly when some at() would. The same samples
// make an AttitudeSpline, with the same invariants, and finite rates.
#include <hamilton/attitude_spline.hpp>
#include <hamilton/trajectory.hpp>

#include "fuzz_support.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

using hamilton_fuzz::finite;
using hamilton_fuzz::unit;

namespace {

enum class Outcome { value, out_of_range, invalid_argument };

template <typename T>
Outcome query(const hamilton::AttitudeTrajectory<T>& traj, typename hamilton::AttitudeTrajectory<T>::TimeType t,
              hamilton::Quaternion<T>& q) {
  try {
    q = traj.at(t);
    return Outcome::value;
  } catch (const std::out_of_range&) {
    return Outcome::out_of_range;
  } catch (const std::invalid_argument&) {
    return Outcome::invalid_argument;
  }
}

template <typename T>
void run(hamilton_fuzz::Input& in) {
  using Q = hamilton::Quaternion<T>;
  using Time = typename hamilton::AttitudeTrajectory<T>::TimeType;  // double for float attitudes
  const T eps = std::numeric_limits<T>::epsilon();
  const std::size_t n = in.index(12);
  std::vector<Time> times(n);
  std::vector<Q> attitudes(n);
  Time t = in.value<Time>(Time(1e6));
  for (std::size_t i = 0; i < n; ++i) {
    times[i] = t;
    const std::size_t kind = in.index(8);
    t = kind == 0 ? in.any_value<Time>() : Time(t + std::abs(in.value<Time>(kind == 1 ? Time(1e-6) : Time(1))));
    attitudes[i] = in.index(4) == 0 ? in.quaternion<T>() : in.unit_quaternion<T>();
  }
  hamilton::TrajectoryOptions<T> options;
  options.extrapolation = static_cast<hamilton::Extrapolation>(in.index(3));
  if (in.index(4) == 0) options.norm_tolerance = in.value<T>(T(1));
  try {
    const hamilton::AttitudeTrajectory<T> traj(times, attitudes, options);
    const std::vector<Q>& stored = traj.attitudes();
    for (std::size_t i = 0; i < stored.size(); ++i) {
      HAMILTON_FUZZ_CHECK(unit(stored[i], T(4)));
      if (i > 0) HAMILTON_FUZZ_CHECK(hamilton::detail::arc_dot(stored[i - 1], stored[i]) >= T(0));
      HAMILTON_FUZZ_CHECK(traj.at(traj.times()[i]) == stored[i]);
    }
    const std::size_t m = in.index(40);
    std::vector<Time> ts(m);
    const Time span = Time(traj.end_time() - traj.start_time());
    for (Time& x : ts) {
      const std::size_t kind = in.index(6);
      x = kind == 0 ? in.any_value<Time>()
                    : kind == 1 ? traj.times()[in.index(traj.size())]
                                : Time(traj.start_time() + span * (in.value<Time>() + Time(1)) / Time(2) * Time(kind == 2 ? 3 : 1));
    }
    if (in.index(2) == 0) std::sort(ts.begin(), ts.end(), [](Time x, Time y) { return x < y; });
    std::vector<Q> single(m);
    bool any_throws = false;
    for (std::size_t i = 0; i < m; ++i) {
      const Outcome o = query(traj, ts[i], single[i]);
      if (o != Outcome::value) {
        any_throws = true;
        if (hamilton::detail::is_nan(ts[i])) HAMILTON_FUZZ_CHECK(o == Outcome::invalid_argument);
        continue;
      }
      HAMILTON_FUZZ_CHECK(finite(single[i]));
      HAMILTON_FUZZ_CHECK(unit(single[i], T(16)));
    }
    std::vector<Q> batch(m, Q(7, 7, 7, 7));
    try {
      traj.sample(ts.data(), m, batch.data());
      HAMILTON_FUZZ_CHECK(!any_throws);
      for (std::size_t i = 0; i < m; ++i) HAMILTON_FUZZ_CHECK(hamilton::is_approx(batch[i], single[i], T(hamilton_fuzz::batch_eps) * eps));
    } catch (const std::out_of_range&) {
      HAMILTON_FUZZ_CHECK(any_throws);
      for (const Q& q : batch) HAMILTON_FUZZ_CHECK(q == Q(7, 7, 7, 7));  // nothing written
    } catch (const std::invalid_argument&) {
      HAMILTON_FUZZ_CHECK(any_throws);
      for (const Q& q : batch) HAMILTON_FUZZ_CHECK(q == Q(7, 7, 7, 7));
    }
  } catch (const std::invalid_argument&) {
    // Rejected input: fewer than two samples, bad times or attitudes.
  }
  try {
    hamilton::SplineOptions<T> so;
    so.extrapolation = options.extrapolation;
    so.norm_tolerance = options.norm_tolerance;
    so.ends = in.index(2) == 0 ? hamilton::SplineEnds::chord_rate : hamilton::SplineEnds::parabolic;
    const hamilton::AttitudeSpline<T> spline(times, attitudes, so);
    const std::vector<Q>& stored = spline.attitudes();
    for (std::size_t i = 0; i < stored.size(); ++i) {
      HAMILTON_FUZZ_CHECK(unit(stored[i], T(4)));
      HAMILTON_FUZZ_CHECK(spline.at(spline.times()[i]) == stored[i]);
    }
    const std::size_t m = in.index(20);
    std::vector<Time> ts(m);
    const Time span = Time(spline.end_time() - spline.start_time());
    for (Time& x : ts) x = Time(spline.start_time() + span * (in.value<Time>() + Time(1)) / Time(2) * Time(1.2));
    std::sort(ts.begin(), ts.end(), [](Time x, Time y) { return x < y; });
    std::vector<Q> single(m), batch(m);
    bool any_throws = false;
    for (std::size_t i = 0; i < m; ++i) {
      try {
        single[i] = spline.at(ts[i]);
        HAMILTON_FUZZ_CHECK(finite(single[i]));
        HAMILTON_FUZZ_CHECK(unit(single[i], T(64)));
        const auto w = spline.angular_velocity_body(ts[i]);
        const auto a = spline.angular_acceleration_world(ts[i]);
        // No NaN (an acceleration beyond T's range may round to ±∞).
        for (int c = 0; c < 3; ++c) HAMILTON_FUZZ_CHECK(!hamilton::detail::is_nan(w(c)) && !hamilton::detail::is_nan(a(c)));
      } catch (const std::out_of_range&) {
        any_throws = true;
      }
    }
    try {
      spline.sample(ts.data(), m, batch.data());
      HAMILTON_FUZZ_CHECK(!any_throws);
      for (std::size_t i = 0; i < m; ++i)
        HAMILTON_FUZZ_CHECK(hamilton::is_approx(batch[i], single[i], T(8 * hamilton_fuzz::batch_eps) * eps));
    } catch (const std::out_of_range&) {
      HAMILTON_FUZZ_CHECK(any_throws);
    }
  } catch (const std::invalid_argument&) {
    // Rejected input, or rate equations that do not converge (said so in the message).
  }
}

}  // namespace

void hamilton_fuzz::harness(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  double_or_float(in, run<double>, run<float>);
}
