// Regression tests for the defects found by fuzzing and by the peers' test cases,
// each with the reproducer that found it. Built twice: as test_edge_cases, and with
// -march=native as test_edge_cases_native (FMA contraction and the AVX kernels).
#include <hamilton/hamilton.hpp>

#include "support/euler_reference.hpp"
#include "support/build_flags.hpp"
#include "support/reference.hpp"
#include "support/tolerance.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using hamilton::EulerSequence;
using hamilton::Quaterniond;
using hamilton::Quaternionf;
using namespace hamilton_test;

namespace {
constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr float epsf = std::numeric_limits<float>::epsilon();

/// Bit-identical; under -ffast-math, which may round the t_i in another order on each
/// path (and so break a tie the other way), the same sign and within 4 eps.
template <typename T>
bool same_bits(const hamilton::Quaternion<T>& a, const hamilton::Quaternion<T>& b) {
  if (fast_math) return hamilton::is_approx(a, b, 4 * std::numeric_limits<T>::epsilon()) && hamilton::dot(a, b) > T(0);
  return std::memcmp(a.data(), b.data(), 4 * sizeof(T)) == 0;
}


template <typename T>
hamilton::EulerAngles<T> extract(EulerSequence s, bool extrinsic, const hamilton::Quaternion<T>& q) {
  return extrinsic ? hamilton::to_euler_extrinsic(s, q) : hamilton::to_euler(s, q);
}

// Every rotation with its middle angle exactly at a lock value, first and third angles on
// a 5° grid, in all 12 sequences read intrinsically and extrinsically: the lock is reported
// through the quaternion and through the matrix overload.
template <typename T>
void check_exact_lock_grid() {
  using hamilton::deg_to_rad;
  int cases = 0;
  for (const EulerSequence s : all_sequences()) {
    const T locks[2] = {proper(s) ? T(0) : deg_to_rad(T(-90)), proper(s) ? deg_to_rad(T(180)) : deg_to_rad(T(90))};
    for (const T b : locks) {
      for (int extrinsic = 0; extrinsic < 2; ++extrinsic) {
        for (int a = -180; a <= 180; a += 5) {
          for (int c = -180; c <= 180; c += 5) {
            const hamilton::Quaternion<T> q =
                extrinsic ? hamilton::from_euler_extrinsic(s, deg_to_rad(T(a)), b, deg_to_rad(T(c)))
                          : hamilton::from_euler(s, deg_to_rad(T(a)), b, deg_to_rad(T(c)));
            const hamilton::EulerAngles<T> r = extract(s, extrinsic != 0, q);
            const hamilton::EulerAngles<T> rm =
                extract(s, extrinsic != 0, hamilton::from_rotation_matrix(hamilton::to_rotation_matrix(q)));
            if (!r.gimbal_lock || !rm.gimbal_lock) {
              FAIL_CHECK(name(s) << (extrinsic ? " extrinsic" : " intrinsic") << " (" << a << ", " << b << ", " << c
                                 << "): lock missed, lock_distance " << r.lock_distance << " (quaternion), "
                                 << rm.lock_distance << " (matrix)");
            }
            ++cases;
          }
        }
      }
    }
  }
  CHECK(cases == 12 * 2 * 2 * 73 * 73);
}
}  // namespace

TEST_CASE("gimbal lock is reported at an exact lock", "[edge][euler]") {
  using hamilton::deg_to_rad;
  // The reproducer: XYZ (−180°, 90°, −90°) came back (−180°, 89.99999999999999°, −90°), no lock.
  const hamilton::EulerAngles<double> r =
      hamilton::to_euler(EulerSequence::XYZ, hamilton::from_euler(EulerSequence::XYZ, deg_to_rad(-180.0), deg_to_rad(90.0),
                                                                  deg_to_rad(-90.0)));
  CHECK(r.gimbal_lock);
  CHECK(r[1] == deg_to_rad(90.0));  // the split rule puts the middle angle on the lock value
  CHECK(r[2] == 0.0);
  // scipy's degenerate case, which FMA contraction turned into (50°, 90°−, 40°).
  const hamilton::EulerAngles<double> z =
      hamilton::to_euler(EulerSequence::ZYX, hamilton::from_euler(EulerSequence::ZYX, deg_to_rad(45.0), deg_to_rad(90.0),
                                                                  deg_to_rad(35.0)));
  CHECK(z.gimbal_lock);
  CHECK(z[1] == deg_to_rad(90.0));
  CHECK(hamilton::is_same_rotation(hamilton::from_euler(EulerSequence::ZYX, z[0], z[1], z[2]),
                                   hamilton::from_euler(EulerSequence::ZYX, deg_to_rad(45.0), deg_to_rad(90.0), deg_to_rad(35.0)),
                                   8 * eps));
  SECTION("5° grid, double") { check_exact_lock_grid<double>(); }
  SECTION("5° grid, float") { check_exact_lock_grid<float>(); }
}

namespace {
// Rotation matrices at ties between the four options and at half turns (w = 0), where the
// paths of from_rotation_matrix could pick different options or signs.
template <typename T>
std::vector<Eigen::Matrix<T, 3, 3>> tie_matrices() {
  std::vector<Eigen::Matrix<T, 3, 3>> out;
  const auto half_turn = [](Vec3L axis) {
    axis.normalize();
    return (2 * axis * axis.transpose() - Mat3L::Identity()).eval();
  };
  // Exact half turns about coordinate axes and the identity: t_i tie exactly.
  out.push_back(Eigen::Matrix<T, 3, 3>::Identity());
  out.push_back(Eigen::Matrix<T, 3, 3>(Eigen::DiagonalMatrix<T, 3>(1, -1, -1)));
  out.push_back(Eigen::Matrix<T, 3, 3>(Eigen::DiagonalMatrix<T, 3>(-1, 1, -1)));
  out.push_back(Eigen::Matrix<T, 3, 3>(Eigen::DiagonalMatrix<T, 3>(-1, -1, 1)));
  // The 120° permutation matrices (all four t_i equal) and their inverses.
  Eigen::Matrix<T, 3, 3> p;
  p << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  out.push_back(p);
  out.push_back(p.transpose());
  // Half turns about diagonal axes: two or three options tie.
  for (const Vec3L& a : {Vec3L(1, 1, 0), Vec3L(1, -1, 0), Vec3L(0, 1, -1), Vec3L(1, 0, 1), Vec3L(1, 1, 1),
                         Vec3L(1, -1, 1), Vec3L(-1, 1, 1), Vec3L(1, 1, -1), Vec3L(2, 2, 1), Vec3L(1, 2, 2)}) {
    out.push_back(half_turn(a).template cast<T>());
  }
  // Quarter turns about the axes and rotations with two equal components.
  std::mt19937_64 g(1501);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 0; n < 200; ++n) {
    QuatL q(u(g), u(g), u(g), u(g));
    const int i = n % 4, j = (n / 4 + 1 + i) % 4;
    q[j] = (n % 3 == 0 ? -1 : 1) * q[i];
    if (n % 5 == 0) q[0] = 0;  // a half turn as well
    out.push_back(reference_matrix(q.normalized()).template cast<T>());
  }
  return out;
}

template <typename T>
void check_one_answer() {
  const std::vector<Eigen::Matrix<T, 3, 3>> ms = tie_matrices<T>();
  for (const Eigen::Matrix<T, 3, 3>& R : ms) {
    INFO("R =\n" << R);
    // Plain code, whatever the target: the selects of quaternion_from_entries.
    hamilton::Quaternion<T> plain;
    hamilton::detail::quaternion_from_entries<T>(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1),
                                                 R(2, 2), plain.w(), plain.x(), plain.y(), plain.z());
    const hamilton::Quaternion<T> q = hamilton::from_rotation_matrix(R);  // the kernel where there is one
    REQUIRE(same_bits(q, plain));
    REQUIRE(q.w() >= T(0));
    const Eigen::Matrix<T, 3, 3, Eigen::RowMajor> row_major = R;
    REQUIRE(same_bits(hamilton::from_rotation_matrix(row_major), plain));  // the plain path
    // The batch form: blocks, head and tail, at every offset against the cache line.
    for (std::size_t offset = 0; offset < 8; ++offset) {
      const std::size_t n = 40;
      const std::vector<Eigen::Matrix<T, 3, 3>> in(n, R);
      std::vector<hamilton::Quaternion<T>> out(n + offset);
      hamilton::batch::from_rotation_matrix(in.data(), n, out.data() + offset);
      for (std::size_t i = 0; i < n; ++i) REQUIRE(same_bits(out[offset + i], plain));
    }
  }
}
}  // namespace

TEST_CASE("equal matrices give bit-identical quaternions on every path", "[edge][rotation_matrix]") {
  SECTION("double") { check_one_answer<double>(); }
  SECTION("float") { check_one_answer<float>(); }
  // The stated tie rule: the first of w, x, y, z among the largest t_i.
  Eigen::Matrix3d p;
  p << 0, 0, 1, 1, 0, 0, 0, 1, 0;  // t0 = … = t3 = 0: option w, q = (½; ½, ½, ½)
  CHECK(hamilton::from_rotation_matrix(p) == Quaterniond(0.5, 0.5, 0.5, 0.5));
  // Half turn about (1, 1, 0)/√2: t1 = t2 tie, option x wins, x > 0, w = +0.
  const Quaterniond h = hamilton::from_rotation_matrix(Eigen::Matrix3d((Eigen::Matrix3d() << 0, 1, 0, 1, 0, 0, 0, 0, -1).finished()));
  CHECK(h.x() > 0);
  CHECK_THAT(h.y(), within_rel(h.x(), 2 * eps));
  CHECK(!std::signbit(h.w()));
}

TEST_CASE("checked_from_rotation_matrix returns a unit quaternion", "[edge][rotation_matrix]") {
  // A rotation off orthonormal by just under the default tolerance √eps.
  std::mt19937_64 g(1503);
  std::uniform_real_distribution<double> u(-1, 1);
  const double tol = hamilton::default_orthonormality_tolerance<double>();
  double worst = 0;
  for (int n = 0; n < 2000; ++n) {
    const Eigen::Matrix3d R = reference_matrix(haar_quaternion(g)).cast<double>();
    Eigen::Matrix3d E;
    for (int i = 0; i < 9; ++i) E.data()[i] = u(g);
    Eigen::Matrix3d M = R + E * (0.45 * tol);
    if (!(hamilton::orthonormality_error(M) <= tol)) M = R + E * (0.2 * tol);
    REQUIRE(hamilton::orthonormality_error(M) <= tol);
    const Quaterniond q = hamilton::checked_from_rotation_matrix(M);
    worst = std::max(worst, std::abs(q.squared_norm() - 1));
    REQUIRE(q.w() >= 0);
    (void)hamilton::rotate(q, Eigen::Vector3d(1, 2, 3));  // asserts |q|² − 1 ≤ √eps in Debug
  }
  INFO("worst | |q|^2 - 1 | = " << worst / eps << " eps");
  CHECK(worst <= 4 * eps);
}

TEST_CASE("nearest_rotation is scale invariant", "[edge][rotation_matrix]") {
  std::mt19937_64 g(1504);
  std::normal_distribution<double> noise(0, 0.05);
  for (int n = 0; n < 200; ++n) {
    Eigen::Matrix3d M = reference_matrix(haar_quaternion(g)).cast<double>();
    for (int i = 0; i < 9; ++i) M.data()[i] += noise(g);
    const Quaterniond q1 = hamilton::nearest_rotation(M);
    for (const double c : {1e-320, 1e-310, 1.1e-162, 1e-100, 1e100, 6.7e153, 1e200, 1e300, 1e308}) {
      INFO("scale " << c);
      if (c < 1e-300 && !denormals_work()) continue;
      const Eigen::Matrix3d Mc = M * c;
      const Quaterniond qc = hamilton::nearest_rotation(Mc);
      // Power-of-two multiples give the same bits; others the same rotation to rounding of M·c.
      // Denormal scalings keep only a few digits of M.
      const double tol = c < 1e-300 ? 1e-3 : 1e-13;
      REQUIRE(hamilton::angular_distance(qc, q1) <= tol);
    }
    REQUIRE(hamilton::nearest_rotation(Eigen::Matrix3d(M * 0x1p-1000)) == q1);
    REQUIRE(hamilton::nearest_rotation(Eigen::Matrix3d(M * 0x1p+1000)) == q1);
  }
  CHECK(hamilton::nearest_rotation(Eigen::Matrix3d::Zero()) == Quaterniond::identity());
}

TEST_CASE("slerp of (nearly) equal ends stays unit", "[edge][slerp]") {
  std::mt19937_64 g(1505);
  std::uniform_real_distribution<double> u(-1, 1);
  float worst_f = 0;
  double worst_d = 0;
  for (int n = 0; n < 20000; ++n) {
    const QuatL r = haar_quaternion(g);
    // Rounded to float and double: off unit by up to a few eps, as stored data is.
    const Quaternionf af = to<float>(r);
    const Quaterniond ad = to<double>(r);
    // Equal ends, and ends one rounding apart.
    const Quaternionf bf = n % 2 == 0 ? af : Quaternionf(af.w(), std::nextafter(af.x(), 2.0f), af.y(), af.z());
    const Quaterniond bd = n % 2 == 0 ? ad : Quaterniond(ad.w(), std::nextafter(ad.x(), 2.0), ad.y(), ad.z());
    for (const double t : {0.5, 2.0, 65.0, -65.0, 1e3, 1e6}) {
      const Quaternionf qf = hamilton::slerp(af, bf, static_cast<float>(t));
      const Quaterniond qd = hamilton::slerp(ad, bd, t);
      // Unit to rounding of the ends' own norms (the result starts at a, |a| ≠ 1 by rounding).
      worst_f = std::max(worst_f, std::abs(qf.norm() - af.norm()));
      worst_d = std::max(worst_d, std::abs(qd.norm() - ad.norm()));
      REQUIRE(hamilton::angular_distance(qd, ad) <= 1e-9);
    }
  }
  INFO("worst drift of |q| from |a|: float " << worst_f / epsf << " eps, double " << worst_d / eps << " eps");
  CHECK(worst_f <= 2 * epsf);  // was 42 eps at t = 65
  CHECK(worst_d <= 2 * eps);
  // The reproducer on a trajectory: a stationary float segment extrapolated for 100 s.
  const Quaternionf a = to<float>(QuatL(0.3L, -0.5L, 0.7L, 0.1L).normalized());
  const hamilton::AttitudeTrajectory<float> traj({0.0f, 0.005f}, {a, a}, hamilton::Extrapolation::constant_velocity);
  for (const float t : {1.0f, 100.0f, -100.0f}) {
    INFO("t = " << t);
    CHECK(std::abs(traj.at(t).norm() - 1) <= 2 * epsf);  // was 1.2e-3 after 100 s
  }
}

TEST_CASE("slerp and sin/cos for unbounded arguments", "[edge][slerp][fast_trig]") {
  const Quaterniond a = to<double>(QuatL(0.9L, 0.1L, -0.3L, 0.2L).normalized());
  const Quaterniond b = to<double>(QuatL(0.8L, 0.3L, -0.2L, 0.4L).normalized());
  // t = 1e18 returned |q| = 1.7e12.
  for (const double t : {1e7, 1e10, 1e14, 1e16, 1e18, 1e300, -1e18, std::numeric_limits<double>::max()}) {
    INFO("t = " << t);
    const Quaterniond q = hamilton::slerp(a, b, t);
    REQUIRE(std::abs(q.norm() - 1) <= 2 * eps);
    if (std::abs(t) <= std::numeric_limits<float>::max()) {
      REQUIRE(std::abs(hamilton::slerp(a.cast<float>(), b.cast<float>(), static_cast<float>(t)).norm() - 1) <= 2 * epsf);
    }
  }
  // Backward stability where k·π/2 is no longer exact (|tθ| beyond 2^20·π/2, e.g. tθ ≈ 2.5e14,
  // which was 1e-2 off): the result is the exact SLERP at a t' within 4 ulp of t. The phase
  // of the result on the circle, from long double, against t·θ reduced in long double.
  const hamilton::detail::GreatCircle<double> arc(a, b);
  const QuatL a_l = a.cast<LD>(), e_l = arc.perp.cast<LD>() / arc.perp.cast<LD>().norm();
  const LD theta_l = std::atan2(arc.perp.cast<LD>().norm(), hamilton::dot(a.cast<LD>(), arc.end.cast<LD>()));
  std::mt19937_64 g(1506);
  std::uniform_real_distribution<double> expo(6, 15.8);  // up to 2^52·π/2 = 7.07e15
  for (int n = 0; n < 20000; ++n) {
    const double t = std::pow(10.0, expo(g)) / arc.theta;  // tθ from 1e6 to 3e15
    const Quaterniond q = hamilton::slerp(a, b, t);
    const LD phase = std::atan2(hamilton::dot(q.cast<LD>(), QuatL(e_l)), hamilton::dot(q.cast<LD>(), a_l));
    const LD exact = std::remainder(static_cast<LD>(t) * theta_l, 2 * pi_ld());
    const LD diff = std::abs(std::remainder(phase - exact, 2 * pi_ld()));
    INFO("t = " << t << ", t theta = " << t * arc.theta << ", phase error " << static_cast<double>(diff));
    REQUIRE(diff <= 4 * eps * std::abs(static_cast<LD>(t) * theta_l));
    REQUIRE(std::abs(q.norm() - 1) <= 2 * eps);  // the reduction's error never leaves the circle
  }
  // NaN with every payload, and ±∞: NaN out, no signed overflow on the bits (UBSan).
  for (const std::uint64_t bits : {0x7FFFFFFFFFFFFFFFull, 0xFFFFFFFFFFFFFFFFull, 0x7FF8000000000000ull,
                                   0x7FF0000000000001ull, 0x7FF0000000000000ull, 0xFFF0000000000000ull}) {
    double x;
    std::memcpy(&x, &bits, sizeof x);
    double s = 0, c = 0;
    hamilton::detail::fast_sin_cos(x, s, c);
    CHECK_NAN_PROPAGATES(hamilton::detail::is_nan(s));  // not guaranteed under -ffast-math
    CHECK_NAN_PROPAGATES(hamilton::detail::is_nan(c));
  }
}

TEST_CASE("trajectories reject times that would give NaN", "[edge][trajectory]") {
  const Quaterniond q = Quaterniond::identity();
  const double tiny = std::numeric_limits<double>::denorm_min();
  // Closer than 1/DBL_MAX: 1/(t1 − t0) = ∞, and at(t0) was NaN.
  CHECK_THROWS_AS(hamilton::AttitudeTrajectory<double>({0.0, tiny}, {q, q}), std::invalid_argument);
  CHECK_NOTHROW(hamilton::AttitudeTrajectory<double>({1.0, 1.0 + 2 * eps, 1.0 + 4 * eps}, {q, q, q}));  // 1/Δt finite
  // A span over DBL_MAX.
  const double big = std::numeric_limits<double>::max();
  CHECK_THROWS_WITH(hamilton::AttitudeTrajectory<double>({-big, big}, {q, q}), Catch::Contains("apart"));
  // Constant-velocity extrapolation to ±∞, or so far that (t − t0)/Δt overflows.
  const Quaterniond r = hamilton::from_axis_angle(Eigen::Vector3d::UnitZ(), 0.1);
  const hamilton::AttitudeTrajectory<double> cv({0.0, 1e-300}, {q, r}, hamilton::Extrapolation::constant_velocity);
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(cv.at(inf), std::out_of_range);
  CHECK_THROWS_AS(cv.at(-inf), std::out_of_range);
  CHECK_THROWS_AS(cv.at(1e10), std::out_of_range);  // τ = 1e310
  std::vector<Quaterniond> out(2);
  const std::vector<double> ts = {0.0, inf};
  CHECK_THROWS_AS(cv.sample(ts.data(), 2, out.data()), std::out_of_range);
  // Clamping holds the ends out to ±∞.
  const hamilton::AttitudeTrajectory<double> clamp({0.0, 1.0}, {q, r}, hamilton::Extrapolation::clamp);
  CHECK(clamp.at(inf) == r);
  CHECK(clamp.at(-inf) == q);
  CHECK_THROWS_AS(clamp.at(std::nan("")), std::invalid_argument);
}

TEST_CASE("checked_inverse scales before dividing", "[edge][quaternion]") {
  const Quaterniond unit = to<double>(QuatL(0.5L, -0.1L, 0.7L, 0.3L).normalized());
  for (const double s : {2.2e-162, 1e-200, 1e-300, 1e-305, 1.3e154, 1e200, 1e300}) {
    INFO("|q| = " << s);
    const Quaterniond q = unit * s;
    const Quaterniond p = q * q.checked_inverse();  // 0.9796 at |q| = 2.2e-162
    REQUIRE(std::abs(p.w() - 1) <= 4 * eps);
    REQUIRE(std::abs(p.x()) + std::abs(p.y()) + std::abs(p.z()) <= 8 * eps);
  }
  // 1/|q| overflows: rejected, not infinite (under -ffast-math the denormal reads as 0).
  CHECK_THROWS_AS((unit * 1e-320).checked_inverse(), std::invalid_argument);
  CHECK_THROWS_AS(Quaterniond(0, 0, 0, 0).checked_inverse(), std::invalid_argument);
  CHECK_THROWS_AS(Quaterniond(1, std::nan(""), 0, 0).checked_inverse(), std::invalid_argument);
}

TEST_CASE("to_euler on quaternions far from unit", "[edge][euler]") {
  std::mt19937_64 g(1509);
  for (int n = 0; n < 200; ++n) {
    const Quaterniond q = to<double>(haar_quaternion(g));
    const Quaternionf qf = q.cast<float>();
    for (const EulerSequence s : all_sequences()) {
      const hamilton::EulerAngles<double> r = hamilton::to_euler(s, q);
      for (const double c : {1e-320, 1e-300, 1e-80, 2e77, 2e155, 1e300}) {
        INFO(name(s) << ", scale " << c);
        if (c < 1e-300 && !denormals_work()) continue;
        const hamilton::EulerAngles<double> rc = hamilton::to_euler(s, Quaterniond(q * c));
        // Denormal scalings keep only a few digits of q.
        const double tol = c < 1e-300 ? 1e-2 : 8 * eps;
        for (std::size_t i = 0; i < 3; ++i) REQUIRE(std::abs(std::remainder(rc[i] - r[i], 2 * M_PI)) <= tol);
      }
      const hamilton::EulerAngles<float> rf = hamilton::to_euler(s, qf);
      for (const float c : {1e-30f, 6e-11f, 9e9f, 1e30f}) {
        INFO(name(s) << ", float scale " << c);
        const hamilton::EulerAngles<float> rc = hamilton::to_euler(s, Quaternionf(qf * c));
        for (std::size_t i = 0; i < 3; ++i) {
          REQUIRE(std::abs(std::remainder(rc[i] - rf[i], 2 * static_cast<float>(M_PI))) <= 8 * epsf);
        }
      }
    }
  }
}

TEST_CASE("batch::slerp with one pair gives the scalar slerp's results", "[edge][batch]") {
  std::mt19937_64 g(1510);
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  for (int n = 0; n < 200; ++n) {
    const Quaternionf a = to<float>(haar_quaternion(g)), b = to<float>(haar_quaternion(g));
    std::vector<float> t(37);
    for (float& x : t) x = static_cast<float>(u(g));
    t[3] = 1;
    t[4] = 0;
    std::vector<Quaternionf> out(t.size());
    hamilton::batch::slerp(a, b, t.data(), t.size(), out.data());
    for (std::size_t i = 0; i < t.size(); ++i) {
      // The same circle in the same type (float; double and rounded once
      // before): within the 1 eps (3 under Clang, 4 under -ffast-math) of a dispatched loop
      // of the scalar code with the batch's errno-free root...
      REQUIRE(hamilton::is_approx(out[i], hamilton::detail::slerp_vectorisable(a, b, t[i]),
                                  epsf * float(fast_math ? 4 : dispatch_eps)));
      // ...and within 2 eps more of slerp(), whose root in scalar builds is std::sqrt: the
      // roots differ by up to 1 ulp, which moves the result by up to 1.5 eps for t in [0, 1]
      // and 2.25 measured at t = 1.24 (each of the two within its own 2-eps bound).
      REQUIRE(hamilton::is_approx(out[i], hamilton::slerp(a, b, t[i]), epsf * float(fast_math ? 6 : dispatch_eps + 2)));
    }
  }
}

namespace {
// slerp() and batch::slerp (both overloads, an element in the batch's vector body and one in
// its tail) on ends a half turn apart, forcing each dispatch level: the same arc on every path.
// The arcs there are a rotation apart (the two results differ by far more than rounding), so
// agreeing to 8 eps means the same arc.
template <typename T>
void check_tie(const hamilton::Quaternion<T>& a, const hamilton::Quaternion<T>& b, T t) {
  struct Restore {
    ~Restore() { hamilton::set_simd_limit(hamilton::SimdLevel::avx512); }
  } restore;
  const hamilton::Quaternion<T> s = hamilton::slerp(a, b, t);
  const T tol = T(8) * std::numeric_limits<T>::epsilon();
  for (const auto level : {hamilton::SimdLevel::baseline, hamilton::SimdLevel::avx2, hamilton::SimdLevel::avx512}) {
    hamilton::set_simd_limit(level);
    INFO("level " << static_cast<int>(hamilton::simd_level()) << ", t = " << t);
    std::vector<hamilton::Quaternion<T>> as(37, a), bs(37, b), out(37), out1(37);
    std::vector<T> ts(37, t);
    hamilton::batch::slerp(as.data(), bs.data(), ts.data(), ts.size(), out.data());
    hamilton::batch::slerp(a, b, ts.data(), ts.size(), out1.data());
    for (const std::size_t i : {std::size_t{0}, std::size_t{17}, std::size_t{36}}) {
      REQUIRE(hamilton::is_approx(out[i], s, tol));
      REQUIRE(hamilton::is_approx(out1[i], s, tol));
    }
  }
}
}  // namespace

TEST_CASE("slerp and batch::slerp take the same arc between ends a half turn apart, on every dispatch path",
          "[edge][slerp][batch]") {
  if (fast_math) {  // docs/conventions.md: under -ffast-math the dot's order is the compiler's
    WARN("SKIPPED under -ffast-math: the arc at a tie is not promised there");
    return;
  }
  // The reproducers from a Clang build, whose dispatched clones contracted q1·q2 (exactly 0)
  // into a residue of the other sign: the batch took the other arc, another rotation.
  check_tie(Quaternionf(0, 0.510157108f, 0.510157108f, 0.692444563f), Quaternionf(-0.0f, 0.707106769f, -0.707106769f, 0),
            0.689770341f);
  check_tie(Quaterniond(0, 0.6, 0, 0.8), Quaterniond(0, 0.8, 0, -0.6), 0.3);
  // Random ends a half turn apart (q2 = q1 (0; u), q1·q2 = 0 up to rounding), t in [0, 1].
  std::mt19937_64 g(1511);
  std::uniform_real_distribution<double> u(0, 1);
  for (int n = 0; n < 300; ++n) {
    const QuatL a = haar_quaternion(g);
    const Vec3L axis = random_unit_vector(g);
    const QuatL b = a * QuatL(0, axis(0), axis(1), axis(2));
    check_tie(to<double>(a), to<double>(b), u(g));
    check_tie(to<float>(a), to<float>(b), static_cast<float>(u(g)));
  }
}

TEST_CASE("fuzzing (fuzz_slerp): ends differing by a denormal, t = 1 gives q2 exactly", "[edge][slerp]") {
  // Reproducer (corpus/slerp/finding_t1_denormal_difference): q2 = q1 but for one zero
  // component replaced by the smallest denormal. |q1 − q2|² underflows to 0, which the
  // baseline SSE2 form (kernels/slerp_sse2.hpp) took for equal ends and answered q1 at t = 1
  // too; t = 1 now wins over that rule. (Under -ffast-math denormals are flushed: skipped.)
  if (!denormals_work()) return;
  auto check = [](auto one) {
    using T = decltype(one);
    using Q = hamilton::Quaternion<T>;
    const T tiny = std::numeric_limits<T>::denorm_min();
    const Q a = Q(T(0.6), T(0), T(-0.8), T(0));
    for (const Q& b : {Q(a.w(), tiny, a.y(), a.z()), Q(T(-a.w()), -tiny, T(-a.y()), T(0))}) {
      INFO("b = " << b);
      CHECK(hamilton::slerp(a, b, T(1)) == (hamilton::dot(a, b) >= T(0) ? b : Q(-b)));
      CHECK(hamilton::slerp(a, b, T(0)) == a);
      const Q mid = hamilton::slerp(a, b, T(0.5));
      CHECK(hamilton::is_approx(mid, a, std::numeric_limits<T>::epsilon()));
    }
    CHECK(hamilton::slerp(a, a, T(1)) == a);
    CHECK(hamilton::slerp(a, a, T(0.3)) == a);
  };
  check(0.0);
  check(0.0f);
}

TEST_CASE("fuzzing (fuzz_estimation): from_two_vectors with an axis whose squares are denormal", "[edge][alignment]") {
  // Reproducer (corpus/estimation/finding_from_two_vectors_denormal_axis): nearly antipodal
  // directions, one of them of norm 1.4e161 and the other with denormal components, gave an
  // axis of components ~1e-161 whose norm underflowed: the quaternion was not unit (found by
  // the assert in align_vectors' single-pair path). The axis is now scaled before its norm.
  const Eigen::Vector3d a(1.3662108059871574e+161, -1.7763455326684549e-15, -10);
  const Eigen::Vector3d b(-9.9999999301508069, 2.6737150204071048e-312, 5.3713167212093105e-314);
  const hamilton::Quaterniond q = hamilton::from_two_vectors(b, a);
  CHECK(std::abs(q.squared_norm() - 1) <= 4 * std::numeric_limits<double>::epsilon());
  const Eigen::Vector3d image = hamilton::rotate(q, Eigen::Vector3d(-1, 0, 0));
  CHECK((image - Eigen::Vector3d(1, 0, 0)).norm() <= 1e-15);
  const auto r = hamilton::align_vectors<double>({a}, {b});
  CHECK(std::abs(r.rotation.squared_norm() - 1) <= 4 * std::numeric_limits<double>::epsilon());
}

TEST_CASE("fuzzing (fuzz_estimation_native): from_two_vectors of exactly antipodal inputs under FMA", "[edge][alignment]") {
  // Reproducer (corpus/estimation/finding_from_two_vectors_fma_antipodal): u = −c(1, 1, 1),
  // v = c′(1, 1, 1). With FMA contraction (-march=native) u × v was not exactly 0 but a residue
  // of arbitrary direction, taken for the axis: û missed v̂ by more than 16 eps. A cross product
  // below 2 eps is now treated as parallel or antipodal. test_edge_cases_native runs it with FMA.
  const Eigen::Vector3d u(-5.3725490196078427, -5.3725490196078427, -5.3725490196078427);
  const Eigen::Vector3d v(0.19607843137254832, 0.19607843137254832, 0.19607843137254832);
  const hamilton::Quaterniond q = hamilton::from_two_vectors(u, v);
  const Eigen::Vector3d image = hamilton::rotate(q, Eigen::Vector3d(u.normalized()));
  CHECK((image - v.normalized()).norm() <= 8 * std::numeric_limits<double>::epsilon());
  CHECK(std::abs(q.w()) <= std::numeric_limits<double>::epsilon());
}

// Beyond 2^1022 (4.5e307 in double) 1/m is denormal: a division by such an m, which
// -ffast-math compiles as a multiplication by 1/m under flush-to-zero, gave 0 and then NaN or
// a zero vector in the scaled paths (found in review; they scale by ldexp now).
// Each value here is checked against the same call on the input with the scale taken out,
// whose squares are safe, or against a closed form, in every build, -ffast-math included.
TEST_CASE("coefficients near the largest double: the scaled paths hold under -ffast-math too", "[edge]") {
  using Eigen::Vector3d;
  for (const double big : {5e307, 1e308, 1.7e308}) {
    INFO("scale " << big);
    const Vector3d axis(big, big / 2, -big);
    CHECK(hamilton::is_approx(hamilton::from_axis_angle(axis, 0.7),
                              hamilton::from_axis_angle(Vector3d(1, 0.5, -1), 0.7), 2 * eps));
    const Quaterniond q(big, -big, big / 2, big);
    const Quaterniond n = q.checked_normalized();
    CHECK(hamilton::is_approx(n, Quaterniond(1, -1, 0.5, 1) / std::sqrt(3.25), 2 * eps));
    // log of (1; v) with |v| huge: (ln|q|; atan2(|v|, 1) v/|v|) = (ln|v|; (π/2) v/|v|) to rounding.
    const Quaterniond l = hamilton::log(Quaterniond(1, big, big / 2, -big));
    // (|(1, 1/2, −1)| = 3/2.)
    CHECK(std::abs(l.w() - (std::log(1.5) + std::log(big))) <= 4 * eps * std::abs(l.w()));
    CHECK((l.vec() - std::acos(0.0) * Vector3d(1, 0.5, -1) / 1.5).cwiseAbs().maxCoeff() <= 4 * eps);
    if (big > 1e308) continue;  // |v| = 1.5 big overflows beyond: exp and Exp are NaN there
    // exp of a pure quaternion with a huge vector part: still a unit quaternion.
    const Quaterniond e = hamilton::exp(Quaterniond(0, big, big / 2, -big));
    CHECK(std::abs(e.norm() - 1) <= 4 * eps);
    // The rotation vector's Exp: unit, and along the vector's direction (or the identity's w).
    const Quaterniond r = hamilton::from_rotation_vector(axis);
    CHECK(std::abs(r.norm() - 1) <= 4 * eps);
    CHECK(std::abs(r.vec().cross(Vector3d(1, 0.5, -1)).norm()) <= 4 * eps);
  }
}

// A trajectory's attitudes are normalised by a scaled norm (as checked_normalized is): with
// the plain |q| their squares overflowed or underflowed, and attitudes were stored as zero,
// as the identity, or off unit by 3e-5, or a tolerance that admitted them refused them as
// "norm inf". The references are the inputs normalised in long double.
TEST_CASE("trajectories normalise huge and tiny attitudes by a scaled norm", "[edge][trajectory]") {
  const auto reference = [](const auto& q) {
    const long double w = q.w(), x = q.x(), y = q.y(), z = q.z();
    const long double n = std::sqrt(w * w + x * x + y * y + z * z);
    return hamilton::Quaternion<long double>(w / n, x / n, y / n, z / n);
  };
  const auto worst = [](const auto& q, const hamilton::Quaternion<long double>& r) {
    long double e = 0;
    for (int c = 0; c < 4; ++c) e = std::max(e, std::abs(static_cast<long double>(q[c]) - r[c]));
    return e;
  };
  hamilton::TrajectoryOptions<float> loose;
  loose.norm_tolerance = std::numeric_limits<float>::infinity();
  const float feps = std::numeric_limits<float>::epsilon();
  {
    const Quaternionf huge(0.99998f, -0.2266f, 0.0f, 2.95e31f);  // |q|² overflows float
    const hamilton::AttitudeTrajectory<float> t({0.0, 1.0}, {Quaternionf::identity(), huge}, loose);
    INFO("stored " << t.attitudes()[1]);
    CHECK(worst(t.attitudes()[1], reference(huge)) <= 2 * feps);
    CHECK(t.at(1.0) == t.attitudes()[1]);
    CHECK(std::abs(t.at(0.5).norm() - 1.0f) <= 4 * feps);  // halfway to the quarter turn, not the identity
    CHECK(hamilton::angular_distance(t.at(0.5), Quaternionf::identity()) > 1.5f);
  }
  {
    const Quaternionf tiny(0.0f, 0.0f, 3e-21f, 0.0f);  // |q|² is below float's normal range
    const hamilton::AttitudeTrajectory<float> t({0.0, 1.0}, {Quaternionf::identity(), tiny}, loose);
    INFO("stored " << t.attitudes()[1]);
    CHECK(worst(t.attitudes()[1], reference(tiny)) <= feps);
  }
  {
    hamilton::TrajectoryOptions<double> any;
    any.norm_tolerance = std::numeric_limits<double>::infinity();
    const Quaterniond tiny(0.0, 3e-160, 0.0, 0.0);  // |q|² is denormal
    const hamilton::AttitudeTrajectory<double> t({0.0, 1.0}, {Quaterniond::identity(), tiny}, any);
    INFO("stored " << t.attitudes()[1]);
    CHECK(worst(t.attitudes()[1], reference(tiny)) <= eps);
  }
  {
    hamilton::TrajectoryOptions<double> wide;
    wide.norm_tolerance = 1e20;
    const Quaterniond big(3e19, 0.0, 0.0, 0.0);  // |q| − 1 = 3e19 is within the tolerance
    const hamilton::AttitudeTrajectory<double> t({0.0, 1.0}, {Quaterniond::identity(), big}, wide);
    CHECK(equal_or_within_ulps4(t.attitudes()[1], Quaterniond::identity()));  // (exact but under -ffast-math)
    wide.norm_tolerance = 1e19;  // and beyond it the norm named is the true one
    CHECK_THROWS_WITH((hamilton::AttitudeTrajectory<double>({0.0, 1.0}, {Quaterniond::identity(), big}, wide)),
                      Catch::Contains("has norm 3e+19"));
  }
}

namespace {
/// A trajectory and a spline through ends a half turn apart return their stored attitudes
/// at the sample times: the hemisphere between consecutive attitudes is chosen by slerp's
/// own arc decision (detail::arc_dot), not by a dot product the compiler may contract.
template <typename T>
void check_keys_at_tie(const hamilton::Quaternion<T>& a, const hamilton::Quaternion<T>& b) {
  INFO("a = " << a << ", b = " << b);
  const hamilton::AttitudeTrajectory<T> traj({0.0, 2.8e-7}, {a, b});
  for (std::size_t i = 0; i < 2; ++i) CHECK(traj.at(traj.times()[i]) == traj.attitudes()[i]);
  CHECK(hamilton::detail::arc_dot(traj.attitudes()[0], traj.attitudes()[1]) >= T(0));
  const hamilton::AttitudeSpline<T> spline({0.0, 1.0, 2.0}, {a, b, a});
  for (std::size_t i = 0; i < 3; ++i) CHECK(spline.at(spline.times()[i]) == spline.attitudes()[i]);
}
}  // namespace

TEST_CASE("fuzzing (fuzz_trajectory_native): consecutive attitudes a half turn apart keep their keys under FMA",
          "[edge][trajectory]") {
  if (fast_math) {  // docs/conventions.md: under -ffast-math the dot's order is the compiler's
    WARN("SKIPPED under -ffast-math: the arc at a tie is not promised there");
    return;
  }
  // The fuzzer's float case: q1·q2 ≈ −2.5e-8 left to right, the other sign contracted into
  // FMA; the trajectory stored −q2 and its segment, evaluated at its end, gave q2 back.
  check_keys_at_tie(Quaternionf(0.413434327f, 0.41835618f, 0.41835618f, 0.692118704f),
                    Quaternionf(6.64960066e-38f, -0.707106829f, 0.707106769f, 1.54142831e-44f));
  check_keys_at_tie(Quaterniond(0, 0.6, 0, 0.8), Quaterniond(0, 0.8, 0, -0.6));
  std::mt19937_64 g(1512);
  for (int n = 0; n < 300; ++n) {
    const QuatL a = haar_quaternion(g);
    const Vec3L axis = random_unit_vector(g);
    const QuatL b = a * QuatL(0, axis(0), axis(1), axis(2));
    check_keys_at_tie(to<double>(a), to<double>(b));
    check_keys_at_tie(to<float>(a), to<float>(b));
  }
}
