// Rotating a small point cloud, and one rotation in every representation hamilton
// converts between: quaternion, axis-angle, rotation vector, rotation matrix, Euler
// angles (omega-phi-kappa), and back.
#include <hamilton/hamilton.hpp>

#include <cstdio>
#include <vector>

using hamilton::Quaterniond;
using Eigen::Vector3d;

namespace {

void print_q(const char* label, const Quaterniond& q) {
  std::printf("%-34s (% .12f; % .12f, % .12f, % .12f)\n", label, q.w(), q.x(), q.y(), q.z());
}

}  // namespace

int main() {
  // A scanner's mounting rotation: 30 deg about an axis tilted out of the xy-plane.
  const Vector3d axis = Vector3d(1, 2, 2).normalized();
  const Quaterniond q = hamilton::from_axis_angle(axis, hamilton::deg_to_rad(30.0));

  std::printf("One rotation, every representation\n");
  print_q("quaternion (w; x, y, z):", q);
  const hamilton::AxisAngle<double> aa = hamilton::to_axis_angle(q);
  std::printf("%-34s axis (% .12f, % .12f, % .12f), angle %.12f deg\n", "axis-angle:", aa.axis(0), aa.axis(1),
              aa.axis(2), hamilton::rad_to_deg(aa.angle));
  const Vector3d rv = hamilton::to_rotation_vector(q);
  std::printf("%-34s (% .12f, % .12f, % .12f) rad\n", "rotation vector:", rv(0), rv(1), rv(2));
  const Eigen::Matrix3d R = hamilton::to_rotation_matrix(q);
  std::printf("rotation matrix:\n");
  for (int i = 0; i < 3; ++i) std::printf("    [% .12f % .12f % .12f]\n", R(i, 0), R(i, 1), R(i, 2));
  const hamilton::EulerAngles<double> opk = hamilton::to_omega_phi_kappa(q);
  std::printf("%-34s (%.9f, %.9f, %.9f) deg\n", "omega-phi-kappa:", hamilton::rad_to_deg(opk[0]),
              hamilton::rad_to_deg(opk[1]), hamilton::rad_to_deg(opk[2]));

  std::printf("\nBack to the quaternion from each (angle to the original, rad)\n");
  const Quaterniond from_aa = hamilton::from_axis_angle(aa);
  const Quaterniond from_rv = hamilton::from_rotation_vector(rv);
  const Quaterniond from_R = hamilton::from_rotation_matrix(R);
  const Quaterniond from_opk = hamilton::from_omega_phi_kappa(opk[0], opk[1], opk[2]);
  std::printf("  from axis-angle:       %.1e\n", hamilton::angular_distance(q, from_aa));
  std::printf("  from rotation vector:  %.1e\n", hamilton::angular_distance(q, from_rv));
  std::printf("  from rotation matrix:  %.1e\n", hamilton::angular_distance(q, from_R));
  std::printf("  from omega-phi-kappa:  %.1e\n", hamilton::angular_distance(q, from_opk));

  std::printf("\nA point cloud rotated three ways: q v q*, R v, and the batch form\n");
  const std::vector<Vector3d> cloud = {Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1),
                                       Vector3d(1, 1, 1), Vector3d(-2, 0.5, 3), axis};
  std::vector<Vector3d> batch(cloud.size());
  hamilton::batch::rotate(q, cloud.data(), cloud.size(), batch.data());
  std::printf("  %-28s %-40s %s\n", "point", "rotated", "|q v q* - R v|, |batch - R v|");
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Vector3d& v = cloud[i];
    const Vector3d a = hamilton::rotate(q, v);
    const Vector3d b = R * v;
    std::printf("  (% .3f, % .3f, % .3f)    (% .9f, % .9f, % .9f)   %.1e, %.1e\n", v(0), v(1), v(2), a(0), a(1),
                a(2), (a - b).norm(), (batch[i] - b).norm());
  }
  std::printf("  (the last point lies on the axis and does not move)\n");
  std::printf("\nLengths and angles are kept: |v| = %.15f -> %.15f; angle(p0, p3) = %.15f -> %.15f\n",
              cloud[4].norm(), hamilton::rotate(q, cloud[4]).norm(), std::acos(cloud[0].dot(cloud[3]) / cloud[3].norm()),
              std::acos(hamilton::rotate(q, cloud[0]).dot(hamilton::rotate(q, cloud[3])) / cloud[3].norm()));
  return 0;
}
