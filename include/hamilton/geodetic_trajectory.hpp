// hamilton/geodetic_trajectory.hpp — a geodetic INS trajectory (an SBET's records) as a pose in
// ECEF, the one Cartesian frame in which direct georeferencing is exact for a survey of any
// extent: position x_e = to_ecef(φ, λ, h), attitude body → ECEF q_b^e = q_n^e(φ, λ) q_b^n
// (geodesy.hpp's ned_to_ecef, sbet.hpp's attitude_ned with its wander convention), velocity
// v_e = R_n^e v_n. ecef_pose_trajectory interpolates them (PoseTrajectory: the attitude by the C²
// spline or SLERP, the position by cubic Hermite from the velocities), so that to_mapping_frame
// maps returns into ECEF, from where they go to a local frame, geodetic coordinates or UTM per
// return (docs/geodesy.md).
#pragma once

#include <hamilton/geodesy.hpp>
#include <hamilton/pose_trajectory.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/sbet.hpp>

#include <Eigen/Core>

#include <utility>
#include <vector>

namespace hamilton {

/// The samples of a pose trajectory in ECEF (see the header): times as the records have them,
/// attitudes body → ECEF, positions and velocities in ECEF (m, m/s).
struct EcefPoses {
  std::vector<double> times;                 ///< GPS seconds (of week, unwrapped)
  std::vector<Quaterniond> attitudes;        ///< q_b^e
  std::vector<Eigen::Vector3d> positions;    ///< x_e, metres
  std::vector<Eigen::Vector3d> velocities;   ///< v_e, m/s
};

/// The ECEF poses of SBET records (see the header).
inline EcefPoses to_ecef_poses(const std::vector<SbetRecord>& records,
                               WanderConvention wander = WanderConvention::platform_minus_wander,
                               const Ellipsoid<double>& ellipsoid = Ellipsoid<double>::wgs84()) {
  EcefPoses p;
  p.times.reserve(records.size());
  p.attitudes.reserve(records.size());
  p.positions.reserve(records.size());
  p.velocities.reserve(records.size());
  for (const SbetRecord& r : records) {
    const Quaterniond q_ne = ned_to_ecef(r.latitude, r.longitude);
    p.times.push_back(r.time);
    p.attitudes.push_back(q_ne * attitude_ned(r, wander));
    p.positions.push_back(to_ecef(Geodetic<double>{r.latitude, r.longitude, r.height}, ellipsoid));
    p.velocities.push_back(rotate(q_ne, velocity_ned(r)));
  }
  return p;
}

/// The pose trajectory in ECEF of SBET records: attitude by options.attitude (the C² spline by
/// default), position by cubic Hermite from the records' velocities. Throws as PoseTrajectory does
/// for fewer than two records or times that do not increase (read_sbet has checked those).
inline PoseTrajectory<double> ecef_pose_trajectory(const std::vector<SbetRecord>& records,
                                                   const PoseOptions<double>& options = PoseOptions<double>(),
                                                   WanderConvention wander = WanderConvention::platform_minus_wander,
                                                   const Ellipsoid<double>& ellipsoid = Ellipsoid<double>::wgs84()) {
  EcefPoses p = to_ecef_poses(records, wander, ellipsoid);
  return PoseTrajectory<double>(std::move(p.times), std::move(p.attitudes), std::move(p.positions),
                                std::move(p.velocities), options);
}

}  // namespace hamilton
