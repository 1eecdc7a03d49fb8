// hamilton/impl/transverse_mercator_batch.hpp — the transverse Mercator projection of one point,
// forward and inverse, written for vectorised loops (batch::utm_forward and batch::utm_inverse in
// hamilton/transverse_mercator.hpp): the methods of TransverseMercator::forward and inverse,
// rearranged so that they need no call and no branch, only core/fast_trig.hpp's sin/cos and
// atan2, core/fast_log.hpp's log1p (for asinh) and exp, square roots and divisions.
//
// The forward rearrangement (φ latitude, λ longitude from the central meridian, τ = tan φ):
//  - the conformal latitude as a ratio, τ' = N / cos φ with N = sin φ √(1 + σ²) − σ and
//    σ = sinh(e atanh(e sin φ)); the series are short for e ≤ 0.1, the condition of this form
//    (atanh to x¹⁷ with x² ≤ e², sinh to y⁷ with |y| ≤ e atanh e, √(1 + σ²) to σ⁸, truncations
//    below 2^-60); cos φ > 0 for every |φ| ≤ π/2 in double, so the poles need no case;
//  - ξ' = atan2(N, cos φ cos λ) and sinh η' = sin λ cos φ / ρ, ρ = √(N² + cos²φ cos²λ), so no
//    tangent is taken;
//  - sin 2ξ', cos 2ξ', sinh 2η', cosh 2η' from those by the double-angle formulas, with no
//    trigonometric or hyperbolic call (their errors are multiplied by α_j ≤ 8.4e-4 in the series);
//  - γ = arg(W conj(dζ/dζ')), W = cos λ √(cos²φ + N²) + i sin λ N (the sphere's convergence
//    γ' = arg W, less the series' rotation), one atan2 instead of two; γ in (−π, π];
//  - k = k0 (A/a) |dζ/dζ'| √(1 − e² sin²φ) / ρ.
// The inverse: transverse_mercator_inverse_point. The Clenshaw sums in complex arithmetic are
// written out on real and imaginary parts (no std::complex, whose multiplication may call a
// library routine for infinities).
#pragma once

#include <hamilton/core/fast_log.hpp>
#include <hamilton/core/fast_trig.hpp>
#include <hamilton/core/scalar.hpp>

#include <cmath>
#include <cstddef>

namespace hamilton {
namespace detail {

/// The constants of one transverse Mercator projection that the batch kernel reads.
struct TransverseMercatorSeries {
  double alpha[6];          ///< Krüger's α_1 … α_6
  double e;                 ///< first eccentricity
  double e2;                ///< e²
  double k0A;               ///< central scale × rectifying radius
  double k0A_over_a;        ///< k0 A / a
  double central_meridian;  ///< λ0, radians
  double false_easting;     ///< metres
  double false_northing;    ///< metres
};

/// One step of Clenshaw's recurrence in complex arithmetic, y ← c + r y0 − y1 (c real).
HAMILTON_ALWAYS_INLINE void clenshaw_step(double c, double rr, double ri, double& y0r, double& y0i, double& y1r,
                                          double& y1i) {
  const double yr = c + (rr * y0r - ri * y0i) - y1r;
  const double yi = (rr * y0i + ri * y0r) - y1i;
  y1r = y0r;
  y1i = y0i;
  y0r = yr;
  y0i = yi;
}

/// σ = sinh(e atanh(e sin φ)) for sin φ = sphi, e ≤ 0.1: atanh x = x + x w P(w), w = x², P to w⁷;
/// sinh y to y⁷ (the file comment's series).
HAMILTON_ALWAYS_INLINE double conformal_sigma(double e, double sphi) {
  const double x = e * sphi;
  const double w = x * x;
  const double w2 = w * w;
  const double w4 = w2 * w2;
  const double p01 = 1.0 / 3 + w * (1.0 / 5);
  const double p23 = 1.0 / 7 + w * (1.0 / 9);
  const double p45 = 1.0 / 11 + w * (1.0 / 13);
  const double p67 = 1.0 / 15 + w * (1.0 / 17);
  const double y = e * (x + (x * w) * ((p01 + w2 * p23) + w4 * (p45 + w2 * p67)));
  const double v = y * y;
  return y + (y * v) * (1.0 / 6 + v * (1.0 / 120 + v * (1.0 / 5040)));
}

/// √(1 + σ²) by its series to σ⁸ (σ² ≤ 1e-4 for e ≤ 0.1: the next term is below 2^-60).
HAMILTON_ALWAYS_INLINE double sqrt_one_plus_sigma2(double sigma) {
  const double q = sigma * sigma;
  return 1.0 + q * (0.5 + q * (-0.125 + q * (0.0625 - q * 0.0390625)));
}

/// The grid point (false origin included) of (latitude, longitude), radians, by the method of the
/// file comment. Precondition: |latitude| ≤ π/2, finite longitude, s.e ≤ 0.1.
HAMILTON_ALWAYS_INLINE void transverse_mercator_forward_point(const TransverseMercatorSeries& s, double latitude,
                                                              double longitude, double& easting, double& northing,
                                                              double& convergence, double& scale) {
  double sphi, cphi, sl, cl;
  fast_sin_cos(latitude, sphi, cphi);
  fast_sin_cos(longitude - s.central_meridian, sl, cl);
  const double sigma = conformal_sigma(s.e, sphi);
  const double root_1_q = sqrt_one_plus_sigma2(sigma);
  const double N = sphi * root_1_q - sigma;  // τ' cos φ
  const double X = cphi * cl;
  const double rho2 = N * N + X * X;
  const double inv_rho = 1.0 / sqrt_normal(rho2);
  const double inv_rho2 = inv_rho * inv_rho;
  const double xip = fast_atan2(N, X);
  const double sinh_eta = sl * cphi * inv_rho;
  const double sinh2 = sinh_eta * sinh_eta;
  const double cosh_eta = sqrt_normal(1.0 + sinh2);
  // η' = asinh(sinh η') = sign · log1p(|sinh η'| + sinh²η'/(1 + cosh η')): no cancellation for
  // either sign or small values, and cosh η' is the root already taken.
  const double etap = std::copysign(fast_log1p(std::fabs(sinh_eta) + sinh2 / (1.0 + cosh_eta)), sinh_eta);
  // sin 2ζ' and cos 2ζ' from the double angles.
  const double sin2xi = 2.0 * N * X * inv_rho2;
  const double cos2xi = (X - N) * (X + N) * inv_rho2;
  const double sinh2eta = 2.0 * sinh_eta * cosh_eta;
  const double cosh2eta = 1.0 + 2.0 * sinh2;
  const double s2r = sin2xi * cosh2eta, s2i = cos2xi * sinh2eta;
  const double c2r = cos2xi * cosh2eta, c2i = -(sin2xi * sinh2eta);
  const double rr = 2.0 * c2r, ri = 2.0 * c2i;
  // Σ α_j sin 2jζ' = sin 2ζ' · y and Σ 2j α_j cos 2jζ' = cos 2ζ' · z0 − z1 by Clenshaw.
  double y0r = 0, y0i = 0, y1r = 0, y1i = 0, z0r = 0, z0i = 0, z1r = 0, z1i = 0;
  clenshaw_step(s.alpha[5], rr, ri, y0r, y0i, y1r, y1i);
  clenshaw_step(12.0 * s.alpha[5], rr, ri, z0r, z0i, z1r, z1i);
  clenshaw_step(s.alpha[4], rr, ri, y0r, y0i, y1r, y1i);
  clenshaw_step(10.0 * s.alpha[4], rr, ri, z0r, z0i, z1r, z1i);
  clenshaw_step(s.alpha[3], rr, ri, y0r, y0i, y1r, y1i);
  clenshaw_step(8.0 * s.alpha[3], rr, ri, z0r, z0i, z1r, z1i);
  clenshaw_step(s.alpha[2], rr, ri, y0r, y0i, y1r, y1i);
  clenshaw_step(6.0 * s.alpha[2], rr, ri, z0r, z0i, z1r, z1i);
  clenshaw_step(s.alpha[1], rr, ri, y0r, y0i, y1r, y1i);
  clenshaw_step(4.0 * s.alpha[1], rr, ri, z0r, z0i, z1r, z1i);
  clenshaw_step(s.alpha[0], rr, ri, y0r, y0i, y1r, y1i);
  clenshaw_step(2.0 * s.alpha[0], rr, ri, z0r, z0i, z1r, z1i);
  const double xi = xip + (s2r * y0r - s2i * y0i);
  const double eta = etap + (s2r * y0i + s2i * y0r);
  const double dzr = 1.0 + ((c2r * z0r - c2i * z0i) - z1r);
  const double dzi = (c2r * z0i + c2i * z0r) - z1i;
  easting = s.k0A * eta + s.false_easting;
  northing = s.k0A * xi + s.false_northing;
  const double Wr = cl * sqrt_normal(cphi * cphi + N * N), Wi = sl * N;
  convergence = fast_atan2(Wi * dzr - Wr * dzi, Wr * dzr + Wi * dzi);
  scale = s.k0A_over_a * sqrt_normal((dzr * dzr + dzi * dzi) * (1.0 - s.e2 * sphi * sphi)) * inv_rho;
}

/// The loop of TransverseMercator::forward's batch form: a function of its own, so that the
/// arrays are restrict parameters and the series a value (written inside the dispatched lambda
/// on its captures, GCC 12 versioned the loop for aliasing and the SSE2 form ran at the scalar
/// loop's speed, 148 against 65 ns a point).
template <typename GeodeticT, typename GridPointT>
HAMILTON_ALWAYS_INLINE void transverse_mercator_forward_loop(const TransverseMercatorSeries s,
                                                             const GeodeticT* HAMILTON_RESTRICT points,
                                                             std::size_t n, GridPointT* HAMILTON_RESTRICT out) {
  for (std::size_t i = 0; i < n; ++i) {
    transverse_mercator_forward_point(s, points[i].latitude, points[i].longitude, out[i].easting, out[i].northing,
                                      out[i].convergence, out[i].scale);
  }
}

/// The constants of one transverse Mercator projection that the batch inverse reads.
struct TransverseMercatorInverseSeries {
  double beta[6];           ///< Krüger's β_1 … β_6
  double e;                 ///< first eccentricity
  double one_minus_e2;      ///< 1 − e²
  double inv_k0A;           ///< 1 / (central scale × rectifying radius)
  double central_meridian;  ///< λ0, radians
  double false_easting;     ///< metres
  double false_northing;    ///< metres
};

/// One Newton step for τ = tan φ from τ' = tan χ: τ'(τ) = τ √(1 + σ²) − σ √(1 + τ²), σ from
/// sin φ = τ/√(1 + τ²), dτ'/dτ = (1 − e²) √(1 + τ'²) √(1 + τ²) / (1 + (1 − e²) τ²) (the scalar
/// form's iteration).
HAMILTON_ALWAYS_INLINE double geodetic_tau_step(double e, double one_minus_e2, double taup, double tau) {
  const double sec = sqrt_normal(1.0 + tau * tau);
  const double sigma = conformal_sigma(e, tau / sec);
  const double tp = tau * sqrt_one_plus_sigma2(sigma) - sigma * sec;
  return tau + (taup - tp) * (1.0 + one_minus_e2 * tau * tau) / (one_minus_e2 * sqrt_normal(1.0 + tp * tp) * sec);
}

/// The geodetic latitude and longitude of grid coordinates (false origin included), by the
/// method of TransverseMercator::inverse rearranged as the forward kernel is: sin 2ζ and cos 2ζ
/// from fast_sin_cos and fast_exp (cosh and sinh as (E ± 1/E)/2, their absolute errors
/// multiplied by β_j ≤ 8.4e-4), the β series by Clenshaw on real and imaginary parts, then
/// τ' = sin ξ' / √(sinh²η' + cos²ξ'), τ by two Newton steps from τ'/(1 − e²) (the scalar form's
/// iteration; over every latitude one step leaves 3.3e-16 rad, two 2.2e-16), φ = atan2(τ, 1) and
/// λ = λ0 + atan2(sinh η', cos ξ'). Precondition: finite input within 3900 km of the central
/// meridian (|η| ≤ 0.7, where the exponentials stay far from overflow), s.e ≤ 0.1.
HAMILTON_ALWAYS_INLINE void transverse_mercator_inverse_point(const TransverseMercatorInverseSeries& s,
                                                              double easting, double northing, double& latitude,
                                                              double& longitude) {
  const double xi = (northing - s.false_northing) * s.inv_k0A;
  const double eta = (easting - s.false_easting) * s.inv_k0A;
  double sin2xi, cos2xi;
  fast_sin_cos(2.0 * xi, sin2xi, cos2xi);
  const double E2 = fast_exp(2.0 * eta);
  const double inv_E2 = 1.0 / E2;
  const double sinh2eta = 0.5 * (E2 - inv_E2), cosh2eta = 0.5 * (E2 + inv_E2);
  const double s2r = sin2xi * cosh2eta, s2i = cos2xi * sinh2eta;
  const double rr = 2.0 * (cos2xi * cosh2eta), ri = -2.0 * (sin2xi * sinh2eta);
  double y0r = 0, y0i = 0, y1r = 0, y1i = 0;
  clenshaw_step(s.beta[5], rr, ri, y0r, y0i, y1r, y1i);
  clenshaw_step(s.beta[4], rr, ri, y0r, y0i, y1r, y1i);
  clenshaw_step(s.beta[3], rr, ri, y0r, y0i, y1r, y1i);
  clenshaw_step(s.beta[2], rr, ri, y0r, y0i, y1r, y1i);
  clenshaw_step(s.beta[1], rr, ri, y0r, y0i, y1r, y1i);
  clenshaw_step(s.beta[0], rr, ri, y0r, y0i, y1r, y1i);
  const double xip = xi - (s2r * y0r - s2i * y0i);
  const double etap = eta - (s2r * y0i + s2i * y0r);
  const double E = fast_exp(etap);
  const double sinh_etap = 0.5 * (E - 1.0 / E);
  double sxi, cxi;
  fast_sin_cos(xip, sxi, cxi);
  // (At a pole both terms vanish: 2^-200 keeps τ' below 2^100, and τ³ in the steps finite; it
  // moves the latitude by 1e-30 rad at most.)
  const double taup = sxi / sqrt_normal(sinh_etap * sinh_etap + cxi * cxi + 0x1p-200);
  double tau = taup / s.one_minus_e2;
  // Two steps written out: a counted inner loop would keep GCC from vectorising the outer one.
  tau = geodetic_tau_step(s.e, s.one_minus_e2, taup, tau);
  tau = geodetic_tau_step(s.e, s.one_minus_e2, taup, tau);
  latitude = fast_atan2(tau, 1.0);
  longitude = s.central_meridian + fast_atan2(sinh_etap, cxi);
}

/// The loop of TransverseMercator::inverse's batch form (a function of its own for the reason
/// given at transverse_mercator_forward_loop).
template <typename GeodeticT>
HAMILTON_ALWAYS_INLINE void transverse_mercator_inverse_loop(const TransverseMercatorInverseSeries s,
                                                             const double* HAMILTON_RESTRICT easting,
                                                             const double* HAMILTON_RESTRICT northing, std::size_t n,
                                                             GeodeticT* HAMILTON_RESTRICT out) {
  for (std::size_t i = 0; i < n; ++i) {
    transverse_mercator_inverse_point(s, easting[i], northing[i], out[i].latitude, out[i].longitude);
    out[i].height = 0.0;
  }
}

}  // namespace detail
}  // namespace hamilton
