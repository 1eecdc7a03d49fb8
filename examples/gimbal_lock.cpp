// Gimbal lock in omega-phi-kappa (R = R_X(ω) R_Y(φ) R_Z(κ)), as on the seed's last
// slides: at φ = 90° the ω and κ rotations turn about the same axis in space, one degree
// of freedom is lost, and interpolating the angles through that region wobbles.
// Given a directory (example_gimbal_lock DIR) it writes the angles extracted along a steady
// turn that passes close to the lock to DIR/gimbal_lock_angles.csv (docs/plots.py draws them).
#include <hamilton/hamilton.hpp>

#include <cmath>
#include <cstdio>
#include <string>

using hamilton::deg_to_rad;
using hamilton::Quaterniond;
using hamilton::rad_to_deg;

namespace {

double max_abs(const Eigen::Matrix3d& m) { return m.cwiseAbs().maxCoeff(); }

void print_matrix(const char* label, const Eigen::Matrix3d& R) {
  std::printf("%s\n", label);
  for (int i = 0; i < 3; ++i) std::printf("    [% .6f % .6f % .6f]\n", R(i, 0), R(i, 1), R(i, 2));
}

}  // namespace

int main(int argc, char** argv) {
  const char* csv_dir = argc > 1 ? argv[1] : nullptr;  // where to write the CSV, if anywhere
  std::printf("1. Two different triples, one rotation (the seed's example)\n");
  const Quaterniond a = hamilton::from_omega_phi_kappa(deg_to_rad(90.0), deg_to_rad(90.0), deg_to_rad(90.0));
  const Quaterniond b = hamilton::from_omega_phi_kappa(deg_to_rad(180.0), deg_to_rad(90.0), deg_to_rad(0.0));
  print_matrix("  R(90, 90, 90):", hamilton::to_rotation_matrix(a));
  print_matrix("  R(180, 90, 0):", hamilton::to_rotation_matrix(b));
  std::printf("  max |difference| = %.1e, angle between them = %.1e rad\n\n",
              max_abs(hamilton::to_rotation_matrix(a) - hamilton::to_rotation_matrix(b)),
              hamilton::angular_distance(a, b));

  std::printf("2. At phi = 90 deg, omega + d and kappa - d change nothing\n");
  for (const double d : {1.0, 10.0, 45.0, 123.0}) {
    const Quaterniond c =
        hamilton::from_omega_phi_kappa(deg_to_rad(90.0 + d), deg_to_rad(90.0), deg_to_rad(90.0 - d));
    std::printf("  d = %5.1f deg: angle from R(90, 90, 90) = %.1e rad\n", d, hamilton::angular_distance(a, c));
  }
  std::printf("  ...while at phi = 60 deg the same change is a real rotation:\n");
  const Quaterniond a60 = hamilton::from_omega_phi_kappa(deg_to_rad(90.0), deg_to_rad(60.0), deg_to_rad(90.0));
  const Quaterniond c60 = hamilton::from_omega_phi_kappa(deg_to_rad(100.0), deg_to_rad(60.0), deg_to_rad(80.0));
  std::printf("  d = 10 deg at phi = 60: angle = %.4f rad\n\n", hamilton::angular_distance(a60, c60));

  std::printf("3. What extraction reports\n");
  const hamilton::EulerAngles<double> r = hamilton::to_omega_phi_kappa(a);
  std::printf("  to_omega_phi_kappa(R(90, 90, 90)) = (%.6f, %.6f, %.6f) deg, gimbal_lock = %s\n",
              rad_to_deg(r[0]), rad_to_deg(r[1]), rad_to_deg(r[2]), r.gimbal_lock ? "true" : "false");
  std::printf("  rule at lock: kappa = 0 and omega carries omega + kappa; the rotation is reproduced:"
              " angle = %.1e rad\n",
              hamilton::angular_distance(hamilton::from_omega_phi_kappa(r[0], r[1], r[2]), a));
  const Quaterniond near = hamilton::from_omega_phi_kappa(deg_to_rad(30.0), deg_to_rad(90.0) - 1e-9, deg_to_rad(20.0));
  const hamilton::EulerAngles<double> rn = hamilton::to_omega_phi_kappa(near);
  std::printf("  1e-9 rad from lock: (%.6f, %.9f, %.6f) deg, gimbal_lock = %s, lock_distance = %.1e rad\n\n",
              rad_to_deg(rn[0]), rad_to_deg(rn[1]), rad_to_deg(rn[2]), rn.gimbal_lock ? "true" : "false",
              rn.lock_distance);

  std::printf("4. Interpolating through the lock: angles wobble, SLERP does not\n");
  // A steady 30 deg pitch-up about the body's y axis, passing phi = 90 deg.
  const Quaterniond start = hamilton::from_omega_phi_kappa(deg_to_rad(20.0), deg_to_rad(75.0), deg_to_rad(40.0));
  const Quaterniond end = start * hamilton::from_axis_angle(Eigen::Vector3d::UnitY(), deg_to_rad(30.0));
  const hamilton::EulerAngles<double> e0 = hamilton::to_omega_phi_kappa(start);
  const hamilton::EulerAngles<double> e1 = hamilton::to_omega_phi_kappa(end);
  std::printf("  start (%.1f, %.1f, %.1f) deg, end (%.1f, %.1f, %.1f) deg: 30 deg apart\n", rad_to_deg(e0[0]),
              rad_to_deg(e0[1]), rad_to_deg(e0[2]), rad_to_deg(e1[0]), rad_to_deg(e1[1]), rad_to_deg(e1[2]));
  std::printf("     t   angle from start: SLERP   angle lerp   | angle lerp off the SLERP path\n");
  double path_slerp = 0, path_euler = 0, worst = 0;
  Quaterniond prev_s = start, prev_e = start;
  for (int k = 0; k <= 20; ++k) {
    const double t = k / 20.0;
    const Quaterniond s = hamilton::slerp(start, end, t);
    const Quaterniond e = hamilton::from_omega_phi_kappa(e0[0] + t * (e1[0] - e0[0]), e0[1] + t * (e1[1] - e0[1]),
                                                         e0[2] + t * (e1[2] - e0[2]));
    path_slerp += hamilton::angular_distance(prev_s, s);
    path_euler += hamilton::angular_distance(prev_e, e);
    prev_s = s;
    prev_e = e;
    const double off = hamilton::angular_distance(s, e);
    worst = std::max(worst, off);
    if (k % 4 == 0) {
      std::printf("  %4.2f   %20.2f deg %10.2f deg   | %8.2f deg\n", t, rad_to_deg(hamilton::angular_distance(start, s)),
                  rad_to_deg(hamilton::angular_distance(start, e)), rad_to_deg(off));
    }
  }
  std::printf("  path length: SLERP %.2f deg (the 30 deg turn), angle lerp %.2f deg; worst gap %.2f deg\n",
              rad_to_deg(path_slerp), rad_to_deg(path_euler), rad_to_deg(worst));

  if (csv_dir) {
    // For the figure: a 40° pitch-up from (ω, φ, κ) = (20°, 70°, 0°) about an axis 1° off
    // the camera's y axis, which passes the lock about a third of a degree away, in fine
    // steps: the angles to_omega_phi_kappa extracts along it, and how far each attitude is
    // from the previous one (the rotation itself moves steadily).
    const std::string path = std::string(csv_dir) + "/gimbal_lock_angles.csv";
    std::FILE* csv = std::fopen(path.c_str(), "w");
    if (!csv) {
      std::fprintf(stderr, "cannot write %s\n", path.c_str());
      return 1;
    }
    const Quaterniond from = hamilton::from_omega_phi_kappa(deg_to_rad(20.0), deg_to_rad(70.0), deg_to_rad(0.0));
    const Eigen::Vector3d axis = Eigen::Vector3d(std::sin(deg_to_rad(1.0)), std::cos(deg_to_rad(1.0)), 0);
    std::fprintf(csv, "t,turned_deg,omega_deg,phi_deg,kappa_deg,gimbal_lock,step_deg\n");
    Quaterniond prev = from;
    for (int k = 0; k <= 800; ++k) {
      const double t = k / 800.0;
      const Quaterniond q = from * hamilton::from_axis_angle(axis, deg_to_rad(40.0) * t);
      const hamilton::EulerAngles<double> angles = hamilton::to_omega_phi_kappa(q);
      std::fprintf(csv, "%.6f,%.6f,%.6f,%.6f,%.6f,%d,%.6e\n", t, rad_to_deg(hamilton::angular_distance(from, q)),
                   rad_to_deg(angles[0]), rad_to_deg(angles[1]), rad_to_deg(angles[2]), angles.gimbal_lock ? 1 : 0,
                   rad_to_deg(hamilton::angular_distance(prev, q)));
      prev = q;
    }
    std::fclose(csv);
    std::printf("\n  the angles along a turn past the lock: %s\n", path.c_str());
  }
  return 0;
}
