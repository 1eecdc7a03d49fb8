// hamilton/uncertainty.hpp — each return's uncertainty: the 1σ of every input of the
// georeferencing equation propagated to the return's position by the equation's Jacobian,
// C = J diag(σ²) Jᵀ (the inputs independent), then to the local frame at the return (east, north,
// up) or to a UTM grid, and THU95 / TVU95 (docs/uncertainty.md).
//
// The equation (georeference.hpp) in ECEF, t' = t + δt:
//   x = r(t') + R_n^e [δr_ned] + R_n^e R_b^n(roll, pitch, heading) (R_s^b(roll_s, pitch_s, yaw_s) p + a)
// with R_b^n = R_z(heading) R_y(pitch) R_x(roll) (the INS's angles, navigation_frames.hpp), R_s^b
// = R_z(yaw_s) R_y(pitch_s) R_x(roll_s) (the boresight, the same convention), R_n^e the NED frame
// at the aircraft's geodetic position, p the return in the sensor frame: its range along p/|p|, its
// scan angle a rotation about the sensor's x axis (a line scanner's scan axis). The Jacobian's 15
// columns (return_jacobian), each the derivative of x by one input at its nominal value:
//   0–2   position north, east, down (m):        R_n^e's columns
//   3–5   roll, pitch, heading (rad):             x_b × w, e_p × w, d × w — w = R_b^e (R_s^b p + a),
//                                                 x_b the body's x axis, d the down axis, e_p the
//                                                 pitch axis R_z(heading) e_y (all in ECEF)
//   6–8   boresight roll, pitch, yaw (rad):       R_b^e of the same in the body frame, on R_s^b p
//   9–11  lever arm x, y, z (m, body):            R_b^e's columns
//   12    time offset (s):                        v + ω × w (the trajectory's velocity, angular rate)
//   13    range (m):                              R_b^e R_s^b p/|p|
//   14    scan angle (rad):                       R_b^e R_s^b (e_x × p)
// The pitch and boresight-pitch axes are undefined at pitch ±90° (gimbal lock: the Euler angles'
// σ mean nothing there); there they are taken as zero.
//
// THU95 = 1.7308 √(σE² + σN²) and TVU95 = 1.96 σU (NOAA's convention for the 95 % horizontal and
// vertical uncertainty; 1.7308 is exact for a circular error and short of an elliptical one's
// 95 % radius by 1.4 % at an axis ratio of 0.7, 5 % at 0.5: docs/uncertainty.md).
#pragma once

#include <hamilton/core/dispatch.hpp>
#include <hamilton/geodesy.hpp>
#include <hamilton/georeference.hpp>
#include <hamilton/impl/uncertainty_batch.hpp>
#include <hamilton/navigation_frames.hpp>
#include <hamilton/pose_trajectory.hpp>
#include <hamilton/rotation_matrix.hpp>
#include <hamilton/sbet.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace hamilton {

/// The 1σ of each input of the georeferencing equation (see the header); the inputs are taken
/// as independent. Angles in radians (read_uncertainty_budget takes degrees).
struct UncertaintyBudget {
  Eigen::Vector3d position_ned = Eigen::Vector3d::Zero();  ///< north, east, down, m
  Eigen::Vector3d attitude = Eigen::Vector3d::Zero();      ///< roll, pitch, heading, rad
  Eigen::Vector3d boresight = Eigen::Vector3d::Zero();     ///< boresight roll, pitch, yaw, rad
  Eigen::Vector3d lever_arm = Eigen::Vector3d::Zero();     ///< body x, y, z, m
  double time_offset = 0;                                  ///< s
  double range = 0;                                        ///< m, along the return
  double scan_angle = 0;                                   ///< rad, about the sensor's x axis
  double beam_divergence = 0;  ///< rad, the full angle γ: adds (γ/4)² to the scan angle's variance

  /// The 15 variances in return_jacobian's column order.
  Eigen::Matrix<double, 15, 1> variances() const {
    Eigen::Matrix<double, 15, 1> v;
    v.segment<3>(0) = position_ned.cwiseAbs2();
    v.segment<3>(3) = attitude.cwiseAbs2();
    v.segment<3>(6) = boresight.cwiseAbs2();
    v.segment<3>(9) = lever_arm.cwiseAbs2();
    v(12) = time_offset * time_offset;
    v(13) = range * range;
    v(14) = scan_angle * scan_angle + beam_divergence * beam_divergence / 16;
    return v;
  }
};

/// What the Jacobian of one return needs: the pose at the INS time t' and its rates, the
/// mounting, the return, and the NED frame at the aircraft (all in ECEF but the mounting).
struct ReturnGeometry {
  Quaterniond body_to_ecef = Quaterniond::identity();    ///< q_b^e(t')
  Eigen::Matrix3d ned_to_ecef = Eigen::Matrix3d::Identity();  ///< R_n^e at the aircraft's position
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          ///< dr/dt at t', m/s
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< ω at t' (ECEF), rad/s
  Quaterniond boresight = Quaterniond::identity();       ///< R_s^b
  Eigen::Vector3d lever_arm = Eigen::Vector3d::Zero();         ///< a, body frame, m
  Eigen::Vector3d sensor_point = Eigen::Vector3d::Zero();      ///< p, sensor frame, m (not zero)
};

namespace detail {

/// The unit pitch axis R_z(heading) e_y of a frame whose x axis is x and whose "down" is d: the
/// normalised d × x (zero where x is along d).
inline Eigen::Vector3d pitch_axis(const Eigen::Vector3d& d, const Eigen::Vector3d& x) {
  const Eigen::Vector3d e = d.cross(x);
  const double n = e.norm();
  return n > 0 ? Eigen::Vector3d(e / n) : Eigen::Vector3d::Zero();
}

}  // namespace detail

/// Per-epoch position and attitude σ, as an smrmsg file has them (sbet.hpp's read_smrmsg; 1 Hz
/// typically): position north, east, down RMS in metres and roll, pitch, heading RMS in
/// arc-minutes as written, taken as 1σ. sigmas(t) interpolates them linearly between epochs and
/// holds the end values outside the file's span. Throws std::invalid_argument for no records.
class EpochAccuracy {
 public:
  /// From smrmsg records (times increasing, as read_smrmsg checks).
  explicit EpochAccuracy(const std::vector<SmrmsgRecord>& records) {
    if (records.empty()) throw std::invalid_argument("hamilton::EpochAccuracy: no smrmsg records");
    const double arc_minute = detail::pi<double>() / (180 * 60);
    for (const SmrmsgRecord& r : records) {
      times_.push_back(r.time);
      Eigen::Matrix<double, 6, 1> s;
      s << r.position_rms, r.roll_rms * arc_minute, r.pitch_rms * arc_minute, r.heading_rms * arc_minute;
      sigmas_.push_back(s);
    }
  }
  /// Position north, east, down (m) and roll, pitch, heading (rad) σ at time t.
  Eigen::Matrix<double, 6, 1> sigmas(double t) const {
    if (!(t > times_.front())) return sigmas_.front();
    if (!(t < times_.back())) return sigmas_.back();
    const std::size_t i =
        static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin()) - 1;
    const double f = (t - times_[i]) / (times_[i + 1] - times_[i]);
    return sigmas_[i] + f * (sigmas_[i + 1] - sigmas_[i]);
  }

 private:
  std::vector<double> times_;
  std::vector<Eigen::Matrix<double, 6, 1>> sigmas_;
};

/// The 3×15 Jacobian of a return's ECEF position by the inputs of the budget, in the column order
/// of the header.
inline Eigen::Matrix<double, 3, 15> return_jacobian(const ReturnGeometry& r) {
  const Eigen::Matrix3d Rbe = to_rotation_matrix(r.body_to_ecef);
  const Eigen::Matrix3d Rsb = to_rotation_matrix(r.boresight);
  const Eigen::Vector3d bp = Rsb * r.sensor_point;       // the return in the body frame
  const Eigen::Vector3d w = Rbe * (bp + r.lever_arm);    // the sensor-to-return vector from the INS, ECEF
  const Eigen::Vector3d down = r.ned_to_ecef.col(2), xb = Rbe.col(0);
  Eigen::Matrix<double, 3, 15> J;
  J.block<3, 3>(0, 0) = r.ned_to_ecef;
  J.col(3) = xb.cross(w);
  J.col(4) = detail::pitch_axis(down, xb).cross(w);
  J.col(5) = down.cross(w);
  const Eigen::Vector3d ez(0, 0, 1), xs = Rsb.col(0);  // body down, the sensor's x axis in the body
  J.col(6) = Rbe * xs.cross(bp);
  J.col(7) = Rbe * detail::pitch_axis(ez, xs).cross(bp);
  J.col(8) = Rbe * ez.cross(bp);
  J.block<3, 3>(0, 9) = Rbe;
  J.col(12) = r.velocity + r.angular_velocity.cross(w);
  J.col(13) = Rbe * (Rsb * r.sensor_point.normalized());
  J.col(14) = Rbe * (Rsb * Eigen::Vector3d::UnitX().cross(r.sensor_point));
  return J;
}

/// The covariance of a return's ECEF position: J diag(σ²) Jᵀ (m²).
inline Eigen::Matrix3d return_covariance_ecef(const ReturnGeometry& r, const UncertaintyBudget& b) {
  const Eigen::Matrix<double, 3, 15> J = return_jacobian(r);
  return J * b.variances().asDiagonal() * J.transpose();
}

/// An ECEF covariance in the local east-north-up frame at (latitude, longitude), radians.
inline Eigen::Matrix3d ecef_to_enu_covariance(const Eigen::Matrix3d& c, double latitude, double longitude) {
  const Eigen::Matrix3d M = to_rotation_matrix(enu_to_ecef(latitude, longitude)).transpose();
  return M * c * M.transpose();
}

/// An east-north-up covariance in UTM grid axes (easting, northing, up): the horizontal part turned
/// by the convergence γ (grid north γ clockwise from true north) and scaled by the point scale k,
/// the projection's own Jacobian; up unchanged.
inline Eigen::Matrix3d enu_to_grid_covariance(const Eigen::Matrix3d& c, double convergence, double scale) {
  const double cg = std::cos(convergence), sg = std::sin(convergence);
  Eigen::Matrix3d G = Eigen::Matrix3d::Identity();
  G(0, 0) = scale * cg;
  G(0, 1) = -scale * sg;
  G(1, 0) = scale * sg;
  G(1, 1) = scale * cg;
  return G * c * G.transpose();
}

/// THU95 and TVU95 (m) of a covariance in east-north-up (or grid) axes: 1.7308 √(σE² + σN²),
/// 1.96 σU.
struct Uncertainty95 {
  double horizontal = 0;  ///< THU95, m
  double vertical = 0;    ///< TVU95, m
};

/// THU95 and TVU95 of a local (or grid) covariance (see Uncertainty95).
inline Uncertainty95 uncertainty95(const Eigen::Matrix3d& local) {
  return Uncertainty95{1.7308 * std::sqrt(std::max(0.0, local(0, 0) + local(1, 1))),
                       1.96 * std::sqrt(std::max(0.0, local(2, 2)))};
}

/// The geometry of the return at sensor time t (sensor point p) on a pose trajectory in ECEF
/// (ecef_pose_trajectory) with the mounting g: the pose, velocity and angular rate at t + δt,
/// the NED frame at the aircraft's geodetic position. Throws as the trajectory does outside its
/// span.
inline ReturnGeometry return_geometry(const PoseTrajectory<double>& trajectory, const GeoreferenceParameters<double>& g,
                                      double t, const Eigen::Vector3d& p) {
  const double ti = t + g.time_offset;
  ReturnGeometry r;
  r.body_to_ecef = trajectory.attitude(ti);
  const auto pv = trajectory.position(ti);
  r.velocity = trajectory.velocity(ti);
  r.angular_velocity = trajectory.angular_velocity_world(ti);
  const Geodetic<double> at = to_geodetic(Eigen::Vector3d(pv));
  r.ned_to_ecef = to_rotation_matrix(ned_to_ecef(at.latitude, at.longitude));
  r.boresight = g.boresight;
  r.lever_arm = g.lever_arm;
  r.sensor_point = p;
  return r;
}

/// The east-north-up covariance at each return (out[i], m²) of n returns at sensor times[i]
/// (sensor points[i], mapped to ECEF positions[i] by to_mapping_frame with the same trajectory
/// and mounting) on a pose trajectory in ECEF (ecef_pose_trajectory), with the mounting g and the
/// budget b: the ECEF covariance turned into the local frame at the return's own geodetic
/// position. In blocks of 2048: the poses by the trajectory's batch sampling, the aircraft's and
/// the returns' geodetic latitudes by batch::to_geodetic, the covariance by a loop the compiler
/// vectorises and dispatches per CPU (hamilton/impl/uncertainty_batch.hpp); the velocity and
/// angular rate (the time offset's column) by the trajectory per return, only where its σ is not
/// zero. Within 1e-12 of return_geometry's and return_covariance_ecef's per return at every SIMD
/// level (tests/test_uncertainty.cpp; measured 1.2e-15). Throws as
/// to_mapping_frame does for a time outside the span (std::out_of_range) or a NaN one. With
/// accuracy, the position and attitude σ are its at each return's INS time, the budget's
/// others.
inline void return_covariance_enu(const PoseTrajectory<double>& trajectory, const GeoreferenceParameters<double>& g,
                                  const UncertaintyBudget& b, const double* times, const Eigen::Vector3d* points,
                                  const Eigen::Vector3d* positions, std::size_t n, Eigen::Matrix3d* out,
                                  const EpochAccuracy* accuracy = nullptr) {
  constexpr std::size_t block = 2048;
  std::vector<double> t(block), c6(6 * block), epoch(6 * block);
  std::vector<Quaterniond> q(block);
  std::vector<Eigen::Vector3d> r(block), motion(block, Eigen::Vector3d::Zero());
  std::vector<Geodetic<double>> aircraft(block), at(block);
  const Eigen::Matrix<double, 15, 1> v = b.variances();
  const Eigen::Matrix3d Rsb = to_rotation_matrix(g.boresight);
  detail::CovarianceConstants k;
  for (int j = 0; j < 15; ++j) k.v[j] = v(j);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) k.rsb[3 * i + j] = Rsb(i, j);
    k.lever[i] = g.lever_arm[i];
  }
  for (std::size_t s = 0; s < n; s += block) {
    const std::size_t m = std::min(block, n - s);
    for (std::size_t i = 0; i < m; ++i) t[i] = times[s + i] + g.time_offset;
    trajectory.sample(t.data(), m, q.data(), r.data());
    batch::to_geodetic(r.data(), m, aircraft.data());
    batch::to_geodetic(positions + s, m, at.data());
    for (std::size_t i = 0; i < m; ++i) {  // position and attitude variances: the budget's or the epoch's
      const Eigen::Matrix<double, 6, 1> e =
          accuracy ? Eigen::Matrix<double, 6, 1>(accuracy->sigmas(t[i]).cwiseAbs2()) : Eigen::Matrix<double, 6, 1>(v.head<6>());
      for (int j = 0; j < 6; ++j) epoch[static_cast<std::size_t>(j) * block + i] = e(j);
    }
    if (v(12) > 0) {  // the time offset's column: v + ω × w, by the trajectory per return
      for (std::size_t i = 0; i < m; ++i) {
        const Eigen::Vector3d w = rotate(q[i], Eigen::Vector3d(Rsb * points[s + i] + g.lever_arm));
        motion[i] = trajectory.velocity(t[i]) + trajectory.angular_velocity_world(t[i]).cross(w);
      }
    }
    const Quaterniond* qp = q.data();
    const Eigen::Vector3d *pp = points + s, *rp = r.data(), *xp = positions + s, *mp = motion.data();
    const Geodetic<double>*ap = aircraft.data(), *tp = at.data();
    double* op = c6.data();
    const double* ep = epoch.data();
    detail::dispatched(
        [&]() HAMILTON_LAMBDA_INLINE { detail::covariance_enu_loop(k, qp, pp, ap, rp, tp, xp, mp, ep, block, m, op); });
    for (std::size_t i = 0; i < m; ++i) {
      const double* e = op + 6 * i;
      out[s + i] << e[0], e[1], e[2], e[1], e[3], e[4], e[2], e[4], e[5];
    }
  }
}

/// return_covariance_enu with the returns' ECEF positions computed here (to_mapping_frame).
inline void return_covariance_enu(const PoseTrajectory<double>& trajectory, const GeoreferenceParameters<double>& g,
                                  const UncertaintyBudget& b, const double* times, const Eigen::Vector3d* points,
                                  std::size_t n, Eigen::Matrix3d* out, const EpochAccuracy* accuracy = nullptr) {
  std::vector<Eigen::Vector3d> x(n);
  to_mapping_frame(trajectory, g, times, points, n, x.data());
  return_covariance_enu(trajectory, g, b, times, points, x.data(), n, out, accuracy);
}

/// A budget file (docs/uncertainty.md): `key = value` lines, 1σ, `#` comments, the keys
/// position_north, position_east, position_down, lever_arm_x, lever_arm_y, lever_arm_z, range
/// (metres), roll, pitch, heading, boresight_roll, boresight_pitch, boresight_yaw, scan_angle,
/// beam_divergence (degrees), time_offset (seconds); a key left out is 0. Throws
/// std::runtime_error naming the file and the line for an unknown or repeated key, a value that
/// is not a number, or a negative σ.
inline UncertaintyBudget read_uncertainty_budget(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("hamilton::read_uncertainty_budget: cannot open " + path);
  UncertaintyBudget b;
  const double deg = detail::pi<double>() / 180;
  struct Key {
    const char* name;
    double* value;
    double unit;
    bool seen;
  } keys[] = {{"position_north", &b.position_ned.x(), 1, false}, {"position_east", &b.position_ned.y(), 1, false},
              {"position_down", &b.position_ned.z(), 1, false},  {"roll", &b.attitude.x(), deg, false},
              {"pitch", &b.attitude.y(), deg, false},            {"heading", &b.attitude.z(), deg, false},
              {"boresight_roll", &b.boresight.x(), deg, false},  {"boresight_pitch", &b.boresight.y(), deg, false},
              {"boresight_yaw", &b.boresight.z(), deg, false},   {"lever_arm_x", &b.lever_arm.x(), 1, false},
              {"lever_arm_y", &b.lever_arm.y(), 1, false},       {"lever_arm_z", &b.lever_arm.z(), 1, false},
              {"range", &b.range, 1, false},                     {"scan_angle", &b.scan_angle, deg, false},
              {"beam_divergence", &b.beam_divergence, deg, false}, {"time_offset", &b.time_offset, 1, false}};
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const auto where = [&] { return "hamilton::read_uncertainty_budget: " + path + ", line " + std::to_string(number) + ": "; };
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) throw std::runtime_error(where() + "not a \"key = value\" line");
    std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    key.erase(0, key.find_first_not_of(" \t"));
    key.erase(key.find_last_not_of(" \t") + 1);
    value.erase(0, value.find_first_not_of(" \t"));
    value.erase(value.find_last_not_of(" \t\r") + 1);
    Key* k = nullptr;
    for (Key& candidate : keys) {
      if (key == candidate.name) k = &candidate;
    }
    if (k == nullptr) throw std::runtime_error(where() + "unknown key \"" + key + "\"");
    if (k->seen) throw std::runtime_error(where() + key + " is given twice");
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (value.empty() || used != value.size() || !detail::is_finite(v)) {
      throw std::runtime_error(where() + key + " = \"" + value + "\" is not a number");
    }
    if (v < 0) throw std::runtime_error(where() + key + " = " + value + " is negative (a σ is not)");
    *k->value = v * k->unit;
    k->seen = true;
  }
  return b;
}

}  // namespace hamilton
