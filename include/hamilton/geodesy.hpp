// hamilton/geodesy.hpp — geodetic coordinates on an ellipsoid of revolution, Earth-centred
// Earth-fixed (ECEF) coordinates, and the local level frames (NED, ENU) that join them.
//
// Conventions (docs/geodesy.md):
//   - Geodetic<T>{latitude, longitude, height}: geodetic (normal) latitude φ and longitude λ in
//     radians, east positive; ellipsoidal height h in metres along the normal.
//   - ECEF: x through (φ, λ) = (0, 0), z along the rotation axis towards the north pole, y
//     completing a right-handed frame (through λ = 90° east); metres.
//   - ned_to_ecef(φ, λ) is q_n^e, the rotation that maps NED coordinates at (φ, λ) into ECEF
//     ones (v_e = R(q) v_n, rotate(q, v)); enu_to_ecef likewise for ENU. A body attitude q_b^n
//     from an INS becomes q_b^e = ned_to_ecef(φ, λ) * q_b^n.
//   - Ellipsoid: semi-major axis a and flattening f; WGS 84 by default (GRS 80 differs in f by
//     1.6e-11, 0.1 mm in b).
//
// Accuracy (tests/test_geodesy.cpp, against GeographicLib's Geocentric and LocalCartesian and
// against long double): to_ecef within 1e-15 relative; to_geodetic everywhere finite — the
// poles, the equator, the centre — and to_ecef(to_geodetic(x)) within 2e-15 relative of x for
// heights from −10 km to 40 000 km; ned_to_ecef's matrix within 1e-15 of GeographicLib's.
// batch::to_geodetic, the loop the compiler vectorises (dispatched as batch.hpp's loops are),
// within 2e-9 m + 1e-15 |x| of to_geodetic's heights and 4 eps of its angles.
#pragma once

#include <hamilton/core/dispatch.hpp>
#include <hamilton/core/scalar.hpp>
#include <hamilton/impl/geodetic_batch.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/rotation_matrix.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace hamilton {

/// An ellipsoid of revolution: semi-major axis a (metres) and flattening f = (a − b)/a.
/// Precondition (checked: std::invalid_argument): a > 0 finite, 0 ≤ f < 1.
template <typename T = double>
class Ellipsoid {
 public:
  /// WGS 84: a = 6 378 137 m, 1/f = 298.257223563.
  static Ellipsoid wgs84() { return Ellipsoid(T(6378137), T(1) / T(298.257223563)); }
  /// GRS 80 (the ellipsoid of ETRS89 and NAD83): a = 6 378 137 m, 1/f = 298.257222101.
  static Ellipsoid grs80() { return Ellipsoid(T(6378137), T(1) / T(298.257222101)); }

  /// The ellipsoid of semi-major axis a (metres) and flattening f; throws std::invalid_argument
  /// unless a > 0 is finite and 0 ≤ f < 1.
  Ellipsoid(const T& semi_major_axis, const T& flattening) : a_(semi_major_axis), f_(flattening) {
    if (!(a_ > T(0)) || !detail::is_finite(a_) || !detail::is_finite(f_) || !(f_ >= T(0) && f_ < T(1))) {
      throw std::invalid_argument("hamilton::Ellipsoid: need a > 0 finite and 0 <= f < 1, got a = " +
                                  std::to_string(static_cast<double>(a_)) +
                                  ", f = " + std::to_string(static_cast<double>(f_)));
    }
    b_ = a_ * (T(1) - f_);
    e2_ = f_ * (T(2) - f_);
  }

  const T& semi_major_axis() const { return a_; }  ///< a
  const T& flattening() const { return f_; }       ///< f
  const T& semi_minor_axis() const { return b_; }  ///< b = a (1 − f)
  const T& eccentricity_squared() const { return e2_; }  ///< e² = f (2 − f)
  /// The third flattening n = f / (2 − f) = (a − b)/(a + b), the Krüger series' parameter.
  T third_flattening() const { return f_ / (T(2) - f_); }
  /// The radius of curvature in the prime vertical at latitude φ: N = a / √(1 − e² sin² φ).
  T prime_vertical_radius(const T& latitude) const {
    const T s = std::sin(latitude);
    return a_ / std::sqrt(T(1) - e2_ * s * s);
  }

 private:
  T a_, f_, b_, e2_;
};

/// Geodetic coordinates: latitude φ and longitude λ in radians (north and east positive),
/// ellipsoidal height h in metres.
template <typename T = double>
struct Geodetic {
  T latitude = T(0);   ///< φ, radians, [−π/2, π/2]
  T longitude = T(0);  ///< λ, radians, east positive
  T height = T(0);     ///< h, metres above the ellipsoid along its normal
};

/// ECEF coordinates (metres) of a geodetic position:
///     x = (N + h) cos φ cos λ,  y = (N + h) cos φ sin λ,  z = (N (1 − e²) + h) sin φ.
/// Precondition: finite input (NaN gives NaN); any latitude (beyond ±π/2 the formula folds over).
template <typename T>
Eigen::Matrix<T, 3, 1> to_ecef(const Geodetic<T>& g, const Ellipsoid<T>& e = Ellipsoid<T>::wgs84()) {
  const T sphi = std::sin(g.latitude), cphi = std::cos(g.latitude);
  const T slam = std::sin(g.longitude), clam = std::cos(g.longitude);
  const T n = e.semi_major_axis() / std::sqrt(T(1) - e.eccentricity_squared() * sphi * sphi);
  const T r = (n + g.height) * cphi;  // distance from the axis
  // N (1 − e²) + h as N − e² N + h: (1 − e²) is not exact, e² N is formed once.
  return Eigen::Matrix<T, 3, 1>(r * clam, r * slam, ((n + g.height) - e.eccentricity_squared() * n) * sphi);
}

namespace detail {

/// One Newton step of the foot of the normal from (p, z) on the meridian ellipse
/// (a cos β, b sin β): the root of g(β) = a p sin β − b z cos β − (a² − b²) sin β cos β,
/// with (c, s) = (cos β, sin β) as a unit pair (no trigonometric call): the step dβ = −g/g'
/// turns the pair by dβ, to second order.
template <typename T>
void geodetic_foot_step(const T& p, const T& z, const T& a, const T& b, const T& c2, T& c, T& s) {
  const T g = (a * p - c2 * c) * s - b * z * c;  // c2 = a² − b²
  const T dg = a * p * c + b * z * s - c2 * (c * c - s * s);
  // (At most a radian a step, and none where g' vanishes: within the evolute only.)
  const T step = -g / dg;
  const T d = detail::is_finite(step) ? (step > T(1) ? T(1) : (step < T(-1) ? T(-1) : step)) : T(0);
  // (c, s) turned by d: cos d ≈ 1 − d²/2, sin d ≈ d (the error, d³/6 ≈ 1e-30 at the last step,
  // vanishes as the step does); renormalised.
  const T cd = T(1) - d * d / T(2);
  const T cn = c * cd - s * d, sn = s * cd + c * d;
  const T r = std::sqrt(cn * cn + sn * sn);
  c = cn / r;
  s = sn / r;
}

/// The foot of a normal through (p, z) for points near the centre (within twice the box that holds
/// the evolute, |p| ≤ 2 (a² − b²)/a, |z| ≤ 2 (a² − b²)/b), where Bowring's start is poor and several
/// normals may pass through a point: a root of g(β) (geodetic_foot_step) on [0, π/2] for |z|,
/// where g(0) = −b|z| ≤ 0 ≤ g(π/2) = a p, by Newton's method kept inside a bracket that bisection
/// narrows.
template <typename T>
void geodetic_foot_near_centre(const T& p, const T& z, const T& a, const T& b, const T& c2, T& c, T& s) {
  const T zabs = std::abs(z);
  const auto g = [&](const T& beta) {
    return (a * p - c2 * std::cos(beta)) * std::sin(beta) - b * zabs * std::cos(beta);
  };
  T lo = T(0), hi = T(1.57079632679489661923132169163975144L);
  T beta = (lo + hi) / T(2);
  for (int i = 0; i < 200 && hi - lo > T(0); ++i) {
    const T gb = g(beta);
    if (gb == T(0)) break;
    (gb < T(0) ? lo : hi) = beta;
    const T dg = a * p * std::cos(beta) + b * zabs * std::sin(beta) - c2 * std::cos(T(2) * beta);
    const T next = beta - gb / dg;
    const T mid = lo + (hi - lo) / T(2);
    beta = (next > lo && next < hi) ? next : mid;
    if (beta == lo || beta == hi) break;
  }
  c = std::cos(beta);
  s = z < T(0) ? T(-std::sin(beta)) : std::sin(beta);
}

}  // namespace detail

/// Geodetic coordinates of an ECEF position (metres): the foot of the normal on the meridian
/// ellipse by Newton's method in the parametric latitude β from Bowring's start (two steps for
/// every height above −3000 km, four below; near the centre a bracketed Newton iteration,
/// geodetic_foot_near_centre), then
/// φ = atan2(a sin β, b cos β) and h = the distance along the normal, signed.
/// Finite for every finite x: on the axis φ = ±π/2 (+π/2 at the centre, h = −b) and λ = 0; within
/// the evolute (less than a e² ≈ 43 km from the centre for WGS 84), where several normals pass
/// through a point, one of them; beyond √(largest value)/1000 (1.3e151 m in double), where the
/// iteration's squares would overflow, the geocentric direction and h = (|x|/a − 1) a (the normal's
/// direction is within e² a/|x| < 1e-144 rad of it), h = +∞ only where |x| itself exceeds the
/// largest value. A NaN or infinite coordinate gives NaN.
template <typename T>
Geodetic<T> to_geodetic(const Eigen::Matrix<T, 3, 1>& x, const Ellipsoid<T>& e = Ellipsoid<T>::wgs84()) {
  const T a = e.semi_major_axis(), b = e.semi_minor_axis();
  const T c2 = (a - b) * (a + b);  // a² − b²
  Geodetic<T> g;
  if (!detail::is_finite(x.x()) || !detail::is_finite(x.y()) || !detail::is_finite(x.z())) {
    g.latitude = g.longitude = g.height = std::numeric_limits<T>::quiet_NaN();  // (no position)
    return g;
  }
  const T far = std::sqrt(std::numeric_limits<T>::max()) / T(1000);
  if (std::abs(x.x()) > far || std::abs(x.y()) > far || std::abs(x.z()) > far) {
    const T xs = x.x() / a, ys = x.y() / a, zs = x.z() / a;  // (no overflow: |x|/a ≪ the largest value)
    const T ps = std::hypot(xs, ys);
    g.longitude = std::atan2(ys, xs);
    g.latitude = std::atan2(zs, ps);
    g.height = (std::hypot(ps, zs) - T(1)) * a;
    return g;
  }
  const T p = std::hypot(x.x(), x.y());
  const T z = x.z();
  g.longitude = (p == T(0)) ? T(0) : std::atan2(x.y(), x.x());
  // Bowring's start: β0 from the geocentric direction, then one substitution (within 1e-5 rad
  // of the foot for points outside the evolute, |p| > a e² or |z| > (a² − b²)/b).
  T c = b * p, s = a * z;  // (cos β, sin β) up to scale: tan β = a z / (b p)
  if (c == T(0) && s == T(0)) s = T(1);  // the centre (the near-centre solver decides)
  T r = std::hypot(c, s);
  c /= r;
  s /= r;
  {
    // tan φ ≈ (z + e'² b sin³ β) / (p − e² a cos³ β), then tan β = (b/a) tan φ.
    const T ep2b = c2 / b, e2a = c2 / a;  // e'² b, e² a
    const T num = z + ep2b * s * s * s, den = p - e2a * c * c * c;
    const T cb = a * den, sb = b * num;  // (cos β, sin β) ∝ (a den, b num)
    r = std::hypot(cb, sb);
    if (den > T(0) && detail::is_finite(r)) {  // (not within the evolute)
      c = cb / r;
      s = sb / r;
    }
  }
  if (p > T(2) * c2 / a || std::abs(z) > T(2) * c2 / b) {
    // Two steps from more than a/2 from the centre (every height above −3000 km), where Bowring's
    // start is within 1e-7 rad; four below.
    const int steps = p * p + z * z > a * a / T(4) ? 2 : 4;
    for (int i = 0; i < steps; ++i) detail::geodetic_foot_step(p, z, a, b, c2, c, s);
  } else {
    detail::geodetic_foot_near_centre(p, z, a, b, c2, c, s);
  }
  // φ from β: tan φ = (a/b) tan β; h along the normal n = (b cos β, a sin β)/|·| (in the
  // meridian plane), from the foot (a cos β, b sin β).
  const T nc = b * c, ns = a * s;
  const T nr = std::hypot(nc, ns);
  g.latitude = std::atan2(ns, nc);
  g.height = ((p - a * c) * nc + (z - b * s) * ns) / nr;
  return g;
}

namespace batch {

/// out[i] = to_geodetic(points[i], e) for n ECEF positions, by a loop the compiler vectorises
/// (hamilton/impl/geodetic_batch.hpp: the same method without calls or branches) and dispatches
/// per CPU; points within a/2 of the centre, beyond 1e100 m, or not finite go to to_geodetic.
/// Within 2e-9 m + 1e-15 |x| in height and 4 eps in latitude and longitude of to_geodetic's
/// results (tests/test_geodesy.cpp; measured 2 eps and 4 ulp of |x|). Output must not overlap the input.
template <typename T>
void to_geodetic(const Eigen::Matrix<T, 3, 1>* HAMILTON_RESTRICT points, std::size_t n,
                 Geodetic<T>* HAMILTON_RESTRICT out, const Ellipsoid<T>& e = Ellipsoid<T>::wgs84()) {
  if constexpr (std::is_same_v<T, double>) {
    detail::GeodeticSeries s;
    s.a = e.semi_major_axis();
    s.b = e.semi_minor_axis();
    s.c2 = (s.a - s.b) * (s.a + s.b);
    s.ep2b = s.c2 / s.b;
    s.e2a = s.c2 / s.a;
    detail::dispatched([&]() HAMILTON_LAMBDA_INLINE { detail::geodetic_loop(s, points, n, out); });
    for (std::size_t i = 0; i < n; ++i) {
      if (!detail::geodetic_point_in_range(s, points[i].x(), points[i].y(), points[i].z()) ||
          !detail::is_finite(points[i].x()) || !detail::is_finite(points[i].y()) || !detail::is_finite(points[i].z())) {
        out[i] = hamilton::to_geodetic(points[i], e);
      }
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) out[i] = hamilton::to_geodetic(points[i], e);
  }
}

}  // namespace batch

namespace detail {

/// √½, to the type's precision.
template <typename T>
T sqrt_half() {
  return T(0.70710678118654752440084436210484903928L);
}

}  // namespace detail

/// q_n^e: the rotation that maps NED coordinates at geodetic (φ, λ) into ECEF ones,
/// R = [north east down] (the axes as columns) = R_z(λ) R_y(−φ − π/2):
///     q = (cz (c − s), sz (c + s), −cz (c + s), sz (c − s)) / √2,
/// (cz, sz) and (c, s) the cosine and sine of λ/2 and φ/2 (the half-angle sums with π/4 written
/// out, so that no rounding of φ/2 + π/4 turns the frame).
template <typename T>
Quaternion<T> ned_to_ecef(const T& latitude, const type_identity_t<T>& longitude) {
  const T cz = std::cos(longitude / T(2)), sz = std::sin(longitude / T(2));
  const T c = std::cos(latitude / T(2)), s = std::sin(latitude / T(2));
  const T r = detail::sqrt_half<T>();
  const T minus = (c - s) * r, plus = (c + s) * r;
  return Quaternion<T>(cz * minus, sz * plus, -(cz * plus), sz * minus);
}

/// q_enu^e: the rotation that maps ENU coordinates at geodetic (φ, λ) into ECEF ones,
/// R = [east north up] = R_z(λ + π/2) R_x(π/2 − φ):
///     q = ((cz − sz)(c + s), (cz − sz)(c − s), (cz + sz)(c − s), (cz + sz)(c + s)) / 2,
/// (cz, sz) and (c, s) of λ/2 and φ/2 as for ned_to_ecef.
template <typename T>
Quaternion<T> enu_to_ecef(const T& latitude, const type_identity_t<T>& longitude) {
  const T cz = std::cos(longitude / T(2)), sz = std::sin(longitude / T(2));
  const T c = std::cos(latitude / T(2)), s = std::sin(latitude / T(2));
  const T lm = cz - sz, lp = cz + sz, pm = c - s, pp = c + s;
  return Quaternion<T>(lm * pp / T(2), lm * pm / T(2), lp * pm / T(2), lp * pp / T(2));
}

/// Which local level frame a LocalFrame's coordinates use.
enum class LocalAxes { enu, ned };

/// A local tangent plane: Cartesian coordinates (metres) with the origin at a geodetic point and
/// the axes of its local level frame (ENU or NED) there. to_local(x_ecef) = Rᵀ (x − x0),
/// from_local(v) = x0 + R v, with R = enu_to_ecef or ned_to_ecef at the origin.
template <typename T = double>
class LocalFrame {
 public:
  using Vector3 = Eigen::Matrix<T, 3, 1>;  ///< a position or vector, metres
  using Matrix3 = Eigen::Matrix<T, 3, 3>;  ///< R, local → ECEF

  /// The frame at `origin` with the given axes, on `ellipsoid`.
  explicit LocalFrame(const Geodetic<T>& origin, LocalAxes axes = LocalAxes::enu,
                      const Ellipsoid<T>& ellipsoid = Ellipsoid<T>::wgs84())
      : origin_(origin), axes_(axes), ellipsoid_(ellipsoid), origin_ecef_(to_ecef(origin, ellipsoid)),
        rotation_(axes == LocalAxes::enu ? enu_to_ecef(origin.latitude, origin.longitude)
                                         : ned_to_ecef(origin.latitude, origin.longitude)),
        matrix_(to_rotation_matrix(rotation_)) {}

  const Geodetic<T>& origin() const { return origin_; }        ///< the origin, geodetic
  LocalAxes axes() const { return axes_; }                      ///< ENU or NED
  const Ellipsoid<T>& ellipsoid() const { return ellipsoid_; }  ///< the ellipsoid of the origin
  const Vector3& origin_ecef() const { return origin_ecef_; }   ///< the origin, ECEF
  /// q_l^e: local coordinates → ECEF.
  const Quaternion<T>& to_ecef_rotation() const { return rotation_; }

  /// Local coordinates of an ECEF position.
  Vector3 to_local(const Vector3& x_ecef) const { return matrix_.transpose() * (x_ecef - origin_ecef_); }
  /// The ECEF position of local coordinates.
  Vector3 from_local(const Vector3& v) const { return origin_ecef_ + matrix_ * v; }
  /// Local coordinates of a geodetic position.
  Vector3 to_local(const Geodetic<T>& g) const { return to_local(to_ecef(g, ellipsoid_)); }
  /// The geodetic position of local coordinates.
  Geodetic<T> to_geodetic(const Vector3& v) const { return hamilton::to_geodetic(from_local(v), ellipsoid_); }

 private:
  Geodetic<T> origin_;
  LocalAxes axes_;
  Ellipsoid<T> ellipsoid_;
  Vector3 origin_ecef_;
  Quaternion<T> rotation_;
  Matrix3 matrix_;
};

}  // namespace hamilton
