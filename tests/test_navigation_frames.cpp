// Tests of hamilton/navigation_frames.hpp: roll-pitch-heading against rotation
// matrices written out by hand from the SBET definition (R = R_z(h) R_y(p) R_x(r), long
// double), hand-worked attitudes (level heading east, pitch up 10°, roll right, a nadir
// camera, grid convergence 1.2°), NED ↔ ENU, and the round trips roll-pitch-heading ↔
// quaternion ↔ omega-phi-kappa on 10⁵ random attitudes and at pitch ±90°.
#include <hamilton/navigation_frames.hpp>

#include "support/euler_reference.hpp"
#include "support/reference.hpp"
#include "support/tolerance.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using hamilton::Quaterniond;
using hamilton::RollPitchHeading;
using hamilton_test::within_abs;
using hamilton_test::LD;
using hamilton_test::Mat3L;
using hamilton_test::rx;
using hamilton_test::ry;
using hamilton_test::rz;
using hamilton_test::Vec3L;
using Eigen::Vector3d;

namespace {

const double pi = 3.14159265358979323846;
const double deg = pi / 180;


// The angle of the rotation between two quaternions, q and −q equal.
double between(const Quaterniond& a, const Quaterniond& b) {
  return hamilton::angular_distance(a.normalized(), b.normalized());
}

Vector3d rot(const Quaterniond& q, const Vector3d& v) { return hamilton::rotate(q, v); }

}  // namespace

TEST_CASE("roll-pitch-heading: R_z(h) R_y(p) R_x(r), against the matrices written out", "[frames]") {
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> u(-pi, pi), up(-pi / 2, pi / 2);
  double worst = 0;
  for (int i = 0; i < 10000; ++i) {
    const double r = u(g), p = up(g), h = u(g);
    const Mat3L expect = rz(h) * ry(p) * rx(r);
    const Mat3L got = hamilton_test::reference_matrix(hamilton::from_roll_pitch_heading(r, p, h));
    worst = std::max(worst, static_cast<double>(hamilton_test::max_abs_diff(got, expect)));
  }
  CHECK(worst <= 8 * std::numeric_limits<double>::epsilon());
}

TEST_CASE("roll-pitch-heading: hand-worked attitudes of a NED body", "[frames]") {
  const double tol = 1e-15;
  // Level, heading east: the nose points east, the right wing south, z still down.
  const Quaterniond east = hamilton::from_roll_pitch_heading(0.0, 0.0, 90 * deg);
  CHECK((rot(east, Vector3d::UnitX()) - Vector3d(0, 1, 0)).norm() <= tol);
  CHECK((rot(east, Vector3d::UnitY()) - Vector3d(-1, 0, 0)).norm() <= tol);
  CHECK((rot(east, Vector3d::UnitZ()) - Vector3d(0, 0, 1)).norm() <= tol);
  // Pitch up 10° heading north: the nose up, i.e. a negative down component.
  const Quaterniond up = hamilton::from_roll_pitch_heading(0.0, 10 * deg, 0.0);
  CHECK((rot(up, Vector3d::UnitX()) - Vector3d(std::cos(10 * deg), 0, -std::sin(10 * deg))).norm() <= tol);
  // Roll 10° (right wing down): the right wing gains a down component.
  const Quaterniond roll = hamilton::from_roll_pitch_heading(10 * deg, 0.0, 0.0);
  CHECK((rot(roll, Vector3d::UnitY()) - Vector3d(0, std::cos(10 * deg), std::sin(10 * deg))).norm() <= tol);
  // And back: the angles come out as put in.
  const RollPitchHeading<double> a = hamilton::to_roll_pitch_heading(
      hamilton::from_roll_pitch_heading(5 * deg, -3 * deg, -170 * deg));
  CHECK_THAT(a.roll, within_abs(5 * deg, 1e-15));
  CHECK_THAT(a.pitch, within_abs(-3 * deg, 1e-15));
  CHECK_THAT(a.heading, within_abs(-170 * deg, 1e-15));
  CHECK(!a.gimbal_lock);
}

TEST_CASE("NED and ENU: the swap, twice the identity, for vectors and attitudes", "[frames]") {
  const Vector3d v(1, 2, 3);
  CHECK(hamilton::ned_to_enu(v) == Vector3d(2, 1, -3));
  CHECK(hamilton::enu_to_ned(hamilton::ned_to_enu(v)) == v);
  CHECK(hamilton::ned_to_enu(hamilton::ned_to_enu(v)) == v);
  // The rotation does what the swap does.
  const Quaterniond q_en = hamilton::ned_to_enu_rotation();
  CHECK((rot(q_en, v) - hamilton::ned_to_enu(v)).norm() <= 4e-16 * v.norm());  // 2 eps
  std::mt19937_64 g(3);
  for (int i = 0; i < 1000; ++i) {
    const Quaterniond q = hamilton_test::to<double>(hamilton_test::haar_quaternion(g));
    const Quaterniond e = hamilton::attitude_ned_to_enu(q);
    // A body vector lands on the same direction, written in ENU.
    CHECK((rot(e, v) - hamilton::ned_to_enu(rot(q, v))).norm() <= 1e-14);
    CHECK(between(hamilton::attitude_enu_to_ned(e), q) <= 1e-15);
  }
}

TEST_CASE("omega-phi-kappa of a nadir camera: hand-worked cases and grid convergence", "[frames]") {
  const double tol = 1e-14;
  const auto opk = [](double r, double p, double h, double gamma) {
    return hamilton::ins_to_omega_phi_kappa(RollPitchHeading<double>{r, p, h, false}, gamma);
  };
  // Level, heading east: camera x east, y north (the left wing), z up — the grid axes.
  auto e = opk(0, 0, 90 * deg, 0);
  CHECK(std::abs(e[0]) <= tol);
  CHECK(std::abs(e[1]) <= tol);
  CHECK(std::abs(e[2]) <= tol);
  // Heading north: the camera turned by +90° about up.
  e = opk(0, 0, 0, 0);
  CHECK(std::abs(e[0]) <= tol);
  CHECK(std::abs(e[1]) <= tol);
  CHECK_THAT(e[2], within_abs(90 * deg, tol));
  // Heading east, pitch up 10°: the camera's x (forward) rises, a turn of −10° about north.
  e = opk(0, 10 * deg, 90 * deg, 0);
  CHECK(std::abs(e[0]) <= tol);
  CHECK_THAT(e[1], within_abs(-10 * deg, tol));
  CHECK(std::abs(e[2]) <= tol);
  // Heading east, right wing down 5°: a turn of +5° about east, so the left wing (camera y,
  // north) rises: R_X(ω) y has the up component sin ω > 0, ω = +5°.
  e = opk(5 * deg, 0, 90 * deg, 0);
  CHECK_THAT(e[0], within_abs(5 * deg, tol));
  CHECK(std::abs(e[1]) <= tol);
  CHECK(std::abs(e[2]) <= tol);
  // Grid convergence 1.2°: grid north is 1.2° east of true north, so true east has grid
  // azimuth 88.8°: the camera x points 1.2° north of grid east, κ = +1.2°.
  e = opk(0, 0, 90 * deg, 1.2 * deg);
  CHECK(std::abs(e[0]) <= tol);
  CHECK(std::abs(e[1]) <= tol);
  CHECK_THAT(e[2], within_abs(1.2 * deg, tol));
  // The same as an explicit grid azimuth: heading 90° true is 88.8° grid.
  const Vector3d x_grid = rot(hamilton::ned_to_grid_enu(1.2 * deg), Vector3d(0, 1, 0));  // true east, NED
  CHECK((x_grid - Vector3d(std::cos(1.2 * deg), std::sin(1.2 * deg), 0)).norm() <= tol);
}

TEST_CASE("round trips: roll-pitch-heading ↔ quaternion ↔ omega-phi-kappa, random and at pitch ±90°", "[frames]") {
  std::mt19937_64 g(17);
  std::uniform_real_distribution<double> u(-pi, pi), up(-pi / 2, pi / 2), conv(-0.05, 0.05);
  double worst_q = 0, worst_angles = 0, worst_opk = 0;
  const Quaterniond mount = hamilton::nadir_camera_to_body() *
                            hamilton::from_roll_pitch_heading(0.3 * deg, -0.2 * deg, 0.5 * deg);  // a boresight too
  for (int i = 0; i < 100000; ++i) {
    const RollPitchHeading<double> in{u(g), up(g), u(g), false};
    const Quaterniond q = hamilton::from_roll_pitch_heading(in.roll, in.pitch, in.heading);
    const RollPitchHeading<double> back = hamilton::to_roll_pitch_heading(q);
    worst_q = std::max(worst_q, between(hamilton::from_roll_pitch_heading(back.roll, back.pitch, back.heading), q));
    if (std::abs(std::abs(in.pitch) - pi / 2) > 1e-3) {  // away from the lock the angles themselves
      const double d = std::max({std::abs(std::remainder(back.roll - in.roll, 2 * pi)), std::abs(back.pitch - in.pitch),
                                 std::abs(std::remainder(back.heading - in.heading, 2 * pi))});
      worst_angles = std::max(worst_angles, d);
    }
    const double gamma = conv(g);
    const auto e = hamilton::ins_to_omega_phi_kappa(in, gamma, mount);
    const RollPitchHeading<double> ins = hamilton::omega_phi_kappa_to_ins(e[0], e[1], e[2], gamma, mount);
    worst_opk = std::max(worst_opk, between(hamilton::from_roll_pitch_heading(ins.roll, ins.pitch, ins.heading), q));
  }
  CHECK(worst_q <= 1e-15);
  CHECK(worst_angles <= 1e-12);  // conditioning 1/cos(pitch) at 1e-3 from the lock
  CHECK(worst_opk <= 4e-15);
  // At pitch ±90° exactly: the lock is reported, roll set to 0, the rotation reproduced.
  for (const double p : {90 * deg, -90 * deg}) {
    for (const double r : {0.0, 30 * deg, -120 * deg}) {
      const Quaterniond q = hamilton::from_roll_pitch_heading(r, p, 40 * deg);
      const RollPitchHeading<double> back = hamilton::to_roll_pitch_heading(q);
      CHECK(back.gimbal_lock);
      CHECK(back.roll == 0);
      CHECK(between(hamilton::from_roll_pitch_heading(back.roll, back.pitch, back.heading), q) <= 1e-15);
      const auto e = hamilton::ins_to_omega_phi_kappa(RollPitchHeading<double>{r, p, 40 * deg, false}, 0.01);
      const RollPitchHeading<double> ins = hamilton::omega_phi_kappa_to_ins(e[0], e[1], e[2], 0.01);
      CHECK(between(hamilton::from_roll_pitch_heading(ins.roll, ins.pitch, ins.heading), q) <= 4e-15);
    }
  }
}
