// hamilton/pose_trajectory.hpp — time-stamped poses (attitude and position) of a GNSS/INS
// stream, interpolated to any time: what direct georeferencing of LiDAR points and camera
// rows needs, r(t) beside R(t).
//
// Attitude by SLERP (AttitudeTrajectory) or by the C² spline (AttitudeSpline); position by
// linear interpolation, by cubic Hermite interpolation of the INS's positions and
// velocities, or by a natural cubic spline through the positions (C², second derivative 0
// at both ends) when no velocities are given. Positions are kept, interpolated and returned
// in double (in T for scalars wider than double): ECEF or projected coordinates of 10^6–10^7 m
// keep their millimetres, which float would round to metres.
#pragma once

#include <hamilton/attitude_spline.hpp>
#include <hamilton/core/scalar.hpp>
#include <hamilton/impl/sorted_queries.hpp>
#include <hamilton/impl/trajectory_core.hpp>
#include <hamilton/dispatch.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/trajectory.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <optional>
#include <utility>
#include <variant>
#include <vector>

namespace hamilton {

/// How a PoseTrajectory interpolates attitude.
enum class AttitudeInterpolation {
  slerp,   ///< SLERP between the keys (AttitudeTrajectory): C⁰ in angular velocity
  spline,  ///< the C² AttitudeSpline (the default)
};

/// How a PoseTrajectory interpolates position.
enum class PositionInterpolation {
  linear,          ///< straight segments: C⁰, velocity constant per segment
  natural_cubic,   ///< C² cubic spline through the positions, zero second derivative at the ends
  cubic_hermite,   ///< cubic per segment from the positions and velocities at its ends: C¹
};

/// Options of a PoseTrajectory. With velocities given, position is cubic Hermite whatever
/// `position` says, unless it says linear.
template <typename T>
struct PoseOptions {
  AttitudeInterpolation attitude = AttitudeInterpolation::spline;  ///< spline (C²) or slerp
  SplineEnds spline_ends = SplineEnds::chord_rate;  ///< the spline's end condition
  PositionInterpolation position = PositionInterpolation::natural_cubic;  ///< see PositionInterpolation
  /// Outside the span, for attitude and position alike: none throws, clamp holds the end
  /// pose (velocity 0), constant_velocity continues at the end rates.
  Extrapolation extrapolation = Extrapolation::none;
  T norm_tolerance = T(1) / T(1000);  ///< as TrajectoryOptions::norm_tolerance

  /// The options of the attitude interpolator, SLERP's: the extrapolation and the tolerance.
  TrajectoryOptions<T> trajectory_options() const {
    TrajectoryOptions<T> o;
    o.extrapolation = extrapolation;
    o.norm_tolerance = norm_tolerance;
    return o;
  }
  /// The spline's: those and the end condition.
  SplineOptions<T> spline_options() const {
    SplineOptions<T> o;
    static_cast<TrajectoryOptions<T>&>(o) = trajectory_options();
    o.ends = spline_ends;
    return o;
  }
};

/// An attitude and a position.
template <typename T>
struct Pose {
  Quaternion<T> attitude;                                 ///< body → world
  Eigen::Matrix<default_time_t<T>, 3, 1> position;        ///< of the body origin, world frame
};

/// One segment of a PoseTrajectory as polynomials in s = (t − t_i)·inverse_duration ∈ [0, 1]:
/// attitude q_i ⊗ exp(((a s + b) s + c) s) (a rotation vector in the body frame at t_i; for
/// SLERP a = b = 0 and c = log(q_i* q_{i+1})), position p_i + ((c3 s + c2) s + c1) s. For
/// evaluators that fuse sampling with what follows (georeference.hpp), or run elsewhere.
template <typename T, typename Time>
struct PoseSegment {
  using Position = Eigen::Matrix<default_time_t<T>, 3, 1>;  ///< as PoseTrajectory::Position
  Time start;                ///< t_i
  Time inverse_duration;     ///< 1 / (t_{i+1} − t_i)
  Quaternion<T> attitude;    ///< q_i, unit
  Eigen::Matrix<T, 3, 1> a;  ///< the rotation vector's s³ coefficient (rad)
  Eigen::Matrix<T, 3, 1> b;  ///< its s² coefficient
  Eigen::Matrix<T, 3, 1> c;  ///< its s coefficient
  Position position;         ///< p_i
  Position c1;               ///< the position increment's s coefficient
  Position c2;               ///< its s² coefficient
  Position c3;               ///< its s³ coefficient
};

/// Poses at strictly increasing times: attitude q_i (body → world) and position p_i (world
/// frame, e.g. the INS reference point in ECEF or a projected frame), optionally the
/// velocities v_i (world frame, per unit of Time).
template <typename T, typename Time = default_time_t<T>>
class PoseTrajectory {
 public:
  using Scalar = T;                                      ///< The attitudes' scalar.
  using TimeType = Time;                                 ///< The times' type.
  using PositionScalar = default_time_t<T>;              ///< Positions' scalar: double for float T.
  using Position = Eigen::Matrix<PositionScalar, 3, 1>;  ///< A world-frame position or velocity.

  /// Validates (std::invalid_argument naming the sample: AttitudeTrajectory's checks on
  /// times and attitudes, and a position count other than the times' or a non-finite
  /// position, or a segment whose position cubic overflows) and precomputes (the natural cubic
  /// spline: one tridiagonal solve).
  PoseTrajectory(std::vector<Time> times, std::vector<Quaternion<T>> attitudes, std::vector<Position> positions,
                 PoseOptions<T> options = PoseOptions<T>())
      : PoseTrajectory(std::move(times), std::move(attitudes), std::move(positions), std::vector<Position>(), options,
                       false) {}

  /// With the INS's velocities (world frame, per unit of Time): cubic Hermite position
  /// (linear if options.position says so). Also throws for a velocity count other than
  /// the times' or a non-finite velocity.
  PoseTrajectory(std::vector<Time> times, std::vector<Quaternion<T>> attitudes, std::vector<Position> positions,
                 std::vector<Position> velocities, PoseOptions<T> options = PoseOptions<T>())
      : PoseTrajectory(std::move(times), std::move(attitudes), std::move(positions), std::move(velocities), options,
                       true) {}

  /// The number of poses.
  std::size_t size() const { return times_.size(); }
  /// The first pose's time.
  const Time& start_time() const { return times_.front(); }
  /// The last pose's time.
  const Time& end_time() const { return times_.back(); }
  /// The poses' times, strictly increasing, as given.
  const std::vector<Time>& times() const { return times_; }
  /// The positions as given (world frame).
  const std::vector<Position>& positions() const { return positions_; }
  /// How position is interpolated (cubic Hermite when velocities were given, unless linear).
  PositionInterpolation position_interpolation() const { return position_mode_; }
  /// The policy outside [start_time(), end_time()], for attitude and position.
  Extrapolation extrapolation() const { return extrapolation_; }
  /// How attitude is interpolated: the C² spline or SLERP.
  AttitudeInterpolation attitude_interpolation() const {
    return std::holds_alternative<Spline>(attitude_) ? AttitudeInterpolation::spline : AttitudeInterpolation::slerp;
  }

  /// The attitude at t (the chosen interpolator's at()).
  Quaternion<T> attitude(const Time& t) const {
    return std::visit([&](const auto& a) { return a.at(t); }, attitude_);
  }

  /// The position at t; outside the span by the extrapolation policy (std::out_of_range
  /// for none, std::invalid_argument for NaN).
  Position position(const Time& t) const { return position_and_velocity(t).first; }

  /// The velocity dp/dt at t (world frame, per unit of Time).
  Position velocity(const Time& t) const { return position_and_velocity(t).second; }

  /// The angular velocity at t in the world frame (rad per unit of Time): the spline's
  /// angular_velocity_world, or SLERP's constant rate of the segment that holds t; outside
  /// the span by the extrapolation (clamp: zero; constant_velocity: the end segment's rate;
  /// none: std::out_of_range, as attitude() throws).
  Eigen::Matrix<T, 3, 1> angular_velocity_world(const Time& t) const {
    if (const Spline* spline = std::get_if<Spline>(&attitude_)) return spline->angular_velocity_world(t);
    const Slerp& slerp = std::get<Slerp>(attitude_);
    (void)slerp.at(t);  // the span and NaN checks of attitude()
    if (extrapolation_ == Extrapolation::clamp && !(t >= start_time() && t <= end_time())) {
      return Eigen::Matrix<T, 3, 1>::Zero();
    }
    return slerp.segment_angular_velocity_world(slerp.segment_index(t));
  }

  /// Attitude and position at t.
  Pose<T> pose(const Time& t) const { return Pose<T>{attitude(t), position(t)}; }

  /// Segment i (0 ≤ i < size() − 1) as polynomials (see PoseSegment); std::out_of_range
  /// for another i. Evaluating them gives attitude() and position() to within a few eps
  /// (but on spline segments that may turn through more than 3.1 rad, where attitude()
  /// avoids the series of exp; and the position's s formed by a multiplication here, by a
  /// division there).
  PoseSegment<T, Time> segment(std::size_t i) const {
    if (i + 1 >= times_.size()) {
      std::ostringstream os;
      os << "hamilton::PoseTrajectory: segment " << i << " does not exist (" << times_.size() - 1 << " segments)";
      throw std::out_of_range(os.str());
    }
    PoseSegment<T, Time> g;
    g.start = times_[i];
    if (const Spline* spline = std::get_if<Spline>(&attitude_)) {
      const SplineSegment<T, Time>& k = spline->segment(i);
      g.inverse_duration = k.inverse_duration;
      g.attitude = spline->attitudes()[i];
      g.a = k.a;
      g.b = k.b;
      g.c = k.c;
    } else {
      const Slerp& slerp = std::get<Slerp>(attitude_);
      g.inverse_duration = Time(Time(1) / Time(times_[i + 1] - times_[i]));
      g.attitude = slerp.attitudes()[i];
      g.a = g.b = Eigen::Matrix<T, 3, 1>::Zero();
      g.c = to_rotation_vector(Quaternion<T>(g.attitude.conjugate() * slerp.attitudes()[i + 1]));
    }
    const PositionCubic& k = cubics_[i];
    g.position = positions_[i];
    g.c1 = k.c1;
    g.c2 = k.c2;
    g.c3 = k.c3;
    return g;
  }

  /// Poses at n times: attitudes by the interpolator's batch sampling (one pass if
  /// sorted), positions alongside. Throws as pose() does before writing anything.
  void sample(const Time* query_times, std::size_t n, Quaternion<T>* attitudes, Position* positions) const {
    if (n == 0) return;
    sample_checked(query_times, n, attitudes, positions, checked_queries(query_times, n));
  }

  /// sample() on up to threads.count threads (core/parallel.hpp): the same results bit for bit
  /// and the same exceptions (tests/test_parallel.cpp); below 16384 times per thread, fewer
  /// threads.
  void sample(Threads threads, const Time* query_times, std::size_t n, Quaternion<T>* attitudes,
              Position* positions) const {
    detail::parallel_sample(
        threads, times_, query_times, n, [&](const Time* t, std::size_t m) { return checked_queries(t, m); },
        [&](std::size_t f, std::size_t m, const QueryScan& scan) {
          sample_checked(query_times + f, m, attitudes + f, positions + f, scan);
        });
  }

  /// The check of sample(), by the attitude interpolator's rules: one scan of the n times,
  /// the first refused one thrown; what it found, for sample_checked().
  QueryScan checked_queries(const Time* query_times, std::size_t n) const {
    return std::visit([&](const auto& a) { return a.checked_queries(query_times, n); }, attitude_);
  }

  /// sample() for times that checked_queries() has passed (georeferencing checks its own
  /// way, naming points), given what the scan found.
  void sample_checked(const Time* query_times, std::size_t n, Quaternion<T>* attitudes, Position* positions,
                      const QueryScan& scan) const {
    std::visit([&](const auto& a) { a.sample_checked(query_times, n, attitudes, scan); }, attitude_);
    if (!scan.sorted) {
      for (std::size_t i = 0; i < n; ++i) positions[i] = position(query_times[i]);
      return;
    }
    std::size_t i = 0;
    for (; i < n && !(query_times[i] >= start_time()); ++i) positions[i] = position(query_times[i]);
    i = detail::for_each_segment_run(times_, query_times, i, n, [&](std::size_t k, std::size_t first, std::size_t m) {
      positions_in(k, query_times + first, positions + first, m);
    });
    for (; i < n; ++i) positions[i] = position(query_times[i]);
  }

  /// Poses at every time of `query_times`.
  std::vector<Pose<T>> sample(const std::vector<Time>& query_times) const {
    std::vector<Quaternion<T>> q(query_times.size());
    std::vector<Position> p(query_times.size());
    sample(query_times.data(), query_times.size(), q.data(), p.data());
    std::vector<Pose<T>> out(query_times.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = Pose<T>{q[i], p[i]};
    return out;
  }

 private:
  using Slerp = AttitudeTrajectory<T, Time>;
  using Spline = AttitudeSpline<T, Time>;
  using P = PositionScalar;

  PoseTrajectory(std::vector<Time> times, std::vector<Quaternion<T>> attitudes, std::vector<Position> positions,
                 std::vector<Position> velocities, PoseOptions<T> options, bool with_velocities)
      : times_(std::move(times)),
        positions_(std::move(positions)),
        velocities_(std::move(velocities)),
        extrapolation_(options.extrapolation),
        attitude_(make_attitude(times_, std::move(attitudes), options)) {
    validate(with_velocities);
    if (options.position == PositionInterpolation::linear) {
      position_mode_ = PositionInterpolation::linear;
    } else if (with_velocities) {
      position_mode_ = PositionInterpolation::cubic_hermite;
    } else {
      if (options.position == PositionInterpolation::cubic_hermite) {
        fail("cubic_hermite positions need the velocities: use the constructor that takes them");
      }
      position_mode_ = PositionInterpolation::natural_cubic;
      solve_natural_spline();
    }
    build_position_cubics();
  }

  [[noreturn]] static void fail(const std::string& what) {
    throw std::invalid_argument("hamilton::PoseTrajectory: " + what);
  }

  // Times and attitudes checked under PoseTrajectory's name, then handed to the
  // attitude interpolator (which checks them again, finding nothing).
  static std::variant<Slerp, Spline> make_attitude(const std::vector<Time>& times, std::vector<Quaternion<T>> attitudes,
                                                   const PoseOptions<T>& options) {
    detail::validate_and_normalise_samples("hamilton::PoseTrajectory", times, attitudes, options.trajectory_options());
    if (options.attitude == AttitudeInterpolation::slerp) {
      return Slerp(times, std::move(attitudes), options.trajectory_options());
    }
    return Spline(times, std::move(attitudes), options.spline_options());
  }

  void validate(bool with_velocities) const {
    const auto check = [&](const std::vector<Position>& v, const char* what, const char* whats) {
      if (v.size() != times_.size()) {
        std::ostringstream os;
        os << times_.size() << " times but " << v.size() << " " << whats << ": the sizes must match";
        fail(os.str());
      }
      for (std::size_t i = 0; i < v.size(); ++i) {
        bool finite = true;
        for (int c = 0; c < 3; ++c) finite = finite && detail::is_finite(v[i](c));
        if (!finite) {
          std::ostringstream os;
          os << what << " " << i << " (" << v[i].transpose() << ") is not finite";
          fail(os.str());
        }
      }
    };
    check(positions_, "position", "positions");
    if (with_velocities) check(velocities_, "velocity", "velocities");
  }

  // Second derivatives M_i of the natural cubic spline: M_0 = M_{n−1} = 0 and, at each
  // interior key, h_{i−1} M_{i−1} + 2 (h_{i−1} + h_i) M_i + h_i M_{i+1} = 6 (slope_i − slope_{i−1})
  // (diagonally dominant: Thomas's algorithm without pivoting).
  void solve_natural_spline() {
    const std::size_t n = times_.size();
    second_.assign(n, Position::Zero());
    if (n < 3) return;
    std::vector<P> h(n - 1), c(n);
    std::vector<Position> d(n);
    for (std::size_t i = 0; i + 1 < n; ++i) h[i] = P(Time(times_[i + 1] - times_[i]));
    const auto slope = [&](std::size_t i) { return Position((positions_[i + 1] - positions_[i]) / h[i]); };
    P prev_c = P(0);
    Position prev_d = Position::Zero();
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const P lower = i > 1 ? h[i - 1] : P(0);
      const P diag = P(2) * (h[i - 1] + h[i]) - lower * prev_c;
      c[i] = h[i] / diag;
      d[i] = (P(6) * (slope(i) - slope(i - 1)) - lower * prev_d) / diag;
      prev_c = c[i];
      prev_d = d[i];
    }
    for (std::size_t i = n - 2; i >= 1; --i) second_[i] = d[i] - c[i] * second_[i + 1];  // M_{n−1} = 0
  }

  std::size_t segment_index(const Time& t) const { return detail::segment_of(times_, t); }

  // Each segment's position as one cubic in s = (t − t_i)/h: p = p_i + ((c₃ s + c₂) s + c₁) s,
  // whichever the interpolation (linear: c₁ = Δp; Hermite: c₁ = h v_i, c₂ = 3Δp − 2h v_i − h v_{i+1},
  // c₃ = h v_i + h v_{i+1} − 2Δp; natural cubic: c₁ = Δp − h²(2M_i + M_{i+1})/6, c₂ = h² M_i/2,
  // c₃ = h²(M_{i+1} − M_i)/6), so that one loop evaluates them all and vectorises. The
  // increment is formed apart from p_i: no cancellation between coordinates of 10⁶ m.
  struct PositionCubic {
    P duration;
    Position c1, c2, c3;
  };

  void build_position_cubics() {
    cubics_.resize(times_.size() - 1);
    for (std::size_t i = 0; i + 1 < times_.size(); ++i) {
      PositionCubic& k = cubics_[i];
      const P h = P(Time(times_[i + 1] - times_[i]));
      const Position dp = positions_[i + 1] - positions_[i];
      k.duration = h;
      switch (position_mode_) {
        case PositionInterpolation::linear:
          k.c1 = dp;
          k.c2 = k.c3 = Position::Zero();
          break;
        case PositionInterpolation::cubic_hermite: {
          const Position a = h * velocities_[i], b = h * velocities_[i + 1];
          k.c1 = a;
          k.c2 = P(3) * dp - P(2) * a - b;
          k.c3 = a + b - P(2) * dp;
          break;
        }
        case PositionInterpolation::natural_cubic: {
          // (h M) h: a zero M gives 0 however long the segment (h² first would be ∞ · 0).
          const Position m0 = (h * second_[i]) * h, m1 = (h * second_[i + 1]) * h;
          k.c1 = dp - (P(2) * m0 + m1) / P(6);
          k.c2 = m0 / P(2);
          k.c3 = (m1 - m0) / P(6);
          break;
        }
      }
      bool finite = true;
      for (int c = 0; c < 3; ++c) {
        finite = finite && detail::is_finite(k.c1(c)) && detail::is_finite(k.c2(c)) && detail::is_finite(k.c3(c));
      }
      if (!finite) {
        std::ostringstream os;
        os << "segment " << i << "'s position cubic is not representable (a velocity or curvature too large for "
           << "the segment's duration)";
        fail(os.str());
      }
    }
  }

  // Position and velocity inside [t_i, t_{i+1}] at s = (t − t_i)/h.
  std::pair<Position, Position> inside(std::size_t i, const Time& t) const {
    const PositionCubic& k = cubics_[i];
    const P s = P(Time(t - times_[i])) / k.duration;
    const Position p = positions_[i] + Position(((k.c3 * s + k.c2) * s + k.c1) * s);
    const Position v = ((P(3) * s * k.c3 + P(2) * k.c2) * s + k.c1) / k.duration;
    return {p, v};
  }

  // Positions at m sorted times inside segment i: inside()'s cubic, constants hoisted, a
  // loop that vectorises on the instructions simd_level() picks.
  void positions_in(std::size_t i, const Time* HAMILTON_RESTRICT t, Position* HAMILTON_RESTRICT out,
                    std::size_t m) const {
    const PositionCubic& k = cubics_[i];
    const Time t0 = times_[i];
    const P h = k.duration, px = positions_[i].x(), py = positions_[i].y(), pz = positions_[i].z();
    const P ax = k.c1.x(), ay = k.c1.y(), az = k.c1.z(), bx = k.c2.x(), by = k.c2.y(), bz = k.c2.z();
    const P cx = k.c3.x(), cy = k.c3.y(), cz = k.c3.z();
    detail::dispatched([&, t0, h, px, py, pz, ax, ay, az, bx, by, bz, cx, cy, cz]() HAMILTON_LAMBDA_INLINE {
      for (std::size_t j = 0; j < m; ++j) {
        const P s = P(Time(t[j] - t0)) / h;
        out[j] = Position(px + P(P(P(cx * s + bx) * s + ax) * s), py + P(P(P(cy * s + by) * s + ay) * s),
                          pz + P(P(P(cz * s + bz) * s + az) * s));
      }
    });
  }

  std::pair<Position, Position> position_and_velocity(const Time& t) const {
    if (detail::is_nan(t)) fail("query time is NaN");
    if (t >= start_time() && t <= end_time()) {
      const std::size_t i = segment_index(t);
      if (t == times_[i + 1]) return {positions_[i + 1], inside(i, t).second};
      return inside(i, t);
    }
    const auto clamp = [&](bool before) {
      return std::pair<Position, Position>(before ? positions_.front() : positions_.back(), Position::Zero());
    };
    const auto extend = [&](bool before) -> std::optional<std::pair<Position, Position>> {
      const Time& edge = before ? start_time() : end_time();
      const Position v = before ? inside(0, times_.front()).second : inside(times_.size() - 2, times_.back()).second;
      const P dt = P(Time(t - edge));
      const Position p = (before ? positions_.front() : positions_.back()) + v * dt;
      bool finite = detail::is_finite(dt);
      for (int c = 0; c < 3; ++c) finite = finite && detail::is_finite(p(c));
      if (!finite) return std::nullopt;
      return std::pair<Position, Position>(p, v);
    };
    return detail::extrapolate<std::pair<Position, Position>>(extrapolation_, "hamilton::PoseTrajectory::position", t,
                                                              start_time(), end_time(), clamp, extend);
  }

  std::vector<Time> times_;
  std::vector<Position> positions_, velocities_, second_;
  std::vector<PositionCubic> cubics_;
  Extrapolation extrapolation_;
  PositionInterpolation position_mode_ = PositionInterpolation::natural_cubic;
  std::variant<Slerp, Spline> attitude_;
};

}  // namespace hamilton
