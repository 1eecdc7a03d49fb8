// Fuzz harness: georeference.hpp and navigation_frames.hpp. Invariants: with a
// trajectory that constructs, to_mapping_frame either throws std::invalid_argument (bad
// parameters, a NaN time, a non-finite point) or std::out_of_range (a time outside the span
// without extrapolation), or writes n results and nothing past them; the results equal the
// one-point form's to rounding; on moderate inputs they are finite and to_sensor_frame
// brings them back. The frames: roll-pitch-heading and omega-phi-kappa round trips give the
// same rotation for any finite angles.
#include <hamilton/dispatch.hpp>
#include <hamilton/georeference.hpp>
#include <hamilton/navigation_frames.hpp>

#include "fuzz_support.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

template <typename T>
void run(hamilton_fuzz::Input& in) {
  using Traj = hamilton::PoseTrajectory<T>;
  using Time = typename Traj::TimeType;
  using Position = typename Traj::Position;
  using P = typename Traj::PositionScalar;
  const std::size_t k = 2 + in.index(8);
  std::vector<Time> times(k);
  std::vector<hamilton::Quaternion<T>> attitudes(k);
  std::vector<Position> positions(k), velocities(k);
  Time t = in.value<Time>(Time(1e6));
  for (std::size_t i = 0; i < k; ++i) {
    times[i] = t;
    t = Time(t + std::abs(in.value<Time>(Time(0.01))));
    attitudes[i] = in.unit_quaternion<T>();
    positions[i] = in.vector<P>() * P(1e5);
    velocities[i] = in.vector<P>() * P(10);
  }
  hamilton::PoseOptions<T> options;
  options.extrapolation = static_cast<hamilton::Extrapolation>(in.index(3));
  options.attitude = static_cast<hamilton::AttitudeInterpolation>(in.index(2));
  const bool with_velocities = in.index(2) == 0;
  hamilton::GeoreferenceParameters<T> g;
  g.boresight = in.index(4) == 0 ? in.quaternion<P>() : in.unit_quaternion<P>();
  g.navigation_to_mapping = in.index(8) == 0 ? in.quaternion<P>() : in.unit_quaternion<P>();
  g.lever_arm = in.vector<P>();
  g.origin = in.index(2) == 0 ? Position(in.vector<P>() * P(1e5)) : Position::Zero();
  g.time_offset = in.index(4) == 0 ? in.value<Time>(Time(0.01)) : Time(0);
  const std::size_t n = in.index(40);
  std::vector<Time> qt(n);
  std::vector<Eigen::Matrix<T, 3, 1>> points(n);
  const Time span = Time(times.back() - times.front());
  for (std::size_t i = 0; i < n; ++i) {
    qt[i] = in.index(16) == 0 ? in.any_value<Time>() : Time(times.front() + span * std::abs(in.value<Time>()));
    points[i] = in.index(16) == 0 ? in.vector<T>() * T(1e30) : Eigen::Matrix<T, 3, 1>(in.vector<T>() * T(50));
  }
  if (in.index(2) == 0) std::sort(qt.begin(), qt.end(), [](Time a, Time b) { return a < b; });
  try {
    const Traj traj = with_velocities ? Traj(times, attitudes, positions, velocities, options)
                                      : Traj(times, attitudes, positions, options);
    using Out = Eigen::Matrix<P, 3, 1>;
    const Out sentinel = Out::Constant(P(-7));
    std::vector<Out> out(n + 2, sentinel);
    bool threw = false;
    // A dispatch level (the fused loop's AVX-512 and AVX2 kernels, the baseline loop), from
    // the input's last bytes: past its end, the machine's own.
    constexpr hamilton::SimdLevel levels[] = {hamilton::SimdLevel::avx512, hamilton::SimdLevel::avx2,
                                              hamilton::SimdLevel::baseline};
    hamilton::set_simd_limit(levels[in.index(3)]);
    try {
      hamilton::to_mapping_frame(traj, g, qt.data(), points.data(), n, out.data());
    } catch (const std::out_of_range&) {
      threw = true;
      HAMILTON_FUZZ_CHECK(options.extrapolation != hamilton::Extrapolation::clamp);
    } catch (const std::invalid_argument&) {
      threw = true;
    }
    hamilton::set_simd_limit(hamilton::SimdLevel::avx512);
    HAMILTON_FUZZ_CHECK(out[n] == sentinel && out[n + 1] == sentinel);  // nothing past n
    if (threw) return;
    // Moderate: the inverse's cancellation (r_m − r_ins) leaves the point to rounding of
    // the positions, so those must be ordinary too.
    bool moderate = std::abs(g.time_offset) <= Time(1) && g.origin.norm() <= P(1e7);
    for (std::size_t i = 0; i < k; ++i) {
      moderate = moderate && positions[i].norm() <= P(1e7) && (!with_velocities || velocities[i].norm() <= P(1e3));
    }
    for (std::size_t i = 0; i < n; ++i) {
      moderate = moderate && points[i].norm() <= T(1e6) && qt[i] >= times.front() && qt[i] <= times.back();
    }
    for (std::size_t i = 0; i < n; ++i) {
      const Out one = hamilton::to_mapping_frame(traj, g, qt[i], points[i].template cast<P>());
      const P scale = P(1) + one.norm() + points[i].template cast<P>().norm() + g.origin.norm();
      HAMILTON_FUZZ_CHECK(!moderate || (out[i] - one).norm() <= P(1e-6) * scale);
      if (moderate) {
        HAMILTON_FUZZ_CHECK(hamilton::detail::is_finite(out[i].x()) && hamilton::detail::is_finite(out[i].y()) &&
                            hamilton::detail::is_finite(out[i].z()));
        // Back through the one-point forward, whose attitude is the inverse's to the bit
        // (the batch's may differ by an ulp of T where a vector clone contracts FMAs).
        const Out back = hamilton::to_sensor_frame(traj, g, qt[i], one);
        HAMILTON_FUZZ_CHECK((back - points[i].template cast<P>()).norm() <= P(1e-9) * scale);
      }
    }
  } catch (const std::invalid_argument&) {
    return;  // the trajectory refused its samples
  }
}

void frames(hamilton_fuzz::Input& in) {
  const double r = in.value<double>(4), p = in.value<double>(2), h = in.value<double>(4), gamma = in.value<double>(0.1);
  if (!(std::isfinite(r) && std::isfinite(p) && std::isfinite(h) && std::isfinite(gamma))) return;
  if (std::abs(r) > 1e6 || std::abs(p) > 1e6 || std::abs(h) > 1e6 || std::abs(gamma) > 1e6) return;
  const hamilton::Quaterniond q = hamilton::from_roll_pitch_heading(r, p, h);
  const hamilton::RollPitchHeading<double> a = hamilton::to_roll_pitch_heading(q);
  HAMILTON_FUZZ_CHECK(hamilton::angular_distance(hamilton::from_roll_pitch_heading(a.roll, a.pitch, a.heading), q) <= 1e-12);
  const hamilton::EulerAngles<double> e = hamilton::ins_to_omega_phi_kappa(hamilton::RollPitchHeading<double>{r, p, h, false}, gamma);
  const hamilton::RollPitchHeading<double> b = hamilton::omega_phi_kappa_to_ins(e[0], e[1], e[2], gamma);
  HAMILTON_FUZZ_CHECK(hamilton::angular_distance(hamilton::from_roll_pitch_heading(b.roll, b.pitch, b.heading), q) <= 1e-12);
}

}  // namespace

void hamilton_fuzz::harness(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  switch (in.index(3)) {
    case 0:
      run<double>(in);
      break;
    case 1:
      run<float>(in);
      break;
    default:
      frames(in);
  }
}
