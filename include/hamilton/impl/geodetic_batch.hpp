// hamilton/impl/geodetic_batch.hpp — ECEF → geodetic for one point, written for vectorised loops
// (batch::to_geodetic in hamilton/geodesy.hpp): to_geodetic's method — Bowring's start, then two
// Newton steps for the parametric latitude β of the normal's foot, φ = atan2(a sin β, b cos β),
// h along the normal — with no call and no branch: square roots by sqrt_normal, atan2 by
// core/fast_trig.hpp's fast_atan2, every choice by select_if_negative or min/max.
//
// The kernel holds for points more than a/2 from the centre (every height above −3000 km) and
// with coordinates below 1e100 m, where to_geodetic itself takes two steps and no square
// overflows; batch::to_geodetic gives the others (and non-finite input) to to_geodetic.
#pragma once

#include <hamilton/core/fast_trig.hpp>
#include <hamilton/core/scalar.hpp>

#include <cmath>
#include <cstddef>

namespace hamilton {
namespace detail {

/// The constants of an ellipsoid that the kernel reads.
struct GeodeticSeries {
  double a, b, c2, ep2b, e2a;  // semi-axes, a² − b², e'² b, e² a
};

/// Whether geodetic_point's method holds at x (see the header): false sends x to to_geodetic.
HAMILTON_ALWAYS_INLINE bool geodetic_point_in_range(const GeodeticSeries& s, double x, double y, double z) {
  const double big = 1e100;
  return std::fabs(x) < big && std::fabs(y) < big && std::fabs(z) < big && x * x + y * y + z * z > s.a * s.a / 4;
}

/// A Newton step of the foot of the normal (to_geodetic's geodetic_foot_step) without branches.
HAMILTON_ALWAYS_INLINE void geodetic_foot_step_vector(const GeodeticSeries& s, double p, double z, double& c,
                                                      double& sn) {
  const double g = (s.a * p - s.c2 * c) * sn - s.b * z * c;
  const double dg = s.a * p * c + s.b * z * sn - s.c2 * (c * c - sn * sn);
  // Clamped to [−1, 1] (dg ≠ 0 more than a/2 from the centre) by sign masks, not min/max: those
  // are compare-and-branch for GCC's AVX2 and SSE2 loops under -ftrapping-math.
  const double d0 = -g / dg;
  const double d1 = select_if_negative(d0 - 1.0, d0, 1.0);
  const double d = select_if_negative(d1 + 1.0, -1.0, d1);
  const double cd = 1.0 - d * d / 2;
  const double cn = c * cd - sn * d, snn = sn * cd + c * d;
  const double r = 1.0 / sqrt_normal(cn * cn + snn * snn);
  c = cn * r;
  sn = snn * r;
}

/// Geodetic latitude, longitude and height of (x, y, z) by to_geodetic's method (see the header).
/// Precondition: geodetic_point_in_range (otherwise the result is meaningless, not undefined).
HAMILTON_ALWAYS_INLINE void geodetic_point(const GeodeticSeries& s, double x, double y, double z, double& latitude,
                                           double& longitude, double& height) {
  const double q = x * x + y * y;
  // p = 0 where q is below 2^-1000 (sqrt_normal takes no denormal; p is then below 1e-150 m).
  const double p = sqrt_normal(select_if_negative(q - 0x1p-1000, 0.0, q));
  longitude = select_if_negative(-p, fast_atan2(y, x), 0.0);  // 0 on the axis, as to_geodetic
  // Bowring's start: the geocentric direction in β, then one substitution where den > 0.
  double c = s.b * p, sn = s.a * z;
  double r = 1.0 / sqrt_normal(c * c + sn * sn);  // > 0: the point is far from the centre
  c *= r;
  sn *= r;
  const double num = z + s.ep2b * sn * sn * sn, den = p - s.e2a * c * c * c;
  const double cb = s.a * den, sb = s.b * num;
  const double rb = 1.0 / sqrt_normal(cb * cb + sb * sb);
  c = select_if_negative(-den, cb * rb, c);
  sn = select_if_negative(-den, sb * rb, sn);
  geodetic_foot_step_vector(s, p, z, c, sn);
  geodetic_foot_step_vector(s, p, z, c, sn);
  const double nc = s.b * c, ns = s.a * sn;
  latitude = fast_atan2(ns, nc);
  height = ((p - s.a * c) * nc + (z - s.b * sn) * ns) / sqrt_normal(nc * nc + ns * ns);
}

/// The loop of batch::to_geodetic: a function of its own, so that the arrays are restrict
/// parameters (see transverse_mercator_forward_loop).
template <typename Vector, typename GeodeticT>
HAMILTON_ALWAYS_INLINE void geodetic_loop(const GeodeticSeries s, const Vector* HAMILTON_RESTRICT points,
                                          std::size_t n, GeodeticT* HAMILTON_RESTRICT out) {
  for (std::size_t i = 0; i < n; ++i) {
    geodetic_point(s, points[i].x(), points[i].y(), points[i].z(), out[i].latitude, out[i].longitude,
                   out[i].height);
  }
}

}  // namespace detail
}  // namespace hamilton
