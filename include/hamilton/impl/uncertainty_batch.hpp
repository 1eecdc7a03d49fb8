// hamilton/impl/uncertainty_batch.hpp — one return's east-north-up covariance written for
// vectorised loops (return_covariance_enu in hamilton/uncertainty.hpp): the 15 columns of
// return_jacobian formed on plain doubles and accumulated as Σ v_k j_k j_kᵀ, in ECEF, then turned
// into the local frame at the return; no call, no branch (square roots by sqrt_normal, sines by
// sin_cos_by_quadrant, choices by select_if_negative), so that the compiler vectorises the loop
// across returns at each dispatch level.
#pragma once

#include <hamilton/core/fast_trig.hpp>
#include <hamilton/core/scalar.hpp>

#include <cstddef>

namespace hamilton {
namespace detail {

/// What every return of a batch shares: the 15 variances (the first 6 taken per return from the
/// loop's epoch array instead), the boresight matrix (row-major) and the lever arm.
struct CovarianceConstants {
  double v[15];
  double rsb[9];
  double lever[3];
};

/// The unit vector along (x, y, z), or zero where it is below 1e-150 in length.
HAMILTON_ALWAYS_INLINE void unit_or_zero(double& x, double& y, double& z) {
  const double n2 = x * x + y * y + z * z;
  const double safe = select_if_negative(n2 - 1e-300, 1.0, n2);
  const double k = select_if_negative(n2 - 1e-300, 0.0, 1.0 / sqrt_normal(safe));
  x *= k;
  y *= k;
  z *= k;
}

/// The east-north-up axes at geodetic latitude φ and the longitude of (x, y): E = (−sλ, cλ, 0),
/// N = (−sφ cλ, −sφ sλ, cφ), U = (cφ cλ, cφ sλ, sφ); λ = 0 on the axis.
HAMILTON_ALWAYS_INLINE void enu_frame(double latitude, double x, double y, double& cl, double& sl, double& sp,
                                      double& cp) {
  const double p2 = x * x + y * y;
  const double safe = select_if_negative(p2 - 1e-300, 1.0, p2);
  const double ip = 1.0 / sqrt_normal(safe);
  cl = select_if_negative(p2 - 1e-300, 1.0, x * ip);
  sl = select_if_negative(p2 - 1e-300, 0.0, y * ip);
  sin_cos_by_quadrant(latitude, sp, cp);
}

/// One return's covariance accumulator: the upper triangle of a symmetric 3×3.
struct Sym3 {
  double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  /// += v (x, y, z)(x, y, z)ᵀ.
  HAMILTON_ALWAYS_INLINE void add(double v, double x, double y, double z) {
    xx += v * x * x;
    xy += v * x * y;
    xz += v * x * z;
    yy += v * y * y;
    yz += v * y * z;
    zz += v * z * z;
  }
  /// (a, b, c)ᵀ S (d, e, f): the bilinear form.
  HAMILTON_ALWAYS_INLINE double form(double a, double b, double c, double d, double e, double f) const {
    return a * (xx * d + xy * e + xz * f) + b * (xy * d + yy * e + yz * f) + c * (xz * d + yz * e + zz * f);
  }
};

/// (ax, ay, az) × (bx, by, bz) into (x, y, z).
HAMILTON_ALWAYS_INLINE void cross3(double ax, double ay, double az, double bx, double by, double bz, double& x,
                                   double& y, double& z) {
  x = ay * bz - az * by;
  y = az * bx - ax * bz;
  z = ax * by - ay * bx;
}

/// One return: attitude q = (w, x, y, z) body → ECEF, sensor point p, the aircraft's latitude and
/// ECEF position r, the return's latitude and ECEF position x, the time offset's column
/// (motion, zero where its σ is), the position and attitude variances of the return's epoch
/// (epoch), into out (6: the ENU covariance's upper triangle). Scalars
/// only (no local array, which the vectoriser would not keep in registers).
HAMILTON_ALWAYS_INLINE void covariance_enu_point(const CovarianceConstants& k, double qw, double qx, double qy, double qz,
                                                 double px, double py, double pz, double lat_a, double rx, double ry,
                                                 double lat_x, double xx, double xy, double mx, double my, double mz,
                                                 const double (&epoch)[6], double* out) {
  // R_b^e from the unit quaternion, by rows.
  const double r00 = 1 - 2 * (qy * qy + qz * qz), r01 = 2 * (qx * qy - qw * qz), r02 = 2 * (qx * qz + qw * qy);
  const double r10 = 2 * (qx * qy + qw * qz), r11 = 1 - 2 * (qx * qx + qz * qz), r12 = 2 * (qy * qz - qw * qx);
  const double r20 = 2 * (qx * qz - qw * qy), r21 = 2 * (qy * qz + qw * qx), r22 = 1 - 2 * (qx * qx + qy * qy);
  const auto rot = [&](double a, double b, double c, double& x, double& y, double& z) HAMILTON_LAMBDA_INLINE {
    x = r00 * a + r01 * b + r02 * c;
    y = r10 * a + r11 * b + r12 * c;
    z = r20 * a + r21 * b + r22 * c;
  };
  const double* B = k.rsb;
  const double bx = B[0] * px + B[1] * py + B[2] * pz, by = B[3] * px + B[4] * py + B[5] * pz,
               bz = B[6] * px + B[7] * py + B[8] * pz;
  double wx, wy, wz;
  rot(bx + k.lever[0], by + k.lever[1], bz + k.lever[2], wx, wy, wz);
  double cl, sl, sp, cp;
  enu_frame(lat_a, rx, ry, cl, sl, sp, cp);  // at the aircraft
  const double dx = -cp * cl, dy = -cp * sl, dz = -sp;  // down
  Sym3 c;
  c.add(epoch[0], -sp * cl, -sp * sl, cp);  // north
  c.add(epoch[1], -sl, cl, 0.0);            // east
  c.add(epoch[2], dx, dy, dz);              // down
  double jx, jy, jz;
  cross3(r00, r10, r20, wx, wy, wz, jx, jy, jz);  // roll: x_b × w
  c.add(epoch[3], jx, jy, jz);
  double ex, ey, ez;
  cross3(dx, dy, dz, r00, r10, r20, ex, ey, ez);  // pitch axis: d × x_b, normalised
  unit_or_zero(ex, ey, ez);
  cross3(ex, ey, ez, wx, wy, wz, jx, jy, jz);
  c.add(epoch[4], jx, jy, jz);
  cross3(dx, dy, dz, wx, wy, wz, jx, jy, jz);  // heading: d × w
  c.add(epoch[5], jx, jy, jz);
  // Boresight, in the body frame, then by R_b^e.
  double sx, sy, sz;
  cross3(B[0], B[3], B[6], bx, by, bz, sx, sy, sz);  // x_s × R_s^b p
  rot(sx, sy, sz, jx, jy, jz);
  c.add(k.v[6], jx, jy, jz);
  double fx = -B[3], fy = B[0], fz = 0.0;  // e_z × x_s, normalised: the boresight's pitch axis
  unit_or_zero(fx, fy, fz);
  cross3(fx, fy, fz, bx, by, bz, sx, sy, sz);
  rot(sx, sy, sz, jx, jy, jz);
  c.add(k.v[7], jx, jy, jz);
  rot(-by, bx, 0.0, jx, jy, jz);  // e_z × R_s^b p
  c.add(k.v[8], jx, jy, jz);
  // Lever arm: R_b^e's columns.
  c.add(k.v[9], r00, r10, r20);
  c.add(k.v[10], r01, r11, r21);
  c.add(k.v[11], r02, r12, r22);
  c.add(k.v[12], mx, my, mz);
  // Range: R_b^e R_s^b p/|p|; scan angle: R_b^e R_s^b (e_x × p).
  const double ip = 1.0 / sqrt_normal(px * px + py * py + pz * pz);
  rot(bx * ip, by * ip, bz * ip, jx, jy, jz);
  c.add(k.v[13], jx, jy, jz);
  rot(B[2] * py - B[1] * pz, B[5] * py - B[4] * pz, B[8] * py - B[7] * pz, jx, jy, jz);
  c.add(k.v[14], jx, jy, jz);
  // Into east, north, up at the return: the bilinear forms of its axes.
  enu_frame(lat_x, xx, xy, cl, sl, sp, cp);
  const double Ex = -sl, Ey = cl, Ez = 0.0, Nx = -sp * cl, Ny = -sp * sl, Nz = cp, Ux = cp * cl, Uy = cp * sl, Uz = sp;
  out[0] = c.form(Ex, Ey, Ez, Ex, Ey, Ez);
  out[1] = c.form(Ex, Ey, Ez, Nx, Ny, Nz);
  out[2] = c.form(Ex, Ey, Ez, Ux, Uy, Uz);
  out[3] = c.form(Nx, Ny, Nz, Nx, Ny, Nz);
  out[4] = c.form(Nx, Ny, Nz, Ux, Uy, Uz);
  out[5] = c.form(Ux, Uy, Uz, Ux, Uy, Uz);
}

/// The loop of return_covariance_enu: a function of its own, so that the arrays are restrict
/// parameters (see transverse_mercator_forward_loop).
template <typename Quat, typename Vector, typename GeodeticT>
HAMILTON_ALWAYS_INLINE void covariance_enu_loop(const CovarianceConstants k, const Quat* HAMILTON_RESTRICT q,
                                                const Vector* HAMILTON_RESTRICT p,
                                                const GeodeticT* HAMILTON_RESTRICT aircraft,
                                                const Vector* HAMILTON_RESTRICT r, const GeodeticT* HAMILTON_RESTRICT at,
                                                const Vector* HAMILTON_RESTRICT x, const Vector* HAMILTON_RESTRICT motion,
                                                const double* HAMILTON_RESTRICT epoch, std::size_t stride,
                                                std::size_t n, double* HAMILTON_RESTRICT out) {
  // (epoch by columns, epoch[j stride + i]: a stride of 6 doubles a return the vectoriser
  // does not take.)
  for (std::size_t i = 0; i < n; ++i) {
    const double e[6] = {epoch[i], epoch[stride + i], epoch[2 * stride + i], epoch[3 * stride + i],
                         epoch[4 * stride + i], epoch[5 * stride + i]};
    covariance_enu_point(k, q[i].w(), q[i].x(), q[i].y(), q[i].z(), p[i].x(), p[i].y(), p[i].z(), aircraft[i].latitude,
                         r[i].x(), r[i].y(), at[i].latitude, x[i].x(), x[i].y(), motion[i].x(), motion[i].y(),
                         motion[i].z(), e, out + 6 * i);
  }
}

}  // namespace detail
}  // namespace hamilton
