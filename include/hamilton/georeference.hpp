// hamilton/georeference.hpp — direct georeferencing: sensor points (LiDAR returns, camera
// rays) into the mapping frame at their own times, and back.
//
//   r_m(t) = r_ins(t') + R_n^m R_b^n(t') (R_s^b r_s + a_b) − o,   t' = t + δt
//
// r_s the point in the sensor frame at sensor time t; R_s^b the boresight (sensor → body);
// a_b the lever arm (the sensor origin in the body frame); δt the time offset (sensor clock
// → INS clock); R_b^n(t') and r_ins(t') the trajectory's interpolated attitude (body →
// its navigation frame, e.g. NED) and position (already in the mapping frame, e.g. UTM
// easting, northing, height, or ECEF); R_n^m the navigation frame → the mapping frame's
// axes (ned_to_grid_enu(γ) from navigation_frames.hpp for a projected frame, identity when
// the attitudes are already body → mapping); o a local origin subtracted from the result,
// so that float outputs keep millimetres at UTM or ECEF magnitudes.
//
// Arithmetic: positions, lever arm, rotation of the point and the origin in double (the
// trajectory's position scalar, wider if T is), whatever the scalars of attitudes, points
// and outputs.
#pragma once

#include <hamilton/detail/fused_segment.hpp>
#include <hamilton/detail/georeference_avx512.hpp>
#include <hamilton/detail/scalar.hpp>
#include <hamilton/detail/sorted_queries.hpp>
#include <hamilton/dispatch.hpp>
#include <hamilton/pose_trajectory.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/rotation.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace hamilton {

/// The sensor's mounting and clock, and where the mapping frame is (see the header's
/// equation). Defaults: the identity everywhere.
template <typename T, typename Time = default_time_t<T>>
struct GeoreferenceParameters {
  using Position = typename PoseTrajectory<T, Time>::Position;  ///< A 3-vector of P.
  using P = typename PoseTrajectory<T, Time>::PositionScalar;    ///< double for float and double T.
  Quaternion<P> boresight = Quaternion<P>::identity();  ///< R_s^b: sensor → body (unit to 10⁻³)
  Position lever_arm = Position::Zero();                 ///< a_b: the sensor origin in the body frame
  Time time_offset = Time(0);                            ///< δt: INS time = sensor time + δt
  Quaternion<P> navigation_to_mapping = Quaternion<P>::identity();  ///< R_n^m (unit to 10⁻³)
  Position origin = Position::Zero();  ///< o: subtracted from every mapping-frame result
};

namespace detail {

// v rotated by the quaternion (w, x, y, z) of any non-zero norm: v + (2/|q|²)(w u×v + u×(u×v)),
// the rotation of q/|q| (float attitudes are unit only to float's rounding; the factor
// removes what that would scale). For unit = true (double attitudes) |q|² is taken as 1.
template <bool unit, typename P>
HAMILTON_ALWAYS_INLINE void rotate_by(P w, P x, P y, P z, P vx, P vy, P vz, P& ox, P& oy, P& oz) {
  const P cx = y * vz - z * vy, cy = z * vx - x * vz, cz = x * vy - y * vx;  // u × v
  const P dx = w * cx + (y * cz - z * cy), dy = w * cy + (z * cx - x * cz), dz = w * cz + (x * cy - y * cx);
  P k = P(2);
  if constexpr (!unit) k = P(2) / (w * w + x * x + y * y + z * z);
  ox = vx + k * dx;
  oy = vy + k * dy;
  oz = vz + k * dz;
}

// x's exponent field plus one unit of it: the sign bit of the result is set when x is
// infinite or NaN (the field all ones), clear otherwise, for the fused loop to OR together
// (integer operations only, and not folded away under -ffinite-math-only).
template <typename S>
HAMILTON_ALWAYS_INLINE auto exponent_all_ones_flag(S x) {
  static_assert(std::is_same_v<S, double> || std::is_same_v<S, float>, "IEEE binary64 or binary32");
  if constexpr (std::is_same_v<S, double>) {
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return (b & 0x7FF0000000000000ull) + 0x0010000000000000ull;
  } else {
    std::uint32_t b;
    std::memcpy(&b, &x, sizeof b);
    return (b & 0x7F800000u) + 0x00800000u;
  }
}

// The fused loop over m points of segment k (times t, sensor points as 3m scalars, outputs
// as 3m scalars; `ahead` ≥ m points in the arrays from pts and out on, the bound of the
// AVX-512 kernel's prefetches); whether some point had a non-finite component. On AVX-512,
// float and double points and outputs take the kernel (detail/georeference_avx512.hpp) for
// all but the last m mod 8, which take the loop below.
template <bool tiny, typename S, typename Q>
bool fused_forward_run(const FusedSegment& k, const double* HAMILTON_RESTRICT t, const S* HAMILTON_RESTRICT pts,
                       Q* HAMILTON_RESTRICT out, std::size_t m, std::size_t ahead) {
  bool kernel_bad = false;
#if HAMILTON_AVX512_GEOREFERENCE
  constexpr bool ieee_s = std::is_same_v<S, double> || std::is_same_v<S, float>;
  constexpr bool ieee_q = std::is_same_v<Q, double> || std::is_same_v<Q, float>;
  if constexpr (ieee_s && ieee_q) {
    if (avx512_georeference::active()) {
      const std::size_t done = m - m % 8;
      kernel_bad = avx512_georeference::run<tiny, S, Q>(k, t, pts, out, done, ahead);
      t += done;
      pts += 3 * done;
      out += 3 * done;
      m -= done;
    }
  }
#else
  (void)ahead;
#endif
  using Flag = std::conditional_t<sizeof(S) == 8, std::uint64_t, std::uint32_t>;
  Flag bad = 0;
  dispatched([&, k]() HAMILTON_LAMBDA_INLINE {
    const double t0 = k.t0, inv = k.inv;
    const double m00 = k.m[0], m01 = k.m[1], m02 = k.m[2], m10 = k.m[3], m11 = k.m[4], m12 = k.m[5], m20 = k.m[6],
                 m21 = k.m[7], m22 = k.m[8], lx = k.l[0], ly = k.l[1], lz = k.l[2];
    const double rax = k.ra[0], ray = k.ra[1], raz = k.ra[2], rbx = k.rb[0], rby = k.rb[1], rbz = k.rb[2];
    const double rcx = k.rc[0], rcy = k.rc[1], rcz = k.rc[2];
    const double pax = k.pa[0], pay = k.pa[1], paz = k.pa[2], pbx = k.pb[0], pby = k.pb[1], pbz = k.pb[2];
    const double pcx = k.pc[0], pcy = k.pc[1], pcz = k.pc[2];
    const double bx = k.base[0], by = k.base[1], bz = k.base[2];
    Flag f = 0;
    for (std::size_t j = 0; j < m; ++j) {
      const double s = (t[j] - t0) * inv;
      const S px = pts[3 * j], py = pts[3 * j + 1], pz = pts[3 * j + 2];
      f |= exponent_all_ones_flag(px) | exponent_all_ones_flag(py) | exponent_all_ones_flag(pz);
      const double sx = double(px), sy = double(py), sz = double(pz);
      const double ux = m00 * sx + m01 * sy + m02 * sz + lx;
      const double uy = m10 * sx + m11 * sy + m12 * sz + ly;
      const double uz = m20 * sx + m21 * sy + m22 * sz + lz;
      // The cubics as (a s + b) s² + c s: one multiplication more than Horner's, a step
      // shorter on the chain s, r, θ², the series, their terms, the sums.
      const double s2 = s * s;
      const double rx = (rax * s + rbx) * s2 + rcx * s;
      const double ry = (ray * s + rby) * s2 + rcy * s;
      const double rz = (raz * s + rbz) * s2 + rcz * s;
      const double z = rx * rx + ry * ry + rz * rz;  // θ²
      double sa, sb;  // sin θ/θ − 1, (1 − cos θ)/θ²
      if constexpr (tiny) {
        sa = (z * (1.0 / 120.0) - 1.0 / 6.0) * z;
        sb = (0.5 - z * (1.0 / 24.0)) + (z * z) * (1.0 / 720.0);
      } else {
        sa = 1.0 / 6227020800.0;
        sa = sa * z - 1.0 / 39916800.0;
        sa = sa * z + 1.0 / 362880.0;
        sa = sa * z - 1.0 / 5040.0;
        sa = sa * z + 1.0 / 120.0;
        sa = (sa * z - 1.0 / 6.0) * z;
        sb = 1.0 / 479001600.0;
        sb = sb * z - 1.0 / 3628800.0;
        sb = sb * z + 1.0 / 40320.0;
        sb = sb * z - 1.0 / 720.0;
        sb = sb * z + 1.0 / 24.0;
        sb = -(sb * z) + 0.5;
      }
      const double cx = ry * uz - rz * uy, cy = rz * ux - rx * uz, cz = rx * uy - ry * ux;  // r × u
      const double dx = ry * cz - rz * cy, dy = rz * cx - rx * cz, dz = rx * cy - ry * cx;  // r × (r × u)
      // The first-order terms (r × u and Δp) early; the second-order ones, which wait for the
      // series, added last but one.
      const double gx = cx + ((pax * s + pbx) * s2 + pcx * s);
      const double gy = cy + ((pay * s + pby) * s2 + pcy * s);
      const double gz = cz + ((paz * s + pbz) * s2 + pcz * s);
      const double hx = sa * cx + sb * dx, hy = sa * cy + sb * dy, hz = sa * cz + sb * dz;
      const double x = bx + ((ux + gx) + hx), y = by + ((uy + gy) + hy), w = bz + ((uz + gz) + hz);
      if constexpr (std::is_same_v<Q, double>) {
        out[3 * j] = x;
        out[3 * j + 1] = y;
        out[3 * j + 2] = w;
      } else {
        out[3 * j] = narrow_to<Q>(x);
        out[3 * j + 1] = narrow_to<Q>(y);
        out[3 * j + 2] = narrow_to<Q>(w);
      }
    }
    bad = f;
  });
  return kernel_bad || (bad >> (8 * sizeof(Flag) - 1)) != 0;
}

// The batch of georeference.hpp, forward or inverse, on points of scalar S into outputs
// of scalar Q. Chunks of `chunk` points: times shifted (unless the offset is zero) and
// checked; then for sorted times inside the span with double attitudes (forward) the fused
// loop per segment run, which checks the points as it reads them; otherwise points
// checked, the trajectory sampled (one pass for sorted runs), then the equation in a
// vectorised loop.
template <bool inverse, typename T, typename Time, typename S, typename Q>
void georeference_batch(const char* who, const PoseTrajectory<T, Time>& trajectory,
                        const GeoreferenceParameters<T, Time>& g, const Time* times,
                        const Eigen::Matrix<S, 3, 1>* points, std::size_t n, Eigen::Matrix<Q, 3, 1>* out) {
  using P = typename PoseTrajectory<T, Time>::PositionScalar;
  using Position = typename PoseTrajectory<T, Time>::Position;
  // Chunks of 2048: the times' check and the trajectory's walk per chunk, then the loop over
  // its points (16 KiB of times in L1; 512 had cost 5% more on 10⁶ points).
  constexpr std::size_t chunk = 2048;
  const std::size_t c = std::min(n, chunk);
  std::vector<Time> t;  // the chunk's INS times, where the offset is not zero (allocated on first use)
  std::vector<Quaternion<T>> q;  // the sampled poses, for the general form (allocated on first use)
  std::vector<Position> r;
  const auto poses = [&] {
    if (q.empty()) {
      q.resize(c);
      r.resize(c);
    }
  };
  // The parameters: finite, rotations unit to within 10⁻³ (then normalised), else refused.
  const auto refuse = [&](const std::string& what) {
    throw std::invalid_argument(std::string("hamilton::") + who + ": " + what);
  };
  const auto rotation = [&](const Quaternion<P>& rot, const char* name) {
    const P norm = rot.norm();
    if (!(is_finite(norm) && abs_value(P(norm - P(1))) <= P(1) / P(1000))) {
      std::ostringstream os;
      os.precision(17);
      os << "the " << name << " (" << rot.w() << ", " << rot.x() << ", " << rot.y() << ", " << rot.z()
         << ") is not a unit quaternion";
      refuse(os.str());
    }
    return Eigen::Matrix<P, 3, 3>(to_rotation_matrix(Quaternion<P>(rot / norm)));
  };
  // (For the parameters' vectors and the points alike.)
  const auto finite3 = [](const auto& v) { return is_finite(v.x()) && is_finite(v.y()) && is_finite(v.z()); };
  if (!finite3(g.lever_arm)) refuse("the lever arm is not finite");
  if (!finite3(g.origin)) refuse("the origin is not finite");
  if (!is_finite(g.time_offset)) refuse("the time offset is not finite");
  // R_s^b and R_n^m as matrices, and the lever arm and origin, by value for the loop.
  const Eigen::Matrix<P, 3, 3> B = rotation(g.boresight, "boresight");
  const Eigen::Matrix<P, 3, 3> N = rotation(g.navigation_to_mapping, "navigation_to_mapping rotation");
  const P b00 = B(0, 0), b01 = B(0, 1), b02 = B(0, 2), b10 = B(1, 0), b11 = B(1, 1), b12 = B(1, 2), b20 = B(2, 0),
          b21 = B(2, 1), b22 = B(2, 2);
  const P n00 = N(0, 0), n01 = N(0, 1), n02 = N(0, 2), n10 = N(1, 0), n11 = N(1, 1), n12 = N(1, 2), n20 = N(2, 0),
          n21 = N(2, 1), n22 = N(2, 2);
  const P ax = g.lever_arm.x(), ay = g.lever_arm.y(), az = g.lever_arm.z();
  const P ox = g.origin.x(), oy = g.origin.y(), oz = g.origin.z();
  const auto fail = [&](std::size_t i, const std::string& what, bool range) {
    std::ostringstream os;
    os.precision(17);
    os << "hamilton::" << who << ": point " << i << " (time " << times[i] << "): " << what;
    if (range) throw std::out_of_range(os.str());
    throw std::invalid_argument(os.str());
  };
  // The equation on outputs [first, first + count) of the chunk from the attitudes and
  // positions sampled into q and r: the general form (any order of times, any scalars, the
  // inverse, segments beyond the fused loop's series).
  const auto equation = [&](const Eigen::Matrix<S, 3, 1>* HAMILTON_RESTRICT pts, Eigen::Matrix<Q, 3, 1>* HAMILTON_RESTRICT o,
                            std::size_t first, std::size_t count) {
    const Quaternion<T>* HAMILTON_RESTRICT qs = q.data();
    const Position* HAMILTON_RESTRICT rs = r.data();
    dispatched([&, first, count, b00, b01, b02, b10, b11, b12, b20, b21, b22, n00, n01, n02, n10, n11, n12, n20, n21,
                n22, ax, ay, az, ox, oy, oz]() HAMILTON_LAMBDA_INLINE {
      constexpr bool unit = !std::is_same_v<T, float>;
      for (std::size_t j = first; j < first + count; ++j) {
        const P qw = P(qs[j].w()), qx = P(qs[j].x()), qy = P(qs[j].y()), qz = P(qs[j].z());
        const P sx = P(pts[j].x()), sy = P(pts[j].y()), sz = P(pts[j].z());
        P x, y, z;
        if constexpr (!inverse) {
          // r_b = R_s^b r_s + a_b, then R_b^n, then R_n^m, then + r_ins − o.
          const P bx = b00 * sx + b01 * sy + b02 * sz + ax;
          const P by = b10 * sx + b11 * sy + b12 * sz + ay;
          const P bz = b20 * sx + b21 * sy + b22 * sz + az;
          P nx, ny, nz;
          rotate_by<unit>(qw, qx, qy, qz, bx, by, bz, nx, ny, nz);
          x = (rs[j].x() - ox) + (n00 * nx + n01 * ny + n02 * nz);
          y = (rs[j].y() - oy) + (n10 * nx + n11 * ny + n12 * nz);
          z = (rs[j].z() - oz) + (n20 * nx + n21 * ny + n22 * nz);
        } else {
          // r_s = R_s^bᵀ (R_b^nᵀ R_n^mᵀ (r_m + o − r_ins) − a_b).
          const P dx = sx + (ox - rs[j].x()), dy = sy + (oy - rs[j].y()), dz = sz + (oz - rs[j].z());
          const P mx = n00 * dx + n10 * dy + n20 * dz;
          const P my = n01 * dx + n11 * dy + n21 * dz;
          const P mz = n02 * dx + n12 * dy + n22 * dz;
          P bx, by, bz;
          rotate_by<unit>(qw, -qx, -qy, -qz, mx, my, mz, bx, by, bz);
          bx -= ax;
          by -= ay;
          bz -= az;
          x = b00 * bx + b10 * by + b20 * bz;
          y = b01 * bx + b11 * by + b21 * bz;
          z = b02 * bx + b12 * by + b22 * bz;
        }
        if constexpr (std::is_same_v<Q, P>) {
          o[j] = Eigen::Matrix<Q, 3, 1>(x, y, z);
        } else {
          o[j] = Eigen::Matrix<Q, 3, 1>(narrow_to<Q>(x), narrow_to<Q>(y), narrow_to<Q>(z));
        }
      }
    });
  };
  // The forward equation fused with the sampling (fused_forward_run): double attitudes and
  // times, sorted times inside the span.
  constexpr bool fusable = !inverse && std::is_same_v<T, double> && std::is_same_v<Time, double> &&
                           std::is_same_v<P, double>;
  const auto refuse_point = [&](const Eigen::Matrix<S, 3, 1>* pts, std::size_t base, std::size_t j) {
    std::ostringstream os;
    os.precision(17);
    os << "the point is not finite (" << pts[j].x() << ", " << pts[j].y() << ", " << pts[j].z() << ")";
    fail(base + j, os.str(), false);
  };
  // The fused loop's segment, set up once for all the chunks that fall in it: its index, its
  // class (0: beyond the series, the general form; 1: θ ≤ 0.3; 2: θ ≤ 0.01) and constants.
  std::size_t fused_k = static_cast<std::size_t>(-1);
  int fused_class = 0;
  FusedSegment fused{};
  const auto set_up = [&](const auto& seg) {
    const Eigen::Matrix<P, 3, 3> NR = N * to_rotation_matrix(seg.attitude);
    const Eigen::Matrix<P, 3, 3> M = NR * B;
    const Position l = NR * g.lever_arm, ra = NR * seg.a, rb = NR * seg.b, rc = NR * seg.c;
    fused.t0 = seg.start;
    fused.inv = seg.inverse_duration;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) fused.m[3 * i + j] = M(i, j);
      fused.l[i] = l(i);
      fused.ra[i] = ra(i);
      fused.rb[i] = rb(i);
      fused.rc[i] = rc(i);
      fused.pa[i] = seg.c3(i);
      fused.pb[i] = seg.c2(i);
      fused.pc[i] = seg.c1(i);
      fused.base[i] = seg.position(i) - g.origin(i);
    }
  };
  for (std::size_t base = 0; base < n; base += chunk) {
    const std::size_t m = std::min(chunk, n - base);
    const Eigen::Matrix<S, 3, 1>* HAMILTON_RESTRICT pts = points + base;
    Eigen::Matrix<Q, 3, 1>* HAMILTON_RESTRICT o = out + base;
    // The INS times: the sensor's, shifted into t unless the offset is zero.
    const Time* HAMILTON_RESTRICT ts = times + base;
    const Time offset = g.time_offset;
    if (offset != Time(0)) {
      if (t.empty()) t.resize(c);
      Time* HAMILTON_RESTRICT shifted = t.data();
      const Time* HAMILTON_RESTRICT sensor_times = times + base;
      dispatched([&, m, offset]() HAMILTON_LAMBDA_INLINE {
        for (std::size_t j = 0; j < m; ++j) shifted[j] = Time(sensor_times[j] + offset);
      });
      ts = t.data();
    }
    const QueryScan scan = scan_queries(ts, m, trajectory.start_time(), trajectory.end_time());
#if defined(__GNUC__)
    // The next chunk's times, requested now: read in a burst at its start, after a loop that
    // streams points and outputs, they would arrive one miss at a time.
    if (base + chunk < n) {
      const char* next = reinterpret_cast<const char*>(times + base + chunk);
      const std::size_t bytes = std::min(chunk, n - base - chunk) * sizeof(Time);
      for (std::size_t b = 0; b < bytes; b += 64) __builtin_prefetch(next + b);
    }
#endif
    // The points as one flat array of 3m scalars (a fixed-size Eigen vector is its three
    // scalars, no padding): contiguous loops, where ones over the vectors' x, y and z at
    // stride 3 had vectorised by gathers.
    static_assert(sizeof(Eigen::Matrix<S, 3, 1>) == 3 * sizeof(S), "Eigen::Matrix<S, 3, 1> is three scalars");
    static_assert(sizeof(Eigen::Matrix<Q, 3, 1>) == 3 * sizeof(Q), "Eigen::Matrix<Q, 3, 1> is three scalars");
    const S* HAMILTON_RESTRICT flat = pts->data();
    if constexpr (fusable) {
      if (scan.inside && scan.sorted) {
        // Points are checked in the loop that reads them (the times have passed): the first
        // non-finite one is refused after the chunk, whose outputs are then partly written.
        bool bad = false;
        Q* HAMILTON_RESTRICT flat_out = o->data();
        const auto general = [&](std::size_t first, std::size_t count) {
          poses();
          trajectory.sample_checked(ts + first, count, q.data() + first, r.data() + first, QueryScan{true, true});
          equation(pts, o, first, count);
          for (std::size_t j = first; j < first + count; ++j) bad = bad || !finite3(pts[j]);
        };
        const std::size_t rest = for_each_segment_run(
            trajectory.times(), ts, 0, m, [&](std::size_t k, std::size_t first, std::size_t count) {
              if (count == 0) return;
              if (k != fused_k) {
                fused_k = k;
                const PoseSegment<double, double> seg = trajectory.segment(k);
                const P bound = scaled_norm(seg.a) + scaled_norm(seg.b) + scaled_norm(seg.c);
                fused_class = !(bound <= P(0.3)) ? 0 : bound <= P(0.01) ? 2 : 1;
                if (fused_class != 0) set_up(seg);
              }
              if (fused_class == 0) {
                general(first, count);
                return;
              }
              const std::size_t ahead = n - (base + first);
              const bool b = fused_class == 2 ? fused_forward_run<true>(fused, ts + first, flat + 3 * first,
                                                                        flat_out + 3 * first, count, ahead)
                                              : fused_forward_run<false>(fused, ts + first, flat + 3 * first,
                                                                         flat_out + 3 * first, count, ahead);
              bad = bad || b;
            });
        if (rest < m) general(rest, m - rest);  // the end time
        if (bad) {
          for (std::size_t j = 0; j < m; ++j) {
            if (!finite3(pts[j])) refuse_point(pts, base, j);
          }
        }
        continue;
      }
    }
    // The points: finite, or the first that is not, by its index (a flag per non-finite
    // component, as wide as the points' scalar, so that the loop vectorises).
    using Flag = std::conditional_t<sizeof(S) == 8, std::uint64_t, std::uint32_t>;
    Flag not_finite = 0;
    dispatched([&, m, flat]() HAMILTON_LAMBDA_INLINE {
      Flag f = 0;
      for (std::size_t k = 0; k < 3 * m; ++k) f |= static_cast<Flag>(!is_finite(flat[k]));
      not_finite = f;
    });
    std::size_t bad_point = m;
    if (not_finite != 0) {
      for (bad_point = 0; bad_point < m; ++bad_point) {
        if (!finite3(pts[bad_point])) break;
      }
    }
    // The times: inside the span, or what the trajectory's extrapolation says of them.
    if (!scan.inside) {
      for (std::size_t j = 0; j < std::min(m, bad_point); ++j) {
        if (is_nan(times[base + j])) fail(base + j, "the time is NaN", false);
        if (is_nan(ts[j])) fail(base + j, "the time plus the offset is NaN", false);
        if (ts[j] >= trajectory.start_time() && ts[j] <= trajectory.end_time()) continue;
        std::ostringstream os;
        os.precision(17);
        os << "INS time " << ts[j] << " is outside the trajectory's span [" << trajectory.start_time() << ", "
           << trajectory.end_time() << "]";
        if (trajectory.extrapolation() == Extrapolation::none) fail(base + j, os.str() + " and it does not extrapolate", true);
        try {
          (void)trajectory.position(ts[j]);  // constant_velocity refuses a time too far out
        } catch (const std::out_of_range& e) {
          fail(base + j, e.what(), true);
        }
      }
    }
    if (bad_point < m) refuse_point(pts, base, bad_point);
    // (Checked above, so the trajectory does not scan the times again.)
    poses();
    trajectory.sample_checked(ts, m, q.data(), r.data(), scan);
    equation(pts, o, 0, m);
  }
}

}  // namespace detail

/// Sensor points into the mapping frame: out[i] = r_ins(t') + R_n^m R_b^n(t') (R_s^b
/// points[i] + a_b) − o with t' = times[i] + δt (the header's equation), n points, any
/// order of times (sorted runs, e.g. scan lines, take one pass over the trajectory each;
/// other orders are correct, only slower). Points and outputs in float or double; the
/// arithmetic in double.
/// Throws std::invalid_argument for parameters that are not finite or rotations that are
/// not unit to within 10⁻³ (those within are normalised). Throws, naming the point's index
/// and time: std::invalid_argument for a NaN time or a
/// non-finite point, std::out_of_range for a time outside the trajectory's span when its
/// extrapolation is none (or too far out for constant_velocity); the first offender by
/// index is named. Outputs in the refused point's chunk of 2048 and before it may have been
/// written; nothing past n ever is. The trajectory's attitudes are body → navigation frame,
/// its positions already in the mapping frame.
/// Sorted runs of times with double attitudes and times take one loop per segment that
/// samples and applies the equation together (≤ 1.3 eps of |R r + a| + |r_ins − o| measured
/// at every dispatch level, tests/test_georeference.cpp; on AVX-512 a kernel that contracts
/// it into FMA, within 2 eps of the plain loop); other
/// batches sample first, then apply it, rounding the
/// position at |r_ins| before the origin is subtracted (0.5 nm at 5·10⁶ m).
template <typename T, typename Time, typename S, typename Q>
void to_mapping_frame(const PoseTrajectory<T, Time>& trajectory, const GeoreferenceParameters<T, Time>& g,
                      const Time* times, const Eigen::Matrix<S, 3, 1>* points, std::size_t n,
                      Eigen::Matrix<Q, 3, 1>* out) {
  detail::georeference_batch<false>("to_mapping_frame", trajectory, g, times, points, n, out);
}

/// One sensor point at sensor time t into the mapping frame (see the batch form).
template <typename T, typename Time>
typename PoseTrajectory<T, Time>::Position to_mapping_frame(const PoseTrajectory<T, Time>& trajectory,
                                                            const GeoreferenceParameters<T, Time>& g,
                                                            const detail::type_identity_t<Time>& t,
                                                            const typename PoseTrajectory<T, Time>::Position& point) {
  typename PoseTrajectory<T, Time>::Position out;
  detail::georeference_batch<false>("to_mapping_frame", trajectory, g, &t, &point, 1, &out);
  return out;
}

/// The inverse: mapping-frame points (less the origin, as to_mapping_frame writes them)
/// into the sensor frame at sensor times[i]: R_s^bᵀ (R_b^n(t')ᵀ R_n^mᵀ (r_m + o − r_ins(t'))
/// − a_b). For checks, and for the rays of camera rows. Throws as to_mapping_frame.
template <typename T, typename Time, typename S, typename Q>
void to_sensor_frame(const PoseTrajectory<T, Time>& trajectory, const GeoreferenceParameters<T, Time>& g,
                     const Time* times, const Eigen::Matrix<S, 3, 1>* points, std::size_t n,
                     Eigen::Matrix<Q, 3, 1>* out) {
  detail::georeference_batch<true>("to_sensor_frame", trajectory, g, times, points, n, out);
}

/// One mapping-frame point (less the origin) into the sensor frame at sensor time t.
template <typename T, typename Time>
typename PoseTrajectory<T, Time>::Position to_sensor_frame(const PoseTrajectory<T, Time>& trajectory,
                                                           const GeoreferenceParameters<T, Time>& g,
                                                           const detail::type_identity_t<Time>& t,
                                                           const typename PoseTrajectory<T, Time>::Position& point) {
  typename PoseTrajectory<T, Time>::Position out;
  detail::georeference_batch<true>("to_sensor_frame", trajectory, g, &t, &point, 1, &out);
  return out;
}

}  // namespace hamilton
