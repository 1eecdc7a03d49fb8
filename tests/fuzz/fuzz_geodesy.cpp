// Fuzz harness: geodesy.hpp and transverse_mercator.hpp, the batch projections above all
// (branch-free kernels on bit tricks: core/fast_trig.hpp, core/fast_log.hpp). Invariants:
// batch::utm_forward throws std::invalid_argument exactly when some position is not finite or
// has |latitude| > π/2, and otherwise gives the scalar utm_forward's result within 1e-7 m (and
// γ within 1e-13 rad, k within 1e-13 relative) within 60° of the central meridian (longitudes
// within 10 rad of it);
// batch::utm_inverse throws exactly for a non-finite coordinate and otherwise agrees with
// utm_inverse within 1e-7 m within 3500 km of the central meridian; any finite input gives no
// sanitizer finding; to_geodetic of a finite point is finite (its height unless |x| overflows),
// and to_ecef brings it back.
#include <hamilton/geodesy.hpp>
#include <hamilton/transverse_mercator.hpp>

#include "fuzz_support.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

const double pi = 3.14159265358979323846;

#define FUZZ_CHECK(c) ((c) ? (void)0 : hamilton_fuzz::fail(#c, __FILE__, __LINE__))

void projections(hamilton_fuzz::Input& in) {
  const std::size_t n = in.index(40);
  const int zone = 1 + static_cast<int>(in.index(60));
  const bool north = in.index(2) == 0;
  const double lambda0 = (6.0 * zone - 183) * pi / 180;
  std::vector<hamilton::Geodetic<double>> p(n);
  bool valid = true;
  for (auto& g : p) {
    g.latitude = in.value<double>(1.6);
    g.longitude = lambda0 + in.value<double>(4.0);
    g.height = in.value<double>(1e4);
    valid = valid && hamilton::detail::is_finite(g.latitude) && hamilton::detail::is_finite(g.longitude) &&
            std::abs(g.latitude) <= pi / 2;
  }
  std::vector<hamilton::GridPoint<double>> out(n);
  bool threw = false;
  try {
    hamilton::batch::utm_forward(p.data(), n, zone, north, out.data());
  } catch (const std::invalid_argument&) {
    threw = true;
  }
  FUZZ_CHECK(threw == !valid);
  if (valid) {
    for (std::size_t i = 0; i < n; ++i) {
      // (Within 10 rad of λ0: the scalar form reduces λ − λ0 by std::remainder with 2π rounded,
      // 2.4e-16 rad off a turn, 1e-12 rad at 3e4 rad; the batch form by fast_sin_cos's
      // three-part π/2, exact to 1.6e6 rad.)
      if (std::abs(p[i].longitude - lambda0) > 10) continue;
      if (std::abs(std::remainder(p[i].longitude - lambda0, 2 * pi)) > pi / 3) continue;
      const hamilton::GridPoint<double> s = hamilton::utm_forward(p[i], zone, north);
      FUZZ_CHECK(std::abs(out[i].easting - s.easting) <= 1e-7);
      FUZZ_CHECK(std::abs(out[i].northing - s.northing) <= 1e-7);
      FUZZ_CHECK(std::abs(std::remainder(out[i].convergence - s.convergence, 2 * pi)) <= 1e-13);
      FUZZ_CHECK(std::abs(out[i].scale - s.scale) <= 1e-13 * s.scale);
    }
  }
  // The inverse, on grid coordinates of any size.
  const hamilton::TransverseMercator<double> tm = hamilton::TransverseMercator<double>::utm();
  const double quarter = tm.central_scale() * tm.rectifying_radius() * pi / 2;
  std::vector<double> easting(n), northing(n);
  bool finite = true;
  for (std::size_t i = 0; i < n; ++i) {
    easting[i] = 500000 + in.value<double>(4e6);
    northing[i] = (north ? 0.0 : 1e7) + in.value<double>(1.1 * quarter);
    finite = finite && hamilton::detail::is_finite(easting[i]) && hamilton::detail::is_finite(northing[i]);
  }
  std::vector<hamilton::Geodetic<double>> back(n);
  threw = false;
  try {
    hamilton::batch::utm_inverse(easting.data(), northing.data(), n, zone, north, back.data());
  } catch (const std::invalid_argument&) {
    threw = true;
  }
  FUZZ_CHECK(threw == !finite);
  if (finite) {
    for (std::size_t i = 0; i < n; ++i) {
      const double y = northing[i] - (north ? 0.0 : 1e7);
      if (std::abs(easting[i] - 500000) > 3.5e6 || std::abs(y) > quarter) continue;
      const hamilton::Geodetic<double> s = hamilton::utm_inverse(easting[i], northing[i], zone, north);
      FUZZ_CHECK(std::abs(back[i].latitude - s.latitude) * 6.4e6 <= 1e-7);
      FUZZ_CHECK(std::abs(std::remainder(back[i].longitude - s.longitude, 2 * pi)) * std::cos(s.latitude) * 6.4e6 <= 1e-7);
    }
  }
}

void ecef(hamilton_fuzz::Input& in) {
  const Eigen::Vector3d x(in.value<double>(1e7), in.value<double>(1e7), in.value<double>(1e7));
  const hamilton::Geodetic<double> g = hamilton::to_geodetic(x);
  const bool finite_in = x.allFinite();
  if (!finite_in) return;  // NaN out (the policy), checked by test_input_policy
  FUZZ_CHECK(hamilton::detail::is_finite(g.latitude) && hamilton::detail::is_finite(g.longitude));
  // (The height is +∞ only where |x| itself overflows.)
  FUZZ_CHECK(hamilton::detail::is_finite(g.height) || !hamilton::detail::is_finite(std::hypot(std::hypot(x.x(), x.y()), x.z())));
  FUZZ_CHECK(std::abs(g.latitude) <= pi / 2);
  if (x.norm() < 1e10) {  // (beyond, to_ecef's (N + h) cos φ may overflow)
    const Eigen::Vector3d y = hamilton::to_ecef(g);
    FUZZ_CHECK((y - x).norm() <= 1e-8 * (1 + x.norm()));
  }
}

void kernels(hamilton_fuzz::Input& in) {
  // Any bit pattern: defined behaviour (the sanitizers watch the conversions) and NaN or a
  // finite value, never a trap.
  const double a = in.any_value<double>(), b = in.any_value<double>();
  const double e = hamilton::detail::fast_exp(a);
  FUZZ_CHECK(hamilton::detail::is_nan(a) || std::isinf(a) || (e >= 0 && hamilton::detail::is_finite(e)));
  if (a > -0.9999 && hamilton::detail::is_finite(a)) {  // (1 + a normal: the precondition)
    const double l = hamilton::detail::fast_log1p(a);
    FUZZ_CHECK(hamilton::detail::is_finite(l));
    FUZZ_CHECK(std::abs(l - std::log1p(a)) <= 4e-16 * std::abs(std::log1p(a)) + 1e-300);
  }
  if (std::abs(a) < 1e300 && std::abs(b) < 1e300) {  // (|a| + |b| finite: the precondition)
    const double t = hamilton::detail::fast_atan2(a, b);
    FUZZ_CHECK(std::abs(t - std::atan2(a, b)) <= 1e-15);
  }
}

}  // namespace

namespace hamilton_fuzz {

void harness(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  switch (in.index(3)) {
    case 0:
      projections(in);
      break;
    case 1:
      ecef(in);
      break;
    default:
      kernels(in);
      break;
  }
}

}  // namespace hamilton_fuzz
