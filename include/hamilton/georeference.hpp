// hamilton/georeference.hpp — direct georeferencing: sensor points (LiDAR returns, camera
// rays) into the mapping frame at their own times, and back.
//
//   r_m(t) = r_ins(t') + R_n^m R_b^n(t') (R_s^b r_s + a_b) − o,   t' = t + δt
//
// r_s the point in the sensor frame at sensor time t; R_s^b the boresight (sensor → body);
// a_b the lever arm (the sensor origin in the body frame); δt the time offset (sensor clock
// → INS clock); R_b^n(t') and r_ins(t') the trajectory's interpolated attitude (body →
// its navigation frame, e.g. NED) and position (already in the mapping frame, e.g. UTM
// easting, northing, height, or ECEF); R_n^m the navigation frame → the mapping frame's
// axes (ned_to_grid_enu(γ) from navigation_frames.hpp for a projected frame, identity when
// the attitudes are already body → mapping); o a local origin subtracted from the result,
// so that float outputs keep millimetres at UTM or ECEF magnitudes.
//
// Arithmetic: positions, lever arm, rotation of the point and the origin in double (the
// trajectory's position scalar, wider if T is), whatever the scalars of attitudes, points
// and outputs.
#pragma once

#include <hamilton/detail/scalar.hpp>
#include <hamilton/detail/sorted_queries.hpp>
#include <hamilton/dispatch.hpp>
#include <hamilton/pose_trajectory.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/rotation.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace hamilton {

/// The sensor's mounting and clock, and where the mapping frame is (see the header's
/// equation). Defaults: the identity everywhere.
template <typename T, typename Time = default_time_t<T>>
struct GeoreferenceParameters {
  using Position = typename PoseTrajectory<T, Time>::Position;  ///< A 3-vector of P.
  using P = typename PoseTrajectory<T, Time>::PositionScalar;    ///< double for float and double T.
  Quaternion<P> boresight = Quaternion<P>::identity();  ///< R_s^b: sensor → body (unit to 10⁻³)
  Position lever_arm = Position::Zero();                 ///< a_b: the sensor origin in the body frame
  Time time_offset = Time(0);                            ///< δt: INS time = sensor time + δt
  Quaternion<P> navigation_to_mapping = Quaternion<P>::identity();  ///< R_n^m (unit to 10⁻³)
  Position origin = Position::Zero();  ///< o: subtracted from every mapping-frame result
};

namespace detail {

// v rotated by the quaternion (w, x, y, z) of any non-zero norm: v + (2/|q|²)(w u×v + u×(u×v)),
// the rotation of q/|q| (float attitudes are unit only to float's rounding; the factor
// removes what that would scale). For unit = true (double attitudes) |q|² is taken as 1.
template <bool unit, typename P>
HAMILTON_ALWAYS_INLINE void rotate_by(P w, P x, P y, P z, P vx, P vy, P vz, P& ox, P& oy, P& oz) {
  const P cx = y * vz - z * vy, cy = z * vx - x * vz, cz = x * vy - y * vx;  // u × v
  const P dx = w * cx + (y * cz - z * cy), dy = w * cy + (z * cx - x * cz), dz = w * cz + (x * cy - y * cx);
  P k = P(2);
  if constexpr (!unit) k = P(2) / (w * w + x * x + y * y + z * z);
  ox = vx + k * dx;
  oy = vy + k * dy;
  oz = vz + k * dz;
}

// The batch of georeference.hpp, forward or inverse, on points of scalar S into outputs
// of scalar Q. Chunks of `chunk` points: times shifted and checked, points checked, the
// trajectory sampled (one pass for sorted runs), then the equation in a vectorised loop.
template <bool inverse, typename T, typename Time, typename S, typename Q>
void georeference_batch(const char* who, const PoseTrajectory<T, Time>& trajectory,
                        const GeoreferenceParameters<T, Time>& g, const Time* times,
                        const Eigen::Matrix<S, 3, 1>* points, std::size_t n, Eigen::Matrix<Q, 3, 1>* out) {
  using P = typename PoseTrajectory<T, Time>::PositionScalar;
  using Position = typename PoseTrajectory<T, Time>::Position;
  constexpr std::size_t chunk = 512;
  const std::size_t c = std::min(n, chunk);
  std::vector<Time> t(c);
  std::vector<Quaternion<T>> q(c);
  std::vector<Position> r(c);
  // The parameters: finite, rotations unit to within 10⁻³ (then normalised), else refused.
  const auto refuse = [&](const std::string& what) {
    throw std::invalid_argument(std::string("hamilton::") + who + ": " + what);
  };
  const auto rotation = [&](const Quaternion<P>& rot, const char* name) {
    const P norm = rot.norm();
    if (!(is_finite(norm) && abs_value(P(norm - P(1))) <= P(1) / P(1000))) {
      std::ostringstream os;
      os.precision(17);
      os << "the " << name << " (" << rot.w() << ", " << rot.x() << ", " << rot.y() << ", " << rot.z()
         << ") is not a unit quaternion";
      refuse(os.str());
    }
    return Eigen::Matrix<P, 3, 3>(to_rotation_matrix(Quaternion<P>(rot / norm)));
  };
  const auto finite3 = [](const Position& v) { return is_finite(v.x()) && is_finite(v.y()) && is_finite(v.z()); };
  if (!finite3(g.lever_arm)) refuse("the lever arm is not finite");
  if (!finite3(g.origin)) refuse("the origin is not finite");
  if (!is_finite(g.time_offset)) refuse("the time offset is not finite");
  // R_s^b and R_n^m as matrices, and the lever arm and origin, by value for the loop.
  const Eigen::Matrix<P, 3, 3> B = rotation(g.boresight, "boresight");
  const Eigen::Matrix<P, 3, 3> N = rotation(g.navigation_to_mapping, "navigation_to_mapping rotation");
  const P b00 = B(0, 0), b01 = B(0, 1), b02 = B(0, 2), b10 = B(1, 0), b11 = B(1, 1), b12 = B(1, 2), b20 = B(2, 0),
          b21 = B(2, 1), b22 = B(2, 2);
  const P n00 = N(0, 0), n01 = N(0, 1), n02 = N(0, 2), n10 = N(1, 0), n11 = N(1, 1), n12 = N(1, 2), n20 = N(2, 0),
          n21 = N(2, 1), n22 = N(2, 2);
  const P ax = g.lever_arm.x(), ay = g.lever_arm.y(), az = g.lever_arm.z();
  const P ox = g.origin.x(), oy = g.origin.y(), oz = g.origin.z();
  const auto fail = [&](std::size_t i, const std::string& what, bool range) {
    std::ostringstream os;
    os.precision(17);
    os << "hamilton::" << who << ": point " << i << " (time " << times[i] << "): " << what;
    if (range) throw std::out_of_range(os.str());
    throw std::invalid_argument(os.str());
  };
  for (std::size_t base = 0; base < n; base += chunk) {
    const std::size_t m = std::min(chunk, n - base);
    const Eigen::Matrix<S, 3, 1>* HAMILTON_RESTRICT pts = points + base;
    // The points: finite, or the first that is not, by its index.
    // The INS times, and a flag per non-finite point (no branch; flags as wide as the
    // points' scalar, so that the loop vectorises).
    using Flag = std::conditional_t<sizeof(S) == 8, std::uint64_t, std::uint32_t>;
    Flag not_finite = 0;
    Time* HAMILTON_RESTRICT shifted = t.data();
    const Time* HAMILTON_RESTRICT sensor_times = times + base;
    const Time offset = g.time_offset;
    // The points' components as one flat array of 3m (a fixed-size Eigen vector is its three
    // scalars, no padding): a contiguous loop, where one over the vectors' x, y and z at
    // stride 3 had vectorised by gathers (a quarter of to_mapping_frame's time).
    static_assert(sizeof(Eigen::Matrix<S, 3, 1>) == 3 * sizeof(S), "Eigen::Matrix<S, 3, 1> is three scalars");
    const S* HAMILTON_RESTRICT flat = pts->data();
    dispatched([&, m, offset, flat]() HAMILTON_LAMBDA_INLINE {
      for (std::size_t j = 0; j < m; ++j) shifted[j] = Time(sensor_times[j] + offset);
      Flag f = 0;
      for (std::size_t k = 0; k < 3 * m; ++k) f |= static_cast<Flag>(!is_finite(flat[k]));
      not_finite = f;
    });
    std::size_t bad_point = m;
    if (not_finite != 0) {
      for (bad_point = 0; bad_point < m; ++bad_point) {
        if (!(is_finite(pts[bad_point].x()) && is_finite(pts[bad_point].y()) && is_finite(pts[bad_point].z()))) break;
      }
    }
    // The times: inside the span, or what the trajectory's extrapolation says of them.
    const QueryScan scan = scan_queries(t.data(), m, trajectory.start_time(), trajectory.end_time());
    if (!scan.inside) {
      for (std::size_t j = 0; j < std::min(m, bad_point); ++j) {
        if (is_nan(times[base + j])) fail(base + j, "the time is NaN", false);
        if (is_nan(t[j])) fail(base + j, "the time plus the offset is NaN", false);
        if (t[j] >= trajectory.start_time() && t[j] <= trajectory.end_time()) continue;
        std::ostringstream os;
        os.precision(17);
        os << "INS time " << t[j] << " is outside the trajectory's span [" << trajectory.start_time() << ", "
           << trajectory.end_time() << "]";
        if (trajectory.extrapolation() == Extrapolation::none) fail(base + j, os.str() + " and it does not extrapolate", true);
        try {
          (void)trajectory.position(t[j]);  // constant_velocity refuses a time too far out
        } catch (const std::out_of_range& e) {
          fail(base + j, e.what(), true);
        }
      }
    }
    if (bad_point < m) {
      std::ostringstream os;
      os.precision(17);
      os << "the point is not finite (" << pts[bad_point].x() << ", " << pts[bad_point].y() << ", " << pts[bad_point].z()
         << ")";
      fail(base + bad_point, os.str(), false);
    }
    // (Checked above, so the trajectory does not scan the times again.)
    trajectory.sample_checked(t.data(), m, q.data(), r.data(), scan);
    const Quaternion<T>* HAMILTON_RESTRICT qs = q.data();
    const Position* HAMILTON_RESTRICT rs = r.data();
    Eigen::Matrix<Q, 3, 1>* HAMILTON_RESTRICT o = out + base;
    dispatched([&, m, b00, b01, b02, b10, b11, b12, b20, b21, b22, n00, n01, n02, n10, n11, n12, n20, n21, n22, ax, ay,
                az, ox, oy, oz]() HAMILTON_LAMBDA_INLINE {
      constexpr bool unit = !std::is_same_v<T, float>;
      for (std::size_t j = 0; j < m; ++j) {
        const P qw = P(qs[j].w()), qx = P(qs[j].x()), qy = P(qs[j].y()), qz = P(qs[j].z());
        const P sx = P(pts[j].x()), sy = P(pts[j].y()), sz = P(pts[j].z());
        P x, y, z;
        if constexpr (!inverse) {
          // r_b = R_s^b r_s + a_b, then R_b^n, then R_n^m, then + r_ins − o.
          const P bx = b00 * sx + b01 * sy + b02 * sz + ax;
          const P by = b10 * sx + b11 * sy + b12 * sz + ay;
          const P bz = b20 * sx + b21 * sy + b22 * sz + az;
          P nx, ny, nz;
          rotate_by<unit>(qw, qx, qy, qz, bx, by, bz, nx, ny, nz);
          x = (rs[j].x() - ox) + (n00 * nx + n01 * ny + n02 * nz);
          y = (rs[j].y() - oy) + (n10 * nx + n11 * ny + n12 * nz);
          z = (rs[j].z() - oz) + (n20 * nx + n21 * ny + n22 * nz);
        } else {
          // r_s = R_s^bᵀ (R_b^nᵀ R_n^mᵀ (r_m + o − r_ins) − a_b).
          const P dx = sx + (ox - rs[j].x()), dy = sy + (oy - rs[j].y()), dz = sz + (oz - rs[j].z());
          const P mx = n00 * dx + n10 * dy + n20 * dz;
          const P my = n01 * dx + n11 * dy + n21 * dz;
          const P mz = n02 * dx + n12 * dy + n22 * dz;
          P bx, by, bz;
          rotate_by<unit>(qw, -qx, -qy, -qz, mx, my, mz, bx, by, bz);
          bx -= ax;
          by -= ay;
          bz -= az;
          x = b00 * bx + b10 * by + b20 * bz;
          y = b01 * bx + b11 * by + b21 * bz;
          z = b02 * bx + b12 * by + b22 * bz;
        }
        if constexpr (std::is_same_v<Q, P>) {
          o[j] = Eigen::Matrix<Q, 3, 1>(x, y, z);
        } else {
          o[j] = Eigen::Matrix<Q, 3, 1>(narrow_to<Q>(x), narrow_to<Q>(y), narrow_to<Q>(z));
        }
      }
    });
  }
}

}  // namespace detail

/// Sensor points into the mapping frame: out[i] = r_ins(t') + R_n^m R_b^n(t') (R_s^b
/// points[i] + a_b) − o with t' = times[i] + δt (the header's equation), n points, any
/// order of times (sorted runs, e.g. scan lines, take one pass over the trajectory each;
/// other orders are correct, only slower). Points and outputs in float or double; the
/// arithmetic in double.
/// Throws std::invalid_argument for parameters that are not finite or rotations that are
/// not unit to within 10⁻³ (those within are normalised). Throws, naming the point's index
/// and time: std::invalid_argument for a NaN time or a
/// non-finite point, std::out_of_range for a time outside the trajectory's span when its
/// extrapolation is none (or too far out for constant_velocity). Outputs of points before
/// the refused one (in its chunk of 512 or earlier) may have been written; nothing at or
/// past n ever is. The trajectory's attitudes are body → navigation frame, its positions
/// already in the mapping frame.
template <typename T, typename Time, typename S, typename Q>
void to_mapping_frame(const PoseTrajectory<T, Time>& trajectory, const GeoreferenceParameters<T, Time>& g,
                      const Time* times, const Eigen::Matrix<S, 3, 1>* points, std::size_t n,
                      Eigen::Matrix<Q, 3, 1>* out) {
  detail::georeference_batch<false>("to_mapping_frame", trajectory, g, times, points, n, out);
}

/// One sensor point at sensor time t into the mapping frame (see the batch form).
template <typename T, typename Time>
typename PoseTrajectory<T, Time>::Position to_mapping_frame(const PoseTrajectory<T, Time>& trajectory,
                                                            const GeoreferenceParameters<T, Time>& g,
                                                            const detail::type_identity_t<Time>& t,
                                                            const typename PoseTrajectory<T, Time>::Position& point) {
  typename PoseTrajectory<T, Time>::Position out;
  detail::georeference_batch<false>("to_mapping_frame", trajectory, g, &t, &point, 1, &out);
  return out;
}

/// The inverse: mapping-frame points (less the origin, as to_mapping_frame writes them)
/// into the sensor frame at sensor times[i]: R_s^bᵀ (R_b^n(t')ᵀ R_n^mᵀ (r_m + o − r_ins(t'))
/// − a_b). For checks, and for the rays of camera rows. Throws as to_mapping_frame.
template <typename T, typename Time, typename S, typename Q>
void to_sensor_frame(const PoseTrajectory<T, Time>& trajectory, const GeoreferenceParameters<T, Time>& g,
                     const Time* times, const Eigen::Matrix<S, 3, 1>* points, std::size_t n,
                     Eigen::Matrix<Q, 3, 1>* out) {
  detail::georeference_batch<true>("to_sensor_frame", trajectory, g, times, points, n, out);
}

/// One mapping-frame point (less the origin) into the sensor frame at sensor time t.
template <typename T, typename Time>
typename PoseTrajectory<T, Time>::Position to_sensor_frame(const PoseTrajectory<T, Time>& trajectory,
                                                           const GeoreferenceParameters<T, Time>& g,
                                                           const detail::type_identity_t<Time>& t,
                                                           const typename PoseTrajectory<T, Time>::Position& point) {
  typename PoseTrajectory<T, Time>::Position out;
  detail::georeference_batch<true>("to_sensor_frame", trajectory, g, &t, &point, 1, &out);
  return out;
}

}  // namespace hamilton
