// Tests of hamilton/transverse_mercator.hpp against GeographicLib's UTMUPS and TransverseMercator
// (Debian's libgeographiclib-dev): UTM easting, northing, convergence and scale over every zone,
// north and south, ±3.5° about the central meridian and every UTM latitude; the inverse and the
// round trip; the standard zone with the Norway and Svalbard exceptions; bad input; the batch
// form at every SIMD level, against GeographicLib and against the scalar form.
#include <hamilton/dispatch.hpp>
#include <hamilton/transverse_mercator.hpp>

#include "support/build_flags.hpp"
#include "support/tolerance.hpp"

#include <GeographicLib/TransverseMercator.hpp>
#include <GeographicLib/UTMUPS.hpp>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

using hamilton::Geodetic;

namespace {

const double pi = 3.14159265358979323846;
const double deg = pi / 180;

}  // namespace

TEST_CASE("utm_forward: GeographicLib's UTMUPS within 1e-8 m, convergence 1e-14 rad, scale 1e-14, every zone, north and south",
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

TEST_CASE("utm_zone: GeographicLib's standard zone, with southwest Norway and Svalbard, the polar caps refused",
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

namespace {

/// Puts the SIMD limit back to none when a test leaves (also by an exception).
struct SimdLimitReset {
  ~SimdLimitReset() { hamilton::set_simd_limit(hamilton::SimdLevel::avx512); }
};

const hamilton::SimdLevel every_level[] = {hamilton::SimdLevel::baseline, hamilton::SimdLevel::avx2,
                                           hamilton::SimdLevel::avx512};

}  // namespace

TEST_CASE("batch::utm_forward: GeographicLib's UTMUPS within 1e-8 m, 1e-14 rad, 1e-14 at every SIMD level, every zone",
          "[transverse_mercator][batch]") {
  // The same points as the scalar test's (each zone ±3.5°, every UTM latitude, the equator,
  // 84° N and 80° S), projected together.
  std::mt19937_64 g(21);
  std::uniform_real_distribution<double> U(0, 1);
  const SimdLimitReset reset;
  for (const hamilton::SimdLevel level : every_level) {
    hamilton::set_simd_limit(level);
    double worst_xy = 0, worst_gamma = 0, worst_k = 0;
    for (int zone = 1; zone <= 60; ++zone) {
      for (const bool north : {true, false}) {
        const double lon0 = 6.0 * zone - 183;
        std::vector<Geodetic<double>> p;
        std::vector<double> lat_deg, lon_deg;
        for (int i = 0; i < 500; ++i) {
          double lat = north ? 84 * U(g) : -80 * U(g);
          if (i == 0) lat = 0;
          if (i == 1) lat = north ? 84 : -80;
          const double lon = lon0 + (i == 2 ? 3.5 : i == 3 ? -3.5 : 7 * (U(g) - 0.5));
          lat_deg.push_back(lat);
          lon_deg.push_back(lon);
          p.push_back({lat * deg, lon * deg, 1000 * U(g)});
        }
        std::vector<hamilton::GridPoint<double>> out(p.size());
        hamilton::batch::utm_forward(p.data(), p.size(), zone, north, out.data());
        for (std::size_t i = 0; i < p.size(); ++i) {
          int z = zone;
          bool n = north;
          double x, y, gamma, k;
          GeographicLib::UTMUPS::Forward(lat_deg[i], lon_deg[i], z, n, x, y, gamma, k, zone);
          if (n != north) y += north ? -1e7 : 1e7;
          worst_xy = std::max({worst_xy, std::abs(out[i].easting - x), std::abs(out[i].northing - y)});
          worst_gamma = std::max(worst_gamma, std::abs(out[i].convergence - gamma * deg));
          worst_k = std::max(worst_k, std::abs(out[i].scale - k));
        }
      }
    }
    INFO("level " << static_cast<int>(hamilton::simd_level()) << ": easting/northing " << worst_xy
                  << " m, convergence " << worst_gamma << " rad, scale " << worst_k);
    CHECK(worst_xy <= 1e-8);
    CHECK(worst_gamma <= 1e-14);
    CHECK(worst_k <= 1e-14);
  }
}

TEST_CASE("TransverseMercator batch form: forward()'s results within 1e-8 m, 1e-15 rad, 2e-15 to 60° off the meridian",
          "[transverse_mercator][batch]") {
  // The rearranged method (impl/transverse_mercator_batch.hpp) against the scalar one over the
  // whole range of latitude, the poles exactly, and far from the central meridian (60° is
  // 6700 km at the equator, beyond the series' own 3900 km).
  const hamilton::TransverseMercator<double> tm = hamilton::TransverseMercator<double>::utm();
  const double lon0 = -123 * deg;
  std::mt19937_64 g(22);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<Geodetic<double>> p;
  for (int i = 0; i < 50000; ++i) p.push_back({90 * U(g) * deg, lon0 + 60 * U(g) * deg, 0});
  p[0].latitude = pi / 2;
  p[1].latitude = -pi / 2;
  p[2].latitude = std::nextafter(pi / 2, 0.0);
  p[3] = {0, lon0, 0};
  p[4] = {1e-300, lon0 + 1e-300, 0};
  p[5] = {-0.0, lon0 - 60 * deg, 0};
  p[6] = {80 * deg, lon0 + 720 * deg + 1e-3, 0};  // two turns away: reduced like forward()'s
  const SimdLimitReset reset;
  for (const hamilton::SimdLevel level : every_level) {
    hamilton::set_simd_limit(level);
    std::vector<hamilton::GridPoint<double>> out(p.size());
    tm.forward(lon0, p.data(), p.size(), out.data(), 500000.0, 1e7);
    double worst_xy = 0, worst_gamma = 0, worst_k = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const hamilton::GridPoint<double> s = tm.forward(lon0, p[i].latitude, p[i].longitude);
      worst_xy = std::max({worst_xy, std::abs(out[i].easting - 500000 - s.easting),
                           std::abs(out[i].northing - 1e7 - s.northing)});
      worst_gamma = std::max(worst_gamma, std::abs(std::remainder(out[i].convergence - s.convergence, 2 * pi)));
      worst_k = std::max(worst_k, std::abs(out[i].scale - s.scale) / s.scale);
    }
    INFO("level " << static_cast<int>(hamilton::simd_level()) << ": " << worst_xy << " m, " << worst_gamma
                  << " rad, scale " << worst_k << " relative");
    CHECK(worst_xy <= 1e-8);
    CHECK(worst_gamma <= 1e-15);
    CHECK(worst_k <= 2e-15);
    CHECK(std::abs(out[0].convergence) <= pi);
  }
}

TEST_CASE("TransverseMercator batch form: other ellipsoids and scalars take forward() itself", "[transverse_mercator][batch]") {
  // e > 0.1 (flattening 1/50) is beyond the batch series: a loop of forward(), the same bits.
  const hamilton::TransverseMercator<double> flat(hamilton::Ellipsoid<double>(6.4e6, 1.0 / 50), 1.0);
  std::vector<Geodetic<double>> p{{0.3, 0.1, 0}, {-1.2, -0.4, 0}, {1.5, 0.02, 0}};
  std::vector<hamilton::GridPoint<double>> out(p.size());
  flat.forward(0.05, p.data(), p.size(), out.data(), 10.0, 20.0);
  // (Under -ffast-math the two copies of forward() may be contracted apart: within 1e-9 m there.)
  const double tol = hamilton_test::fast_math ? 1e-9 : 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const hamilton::GridPoint<double> s = flat.forward(0.05, p[i].latitude, p[i].longitude);
    CHECK(std::abs(out[i].easting - (s.easting + 10.0)) <= tol);
    CHECK(std::abs(out[i].northing - (s.northing + 20.0)) <= tol);
    CHECK(std::abs(out[i].convergence - s.convergence) <= tol);
    CHECK(std::abs(out[i].scale - s.scale) <= tol);
  }
  // float: the scalar form, element by element.
  const std::vector<Geodetic<float>> pf{{0.8f, 0.15f, 0.0f}};
  std::vector<hamilton::GridPoint<float>> outf(1);
  hamilton::batch::utm_forward(pf.data(), 1, 32, true, outf.data());
  const hamilton::GridPoint<float> sf = hamilton::utm_forward(pf[0], 32, true);
  const float tolf = hamilton_test::fast_math ? 0.25f : 0.0f;  // (2 ulp of 5e5 measured there)
  CHECK(std::abs(outf[0].easting - sf.easting) <= tolf);
  CHECK(std::abs(outf[0].northing - sf.northing) <= tolf);
}

TEST_CASE("batch::utm_inverse: GeographicLib's UTMUPS::Reverse within 1e-8 m at every SIMD level, the round trip",
          "[transverse_mercator][batch]") {
  std::mt19937_64 g(23);
  std::uniform_real_distribution<double> U(0, 1);
  const SimdLimitReset reset;
  std::vector<double> x, y;
  std::vector<int> zones;
  for (int i = 0; i < 60000; ++i) {
    x.push_back(500000 + 4e5 * (U(g) - 0.5));  // ±200 km about the central meridian
    y.push_back(9.3e6 * U(g));
  }
  for (const hamilton::SimdLevel level : every_level) {
    hamilton::set_simd_limit(level);
    double worst = 0, worst_round_trip = 0;
    for (const int zone : {1, 17, 32, 60}) {
      for (const bool north : {true, false}) {
        std::vector<double> yn(y);
        if (!north) for (double& v : yn) v = 1e7 - 0.95 * v;
        std::vector<Geodetic<double>> out(x.size());
        hamilton::batch::utm_inverse(x.data(), yn.data(), x.size(), zone, north, out.data());
        std::vector<hamilton::GridPoint<double>> back(x.size());
        hamilton::batch::utm_forward(out.data(), out.size(), zone, north, back.data());
        for (std::size_t i = 0; i < x.size(); i += 3) {
          double lat, lon;
          GeographicLib::UTMUPS::Reverse(zone, north, x[i], yn[i], lat, lon);
          const double dlon = std::remainder(out[i].longitude - lon * deg, 2 * pi);
          worst = std::max({worst, std::abs(out[i].latitude - lat * deg) * 6.4e6,
                            std::abs(dlon) * 6.4e6 * std::cos(lat * deg)});
          REQUIRE(out[i].height == 0);
        }
        for (std::size_t i = 0; i < x.size(); ++i) {
          worst_round_trip = std::max({worst_round_trip, std::abs(back[i].easting - x[i]), std::abs(back[i].northing - yn[i])});
        }
      }
    }
    INFO("level " << static_cast<int>(hamilton::simd_level()) << ": against UTMUPS::Reverse " << worst
                  << " m; forward(inverse(x)) " << worst_round_trip << " m");
    CHECK(worst <= 1e-8);
    CHECK(worst_round_trip <= 1e-8);
  }
}

TEST_CASE("TransverseMercator batch inverse: inverse()'s results within 1e-8 m to 3500 km, poles included",
          "[transverse_mercator][batch]") {
  const hamilton::TransverseMercator<double> tm = hamilton::TransverseMercator<double>::utm();
  const double lon0 = 147 * deg;
  const double quarter = tm.central_scale() * tm.rectifying_radius() * pi / 2;  // pole's northing
  std::mt19937_64 g(24);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<double> x, y;
  for (int i = 0; i < 50000; ++i) {
    x.push_back(3.5e6 * U(g) * std::abs(U(g)));
    y.push_back(quarter * U(g));
  }
  const double special_x[] = {0, 0, 0, 0, 1e-9, -3.5e6};
  const double special_y[] = {quarter, -quarter, 0, quarter - 1e-3, -0.0, 0};
  for (int k = 0; k < 6; ++k) {
    x[static_cast<std::size_t>(k)] = special_x[k];
    y[static_cast<std::size_t>(k)] = special_y[k];
  }
  const SimdLimitReset reset;
  for (const hamilton::SimdLevel level : every_level) {
    hamilton::set_simd_limit(level);
    std::vector<Geodetic<double>> out(x.size());
    std::vector<double> xe(x), yn(y);
    for (double& v : xe) v += 500000;
    tm.inverse(lon0, xe.data(), yn.data(), x.size(), out.data(), 500000.0, 0.0);
    double worst = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const Geodetic<double> s = tm.inverse(lon0, x[i], y[i]);
      const double dlon = std::remainder(out[i].longitude - s.longitude, 2 * pi);
      worst = std::max({worst, std::abs(out[i].latitude - s.latitude) * 6.4e6, std::abs(dlon) * 6.4e6 * std::cos(s.latitude)});
    }
    INFO("level " << static_cast<int>(hamilton::simd_level()) << ": " << worst << " m");
    CHECK(worst <= 1e-8);
    CHECK(std::abs(out[0].latitude - pi / 2) <= 1e-15);
    CHECK(std::abs(out[1].latitude + pi / 2) <= 1e-15);
    CHECK(out[2].latitude == 0);
    CHECK(out[2].longitude == lon0);
  }
  // Other ellipsoids beyond the batch series: a loop of inverse().
  const hamilton::TransverseMercator<double> flat(hamilton::Ellipsoid<double>(6.4e6, 1.0 / 50), 1.0);
  const double fx[] = {1e5, -3e5}, fy[] = {2e6, -4e6};
  Geodetic<double> fo[2];
  flat.inverse(0.1, fx, fy, 2, fo);
  const double tol = hamilton_test::fast_math ? 1e-15 : 0.0;
  for (int k = 0; k < 2; ++k) {
    CHECK(std::abs(fo[k].latitude - flat.inverse(0.1, fx[k], fy[k]).latitude) <= tol);
    CHECK(std::abs(fo[k].longitude - flat.inverse(0.1, fx[k], fy[k]).longitude) <= tol);
  }
}

TEST_CASE("batch::utm_forward and utm_inverse bad input: the index named, nothing written", "[transverse_mercator][batch][input]") {
  std::vector<Geodetic<double>> p(40, Geodetic<double>{45 * deg, 9 * deg, 0});
  hamilton::GridPoint<double> sentinel;
  sentinel.easting = -1;
  std::vector<hamilton::GridPoint<double>> out(p.size(), sentinel);
  p[17].longitude = std::nan("");
  CHECK_THROWS_WITH(hamilton::batch::utm_forward(p.data(), p.size(), 32, true, out.data()), Catch::Contains("point 17"));
  p[17].longitude = 9 * deg;
  p[23].latitude = 1.6;
  CHECK_THROWS_WITH(hamilton::batch::utm_forward(p.data(), p.size(), 32, true, out.data()), Catch::Contains("point 23"));
  p[23].latitude = -std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(hamilton::batch::utm_forward(p.data(), p.size(), 32, true, out.data()), std::invalid_argument);
  CHECK(std::all_of(out.begin(), out.end(), [](const hamilton::GridPoint<double>& q) { return q.easting == -1; }));
  p[23].latitude = 45 * deg;
  CHECK_THROWS_WITH(hamilton::batch::utm_forward(p.data(), p.size(), 61, true, out.data()), Catch::Contains("zone 61"));
  hamilton::batch::utm_forward(p.data(), 0, 32, true, out.data());  // nothing to do
  CHECK(out[0].easting == -1);
  hamilton::batch::utm_forward(p.data(), p.size(), 32, true, out.data());
  CHECK(std::abs(out[39].easting - hamilton::utm_forward(p[39], 32, true).easting) <= 1e-8);
  // The inverse: a non-finite coordinate named by its index, nothing written.
  std::vector<double> e(10, 500000.0), n(10, 5e6);
  std::vector<Geodetic<double>> geo(10, Geodetic<double>{-9, -9, -9});
  n[6] = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(hamilton::batch::utm_inverse(e.data(), n.data(), 10, 32, true, geo.data()), Catch::Contains("point 6"));
  n[6] = 5e6;
  e[2] = std::nan("");
  CHECK_THROWS_WITH(hamilton::batch::utm_inverse(e.data(), n.data(), 10, 32, true, geo.data()), Catch::Contains("point 2"));
  CHECK(std::all_of(geo.begin(), geo.end(), [](const Geodetic<double>& q) { return q.latitude == -9; }));
  CHECK_THROWS_WITH(hamilton::batch::utm_inverse(e.data(), n.data(), 10, 0, true, geo.data()), Catch::Contains("zone 0"));
}
