// The thread-parallel forms (Threads first: core/parallel.hpp): the same results as the serial
// forms bit for bit, at sizes that do and do not fill whole ranges, with 2 and 3 threads (more
// threads than this machine's cores split the work all the same), and the same exceptions:
// the first offender by index is the one named.
#include <hamilton/hamilton.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <new>
#include <algorithm>
#include <limits>
#include <mutex>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

using hamilton::Quaternion;
using hamilton::Threads;
using Vector3d = Eigen::Vector3d;
using Matrix3d = Eigen::Matrix3d;

namespace {

template <typename A>
bool same_bits(const std::vector<A>& x, const std::vector<A>& y) {
  return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(A)) == 0;
}

// n elements `offset` bytes (rounded down to the type's alignment) past a 64-byte boundary. A batch function's results may depend on
// where its output lies relative to the cache lines (the elements before the first boundary
// take the scalar code, which in -march=native builds contracts into FMA otherwise than the
// vector loop): the serial and the threaded runs are compared on outputs at the same offset.
template <typename A>
struct Output {
  std::vector<unsigned char> bytes;
  A* p;
  std::size_t n;
  Output(std::size_t count, std::size_t offset) : bytes((count + 1) * sizeof(A) + 128), n(count) {
    const auto base = reinterpret_cast<std::uintptr_t>(bytes.data());
    p = reinterpret_cast<A*>((base + 63) / 64 * 64 + offset / alignof(A) * alignof(A));
    for (std::size_t i = 0; i < n; ++i) new (p + i) A();
  }
  A* data() { return p; }
};

template <typename A>
bool same_bits(const Output<A>& x, const Output<A>& y) {
  return x.n == y.n && std::memcmp(x.p, y.p, x.n * sizeof(A)) == 0;
}

// 100 Hz attitudes and positions over [0, 100] s: a random walk of turns up to 0.05 rad.
struct Flight {
  std::vector<double> t;
  std::vector<Quaternion<double>> q;
  std::vector<Vector3d> p;
  explicit Flight(std::mt19937_64& g) {
    Quaternion<double> a = hamilton::random_rotation(g);
    std::normal_distribution<double> N(0, 1);
    for (int i = 0; i <= 10000; ++i) {
      t.push_back(i / 100.0);
      q.push_back(a);
      p.push_back(Vector3d(500000 + i * 0.6, 4000000 - i * 0.3, 1000 + N(g)));
      a = hamilton::random_rotation_near(a, 0.05, g);
    }
  }
};

// n times over the flight's span: sorted (as a scanner's), or shuffled.
std::vector<double> times(std::mt19937_64& g, std::size_t n, bool sorted) {
  std::uniform_real_distribution<double> U(0, 99.9);  // (the time offset stays inside)
  std::vector<double> ts(n);
  for (double& x : ts) x = U(g);
  if (sorted) std::sort(ts.begin(), ts.end());
  return ts;
}

const std::size_t sizes[] = {40000, 65536, 100003};

}  // namespace

TEST_CASE("parallel: every batch function's Threads form gives the serial results bit for bit", "[parallel]") {
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> U(-0.25, 1.25);
  for (const std::size_t n : sizes) {
    std::vector<Quaternion<double>> a(n), b(n);
    std::vector<Quaternion<float>> af(n), bf(n);
    std::vector<Vector3d> v(n);
    std::vector<double> t(n);
    std::vector<float> tf(n);
    for (std::size_t i = 0; i < n; ++i) {
      a[i] = hamilton::random_rotation(g);
      // Half the pairs near (a scanner's neighbouring samples), half independent.
      b[i] = i % 2 == 0 ? hamilton::random_rotation_near(a[i], 0.5, g) : hamilton::random_rotation(g);
      af[i] = a[i].cast<float>();
      bf[i] = b[i].cast<float>();
      v[i] = Vector3d::Random() * 100;
      t[i] = U(g);
      tf[i] = static_cast<float>(t[i]);
    }
    std::vector<Matrix3d> R(n);
    hamilton::batch::to_rotation_matrix(a.data(), n, R.data());
    for (const unsigned k : {2u, 3u}) {
     for (const std::size_t offset : {0u, 16u, 32u, 48u}) {
      INFO("n = " << n << ", " << k << " threads, outputs " << offset << " bytes past a cache line");
      const Threads th{k};
      {
        Output<Quaternion<double>> s(n, offset), p(n, offset);
        hamilton::batch::multiply(a.data(), b.data(), n, s.data());
        hamilton::batch::multiply(th, a.data(), b.data(), n, p.data());
        CHECK(same_bits(s, p));
        hamilton::batch::slerp(a.data(), b.data(), t.data(), n, s.data());
        hamilton::batch::slerp(th, a.data(), b.data(), t.data(), n, p.data());
        CHECK(same_bits(s, p));
        hamilton::batch::slerp(a[0], b[1], t.data(), n, s.data());
        hamilton::batch::slerp(th, a[0], b[1], t.data(), n, p.data());
        CHECK(same_bits(s, p));
        hamilton::batch::from_rotation_matrix(R.data(), n, s.data());
        hamilton::batch::from_rotation_matrix(th, R.data(), n, p.data());
        CHECK(same_bits(s, p));
      }
      {
        Output<Quaternion<float>> s(n, offset), p(n, offset);
        hamilton::batch::slerp(af.data(), bf.data(), tf.data(), n, s.data());
        hamilton::batch::slerp(th, af.data(), bf.data(), tf.data(), n, p.data());
        CHECK(same_bits(s, p));
      }
      {
        Output<Vector3d> s(n, offset / 8 * 8), p(n, offset / 8 * 8);
        hamilton::batch::rotate(a.data(), v.data(), n, s.data());
        hamilton::batch::rotate(th, a.data(), v.data(), n, p.data());
        CHECK(same_bits(s, p));
        hamilton::batch::rotate(a[3], v.data(), n, s.data());
        hamilton::batch::rotate(th, a[3], v.data(), n, p.data());
        CHECK(same_bits(s, p));
      }
      {
        Output<Matrix3d> s(n, offset / 8 * 8), p(n, offset / 8 * 8);
        hamilton::batch::to_rotation_matrix(a.data(), n, s.data());
        hamilton::batch::to_rotation_matrix(th, a.data(), n, p.data());
        CHECK(same_bits(s, p));
      }
     }
    }
  }
}

TEST_CASE("parallel: trajectory sample and to_mapping_frame in Threads form give the serial results bit for bit",
          "[parallel]") {
  std::mt19937_64 g(11);
  const Flight f(g);
  const hamilton::AttitudeTrajectory<double> slerp_trajectory(f.t, f.q);
  const hamilton::AttitudeSpline<double> spline(f.t, f.q);
  const hamilton::PoseTrajectory<double> pose(f.t, f.q, f.p);
  hamilton::GeoreferenceParameters<double> gp;
  gp.boresight = hamilton::random_rotation_near(Quaternion<double>::identity(), 0.01, g);
  gp.lever_arm = Vector3d(0.3, -0.1, 0.5);
  gp.navigation_to_mapping = hamilton::ned_to_grid_enu(0.01);
  gp.origin = Vector3d(500000, 4000000, 0);
  gp.time_offset = 0.001;
  for (const std::size_t n : sizes) {
    for (const bool sorted : {true, false}) {
      const std::vector<double> ts = times(g, n, sorted);
      std::vector<Vector3d> points(n);
      for (Vector3d& x : points) x = Vector3d::Random() * 300;
      for (const unsigned k : {2u, 3u}) {
        INFO("n = " << n << (sorted ? ", sorted, " : ", shuffled, ") << k << " threads");
        const Threads th{k};
        std::vector<Quaternion<double>> s(n), p(n);
        slerp_trajectory.sample(ts.data(), n, s.data());
        slerp_trajectory.sample(th, ts.data(), n, p.data());
        CHECK(same_bits(s, p));
        spline.sample(ts.data(), n, s.data());
        spline.sample(th, ts.data(), n, p.data());
        CHECK(same_bits(s, p));
        std::vector<Vector3d> sp(n), pp(n);
        pose.sample(ts.data(), n, s.data(), sp.data());
        pose.sample(th, ts.data(), n, p.data(), pp.data());
        CHECK(same_bits(s, p));
        CHECK(same_bits(sp, pp));
        std::vector<Vector3d> sm(n), pm(n);
        hamilton::to_mapping_frame(pose, gp, ts.data(), points.data(), n, sm.data());
        hamilton::to_mapping_frame(th, pose, gp, ts.data(), points.data(), n, pm.data());
        CHECK(same_bits(sm, pm));
        std::vector<Vector3d> ss(n), ps(n);
        hamilton::to_sensor_frame(pose, gp, ts.data(), sm.data(), n, ss.data());
        hamilton::to_sensor_frame(th, pose, gp, ts.data(), sm.data(), n, ps.data());
        CHECK(same_bits(ss, ps));
      }
    }
  }
}

TEST_CASE("parallel: the Threads forms name the first offender by index, as the serial forms do", "[parallel]") {
  std::mt19937_64 g(13);
  const Flight f(g);
  const hamilton::PoseTrajectory<double> pose(f.t, f.q, f.p);
  const hamilton::GeoreferenceParameters<double> gp;
  const std::size_t n = 100000;
  std::vector<double> ts = times(g, n, true);
  std::vector<Vector3d> points(n, Vector3d(1, 2, 3)), out(n);
  // Offenders in the second and the third of three ranges: the earlier one is named.
  points[70001].x() = std::numeric_limits<double>::quiet_NaN();
  points[40000].y() = std::numeric_limits<double>::infinity();
  const auto message = [&](auto&& call) {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  const std::string serial = message([&] { hamilton::to_mapping_frame(pose, gp, ts.data(), points.data(), n, out.data()); });
  const std::string threaded =
      message([&] { hamilton::to_mapping_frame(Threads{3}, pose, gp, ts.data(), points.data(), n, out.data()); });
  CHECK(serial.find("point 40000 ") != std::string::npos);
  CHECK(threaded == serial);
  // A time past the span in the last range only: out_of_range, naming it.
  points[70001].x() = 1;
  points[40000].y() = 2;
  ts[99990] = 1000;
  try {
    hamilton::to_mapping_frame(Threads{2}, pose, gp, ts.data(), points.data(), n, out.data());
    FAIL("no exception for a time past the span");
  } catch (const std::out_of_range& e) {
    CHECK(std::string(e.what()).find("point 99990 ") != std::string::npos);
  }
  // Trajectory sample: a NaN time in the second range is refused as the serial form refuses it.
  ts[99990] = 50;
  ts[60000] = std::numeric_limits<double>::quiet_NaN();
  std::vector<Quaternion<double>> q(n);
  std::vector<Vector3d> p(n);
  const hamilton::AttitudeTrajectory<double> attitudes(f.t, f.q);
  CHECK_THROWS_AS(attitudes.sample(Threads{2}, ts.data(), n, q.data()), std::invalid_argument);
  CHECK_THROWS_AS(pose.sample(Threads{2}, ts.data(), n, q.data(), p.data()), std::invalid_argument);
}

TEST_CASE("parallel: Threads::all() is at least one thread, small batches and one thread stay serial", "[parallel]") {
  CHECK(Threads::all().count >= 1);
  // (The split itself: below 2 x 16384 elements one range, the calling thread's.)
  std::size_t calls = 0;
  hamilton::detail::parallel_ranges(Threads{4}, 32767, 64, [&](std::size_t first, std::size_t count) {
    ++calls;
    CHECK(first == 0);
    CHECK(count == 32767);
  });
  CHECK(calls == 1);
  std::vector<std::size_t> starts;
  std::mutex m;
  hamilton::detail::parallel_ranges(Threads{3}, 100000, 2048, [&](std::size_t first, std::size_t count) {
    std::lock_guard<std::mutex> lock(m);
    starts.push_back(first);
    CHECK(first % 2048 == 0);
    CHECK(count > 0);
  });
  CHECK(starts.size() == 3);
}
