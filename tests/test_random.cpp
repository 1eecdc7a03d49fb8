// Tests of hamilton/random.hpp: χ² tests of uniformity (the rotation angle against the Haar
// density (1 − cos θ)/π, the axis' z and azimuth against uniform) at fixed seeds, which a
// sampler of normalised uniform-cube quaternions fails (shown); random_rotation_near's angle
// against its truncated density; reproducibility; bad input.
#include <hamilton/random.hpp>
#include <hamilton/rotation.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>

using Eigen::Vector3d;
using hamilton::Quaterniond;

namespace {

const double pi = 3.14159265358979323846;

// χ² of `samples` in `bins` equal bins of [lo, hi] against the distribution function F.
double chi_squared(const std::vector<double>& samples, int bins, double lo, double hi,
                   const std::function<double(double)>& F) {
  std::vector<double> count(static_cast<std::size_t>(bins), 0.0);
  for (double x : samples) {
    int b = static_cast<int>((x - lo) / (hi - lo) * bins);
    b = std::min(std::max(b, 0), bins - 1);
    count[static_cast<std::size_t>(b)] += 1;
  }
  double chi2 = 0;
  const double n = static_cast<double>(samples.size());
  for (int b = 0; b < bins; ++b) {
    const double e = n * (F(lo + (hi - lo) * (b + 1) / bins) - F(lo + (hi - lo) * b / bins));
    chi2 += (count[static_cast<std::size_t>(b)] - e) * (count[static_cast<std::size_t>(b)] - e) / e;
  }
  return chi2;
}

// The 0.999 quantiles of χ² with 29 and 19 degrees of freedom (30 and 20 bins).
constexpr double chi2_29 = 58.30;
constexpr double chi2_19 = 43.82;

struct Statistics {
  double angle, axis_z, azimuth;
};

// The three χ² statistics of n rotations from `draw`: angle in [0, π] against (θ − sin θ)/π,
// the axis' z in [−1, 1] and its azimuth in [−π, π] against uniform.
Statistics uniformity(const std::function<Quaterniond()>& draw, int n) {
  std::vector<double> angle, z, azimuth;
  for (int i = 0; i < n; ++i) {
    Quaterniond q = draw();
    if (q.w() < 0) q = -q;
    const double s = q.vec().norm();
    angle.push_back(2 * std::atan2(s, q.w()));
    const Vector3d a = q.vec() / s;
    z.push_back(a.z());
    azimuth.push_back(std::atan2(a.y(), a.x()));
  }
  return {chi_squared(angle, 30, 0, pi, [](double t) { return (t - std::sin(t)) / pi; }),
          chi_squared(z, 20, -1, 1, [](double x) { return (x + 1) / 2; }),
          chi_squared(azimuth, 20, -pi, pi, [](double x) { return (x + pi) / (2 * pi); })};
}

}  // namespace

TEST_CASE("random_rotation is uniform (chi-squared at fixed seeds), normalised cube samples are not", "[random]") {
  for (const unsigned seed : {1u, 2u, 3u}) {
    std::mt19937_64 g(seed);
    const Statistics s = uniformity([&] { return hamilton::random_rotation(g); }, 200000);
    INFO("seed " << seed << ": angle " << s.angle << ", axis z " << s.axis_z << ", azimuth " << s.azimuth);
    CHECK(s.angle < chi2_29);
    CHECK(s.axis_z < chi2_19);
    CHECK(s.azimuth < chi2_19);
  }
  // 32-bit generator and float.
  std::mt19937 g32(5);
  const Statistics s32 = uniformity([&] { return hamilton::random_rotation(g32); }, 200000);
  CHECK(s32.angle < chi2_29);
  std::mt19937 gf(6);
  const Statistics sf = uniformity([&] { return hamilton::random_rotation<float>(gf).cast<double>(); }, 200000);
  CHECK(sf.angle < chi2_29);
  CHECK(sf.axis_z < chi2_19);
  // The test can fail: quaternions drawn uniformly in the cube [−1, 1]⁴ and normalised crowd
  // towards the cube's corners and are rejected.
  std::mt19937_64 gc(1);
  std::uniform_real_distribution<double> cube(-1, 1);
  const Statistics bad = uniformity([&] { return Quaterniond(cube(gc), cube(gc), cube(gc), cube(gc)).normalized(); }, 200000);
  INFO("cube: angle " << bad.angle << ", axis z " << bad.axis_z);
  CHECK(bad.angle > 10 * chi2_29);
}

TEST_CASE("random_rotation: unit, reproducible from the seed, both hemispheres", "[random]") {
  std::mt19937_64 a(42), b(42);
  int negative = 0;
  for (int i = 0; i < 10000; ++i) {
    const Quaterniond p = hamilton::random_rotation(a), q = hamilton::random_rotation(b);
    CHECK(p == q);
    CHECK(std::abs(p.squared_norm() - 1) <= 4 * std::numeric_limits<double>::epsilon());
    negative += p.w() < 0;
  }
  CHECK(negative > 4500);
  CHECK(negative < 5500);
}

TEST_CASE("random_rotation_near: within the angle, Haar-distributed in the ball", "[random]") {
  std::mt19937_64 g(8);
  for (const double alpha : {1e-4, 0.1, 1.0, 2.5}) {
    const Quaterniond c = hamilton::random_rotation(g);
    std::vector<double> angle;
    double largest = 0;
    for (int i = 0; i < 100000; ++i) {
      const Quaterniond q = hamilton::random_rotation_near(c, alpha, g);
      const double t = hamilton::to_rotation_vector(Quaterniond(c.conjugate() * q)).norm();
      angle.push_back(t);
      largest = std::max(largest, t);
    }
    const double norm = alpha - std::sin(alpha);
    const double chi2 = chi_squared(angle, 30, 0, alpha, [&](double t) {
      // (t − sin t)/(α − sin α) without cancellation for small α: the series' first terms.
      if (alpha < 1e-2) return (t * t * t / 6 - std::pow(t, 5) / 120) / (alpha * alpha * alpha / 6 - std::pow(alpha, 5) / 120);
      return (t - std::sin(t)) / norm;
    });
    INFO("alpha " << alpha << ": chi2 " << chi2 << ", largest angle " << largest);
    CHECK(chi2 < chi2_29);
    CHECK(largest <= alpha * (1 + 1e-12));
  }
  // α ≥ π: uniform over all rotations.
  std::mt19937_64 h(9);
  const Statistics s = uniformity([&] { return hamilton::random_rotation_near(Quaterniond::identity(), 4.0, h); }, 100000);
  CHECK(s.angle < chi2_29);
  CHECK_THROWS_AS(hamilton::random_rotation_near(Quaterniond::identity(), -0.1, h), std::invalid_argument);
  CHECK_THROWS_AS(hamilton::random_rotation_near(Quaterniond::identity(), std::nan(""), h), std::invalid_argument);
  CHECK(hamilton::random_rotation_near(Quaterniond::identity(), 0.0, h) == Quaterniond::identity());
}
