// hamilton/hamilton.hpp — the umbrella header: everything hamilton offers.
//
// Conventions (README, docs/conventions.md): Hamilton's i² = j² = k² = ijk = −1,
// scalar first (w, x, y, z), active rotations v' = q v q*, R(q1 q2) = R(q1) R(q2).
#pragma once

#include <hamilton/version.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/product_matrices.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/rotation_matrix.hpp>
#include <hamilton/slerp.hpp>
#include <hamilton/tangent.hpp>
#include <hamilton/jacobians.hpp>
#include <hamilton/mean.hpp>
#include <hamilton/alignment.hpp>
#include <hamilton/random.hpp>
#include <hamilton/conventions.hpp>
#include <hamilton/euler.hpp>
#include <hamilton/trajectory_options.hpp>
#include <hamilton/trajectory.hpp>
#include <hamilton/attitude_spline.hpp>
#include <hamilton/pose_trajectory.hpp>
#include <hamilton/navigation_frames.hpp>
#include <hamilton/georeference.hpp>
#include <hamilton/geodesy.hpp>
#include <hamilton/transverse_mercator.hpp>
#include <hamilton/gps_time.hpp>
#include <hamilton/sbet.hpp>
#include <hamilton/las.hpp>
#include <hamilton/sensor_returns.hpp>
#include <hamilton/optech_csd.hpp>
#include <hamilton/uncertainty.hpp>
#include <hamilton/geodetic_trajectory.hpp>
#include <hamilton/batch.hpp>
#include <hamilton/dispatch.hpp>
