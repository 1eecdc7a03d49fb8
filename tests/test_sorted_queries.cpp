// Tests of hamilton/impl/sorted_queries.hpp, the batch sampling the three trajectories
// share: the vectorised check of a batch of query times (against a plain per-time loop,
// at every SIMD level, NaN and ±∞ at every position of a vector's lanes), the walk over
// sorted queries (against a binary search per query), and the batch refusals of
// AttitudeTrajectory, AttitudeSpline and PoseTrajectory (the first offending time, nothing
// written).
#include <hamilton/impl/sorted_queries.hpp>
#include <hamilton/dispatch.hpp>
#include <hamilton/pose_trajectory.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

using hamilton::SimdLevel;
using hamilton::detail::QueryScan;
using hamilton::detail::scan_queries;

namespace {

// The check written per time, as the trajectories' at() would do it.
template <typename Time>
QueryScan plain_scan(const std::vector<Time>& t, Time lo, Time hi) {
  QueryScan s{true, true};
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (hamilton::detail::is_nan(t[i]) || t[i] < lo || t[i] > hi) s.inside = false;
    if (i > 0 && t[i] < t[i - 1]) s.sorted = false;
  }
  return s;
}

const SimdLevel levels[] = {SimdLevel::baseline, SimdLevel::avx2, SimdLevel::avx512};

template <typename Time>
void check_scan_at_every_level() {
  const Time lo = Time(345600), hi = Time(345610);
  const Time bad[] = {std::numeric_limits<Time>::quiet_NaN(), -std::numeric_limits<Time>::quiet_NaN(),
                      std::numeric_limits<Time>::infinity(), -std::numeric_limits<Time>::infinity(),
                      std::nextafter(lo, Time(0)), std::nextafter(hi, Time(1e9))};
  std::mt19937 g(41);
  std::uniform_real_distribution<double> u(345600, 345610);
  for (const SimdLevel level : levels) {
    hamilton::set_simd_limit(level);
    for (std::size_t n : {1u, 2u, 7u, 16u, 17u, 33u, 100u}) {
      std::vector<Time> t(n);
      for (Time& x : t) x = Time(u(g));
      std::sort(t.begin(), t.end());
      t.front() = lo;  // the ends themselves are inside
      t.back() = hi;
      QueryScan s = scan_queries(t.data(), n, lo, hi);
      REQUIRE(s.inside);
      REQUIRE(s.sorted);
      for (std::size_t p = 0; p < n; ++p) {  // every lane, head and tail of the vector loop
        for (const Time b : bad) {
          std::vector<Time> v = t;
          v[p] = b;
          s = scan_queries(v.data(), n, lo, hi);
          const QueryScan expect = plain_scan(v, lo, hi);
          REQUIRE(!s.inside);
          // (Order against NaN means nothing, and -ffast-math compilers may invert it.)
          if (!hamilton::detail::is_nan(b)) REQUIRE(s.sorted == expect.sorted);
        }
        if (p > 0 && t[p - 1] < t[p]) {  // one step back
          std::vector<Time> v = t;
          std::swap(v[p - 1], v[p]);
          s = scan_queries(v.data(), n, lo, hi);
          REQUIRE(s.inside);
          REQUIRE(!s.sorted);
        }
      }
      std::vector<Time> ties(n, Time(345605));  // equal times are sorted
      s = scan_queries(ties.data(), n, lo, hi);
      REQUIRE((s.inside && s.sorted));
    }
  }
  hamilton::set_simd_limit(SimdLevel::avx512);
}

}  // namespace

TEST_CASE("scan_queries: the vectorised check equals a per-time check at every SIMD level", "[trajectory]") {
  check_scan_at_every_level<double>();
  check_scan_at_every_level<float>();
  // Wider times take the generic loop.
  const std::vector<long double> t = {0.5L, 1.0L, 0.75L};
  const QueryScan s = scan_queries(t.data(), t.size(), 0.0L, 1.0L);
  CHECK(s.inside);
  CHECK(!s.sorted);
  const std::vector<long double> nan = {0.5L, std::numeric_limits<long double>::quiet_NaN()};
  CHECK(!scan_queries(nan.data(), nan.size(), 0.0L, 1.0L).inside);
}

TEST_CASE("for_each_segment_run: runs cover the sorted queries, each in its binary-search segment", "[trajectory]") {
  std::mt19937 g(7);
  for (int trial = 0; trial < 200; ++trial) {
    // Knots with gaps (empty segments) and queries with ties at knots.
    std::vector<double> knots = {0};
    const int k = 2 + trial % 30;
    for (int i = 1; i < k; ++i) knots.push_back(knots.back() + std::uniform_real_distribution<double>(0.01, 1)(g));
    std::vector<double> q;
    const int m = trial % 50;
    for (int i = 0; i < m; ++i) {
      const double x = std::uniform_real_distribution<double>(0, knots.back())(g);
      q.push_back(i % 7 == 3 ? knots[static_cast<std::size_t>(i) % knots.size()] : x);
    }
    if (trial % 3 == 0) q.push_back(knots.back());
    std::sort(q.begin(), q.end());
    std::size_t next = 0;
    const std::size_t end =
        hamilton::detail::for_each_segment_run(knots, q.data(), 0, q.size(), [&](std::size_t s, std::size_t first, std::size_t count) {
          REQUIRE(first == next);  // contiguous, in order
          for (std::size_t j = first; j < first + count; ++j) {
            REQUIRE(hamilton::detail::segment_of(knots, q[j]) == s);
            REQUIRE(q[j] < knots[s + 1]);
          }
          next = first + count;
        });
    REQUIRE(end == next);
    for (std::size_t j = end; j < q.size(); ++j) REQUIRE(q[j] >= knots.back());  // left to the caller
    REQUIRE((end == q.size() || q[end] >= knots.back()));
  }
}

TEST_CASE("batch sampling refuses as at() does, for the first offending time, before writing", "[trajectory]") {
  std::vector<double> t;
  std::vector<hamilton::Quaterniond> q;
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < 20; ++i) {
    t.push_back(345600 + 0.005 * i);
    q.push_back(hamilton::from_rotation_vector(Eigen::Vector3d(0.01 * i, -0.02 * i, 0.03)));
    p.push_back(Eigen::Vector3d(i, 2 * i, 0));
  }
  const hamilton::AttitudeTrajectory<double> slerp(t, q);  // Extrapolation::none by default
  const hamilton::AttitudeSpline<double> spline(t, q);
  const hamilton::PoseTrajectory<double> pose(t, q, p);
  const hamilton::Quaterniond sentinel(2, 0, 0, 0);
  for (std::size_t bad = 0; bad < 40; bad += 13) {
    std::vector<double> query(40);
    for (std::size_t i = 0; i < query.size(); ++i) query[i] = 345600 + 0.0024 * static_cast<double>(i);
    std::vector<double> nan = query, late = query;
    nan[bad] = std::nan("");
    late[bad] = 345700;
    if (bad + 1 < query.size()) late[bad + 1] = std::nan("");  // the earlier refusal wins
    std::vector<hamilton::Quaterniond> out(query.size(), sentinel);
    std::vector<Eigen::Vector3d> pos(query.size(), Eigen::Vector3d::Constant(-1));
    CHECK_THROWS_AS(slerp.sample(nan.data(), nan.size(), out.data()), std::invalid_argument);
    CHECK_THROWS_AS(spline.sample(nan.data(), nan.size(), out.data()), std::invalid_argument);
    CHECK_THROWS_AS(pose.sample(nan.data(), nan.size(), out.data(), pos.data()), std::invalid_argument);
    CHECK_THROWS_AS(slerp.sample(late.data(), late.size(), out.data()), std::out_of_range);
    CHECK_THROWS_AS(spline.sample(late.data(), late.size(), out.data()), std::out_of_range);
    CHECK_THROWS_AS(pose.sample(late.data(), late.size(), out.data(), pos.data()), std::out_of_range);
    for (std::size_t i = 0; i < out.size(); ++i) {
      REQUIRE(out[i].w() == 2);
      REQUIRE(pos[i].x() == -1);
    }
    // The same batch, valid, sorted and not: equal to at() and position() one by one.
    std::vector<double> shuffled = query;
    std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(static_cast<unsigned>(bad)));
    for (const auto* times : {&query, &shuffled}) {
      pose.sample(times->data(), times->size(), out.data(), pos.data());
      for (std::size_t i = 0; i < out.size(); ++i) {
        REQUIRE(hamilton::angular_distance(out[i], spline.at((*times)[i])) <= 4e-15);
        // The same cubic (the batch's loop may be an AVX clone: within rounding).
        REQUIRE((pos[i] - pose.position((*times)[i])).norm() <= 1e-15 * (1 + pos[i].norm()));
      }
    }
  }
}
