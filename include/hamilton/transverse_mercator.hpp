// hamilton/transverse_mercator.hpp — the transverse Mercator projection by Krüger's series to
// sixth order in the third flattening n, and UTM (zones 1–60, north and south) on it: grid
// coordinates with the point's meridian convergence γ and scale k, and back.
//
// Conventions (docs/geodesy.md): latitude and longitude in radians; easting and northing in
// metres; γ, the meridian convergence, is the bearing of grid north measured clockwise from
// true north (GeographicLib's definition: positive east of the central meridian in the northern
// hemisphere), radians; k is the point scale (grid distance over ellipsoid distance). UTM: scale
// 0.9996 on the central meridian λ0 = 6°·zone − 183°, false easting 500 000 m, false northing
// 0 (north) or 10 000 000 m (south). Zones and their Norway and Svalbard exceptions: utm_zone.
// UPS (the polar caps beyond 84° N and 80° S) is not provided: utm_zone refuses those latitudes.
//
// Method (Krüger 1912, in the form of Karney 2011, "Transverse Mercator with an accuracy of a few
// nanometers", J. Geodesy 85): the conformal latitude τ' = sinh(asinh τ − e atanh(e τ/√(1+τ²)))
// (τ = tan φ), the spherical transverse Mercator (ξ', η') of (τ', λ − λ0), then
// ξ + iη = ζ' + Σ α_j sin(2j ζ'), ζ' = ξ' + iη', the sum by Clenshaw's recurrence in complex
// arithmetic; inverse by the β_j series and Newton's method for τ from τ'. The series' truncation
// error is below 5 nm within 3900 km of the central meridian (Karney 2011).
// Accuracy (tests/test_transverse_mercator.cpp, against GeographicLib's UTMUPS and
// TransverseMercator): within 1e-8 m, γ within 1e-14 rad and k within 1e-14 over each zone ±3.5°
// and all latitudes of UTM; the round trip within 1e-8 m. The same for the batch forms,
// batch::utm_forward and batch::utm_inverse, TransverseMercator::forward and inverse over arrays
// (the methods rearranged for vectors: hamilton/impl/transverse_mercator_batch.hpp), at every
// SIMD level.
#pragma once

#include <hamilton/core/dispatch.hpp>
#include <hamilton/core/scalar.hpp>
#include <hamilton/geodesy.hpp>
#include <hamilton/impl/transverse_mercator_batch.hpp>

#include <cmath>
#include <complex>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace hamilton {

/// A point in a transverse Mercator grid, with the grid's convergence and scale there.
template <typename T = double>
struct GridPoint {
  T easting = T(0);      ///< metres (false easting included)
  T northing = T(0);     ///< metres (false northing included)
  T convergence = T(0);  ///< γ: bearing of grid north clockwise from true north, radians
  T scale = T(1);        ///< k: grid distance / ellipsoid distance
};

/// The transverse Mercator projection of an ellipsoid with central scale k0, about a central
/// meridian given per call, without false easting or northing (see the header for the method).
template <typename T = double>
class TransverseMercator {
 public:
  /// UTM's: WGS 84, k0 = 0.9996.
  static TransverseMercator utm() { return TransverseMercator(Ellipsoid<T>::wgs84(), T(0.9996)); }

  /// The projection of `ellipsoid` with scale `central_scale` on the central meridian
  /// (precondition, checked: std::invalid_argument, 0 < k0 finite).
  explicit TransverseMercator(const Ellipsoid<T>& ellipsoid, const T& central_scale = T(0.9996))
      : ellipsoid_(ellipsoid), k0_(central_scale) {
    if (!(k0_ > T(0)) || !detail::is_finite(k0_)) {
      throw std::invalid_argument("hamilton::TransverseMercator: the central scale must be positive and finite, got " +
                                  std::to_string(static_cast<double>(k0_)));
    }
    const T n = ellipsoid.third_flattening();
    const T n2 = n * n, n3 = n2 * n, n4 = n3 * n, n5 = n4 * n, n6 = n5 * n;
    // The rectifying radius A = a/(1 + n) (1 + n²/4 + n⁴/64 + n⁶/256).
    A_ = ellipsoid.semi_major_axis() / (T(1) + n) * (T(1) + n2 / T(4) + n4 / T(64) + n6 / T(256));
    // Krüger's α_j (forward) and β_j (inverse) to n⁶ (Karney 2011, eqs. 35 and 36).
    alpha_[0] = n / T(2) - T(2) * n2 / T(3) + T(5) * n3 / T(16) + T(41) * n4 / T(180) - T(127) * n5 / T(288) +
                T(7891) * n6 / T(37800);
    alpha_[1] = T(13) * n2 / T(48) - T(3) * n3 / T(5) + T(557) * n4 / T(1440) + T(281) * n5 / T(630) -
                T(1983433) * n6 / T(1935360);
    alpha_[2] = T(61) * n3 / T(240) - T(103) * n4 / T(140) + T(15061) * n5 / T(26880) + T(167603) * n6 / T(181440);
    alpha_[3] = T(49561) * n4 / T(161280) - T(179) * n5 / T(168) + T(6601661) * n6 / T(7257600);
    alpha_[4] = T(34729) * n5 / T(80640) - T(3418889) * n6 / T(1995840);
    alpha_[5] = T(212378941) * n6 / T(319334400);
    beta_[0] = n / T(2) - T(2) * n2 / T(3) + T(37) * n3 / T(96) - n4 / T(360) - T(81) * n5 / T(512) +
               T(96199) * n6 / T(604800);
    beta_[1] = n2 / T(48) + n3 / T(15) - T(437) * n4 / T(1440) + T(46) * n5 / T(105) - T(1118711) * n6 / T(3870720);
    beta_[2] = T(17) * n3 / T(480) - T(37) * n4 / T(840) - T(209) * n5 / T(4480) + T(5569) * n6 / T(90720);
    beta_[3] = T(4397) * n4 / T(161280) - T(11) * n5 / T(504) - T(830251) * n6 / T(7257600);
    beta_[4] = T(4583) * n5 / T(161280) - T(108847) * n6 / T(3991680);
    beta_[5] = T(20648693) * n6 / T(638668800);
    e_ = std::sqrt(ellipsoid.eccentricity_squared());
  }

  const Ellipsoid<T>& ellipsoid() const { return ellipsoid_; }  ///< the ellipsoid
  const T& central_scale() const { return k0_; }                ///< k0
  const T& rectifying_radius() const { return A_; }             ///< A

  /// Grid coordinates (x east, y north, metres, no false origin) of (latitude, longitude) about
  /// central_meridian, with the convergence and scale there. Precondition: finite input,
  /// |latitude| ≤ π/2; accurate to nanometres within 3900 km of the central meridian.
  GridPoint<T> forward(const T& central_meridian, const T& latitude, const T& longitude) const {
    const T lam = std::remainder(longitude - central_meridian, T(2) * detail::pi<T>());
    const T cl = std::cos(lam), sl = std::sin(lam);
    const T tau = std::tan(latitude);
    const T sec = std::hypot(T(1), tau);  // √(1 + τ²)
    const T taup = conformal(tau, sec);
    const T secp = std::hypot(T(1), taup);
    // The spherical transverse Mercator of the conformal sphere.
    const T xip = std::atan2(taup, cl);
    const T etap = std::asinh(sl / std::hypot(taup, cl));
    // ζ = ζ' + Σ α_j sin(2j ζ') and dζ/dζ' = 1 + Σ 2j α_j cos(2j ζ') by Clenshaw's recurrence.
    const std::complex<T> zp(xip, etap);
    const std::complex<T> two_zp = T(2) * zp;
    const std::complex<T> s2 = std::sin(two_zp), c2 = std::cos(two_zp);
    const std::complex<T> r = T(2) * c2;
    std::complex<T> y0(0), y1(0), z0(0), z1(0);  // sums of the sines; of the derivative's cosines
    for (int j = 6; j >= 1; --j) {
      const std::complex<T> y = alpha_[j - 1] + r * y0 - y1;
      y1 = y0;
      y0 = y;
      const std::complex<T> z = T(2 * j) * alpha_[j - 1] + r * z0 - z1;
      z1 = z0;
      z0 = z;
    }
    const std::complex<T> zeta = zp + s2 * y0;
    const std::complex<T> dzeta = T(1) + (c2 * z0 - z1);
    GridPoint<T> g;
    g.easting = k0_ * A_ * zeta.imag();
    g.northing = k0_ * A_ * zeta.real();
    // γ: the sphere's γ' = atan(tan λ sin χ) less the series' rotation (dζ/dζ' = p − iq).
    const T gamma_sphere = std::atan2(sl * taup, cl * secp);
    g.convergence = gamma_sphere - std::arg(dzeta);
    // k: k0 (A/a) |dζ/dζ'| √(1 − e² sin²φ) √(1 + τ²) / √(τ'² + cos²λ).
    const T sphi = tau / sec;
    g.scale = k0_ * (A_ / ellipsoid_.semi_major_axis()) * std::abs(dzeta) *
              std::sqrt(T(1) - ellipsoid_.eccentricity_squared() * sphi * sphi) * sec / std::hypot(taup, cl);
    return g;
  }

  /// forward() for n points at once, with a false origin added: out[i] is forward(central_meridian,
  /// points[i].latitude, points[i].longitude) plus (false_easting, false_northing); the heights are
  /// not used. For double on an ellipsoid with e ≤ 0.1 (every Earth ellipsoid) a loop that the
  /// compiler vectorises, compiled for AVX2 and AVX-512 too and chosen per CPU as
  /// hamilton/batch.hpp's are (the method: hamilton/impl/transverse_mercator_batch.hpp); otherwise
  /// a loop of forward().
  /// Its results agree with forward()'s to 1e-8 m, 1e-15 rad in γ and 2e-15 relative in k within
  /// 60° of the central meridian, poles included (tests/test_transverse_mercator.cpp); γ is
  /// reduced to (−π, π]; λ − λ0 is reduced exactly up to 1.6e6 rad (core/fast_trig.hpp's
  /// fast_sin_cos; beyond, a longitude is no angle).
  /// Throws std::invalid_argument, naming the index, for a non-finite position or |latitude| > π/2,
  /// before writing anything. Output must not overlap the input.
  void forward(const T& central_meridian, const Geodetic<T>* HAMILTON_RESTRICT points, std::size_t n,
               GridPoint<T>* HAMILTON_RESTRICT out, const T& false_easting = T(0),
               const T& false_northing = T(0)) const {
    check_positions(points, n);
    if constexpr (std::is_same_v<T, double>) {
      if (e_ <= 0.1) {
        detail::TransverseMercatorSeries s;
        for (int j = 0; j < 6; ++j) s.alpha[j] = alpha_[j];
        s.e = e_;
        s.e2 = ellipsoid_.eccentricity_squared();
        s.k0A = k0_ * A_;
        s.k0A_over_a = k0_ * A_ / ellipsoid_.semi_major_axis();
        s.central_meridian = central_meridian;
        s.false_easting = false_easting;
        s.false_northing = false_northing;
        detail::dispatched(
            [&]() HAMILTON_LAMBDA_INLINE { detail::transverse_mercator_forward_loop(s, points, n, out); });
        return;
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = forward(central_meridian, points[i].latitude, points[i].longitude);
      out[i].easting += false_easting;
      out[i].northing += false_northing;
    }
  }

  /// inverse() for n points at once, the false origin (false_easting, false_northing) taken off
  /// first: out[i] is inverse(central_meridian, easting[i] − false_easting, northing[i] −
  /// false_northing), height 0. For double on an ellipsoid with e ≤ 0.1 a loop that the compiler
  /// vectorises and dispatches as forward()'s batch form does
  /// (hamilton/impl/transverse_mercator_batch.hpp); otherwise a loop of inverse(). Within 1e-8 m of inverse()'s results within 3900 km of the
  /// central meridian, poles included (tests/test_transverse_mercator.cpp). Throws
  /// std::invalid_argument, naming the index, for a non-finite coordinate, before writing
  /// anything. Output must not overlap the input.
  void inverse(const T& central_meridian, const T* HAMILTON_RESTRICT easting, const T* HAMILTON_RESTRICT northing,
               std::size_t n, Geodetic<T>* HAMILTON_RESTRICT out, const T& false_easting = T(0),
               const T& false_northing = T(0)) const {
    check_grid_coordinates(easting, northing, n);
    if constexpr (std::is_same_v<T, double>) {
      if (e_ <= 0.1) {
        detail::TransverseMercatorInverseSeries s;
        for (int j = 0; j < 6; ++j) s.beta[j] = beta_[j];
        s.e = e_;
        s.one_minus_e2 = 1 - ellipsoid_.eccentricity_squared();
        s.inv_k0A = 1 / (k0_ * A_);
        s.central_meridian = central_meridian;
        s.false_easting = false_easting;
        s.false_northing = false_northing;
        detail::dispatched([&]() HAMILTON_LAMBDA_INLINE {
          detail::transverse_mercator_inverse_loop(s, easting, northing, n, out);
        });
        return;
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = inverse(central_meridian, T(easting[i] - false_easting), T(northing[i] - false_northing));
    }
  }

  /// Latitude and longitude (height 0) of grid coordinates (x east, y north, metres, no false
  /// origin) about central_meridian. Precondition: finite input.
  Geodetic<T> inverse(const T& central_meridian, const T& x, const T& y) const {
    const std::complex<T> zeta(y / (k0_ * A_), x / (k0_ * A_));
    const std::complex<T> two_z = T(2) * zeta;
    const std::complex<T> s2 = std::sin(two_z), r = T(2) * std::cos(two_z);
    std::complex<T> y0(0), y1(0);
    for (int j = 6; j >= 1; --j) {
      const std::complex<T> v = beta_[j - 1] + r * y0 - y1;
      y1 = y0;
      y0 = v;
    }
    const std::complex<T> zp = zeta - s2 * y0;
    const T xip = zp.real(), etap = zp.imag();
    const T she = std::sinh(etap), cxi = std::cos(xip);
    const T taup = std::sin(xip) / std::hypot(she, cxi);
    Geodetic<T> g;
    g.latitude = std::atan(geodetic_tau(taup));
    g.longitude = central_meridian + std::atan2(she, cxi);
    return g;
  }

 private:
  /// τ' = τ √(1 + σ²) − σ √(1 + τ²), σ = sinh(e atanh(e τ/√(1 + τ²))): the conformal latitude's
  /// tangent from the geodetic one (sec = √(1 + τ²)).
  T conformal(const T& tau, const T& sec) const {
    const T sig = std::sinh(e_ * std::atanh(e_ * tau / sec));
    return tau * std::hypot(T(1), sig) - sig * sec;
  }

  /// τ from τ' by Newton's method (dτ'/dτ = (1 − e²) √(1 + τ'²) √(1 + τ²) / (1 + (1 − e²) τ²)),
  /// from τ'/(1 − e²); a few steps converge to rounding.
  T geodetic_tau(const T& taup) const {
    const T one_e2 = T(1) - ellipsoid_.eccentricity_squared();
    T tau = taup / one_e2;
    for (int i = 0; i < 6; ++i) {
      const T sec = std::hypot(T(1), tau);
      const T tp = conformal(tau, sec);
      const T d = (taup - tp) * (T(1) + one_e2 * tau * tau) / (one_e2 * std::hypot(T(1), tp) * sec);
      tau += d;
      if (!(std::abs(d) > std::abs(tau) * T(1e-17))) break;
    }
    return tau;
  }

  /// Throws std::invalid_argument naming the first of points[0 .. n) that is not finite or has
  /// |latitude| > π/2 (a pass that vectorises, then a search only when one is found).
  static void check_positions(const Geodetic<T>* points, std::size_t n) {
    const auto bad = [](const Geodetic<T>& g) {
      return !(detail::is_finite(g.latitude) && detail::is_finite(g.longitude) &&
               std::abs(static_cast<double>(g.latitude)) <= 1.5707963267948966192313216916397514);
    };
    bool any = false;
    for (std::size_t i = 0; i < n; ++i) any |= bad(points[i]);
    if (!any) return;
    for (std::size_t i = 0; i < n; ++i) {
      if (bad(points[i])) {
        throw std::invalid_argument("hamilton::TransverseMercator::forward: point " + std::to_string(i) +
                                    " (latitude " + std::to_string(static_cast<double>(points[i].latitude)) +
                                    " rad, longitude " + std::to_string(static_cast<double>(points[i].longitude)) +
                                    " rad) is not a finite position with |latitude| <= pi/2");
      }
    }
  }

  /// Throws std::invalid_argument naming the first i < n whose easting or northing is not finite.
  static void check_grid_coordinates(const T* easting, const T* northing, std::size_t n) {
    bool any = false;
    for (std::size_t i = 0; i < n; ++i) any |= !(detail::is_finite(easting[i]) && detail::is_finite(northing[i]));
    if (!any) return;
    for (std::size_t i = 0; i < n; ++i) {
      if (!(detail::is_finite(easting[i]) && detail::is_finite(northing[i]))) {
        throw std::invalid_argument("hamilton::TransverseMercator::inverse: point " + std::to_string(i) +
                                    " (easting " + std::to_string(static_cast<double>(easting[i])) + ", northing " +
                                    std::to_string(static_cast<double>(northing[i])) + ") is not finite");
      }
    }
  }

  Ellipsoid<T> ellipsoid_;
  T k0_;
  T A_;
  T alpha_[6];
  T beta_[6];
  T e_;
};

namespace detail {

/// A UTM zone's central meridian (radians): 6°·zone − 183°; checks the zone (1–60).
template <typename T>
T utm_central_meridian(int zone) {
  if (zone < 1 || zone > 60) {
    throw std::invalid_argument("hamilton: UTM zone " + std::to_string(zone) + " is outside 1-60");
  }
  return T(6 * zone - 183) * detail::pi<T>() / T(180);
}

}  // namespace detail

/// The standard UTM zone of a geodetic position (radians): 1 + ⌊(λ + 180°)/6°⌋, with the
/// exceptions of southwest Norway (56°–64° N, 3°–12° E: zone 32) and Svalbard (72°–84° N:
/// zones 31, 33, 35, 37 for 0°–9°, 9°–21°, 21°–33°, 33°–42° E). A position within 1e-10° of a
/// boundary (a whole degree, which no radian value hits exactly) counts as on it.
/// Throws std::invalid_argument for latitudes beyond 84° N or 80° S (UPS, not provided) and for
/// non-finite input.
template <typename T>
int utm_zone(const T& latitude, const type_identity_t<T>& longitude) {
  const double to_degrees = 180 / detail::pi<double>();
  const double lat = static_cast<double>(latitude) * to_degrees;
  double lon = static_cast<double>(longitude) * to_degrees;
  if (!detail::is_finite(lat) || !detail::is_finite(lon)) throw std::invalid_argument("hamilton::utm_zone: non-finite position");
  if (lat > 84 || lat < -80) {
    throw std::invalid_argument("hamilton::utm_zone: latitude " + std::to_string(lat) +
                            "° is in a polar cap (UPS beyond 84° N and 80° S), which hamilton does not project");
  }
  lon = std::remainder(lon, 360.0);  // [−180, 180]
  // Every boundary is a whole degree, which no radian value hits exactly: within 1e-10° (11 µm) of
  // one, the position counts as on it (the east side of a meridian, the north side of a parallel).
  const auto snap = [](double d) { return std::abs(d - std::round(d)) < 1e-10 ? std::round(d) : d; };
  lon = snap(lon);
  const double lat_snapped = snap(lat);
  if (lon >= 180) lon -= 360;
  int zone = 1 + static_cast<int>(std::floor((lon + 180) / 6));
  if (zone > 60) zone = 60;
  if (lat_snapped >= 56 && lat_snapped < 64 && lon >= 3 && lon < 12) zone = 32;
  if (lat_snapped >= 72) {
    if (lon >= 0 && lon < 9) zone = 31;
    else if (lon >= 9 && lon < 21) zone = 33;
    else if (lon >= 21 && lon < 33) zone = 35;
    else if (lon >= 33 && lon < 42) zone = 37;
  }
  return zone;
}

/// UTM grid coordinates of a geodetic position (radians; the height is not used) in `zone`
/// (1–60) of the northern (north = true) or southern grid, with the convergence and scale there.
/// Throws std::invalid_argument for a zone outside 1–60, a latitude outside ±90° or non-finite
/// input. Any zone may be asked for (a neighbour's, for a survey that crosses a boundary);
/// accurate to nanometres within 3900 km of its central meridian.
template <typename T>
GridPoint<T> utm_forward(const Geodetic<T>& g, int zone, bool north,
                         const TransverseMercator<T>& tm = TransverseMercator<T>::utm()) {
  const T lambda0 = detail::utm_central_meridian<T>(zone);
  if (!detail::is_finite(g.latitude) || !detail::is_finite(g.longitude) ||
      std::abs(static_cast<double>(g.latitude)) > 1.5707963267948966192313216916397514) {
    throw std::invalid_argument("hamilton::utm_forward: latitude " + std::to_string(static_cast<double>(g.latitude)) +
                                " rad, longitude " + std::to_string(static_cast<double>(g.longitude)) +
                                " rad is not a finite position with |latitude| <= pi/2");
  }
  GridPoint<T> p = tm.forward(lambda0, g.latitude, g.longitude);
  p.easting += T(500000);
  if (!north) p.northing += T(10000000);
  return p;
}

/// The geodetic position (radians, height 0) of UTM grid coordinates in `zone` of the northern
/// or southern grid. Throws std::invalid_argument for a zone outside 1–60 or non-finite input.
template <typename T>
Geodetic<T> utm_inverse(const T& easting, const type_identity_t<T>& northing, int zone, bool north,
                        const TransverseMercator<T>& tm = TransverseMercator<T>::utm()) {
  const T lambda0 = detail::utm_central_meridian<T>(zone);
  if (!detail::is_finite(easting) || !detail::is_finite(northing)) {
    throw std::invalid_argument("hamilton::utm_inverse: non-finite easting or northing");
  }
  return tm.inverse(lambda0, T(easting - T(500000)), north ? northing : T(northing - T(10000000)));
}

namespace batch {

/// UTM grid coordinates of n geodetic positions (radians; heights not used) in `zone` (1–60)
/// of the northern or southern grid: out[i] = utm_forward(points[i], zone, north), by
/// TransverseMercator::forward's vectorised loop (its accuracy against the scalar form there).
/// Throws std::invalid_argument for a zone outside 1–60 and, naming the index, for a position
/// that is not finite or has |latitude| > π/2, before writing anything.
template <typename T>
void utm_forward(const Geodetic<T>* HAMILTON_RESTRICT points, std::size_t n, int zone, bool north,
                 GridPoint<T>* HAMILTON_RESTRICT out, const TransverseMercator<T>& tm = TransverseMercator<T>::utm()) {
  tm.forward(detail::utm_central_meridian<T>(zone), points, n, out, T(500000), north ? T(0) : T(10000000));
}

/// The geodetic positions (radians, height 0) of n UTM grid coordinates in `zone` of the
/// northern or southern grid: out[i] = utm_inverse(easting[i], northing[i], zone, north), by
/// TransverseMercator::inverse's vectorised loop (its accuracy against the scalar form there).
/// Throws std::invalid_argument for a zone outside 1–60 and, naming the index, for a coordinate
/// that is not finite, before writing anything.
template <typename T>
void utm_inverse(const T* HAMILTON_RESTRICT easting, const T* HAMILTON_RESTRICT northing, std::size_t n, int zone,
                 bool north, Geodetic<T>* HAMILTON_RESTRICT out,
                 const TransverseMercator<T>& tm = TransverseMercator<T>::utm()) {
  tm.inverse(detail::utm_central_meridian<T>(zone), easting, northing, n, out, T(500000), north ? T(0) : T(10000000));
}

}  // namespace batch
}  // namespace hamilton
