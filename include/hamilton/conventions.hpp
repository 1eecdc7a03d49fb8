// hamilton/conventions.hpp — the other conventions' quaternions, to and from hamilton's.
//
// hamilton: Hamilton's product (ij = k), scalar first in storage (w, x, y, z), active
// rotations v' = q v q* = R(q) v (docs/conventions.md). What the others store, and the function
// that takes each here and back (each a named function: no macro, no global switch):
//  - scalar last, (x, y, z, w), the same quaternion: scipy's `Rotation.from_quat` /
//    `as_quat` (default), ROS `geometry_msgs/Quaternion` and tf2, Unity, three.js, GLM's
//    storage (glm::quat's members x, y, z, w since GLM 0.9.9 without GLM_FORCE_QUAT_DATA_WXYZ):
//    `from_scalar_last`, `to_scalar_last`;
//  - Eigen's `Quaternion<T>`: the same quaternion (Hamilton's product, active), constructed
//    as Quaternion(w, x, y, z) but stored and returned by coeffs() as (x, y, z, w):
//    `from_eigen`, `to_eigen` (copying the components by name, never by memory layout);
//  - JPL (Trawny & Roumeliotis 2005, Breckenridge 1979; MSF, some EKF codes): scalar last
//    (q1, q2, q3, q4) with the product rule ij = −k and the matrix
//        C(q̄) = (2q4² − 1) I − 2 q4 [q×] + 2 q qᵀ,   q = (q1, q2, q3),
//    which for the same four numbers is hamilton's R(q4; q1, q2, q3) transposed. So the JPL
//    quaternion whose C equals R(q) is (−x, −y, −z, w): `to_jpl(q)`, and `from_jpl` back.
//    The JPL product ⊗ then matches hamilton's: from_jpl(p̄ ⊗ q̄) = ±from_jpl(p̄) from_jpl(q̄).
//    (Reading a JPL quaternion's numbers as hamilton's without this gives the inverse rotation.)
//  - passive (frame-transforming, "alias") quaternions: when q rotates a frame F into F′
//    (active: F′'s axes are R(q) applied to F's), a vector's coordinates change from F to F′
//    by R(q)ᵀ = R(q*): the passive quaternion is q*. `active_to_passive`, `passive_to_active`.
// Round trips are exact: each is a permutation and sign changes of the four components.
#pragma once

#include <hamilton/quaternion.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>

namespace hamilton {

/// hamilton's q from the scalar-last components (x, y, z, w) (scipy's as_quat order, ROS).
template <typename T>
Quaternion<T> from_scalar_last(const T* xyzw) {
  return Quaternion<T>(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
}

/// hamilton's q from the scalar-last array {x, y, z, w}.
template <typename T>
Quaternion<T> from_scalar_last(const std::array<T, 4>& xyzw) {
  return from_scalar_last(xyzw.data());
}

/// q's components in scalar-last order {x, y, z, w}.
template <typename T>
std::array<T, 4> to_scalar_last(const Quaternion<T>& q) {
  return {q.x(), q.y(), q.z(), q.w()};
}

/// hamilton's q from an Eigen quaternion: the same quaternion and rotation (Eigen too uses
/// Hamilton's product and active rotations; only its storage order differs).
template <typename T>
Quaternion<T> from_eigen(const Eigen::Quaternion<T>& e) {
  return Quaternion<T>(e.w(), e.x(), e.y(), e.z());
}

/// The Eigen quaternion of q: e.toRotationMatrix() equals to_rotation_matrix(q).
template <typename T>
Eigen::Quaternion<T> to_eigen(const Quaternion<T>& q) {
  return Eigen::Quaternion<T>(q.w(), q.x(), q.y(), q.z());
}

/// The JPL quaternion {q1, q2, q3, q4} (scalar last, ij = −k) of the same rotation matrix as
/// q: C(q̄) = R(q) for q̄ = (−x, −y, −z, w). See the top of this file.
template <typename T>
std::array<T, 4> to_jpl(const Quaternion<T>& q) {
  return {T(-q.x()), T(-q.y()), T(-q.z()), q.w()};
}

/// hamilton's quaternion of the JPL quaternion {q1, q2, q3, q4}: R(result) = C(q̄).
template <typename T>
Quaternion<T> from_jpl(const std::array<T, 4>& jpl) {
  return Quaternion<T>(jpl[3], T(-jpl[0]), T(-jpl[1]), T(-jpl[2]));
}

/// The passive (frame-transforming) quaternion of the active rotation q: q*, R(q*) = R(q)ᵀ.
template <typename T>
Quaternion<T> active_to_passive(const Quaternion<T>& q) {
  return q.conjugate();
}

/// The active rotation of the passive quaternion p: p*.
template <typename T>
Quaternion<T> passive_to_active(const Quaternion<T>& p) {
  return p.conjugate();
}

}  // namespace hamilton
