// Tests of hamilton/transverse_mercator.hpp against GeographicLib's UTMUPS and TransverseMercator
// (Debian's libgeographiclib-dev): UTM easting, northing, convergence and scale over every zone,
// north and south, ±3.5° about the central meridian and every UTM latitude; the inverse and the
// round trip; the standard zone with the Norway and Svalbard exceptions; bad input.
#include <hamilton/transverse_mercator.hpp>

#include "support/tolerance.hpp"

#include <GeographicLib/TransverseMercator.hpp>
#include <GeographicLib/UTMUPS.hpp>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

using hamilton::Geodetic;

namespace {

const double pi = 3.14159265358979323846;
const double deg = pi / 180;

}  // namespace

TEST_CASE("utm_forward: GeographicLib's UTMUPS within 1e-8 m, convergence 1e-14 rad, scale 1e-14; every zone, north and south",
          "[transverse_mercator]") {
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> U(0, 1);
  double worst_xy = 0, worst_gamma = 0, worst_k = 0, worst_round_trip = 0;
  for (int zone = 1; zone <= 60; ++zone) {
    for (const bool north : {true, false}) {
      const double lon0 = 6.0 * zone - 183;
      for (int i = 0; i < 1000; ++i) {
        double lat = north ? 84 * U(g) : -80 * U(g);
        if (i == 0) lat = 0;
        if (i == 1) lat = north ? 84 : -80;
        const double lon = lon0 + (i == 2 ? 3.5 : i == 3 ? -3.5 : 7 * (U(g) - 0.5));
        const Geodetic<double> p{lat * deg, lon * deg, 0};
        const hamilton::GridPoint<double> h = hamilton::utm_forward(p, zone, north);
        int z = zone;
        bool n = north;
        double x, y, gamma, k;
        GeographicLib::UTMUPS::Forward(lat, lon, z, n, x, y, gamma, k, zone);
        REQUIRE(z == zone);
        if (n != north) y += north ? -1e7 : 1e7;  // (GeographicLib puts latitude 0 in the north)
        worst_xy = std::max({worst_xy, std::abs(h.easting - x), std::abs(h.northing - y)});
        worst_gamma = std::max(worst_gamma, std::abs(h.convergence - gamma * deg));
        worst_k = std::max(worst_k, std::abs(h.scale - k));
        // Back: the position within 1e-8 m (latitude and longitude differences as metres).
        const Geodetic<double> back = hamilton::utm_inverse(h.easting, h.northing, zone, north);
        const double along = std::abs(back.latitude - p.latitude) * 6.4e6;
        const double across = std::abs(back.longitude - p.longitude) * 6.4e6 * std::cos(p.latitude);
        worst_round_trip = std::max({worst_round_trip, along, across});
      }
    }
  }
  INFO("against UTMUPS: easting/northing " << worst_xy << " m, convergence " << worst_gamma << " rad, scale "
                                            << worst_k << "; round trip " << worst_round_trip << " m");
  CHECK(worst_xy <= 1e-8);
  CHECK(worst_gamma <= 1e-14);
  CHECK(worst_k <= 1e-14);
  CHECK(worst_round_trip <= 1e-8);
}

TEST_CASE("utm_inverse: GeographicLib's UTMUPS::Reverse within 1e-8 m", "[transverse_mercator]") {
  std::mt19937_64 g(12);
  std::uniform_real_distribution<double> U(0, 1);
  double worst = 0;
  for (int i = 0; i < 100000; ++i) {
    const int zone = 1 + i % 60;
    const bool north = (i / 60) % 2 == 0;
    const double x = 500000 + 4e5 * (U(g) - 0.5);  // ±200 km about the central meridian
    const double y = north ? 9.3e6 * U(g) : 1e7 - 8.8e6 * U(g);
    double lat, lon;
    GeographicLib::UTMUPS::Reverse(zone, north, x, y, lat, lon);
    const Geodetic<double> h = hamilton::utm_inverse(x, y, zone, north);
    double dlon = std::remainder(h.longitude - lon * deg, 2 * pi);
    worst = std::max({worst, std::abs(h.latitude - lat * deg) * 6.4e6, std::abs(dlon) * 6.4e6 * std::cos(lat * deg)});
    REQUIRE(h.height == 0);
  }
  INFO("against UTMUPS::Reverse: " << worst << " m");
  CHECK(worst <= 1e-8);
}

TEST_CASE("TransverseMercator far from the central meridian: GeographicLib's series within 1e-7 m to 3000 km",
          "[transverse_mercator]") {
  const GeographicLib::TransverseMercator& ref = GeographicLib::TransverseMercator::UTM();
  const hamilton::TransverseMercator<double> tm = hamilton::TransverseMercator<double>::utm();
  std::mt19937_64 g(13);
  std::uniform_real_distribution<double> U(-1, 1);
  double worst = 0, worst_gamma = 0, worst_k = 0;
  for (int i = 0; i < 100000; ++i) {
    const double lat = 85 * U(g), lon = 27 * U(g);  // up to ~3000 km east or west
    double x, y, gamma, k;
    ref.Forward(0, lat, lon, x, y, gamma, k);
    const hamilton::GridPoint<double> h = tm.forward(0.0, lat * deg, lon * deg);
    worst = std::max({worst, std::abs(h.easting - x), std::abs(h.northing - y)});
    worst_gamma = std::max(worst_gamma, std::abs(h.convergence - gamma * deg));
    worst_k = std::max(worst_k, std::abs(h.scale - k));
  }
  INFO("easting/northing " << worst << " m, convergence " << worst_gamma << " rad, scale " << worst_k);
  CHECK(worst <= 1e-7);
  CHECK(worst_gamma <= 1e-13);
  CHECK(worst_k <= 1e-13);
}

TEST_CASE("utm_zone: GeographicLib's standard zone, with southwest Norway and Svalbard; the polar caps refused",
          "[transverse_mercator]") {
  std::mt19937_64 g(14);
  std::uniform_real_distribution<double> U(0, 1);
  for (int i = 0; i < 200000; ++i) {
    double lat = -80 + 164 * U(g), lon = -180 + 360 * U(g);
    if (i % 4 == 0) {  // the exceptions' boxes and their edges
      lat = 56 + 28 * U(g);
      lon = 45 * U(g) - 1;
    }
    if (i % 97 == 0) lon = std::round(lon / 3) * 3;  // on zone and box boundaries
    if (i % 89 == 0) lat = std::round(lat / 8) * 8;
    INFO("lat " << lat << "°, lon " << lon << "°");
    REQUIRE(hamilton::utm_zone(lat * deg, lon * deg) == GeographicLib::UTMUPS::StandardZone(lat, lon));
  }
  CHECK(hamilton::utm_zone(60 * deg, 5 * deg) == 32);   // Bergen
  CHECK(hamilton::utm_zone(78 * deg, 15 * deg) == 33);  // Longyearbyen
  CHECK(hamilton::utm_zone(0.0, 180 * deg) == 1);
  CHECK_THROWS_AS(hamilton::utm_zone(85 * deg, 0.0), std::invalid_argument);
  CHECK_THROWS_WITH(hamilton::utm_zone(-81 * deg, 0.0), Catch::Contains("UPS"));
}

TEST_CASE("UTM bad input: a clear exception, nothing computed", "[transverse_mercator][input]") {
  const Geodetic<double> p{45 * deg, 9 * deg, 0};
  CHECK_THROWS_WITH(hamilton::utm_forward(p, 0, true), Catch::Contains("zone 0 is outside 1-60"));
  CHECK_THROWS_WITH(hamilton::utm_forward(p, 61, true), Catch::Contains("zone 61"));
  CHECK_THROWS_AS(hamilton::utm_forward(Geodetic<double>{2.0, 0.0, 0.0}, 32, true), std::invalid_argument);
  CHECK_THROWS_AS(hamilton::utm_forward(Geodetic<double>{std::nan(""), 0.0, 0.0}, 32, true), std::invalid_argument);
  CHECK_THROWS_AS(hamilton::utm_inverse(500000.0, std::nan(""), 32, true), std::invalid_argument);
  CHECK_THROWS_AS(hamilton::utm_inverse(500000.0, 1e6, -3, true), std::invalid_argument);
  CHECK_THROWS_AS(hamilton::TransverseMercator<double>(hamilton::Ellipsoid<>::wgs84(), 0.0), std::invalid_argument);
}
