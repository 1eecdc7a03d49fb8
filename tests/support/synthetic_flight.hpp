// A synthetic 200 Hz INS flight with analytic truth, for the geodetic trajectory's and the
// georeferencing program's tests: 120 s at 70–100 m/s near 47° N, 2° east of UTM zone 32's
// central meridian, latitude swinging, height undulating, banking into the turns, and the wander
// angle drifting, with the SBET record an INS would write at any time.
#pragma once

#include <hamilton/geodesy.hpp>
#include <hamilton/navigation_frames.hpp>
#include <hamilton/sbet.hpp>

#include <Eigen/Core>

#include <cmath>

namespace hamilton_test {

using Eigen::Vector3d;
using hamilton::Geodetic;
using hamilton::Quaterniond;

// The flight: 120 s at 70–100 m/s, 47° N, 2° east of zone 32's central meridian (9° E).
struct Flight {
  static constexpr double deg = 3.14159265358979323846 / 180;
  const hamilton::Ellipsoid<double> e = hamilton::Ellipsoid<double>::wgs84();
  double lat(double t) const { return 47 * deg + 0.0002 * std::sin(0.05 * t); }
  double lon(double t) const { return 11 * deg + 1.6e-5 * t; }
  double height(double t) const { return 1500 + 20 * std::sin(0.1 * t); }
  double dlat(double t) const { return 0.0002 * 0.05 * std::cos(0.05 * t); }
  double dlon(double) const { return 1.6e-5; }
  double dheight(double t) const { return 2 * std::cos(0.1 * t); }
  double wander(double t) const { return 0.3 + 0.002 * t; }  // drifting, as a wander azimuth does
  Vector3d velocity_ned(double t) const {
    const double s = std::sin(lat(t));
    const double w = 1 - e.eccentricity_squared() * s * s;
    const double n = e.semi_major_axis() / std::sqrt(w);
    const double m = n * (1 - e.eccentricity_squared()) / w;
    return Vector3d((m + height(t)) * dlat(t), (n + height(t)) * std::cos(lat(t)) * dlon(t), -dheight(t));
  }
  double heading(double t) const {
    const Vector3d v = velocity_ned(t);
    return std::atan2(v.y(), v.x());
  }
  double roll(double t) const { return 0.2 * std::sin(0.05 * t); }
  double pitch(double t) const { return 0.02 + 0.01 * std::cos(0.1 * t); }
  Quaterniond attitude_ecef(double t) const {
    return hamilton::ned_to_ecef(lat(t), lon(t)) * hamilton::from_roll_pitch_heading(roll(t), pitch(t), heading(t));
  }
  Vector3d position_ecef(double t) const { return hamilton::to_ecef(Geodetic<double>{lat(t), lon(t), height(t)}); }
  // The record an SBET would hold at t: platform heading = true heading + α, velocity in the
  // wander-azimuth frame (the inverse of velocity_ned's relation, which is its own inverse).
  hamilton::SbetRecord record(double t) const {
    hamilton::SbetRecord r;
    r.time = 345600 + t;
    r.latitude = lat(t);
    r.longitude = lon(t);
    r.height = height(t);
    const double a = wander(t), c = std::cos(a), s = std::sin(a);
    const Vector3d v = velocity_ned(t);
    r.velocity = Vector3d(c * v.x() - s * v.y(), -s * v.x() - c * v.y(), -v.z());
    r.roll = roll(t);
    r.pitch = pitch(t);
    r.heading = heading(t) + a;
    r.wander = a;
    return r;
  }
};


}  // namespace hamilton_test
