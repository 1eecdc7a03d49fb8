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

#include <hamilton/impl/georeference_batch.hpp>
#include <hamilton/pose_trajectory.hpp>
#include <hamilton/quaternion.hpp>

#include <Eigen/Core>

#include <cstddef>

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

/// Sensor points into the mapping frame: out[i] = r_ins(t') + R_n^m R_b^n(t') (R_s^b
/// points[i] + a_b) − o with t' = times[i] + δt (the header's equation), n points, any
/// order of times (sorted runs, e.g. scan lines, take one pass over the trajectory each;
/// other orders are correct, only slower). Points and outputs in float or double; the
/// arithmetic in double.
/// Throws std::invalid_argument for parameters that are not finite or rotations that are
/// not unit to within 10⁻³ (those within are normalised). Throws, naming the point's index
/// and time: std::invalid_argument for a NaN time or a
/// non-finite point, std::out_of_range for a time outside the trajectory's span when its
/// extrapolation is none (or too far out for constant_velocity); the first offender by
/// index is named. Outputs in the refused point's chunk of 2048 and before it may have been
/// written; nothing past n ever is. The trajectory's attitudes are body → navigation frame,
/// its positions already in the mapping frame.
/// Sorted runs of times with double attitudes and times take one loop per segment that
/// samples and applies the equation together (≤ 1.3 eps of |R r + a| + |r_ins − o| measured
/// at every dispatch level, tests/test_georeference.cpp; on AVX-512 a kernel that contracts
/// it into FMA, within 2 eps of the plain loop); other
/// batches sample first, then apply it, rounding the
/// position at |r_ins| before the origin is subtracted (0.5 nm at 5·10⁶ m).
template <typename T, typename Time, typename S, typename Q>
void to_mapping_frame(const PoseTrajectory<T, Time>& trajectory, const GeoreferenceParameters<T, Time>& g,
                      const Time* times, const Eigen::Matrix<S, 3, 1>* points, std::size_t n,
                      Eigen::Matrix<Q, 3, 1>* out) {
  detail::georeference_batch<false>("to_mapping_frame", trajectory, g, times, points, n, out);
}

/// to_mapping_frame on up to threads.count threads (core/parallel.hpp): ranges of whole chunks
/// of 2048 points, the same results bit for bit (tests/test_parallel.cpp); the same exceptions,
/// but outputs past the offender's chunk may have been written. Below 16384 points per thread,
/// fewer threads.
template <typename T, typename Time, typename S, typename Q>
void to_mapping_frame(Threads threads, const PoseTrajectory<T, Time>& trajectory,
                      const GeoreferenceParameters<T, Time>& g, const Time* times,
                      const Eigen::Matrix<S, 3, 1>* points, std::size_t n, Eigen::Matrix<Q, 3, 1>* out) {
  detail::georeference_batch<false>(threads, "to_mapping_frame", trajectory, g, times, points, n, out);
}

/// One sensor point at sensor time t into the mapping frame (see the batch form).
template <typename T, typename Time>
typename PoseTrajectory<T, Time>::Position to_mapping_frame(const PoseTrajectory<T, Time>& trajectory,
                                                            const GeoreferenceParameters<T, Time>& g,
                                                            const type_identity_t<Time>& t,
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

/// to_sensor_frame on up to threads.count threads (see to_mapping_frame's threaded form).
template <typename T, typename Time, typename S, typename Q>
void to_sensor_frame(Threads threads, const PoseTrajectory<T, Time>& trajectory,
                     const GeoreferenceParameters<T, Time>& g, const Time* times,
                     const Eigen::Matrix<S, 3, 1>* points, std::size_t n, Eigen::Matrix<Q, 3, 1>* out) {
  detail::georeference_batch<true>(threads, "to_sensor_frame", trajectory, g, times, points, n, out);
}

/// One mapping-frame point (less the origin) into the sensor frame at sensor time t.
template <typename T, typename Time>
typename PoseTrajectory<T, Time>::Position to_sensor_frame(const PoseTrajectory<T, Time>& trajectory,
                                                           const GeoreferenceParameters<T, Time>& g,
                                                           const type_identity_t<Time>& t,
                                                           const typename PoseTrajectory<T, Time>::Position& point) {
  typename PoseTrajectory<T, Time>::Position out;
  detail::georeference_batch<true>("to_sensor_frame", trajectory, g, &t, &point, 1, &out);
  return out;
}

}  // namespace hamilton
