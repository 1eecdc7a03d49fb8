// hamilton/navigation_frames.hpp — the frames of an INS and of a mapping project, named:
// roll-pitch-heading in NED, NED ↔ ENU, the grid convergence of a projected mapping frame,
// and a camera's omega-phi-kappa in that mapping frame.
//
// The frames, in words (every rotation here is active and maps coordinates of the first
// frame into the second: v_to = R · v_from, R(q) as rotate(q, v)):
//
//   body b (the INS's, FRD): x forward (the nose), y right (the right wing), z down.
//   navigation n (local level, NED): x north (true), y east, z down.
//   ENU: x east, y north, z up — the axes of a projected mapping frame m (easting,
//     northing, height), whose grid north differs from true north by the convergence γ.
//   camera c (photogrammetry's): x and y in the image plane, z out of the lens towards the
//     back, so the camera looks along −z. Nadir-mounted on a NED body, the usual mount is
//     the half turn about x: x_c = x_b (forward), y_c = −y_b (left), z_c = −z_b (up).
//
// Roll-pitch-heading (the SBET / ARINC 705 convention): R_b^n = R_z(heading) R_y(pitch)
// R_x(roll), the ZYX intrinsic sequence: heading turns the nose east of true north,
// pitch raises it, roll lowers the right wing. heading ∈ (−π, π], pitch ∈ [−π/2, π/2],
// roll ∈ (−π, π]; at pitch ±90° (gimbal lock) roll is set to 0 and heading carries the
// turn (hamilton's split rule for Euler angles).
//
// Names: a conversion between a quaternion and another representation of the same attitude
// is from_X / to_X (from_roll_pitch_heading, as from_euler); a change of frame, or of one
// frame's angles into another's, is source_to_target (ned_to_enu, camera_to_mapping,
// ins_to_omega_phi_kappa).
#pragma once

#include <hamilton/euler.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/rotation.hpp>

#include <Eigen/Core>

#include <cmath>

namespace hamilton {

/// An INS attitude: R_b^n = R_z(heading) R_y(pitch) R_x(roll), radians (see the header).
template <typename T>
struct RollPitchHeading {
  T roll = T(0);     ///< lowers the right wing; radians, (−π, π]
  T pitch = T(0);    ///< raises the nose; radians, [−π/2, π/2]
  T heading = T(0);  ///< turns the nose east of true north; radians, (−π, π]
  /// pitch at ±90° to within rounding: roll was set to 0 (EulerAngles::gimbal_lock).
  bool gimbal_lock = false;
};

/// q_b^n, body (FRD) → NED, of an INS's roll, pitch and heading (radians).
template <typename T>
Quaternion<T> from_roll_pitch_heading(const T& roll, const type_identity_t<T>& pitch,
                                      const type_identity_t<T>& heading) {
  return from_euler(EulerSequence::ZYX, heading, pitch, roll);
}

/// The roll, pitch and heading of q_b^n (body → NED). Precondition: q ≠ 0.
template <typename T>
RollPitchHeading<T> to_roll_pitch_heading(const Quaternion<T>& q_nb) {
  const EulerAngles<T> e = to_euler(EulerSequence::ZYX, q_nb);
  RollPitchHeading<T> r;
  r.heading = e[0];
  r.pitch = e[1];
  r.roll = e[2];
  r.gimbal_lock = e.gimbal_lock;
  return r;
}

/// NED coordinates of an ENU vector and back (the same swap both ways): (n, e, d) ↔ (e, n, −d).
template <typename T>
Eigen::Matrix<T, 3, 1> ned_to_enu(const Eigen::Matrix<T, 3, 1>& v) {
  return Eigen::Matrix<T, 3, 1>(v.y(), v.x(), -v.z());
}
/// ENU coordinates → NED (see ned_to_enu).
template <typename T>
Eigen::Matrix<T, 3, 1> enu_to_ned(const Eigen::Matrix<T, 3, 1>& v) {
  return Eigen::Matrix<T, 3, 1>(v.y(), v.x(), -v.z());
}

/// The rotation that maps NED coordinates to ENU ones (and, being a half turn, ENU to NED):
/// the half turn about (1, 1, 0)/√2, q = (0, √½, √½, 0).
template <typename T = double>
Quaternion<T> ned_to_enu_rotation() {
  using std::sqrt;
  const T h = T(sqrt(T(2))) / T(2);
  return Quaternion<T>(T(0), h, h, T(0));
}

/// An attitude body → NED as body → ENU (the body frame unchanged): q_en ⊗ q_nb.
template <typename T>
Quaternion<T> attitude_ned_to_enu(const Quaternion<T>& q_nb) {
  return ned_to_enu_rotation<T>() * q_nb;
}
/// An attitude body → ENU as body → NED: q_ne ⊗ q_eb (q_ne = q_en, a half turn).
template <typename T>
Quaternion<T> attitude_enu_to_ned(const Quaternion<T>& q_eb) {
  return ned_to_enu_rotation<T>() * q_eb;
}

/// The rotation NED → a projected mapping frame's ENU grid axes (easting, northing, up),
/// for grid convergence γ (radians): the true azimuth of grid north, so that a grid
/// azimuth is the true azimuth − γ. For Transverse Mercator (UTM) γ ≈ (λ − λ₀) sin φ, positive
/// east of the central meridian in the northern hemisphere. R = R_en · R_z(−γ) (the turn
/// about down by −γ takes true azimuths to grid ones). γ = 0: ned_to_enu_rotation().
template <typename T>
Quaternion<T> ned_to_grid_enu(const T& convergence) {
  return ned_to_enu_rotation<T>() * detail::axis_rotation(3, T(-convergence));
}

/// The usual mount of a nadir camera on a NED (FRD) body, camera → body: the half turn
/// about x (x_c = x_b, y_c = −y_b, z_c = −z_b).
template <typename T = double>
Quaternion<T> nadir_camera_to_body() {
  return Quaternion<T>(T(0), T(1), T(0), T(0));
}

/// The camera's attitude in the mapping frame, camera → mapping: R_c^m = R_n^m(γ) R_b^n
/// R_c^b, with R_b^n from roll, pitch, heading, R_n^m = ned_to_grid_enu(γ) and
/// camera_to_body = R_c^b (the boresight composed with the mount, nadir by default).
template <typename T>
Quaternion<T> camera_to_mapping(const RollPitchHeading<T>& ins, const T& convergence,
                                const Quaternion<T>& camera_to_body = nadir_camera_to_body<T>()) {
  return ned_to_grid_enu(convergence) * from_roll_pitch_heading(ins.roll, ins.pitch, ins.heading) * camera_to_body;
}

/// Photogrammetry's (ω, φ, κ) of a camera carried by an INS: R_c^m = R_X(ω) R_Y(φ) R_Z(κ)
/// for R_c^m = camera_to_mapping(ins, convergence, camera_to_body). A level aircraft
/// heading east with a nadir camera has (0, 0, 0); heading north, κ = 90°.
template <typename T>
EulerAngles<T> ins_to_omega_phi_kappa(const RollPitchHeading<T>& ins, const T& convergence,
                                      const Quaternion<T>& camera_to_body = nadir_camera_to_body<T>()) {
  return to_omega_phi_kappa(camera_to_mapping(ins, convergence, camera_to_body));
}

/// The INS attitude that gives a camera the mapping-frame (ω, φ, κ): the inverse of
/// ins_to_omega_phi_kappa, R_b^n = R_n^mᵀ R_c^m R_c^bᵀ.
template <typename T>
RollPitchHeading<T> omega_phi_kappa_to_ins(const T& omega, const type_identity_t<T>& phi,
                                           const type_identity_t<T>& kappa,
                                           const type_identity_t<T>& convergence,
                                           const Quaternion<T>& camera_to_body = nadir_camera_to_body<T>()) {
  const Quaternion<T> q_mc = from_omega_phi_kappa(omega, phi, kappa);
  return to_roll_pitch_heading(Quaternion<T>(ned_to_grid_enu(convergence).conjugate() * q_mc *
                                             camera_to_body.conjugate()));
}

/// Deprecated: use ins_to_omega_phi_kappa.
template <typename T>
[[deprecated("use ins_to_omega_phi_kappa")]] EulerAngles<T> omega_phi_kappa_from_ins(
    const RollPitchHeading<T>& ins, const T& convergence,
    const Quaternion<T>& camera_to_body = nadir_camera_to_body<T>()) {
  return ins_to_omega_phi_kappa(ins, convergence, camera_to_body);
}

/// Deprecated: use omega_phi_kappa_to_ins.
template <typename T>
[[deprecated("use omega_phi_kappa_to_ins")]] RollPitchHeading<T> ins_from_omega_phi_kappa(
    const T& omega, const type_identity_t<T>& phi, const type_identity_t<T>& kappa,
    const type_identity_t<T>& convergence, const Quaternion<T>& camera_to_body = nadir_camera_to_body<T>()) {
  return omega_phi_kappa_to_ins(omega, phi, kappa, convergence, camera_to_body);
}

}  // namespace hamilton
