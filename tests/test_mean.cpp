// Tests of hamilton/mean.hpp: the chordal mean against scipy 1.10's Rotation.mean (data from
// tests/data/make_estimation_reference.py) and against the closed form for two rotations; its
// sign invariance; the geodesic mean against the weighted mean angle about a common axis and
// by its first-order condition; bad input.
#include <hamilton/dispatch.hpp>
#include <hamilton/mean.hpp>
#include <hamilton/slerp.hpp>

#include "support/random_double.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using Eigen::Vector3d;
using hamilton::Quaterniond;

namespace {

using hamilton_test::random_rotation;
using hamilton_test::random_unit;

constexpr double eps = std::numeric_limits<double>::epsilon();


// ∞-norm distance of unit quaternions up to sign, in eps.
double distance_in_eps(const Quaterniond& a, const Quaterniond& b) {
  double plus = 0, minus = 0;
  for (int i = 0; i < 4; ++i) {
    plus = std::max(plus, std::abs(a[i] - b[i]));
    minus = std::max(minus, std::abs(a[i] + b[i]));
  }
  return std::min(plus, minus) / eps;
}

}  // namespace

TEST_CASE("mean against scipy 1.10: weights, random signs and norms, <= 4 eps", "[mean]") {
  std::ifstream in(std::string(HAMILTON_TEST_DATA_DIR) + "/estimation_scipy.txt");
  REQUIRE(in);
  std::string line;
  int cases = 0;
  double worst = 0;
  while (std::getline(in, line)) {
    std::istringstream head(line);
    std::string kind, name;
    std::size_t n = 0;
    head >> kind >> name >> n;
    if (kind != "mean") continue;
    std::vector<Quaterniond> q(n);
    std::vector<double> w(n);
    for (std::size_t i = 0; i < n; ++i) in >> q[i].w() >> q[i].x() >> q[i].y() >> q[i].z() >> w[i];
    Quaterniond ref;
    in >> ref.w() >> ref.x() >> ref.y() >> ref.z();
    std::getline(in, line);
    const Quaterniond m = hamilton::mean(q, w);
    INFO(name);
    const double d = distance_in_eps(m, ref);
    CHECK(d <= 4);
    CHECK(m.w() >= 0);
    worst = std::max(worst, d);
    ++cases;
  }
  INFO(cases << " cases, worst " << worst << " eps");
  CHECK(cases >= 8);
}

TEST_CASE("mean of two rotations: the closed form on their great circle, equal weights give the midpoint",
          "[mean]") {
  // On the circle through q1 and q2 (angle θ between them in ℝ⁴, q2 on q1's hemisphere), w1 (q·q1)²
  // + w2 (q·q2)² is largest at the angle φ from q1 with tan 2φ = w2 sin 2θ / (w1 + w2 cos 2θ).
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(0, 1);
  double worst = 0, worst_mid = 0;
  for (int k = 0; k < 20000; ++k) {
    const Quaterniond q1 = random_rotation(g);
    const double spread = k % 3 == 0 ? std::pow(10.0, -1 - 14 * u(g)) : 3.0 * u(g);
    Quaterniond q2 = hamilton::plus_right(q1, Vector3d(spread * random_unit(g)));
    const double w1 = 0.1 + u(g), w2 = 0.1 + u(g);
    if (k % 2) q2 = -q2;  // the mean does not care
    // The closed form in long double.
    long double d = 0;
    for (int i = 0; i < 4; ++i) d += static_cast<long double>(q1[i]) * q2[i];
    const long double sgn = d < 0 ? -1 : 1;
    Eigen::Matrix<long double, 4, 1> e1, e2;
    for (int i = 0; i < 4; ++i) {
      e1(i) = q1[i];
      e2(i) = sgn * q2[i];
    }
    e1 /= e1.norm();
    e2 /= e2.norm();
    const long double c = e1.dot(e2);
    Eigen::Matrix<long double, 4, 1> p = e2 - c * e1;  // ⊥ e1 in the plane
    const long double s = p.norm();
    const long double theta = std::atan2(s, c);
    long double phi = 0;
    if (s > 0) {
      p /= s;
      phi = std::atan2(w2 * std::sin(2 * theta), w1 + w2 * std::cos(2 * theta)) / 2;
    }
    const Eigen::Matrix<long double, 4, 1> ref = std::cos(phi) * e1 + std::sin(phi) * p;
    const Quaterniond refq(static_cast<double>(ref(0)), static_cast<double>(ref(1)), static_cast<double>(ref(2)),
                           static_cast<double>(ref(3)));
    const Quaterniond m = hamilton::mean<double>({q1, q2}, {w1, w2});
    // The conditioning: M = Σ wᵢ qᵢ qᵢᵀ rounded to eps tr(M) moves its top eigenvector by up to
    // eps tr(M) / (λ₁ − λ₂), λ₁ − λ₂ = √((w1 − w2)² + 4 w1 w2 c²) here: for two rotations nearly a
    // half turn apart (c → 0) with equal weights the mean is not determined.
    const double gap = static_cast<double>(std::sqrt((w1 - w2) * (w1 - w2) + 4 * w1 * w2 * c * c));
    const double amplification = std::max(1.0, (w1 + w2) / gap);
    worst = std::max(worst, distance_in_eps(m, refq) / amplification);
    // Equal weights: the midpoint slerp(q1, q2, ½); gap 2|c| w.
    const Quaterniond mid = hamilton::mean<double>({q1, q2}, {});
    worst_mid = std::max(worst_mid, distance_in_eps(mid, hamilton::slerp(q1, q2, 0.5)) /
                                        std::max(1.0, static_cast<double>(1 / std::abs(c))));
  }
  INFO("closed form " << worst << " eps, midpoint " << worst_mid << " eps (each over max(1, tr M / gap))");
  CHECK(worst <= 4);
  CHECK(worst_mid <= 4);
}

TEST_CASE("mean: sign and scale of each input do not change the result, pointer form, one rotation", "[mean]") {
  std::mt19937_64 g(9);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Quaterniond> q;
  std::vector<double> w;
  const Quaterniond c = random_rotation(g);
  for (int i = 0; i < 100; ++i) {
    q.push_back(hamilton::plus_right(c, Vector3d(0.5 * random_unit(g))));
    w.push_back(u(g));
  }
  const Quaterniond m = hamilton::mean(q, w);
  std::vector<Quaterniond> flipped = q;
  for (std::size_t i = 0; i < q.size(); i += 3) flipped[i] = -flipped[i];
  CHECK(hamilton::mean(flipped, w) == m);  // (−x)(−y) = xy exactly
  std::vector<Quaterniond> scaled = q;
  for (auto& s : scaled) s = s * 4.0;
  CHECK(distance_in_eps(hamilton::mean(scaled, w), m) <= 2);  // (1/|q|² by a division, not 1 − d)
  CHECK(hamilton::mean(q.data(), q.size(), w.data()) == m);
  CHECK(distance_in_eps(hamilton::mean<double>({q[5]}, {}), q[5]) <= 2);
  CHECK(distance_in_eps(hamilton::mean<double>({q[5], q[6]}, {1.0, 0.0}), q[5]) <= 2);
}

TEST_CASE("geodesic_mean: the weighted mean angle about a common axis, and a zero mean residual", "[mean]") {
  std::mt19937_64 g(21);
  std::uniform_real_distribution<double> u(0, 1);
  double worst_axis = 0, worst_residual = 0;
  for (int k = 0; k < 500; ++k) {
    const Quaterniond c = random_rotation(g);
    const Vector3d axis = random_unit(g);
    const double spread = k % 2 ? 2.5 : 0.2;  // angles within ±spread/2 about c
    std::vector<Quaterniond> q;
    std::vector<double> w;
    long double sum = 0, wsum = 0;
    for (int i = 0; i < 8; ++i) {
      const double a = spread * (u(g) - 0.5);
      w.push_back(0.2 + u(g));
      sum += static_cast<long double>(w.back()) * a;
      wsum += w.back();
      q.push_back(hamilton::plus_right(c, Vector3d(a * axis)) * (i % 2 ? -1.0 : 1.0));
    }
    const Quaterniond ref = hamilton::plus_right(c, Vector3d(static_cast<double>(sum / wsum) * axis));
    const Quaterniond m = hamilton::geodesic_mean(q, w);
    worst_axis = std::max(worst_axis, distance_in_eps(m, ref));
    // Random spread (not about one axis): Σ wᵢ Log(m* qᵢ) = 0.
    std::vector<Quaterniond> r;
    for (int i = 0; i < 10; ++i) r.push_back(hamilton::plus_right(c, Vector3d(1.0 * u(g) * random_unit(g))));
    const Quaterniond mr = hamilton::geodesic_mean(r, std::vector<double>(r.size(), 1.0));
    Vector3d res = Vector3d::Zero();
    for (const auto& x : r) res += hamilton::minus_right(x, mr);
    worst_residual = std::max(worst_residual, res.norm() / 10 / eps);
  }
  INFO("common axis " << worst_axis << " eps, residual " << worst_residual << " eps");
  CHECK(worst_axis <= 16);
  CHECK(worst_residual <= 16);
}

TEST_CASE("mean refuses bad input with a message", "[mean]") {
  const Quaterniond q(1, 0, 0, 0);
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(hamilton::mean(std::vector<Quaterniond>{}), Catch::Contains("no rotations"));
  CHECK_THROWS_WITH(hamilton::mean<double>({q, q}, {1.0}), Catch::Contains("1 weights for 2"));
  CHECK_THROWS_WITH(hamilton::mean<double>({q, q}, {1.0, -2.0}), Catch::Contains("weight 1 is -2"));
  CHECK_THROWS_WITH(hamilton::mean<double>({q, q}, {inf, 1.0}), Catch::Contains("weight 0"));
  CHECK_THROWS_WITH(hamilton::mean<double>({q, q}, {0.0, 0.0}), Catch::Contains("all weights are zero"));
  CHECK_THROWS_WITH(hamilton::mean<double>({q, Quaterniond(0, 0, 0, 0)}, {}), Catch::Contains("rotation 1 is zero"));
  CHECK_THROWS_WITH(hamilton::mean<double>({Quaterniond(std::nan(""), 0, 0, 0)}, {}), Catch::Contains("not finite"));
  CHECK_THROWS_AS(hamilton::mean<double>(nullptr, 3, nullptr), std::invalid_argument);
}

TEST_CASE("mean: every dispatch path equals the long-double mean to 4 eps", "[mean][dispatch]") {
  // The float and double sums run in dispatched clones (dispatch.hpp): each level the CPU runs
  // is forced in turn and checked against the same mean in long double (the per-rotation form).
  struct Reset {
    ~Reset() { hamilton::set_simd_limit(hamilton::SimdLevel::avx512); }
  } reset;
  std::mt19937_64 g(33);
  std::uniform_real_distribution<double> u(0, 1);
  const Quaterniond c = random_rotation(g);
  for (const std::size_t n : {std::size_t(1), std::size_t(7), std::size_t(8), std::size_t(9), std::size_t(1001)}) {
    std::vector<Quaterniond> q;
    std::vector<double> w;
    std::vector<hamilton::Quaternion<long double>> ql;
    std::vector<long double> wl;
    for (std::size_t i = 0; i < n; ++i) {
      q.push_back(hamilton::plus_right(c, Vector3d(0.7 * u(g) * random_unit(g))) * (i % 3 ? 1.0 : -2.0));
      w.push_back(0.1 + u(g));
      ql.push_back(q.back().cast<long double>());
      wl.push_back(w.back());
    }
    const hamilton::Quaternion<long double> ref = hamilton::mean(ql, wl);
    const Quaterniond refd = ref.cast<double>();
    for (const auto level : {hamilton::SimdLevel::baseline, hamilton::SimdLevel::avx2, hamilton::SimdLevel::avx512}) {
      hamilton::set_simd_limit(level);
      INFO("n " << n << ", level " << static_cast<int>(hamilton::simd_level()));
      CHECK(distance_in_eps(hamilton::mean(q, w), refd) <= 4);
      CHECK(distance_in_eps(hamilton::mean(q, {}), hamilton::mean(q, std::vector<double>(n, 1.0))) <= 2);
      std::vector<hamilton::Quaternionf> qf;
      for (const auto& x : q) qf.push_back(x.cast<float>());
      std::vector<float> wf(w.begin(), w.end());
      const hamilton::Quaternionf mf = hamilton::mean(qf, wf);
      double d = 0;
      for (int i = 0; i < 4; ++i) d = std::max(d, std::min(std::abs(double(mf[i]) - refd[i]), std::abs(double(mf[i]) + refd[i])));
      CHECK(d <= 8 * std::numeric_limits<float>::epsilon());
    }
  }
}
