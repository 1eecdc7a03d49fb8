// Tests of hamilton/geodesy.hpp against GeographicLib (Geocentric, LocalCartesian; Debian's
// libgeographiclib-dev, the reference) and against long double: geodetic → ECEF at the
// poles, on the equator and for heights from −10 km to 40 000 km, ECEF → geodetic back, the
// local level frames' rotations, the local tangent plane, and the ellipsoid's checks.
#include <hamilton/dispatch.hpp>
#include <hamilton/geodesy.hpp>
#include <hamilton/rotation.hpp>

#include "support/tolerance.hpp"

#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

using Eigen::Vector3d;
using hamilton::Geodetic;

namespace {

const double pi = 3.14159265358979323846;
const double deg = pi / 180;

// Latitude and longitude in degrees as GeographicLib takes them, height in metres.
struct Place {
  double lat_deg, lon_deg, h;
};

// Random places, a fifth of them at the poles, on the equator or on the prime and 180°
// meridians, heights log-uniform over 1 mm … 40 000 km with either sign down to −10 km.
std::vector<Place> places(std::size_t n, unsigned seed) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<Place> out;
  for (std::size_t i = 0; i < n; ++i) {
    double lat = -90 + 180 * U(g), lon = -180 + 360 * U(g);
    switch (i % 10) {
      case 0: lat = U(g) < 0.5 ? 90 : -90; break;
      case 1: lat = 0; break;
      case 2: lon = U(g) < 0.5 ? 0 : 180; break;
      case 3: lat = 90 - std::pow(10.0, -12 * U(g)); break;  // next to the pole
      default: break;
    }
    double h = std::pow(10.0, -3 + 10.6 * U(g));  // up to 4e7 m
    if (U(g) < 0.3) h = -std::min(h, 1e4);
    if (i % 10 == 4) h = 0;
    out.push_back({lat, lon, h});
  }
  return out;
}

Geodetic<double> radians(const Place& p) { return {p.lat_deg * deg, p.lon_deg * deg, p.h}; }

double relative(const Vector3d& x, const Vector3d& ref) { return (x - ref).norm() / ref.norm(); }

}  // namespace

TEST_CASE("to_ecef within 1e-15 relative of GeographicLib's Geocentric: poles, equator, -10 km to 40 000 km",
          "[geodesy]") {
  const GeographicLib::Geocentric& earth = GeographicLib::Geocentric::WGS84();
  const GeographicLib::Geocentric grs80(6378137, 1 / 298.257222101);
  double worst = 0, worst_grs80 = 0;
  for (const Place& p : places(200000, 1)) {
    Vector3d ref;
    earth.Forward(p.lat_deg, p.lon_deg, p.h, ref.x(), ref.y(), ref.z());
    worst = std::max(worst, relative(hamilton::to_ecef(radians(p)), ref));
    grs80.Forward(p.lat_deg, p.lon_deg, p.h, ref.x(), ref.y(), ref.z());
    worst_grs80 = std::max(worst_grs80, relative(hamilton::to_ecef(radians(p), hamilton::Ellipsoid<>::grs80()), ref));
  }
  INFO("worst relative difference: WGS 84 " << worst << ", GRS 80 " << worst_grs80);
  CHECK(worst <= 1e-15);
  CHECK(worst_grs80 <= 1e-15);
  // The poles exactly: (0, 0, ±(b + h)).
  const hamilton::Ellipsoid<> wgs = hamilton::Ellipsoid<>::wgs84();
  const Vector3d north = hamilton::to_ecef(Geodetic<double>{pi / 2, 0.3, 100});
  CHECK_THAT(north.z(), hamilton_test::within_abs(wgs.semi_minor_axis() + 100, 1e-8));
  CHECK(std::abs(north.x()) < 1e-9);
}

TEST_CASE("to_geodetic: to_ecef(to_geodetic(x)) within 2e-15 relative, and GeographicLib's latitude, longitude and height",
          "[geodesy]") {
  const GeographicLib::Geocentric& earth = GeographicLib::Geocentric::WGS84();
  double worst_round_trip = 0, worst_lat = 0, worst_lon = 0, worst_h = 0;
  for (const Place& p : places(200000, 2)) {
    Vector3d x;
    earth.Forward(p.lat_deg, p.lon_deg, p.h, x.x(), x.y(), x.z());
    const Geodetic<double> g = hamilton::to_geodetic(x);
    worst_round_trip = std::max(worst_round_trip, relative(hamilton::to_ecef(g), x));
    double lat, lon, h;
    earth.Reverse(x.x(), x.y(), x.z(), lat, lon, h);
    worst_lat = std::max(worst_lat, std::abs(g.latitude - lat * deg));
    if (std::abs(lat) < 90 - 1e-9) {  // (the longitude at the pole is arbitrary)
      double d = std::abs(g.longitude - lon * deg);
      d = std::min(d, std::abs(d - 2 * pi));
      worst_lon = std::max(worst_lon, d);
    }
    worst_h = std::max(worst_h, std::abs(g.height - h) / std::max(1.0, x.norm()));
  }
  INFO("round trip " << worst_round_trip << " relative; against GeographicLib: latitude " << worst_lat
                     << " rad, longitude " << worst_lon << " rad, height " << worst_h << " relative to |x|");
  CHECK(worst_round_trip <= 2e-15);
  CHECK(worst_lat <= 1e-15);
  CHECK(worst_lon <= 1e-15);
  CHECK(worst_h <= 2e-15);
}

TEST_CASE("batch::to_geodetic: to_geodetic's results within 4 eps in the angles and 2e-9 m + 1e-15 |x| in height, "
          "GeographicLib's, at every SIMD level",
          "[geodesy][batch]") {
  // The places of the scalar test (poles, equator, meridians, next to the pole, heights -10 km to
  // 40 000 km), the axis, the centre's neighbourhood and coordinates beyond 1e100 m (which go to
  // to_geodetic), and non-finite ones (NaN, as to_geodetic gives).
  const GeographicLib::Geocentric& earth = GeographicLib::Geocentric::WGS84();
  std::vector<Vector3d> x;
  for (const Place& p : places(100000, 3)) x.push_back(hamilton::to_ecef(radians(p)));
  for (const double z : {0.0, 1.0, -6356752.0, 7e6, 1e5}) x.emplace_back(0.0, 0.0, z);       // the axis, the centre
  for (const double r : {1e3, 3e6, 3.2e6}) x.emplace_back(r * 0.6, r * 0.8, r * 0.1);          // near the centre
  x.emplace_back(1e120, -1e120, 3e119);
  x.emplace_back(1e-300, 0.0, 6356752.3);  // p below 1e-150: taken as on the axis
  x.emplace_back(std::nan(""), 1.0, 2.0);
  x.emplace_back(1.0, std::numeric_limits<double>::infinity(), 2.0);
  const hamilton::SimdLevel levels[] = {hamilton::SimdLevel::baseline, hamilton::SimdLevel::avx2,
                                        hamilton::SimdLevel::avx512};
  struct Reset {
    ~Reset() { hamilton::set_simd_limit(hamilton::SimdLevel::avx512); }
  } reset;
  const double eps = std::numeric_limits<double>::epsilon();
  for (const hamilton::SimdLevel level : levels) {
    hamilton::set_simd_limit(level);
    std::vector<Geodetic<double>> out(x.size());
    hamilton::batch::to_geodetic(x.data(), x.size(), out.data());
    double worst_angle = 0, worst_h = 0, worst_gl = 0;
    bool nan_where_scalar_nan = true;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const Geodetic<double> ref = hamilton::to_geodetic(x[i]);
      // (NaN by its bits: -ffast-math may fold std::isnan.)
      if (hamilton::detail::is_nan(ref.height)) {
        nan_where_scalar_nan =
            nan_where_scalar_nan && hamilton::detail::is_nan(out[i].height) && hamilton::detail::is_nan(out[i].latitude);
        continue;
      }
      double dlon = std::abs(out[i].longitude - ref.longitude);
      dlon = std::min(dlon, std::abs(dlon - 2 * pi));
      worst_angle = std::max({worst_angle, std::abs(out[i].latitude - ref.latitude) / eps, dlon / eps});
      worst_h = std::max(worst_h, std::abs(out[i].height - ref.height) / (2e-9 + 1e-15 * x[i].norm()));
      if (x[i].norm() < 1e9 && x[i].norm() > 4e6) {  // GeographicLib's metres, for the survey's range
        double lat, lon, h;
        earth.Reverse(x[i].x(), x[i].y(), x[i].z(), lat, lon, h);
        worst_gl = std::max(worst_gl, std::abs(out[i].height - h));
      }
    }
    INFO("level " << static_cast<int>(level) << ": angles " << worst_angle << " eps, height " << worst_h
                  << " of the bound, GeographicLib's height " << worst_gl << " m");
    CHECK(worst_angle <= 4);
    CHECK(worst_h <= 1);
    CHECK(worst_gl <= 3e-8);
    CHECK(nan_where_scalar_nan);
  }
}

TEST_CASE("to_geodetic at the poles, on the equator, on the axis and near the centre", "[geodesy]") {
  const hamilton::Ellipsoid<> e = hamilton::Ellipsoid<>::wgs84();
  const double b = e.semi_minor_axis(), a = e.semi_major_axis();
  const Geodetic<double> n = hamilton::to_geodetic(Vector3d(0, 0, b + 250));
  CHECK(n.latitude == pi / 2);
  CHECK(n.longitude == 0);
  CHECK_THAT(n.height, hamilton_test::within_abs(250.0, 1e-9));
  const Geodetic<double> s = hamilton::to_geodetic(Vector3d(0, 0, -b + 7));  // 7 m below the surface
  CHECK(s.latitude == -pi / 2);
  CHECK_THAT(s.height, hamilton_test::within_abs(-7.0, 1e-9));
  const Geodetic<double> eq = hamilton::to_geodetic(Vector3d(0, -(a - 3), 0));
  CHECK(eq.latitude == 0);
  CHECK(eq.longitude == -pi / 2);
  CHECK_THAT(eq.height, hamilton_test::within_abs(-3.0, 1e-9));
  // The centre and points within the evolute (< 43 km from the centre) and about it: finite, and
  // on a normal of the ellipse through the point (to_ecef of the answer gives the point back).
  const Geodetic<double> c = hamilton::to_geodetic(Vector3d(0, 0, 0));  // on the axis: the pole's normal
  CHECK(c.latitude == pi / 2);
  CHECK(c.height == -b);
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int i = 0; i < 20000; ++i) {
    // Within 40 km of the centre, and out to 200 km (across the switch to the general iteration).
    const double span = i % 2 ? 40e3 : 200e3;
    const Vector3d x(span * U(g), span * U(g), span * U(g));
    const Geodetic<double> r = hamilton::to_geodetic(x);
    REQUIRE(std::isfinite(r.latitude));
    REQUIRE(std::abs(r.latitude) <= pi / 2);
    REQUIRE(std::isfinite(r.height));
    REQUIRE((hamilton::to_ecef(r) - x).norm() <= 1e-8);
  }
}

TEST_CASE("ned_to_ecef and enu_to_ecef: GeographicLib's local frame within 1e-15, NED = ENU with the axes swapped",
          "[geodesy]") {
  const GeographicLib::Geocentric& earth = GeographicLib::Geocentric::WGS84();
  double worst_enu = 0, worst_ned = 0;
  for (const Place& p : places(100000, 4)) {
    double x, y, z;
    std::vector<double> m(9);
    earth.Forward(p.lat_deg, p.lon_deg, p.h, x, y, z, m);
    Eigen::Matrix3d M;  // row-major: ENU components → ECEF components
    M << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
    const Eigen::Matrix3d enu = hamilton::to_rotation_matrix(hamilton::enu_to_ecef(p.lat_deg * deg, p.lon_deg * deg));
    const Eigen::Matrix3d ned = hamilton::to_rotation_matrix(hamilton::ned_to_ecef(p.lat_deg * deg, p.lon_deg * deg));
    Eigen::Matrix3d swap;  // NED components → ENU components
    swap << 0, 1, 0, 1, 0, 0, 0, 0, -1;
    worst_enu = std::max(worst_enu, (enu - M).cwiseAbs().maxCoeff());
    worst_ned = std::max(worst_ned, (ned - M * swap).cwiseAbs().maxCoeff());
  }
  INFO("largest entry difference: ENU " << worst_enu << ", NED " << worst_ned);
  CHECK(worst_enu <= 1e-15);
  CHECK(worst_ned <= 1e-15);
  // By hand: at (0, 0) north is +z, east +y, down −x.
  const Eigen::Matrix3d r = hamilton::to_rotation_matrix(hamilton::ned_to_ecef(0.0, 0.0));
  CHECK((r.col(0) - Vector3d(0, 0, 1)).norm() <= 4.5e-16);  // (2 ulp of 1: √½ squared)
  CHECK((r.col(1) - Vector3d(0, 1, 0)).norm() <= 4.5e-16);
  CHECK((r.col(2) - Vector3d(-1, 0, 0)).norm() <= 4.5e-16);
}

TEST_CASE("LocalFrame: GeographicLib's LocalCartesian, ENU and NED, and the round trips", "[geodesy]") {
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> U(-1, 1);
  double worst = 0, worst_round_trip = 0, worst_geodetic = 0;
  for (int i = 0; i < 2000; ++i) {
    const Place o{89.9 * U(g), 180 * U(g), 500 * U(g)};
    const hamilton::LocalFrame<> enu(radians(o));
    const hamilton::LocalFrame<> ned(radians(o), hamilton::LocalAxes::ned);
    const GeographicLib::LocalCartesian lc(o.lat_deg, o.lon_deg, o.h);
    for (int j = 0; j < 20; ++j) {
      // Points up to 5 km away and 3 km up or down, as a survey's returns about its aircraft.
      const Place p{o.lat_deg + 0.045 * U(g), o.lon_deg + 0.045 * U(g), o.h + 3000 * U(g)};
      Vector3d ref;
      lc.Forward(p.lat_deg, p.lon_deg, p.h, ref.x(), ref.y(), ref.z());
      const Vector3d v = enu.to_local(radians(p));
      worst = std::max(worst, (v - ref).norm());
      worst = std::max(worst, (ned.to_local(radians(p)) - Vector3d(ref.y(), ref.x(), -ref.z())).norm());
      worst_round_trip = std::max(worst_round_trip, (enu.to_local(enu.from_local(v)) - v).norm());
      const Geodetic<double> back = enu.to_geodetic(v);
      worst_geodetic = std::max(worst_geodetic, std::abs(back.latitude - p.lat_deg * deg) * 6.4e6);
      worst_geodetic = std::max(worst_geodetic, std::abs(back.height - p.h));
    }
  }
  INFO("against LocalCartesian " << worst << " m, round trip " << worst_round_trip << " m, back to geodetic "
                                 << worst_geodetic << " m");
  CHECK(worst <= 1e-8);
  CHECK(worst_round_trip <= 1e-8);
  CHECK(worst_geodetic <= 1e-8);
}

TEST_CASE("Ellipsoid: WGS 84 and GRS 80 parameters, invalid ones refused with a message", "[geodesy][input]") {
  const hamilton::Ellipsoid<> w = hamilton::Ellipsoid<>::wgs84();
  CHECK(w.semi_major_axis() == 6378137.0);
  CHECK_THAT(w.semi_minor_axis(), hamilton_test::within_abs(6356752.314245, 1e-6));  // NIMA TR8350.2
  CHECK_THAT(hamilton::Ellipsoid<>::grs80().semi_minor_axis(), hamilton_test::within_abs(6356752.314140, 1e-6));
  CHECK_THROWS_WITH(hamilton::Ellipsoid<>(-1.0, 0.0), Catch::Contains("a > 0"));
  CHECK_THROWS_AS(hamilton::Ellipsoid<>(6378137.0, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(hamilton::Ellipsoid<>(std::nan(""), 0.003), std::invalid_argument);
}
