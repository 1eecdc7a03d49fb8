// hamilton/impl/georeference_batch.hpp — the batch behind georeference.hpp's
// to_mapping_frame and to_sensor_frame: the parameters' checks, chunks of points with their
// times checked, the fused loop per segment run for sorted double times (the forward
// equation sampled and applied together, kernels/georeference_avx512.hpp on AVX-512 and
// kernels/georeference_avx2.hpp on AVX2), and
// the general form (sample, then apply) for everything else.
#pragma once

#include <hamilton/core/dispatch.hpp>
#include <hamilton/core/parallel.hpp>
#include <hamilton/core/scalar.hpp>
#include <hamilton/impl/sorted_queries.hpp>
#include <hamilton/kernels/fused_segment.hpp>
#include <hamilton/kernels/georeference_avx2.hpp>
#include <hamilton/kernels/georeference_avx512.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/rotation_matrix.hpp>
#include <hamilton/tangent.hpp>  // scaled_norm
#include <hamilton/trajectory_options.hpp>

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
// kernels' prefetches); whether some point had a non-finite component. On AVX-512, float and
// double points and outputs take the kernel (kernels/georeference_avx512.hpp) for all but the
// last m mod 8, on AVX2 kernels/georeference_avx2.hpp for all but the last m mod 4; those
// take the loop below.
template <bool tiny, typename S, typename Q>
bool fused_forward_run(const FusedSegment& k, const double* HAMILTON_RESTRICT t, const S* HAMILTON_RESTRICT pts,
                       Q* HAMILTON_RESTRICT out, std::size_t m, std::size_t ahead) {
  bool kernel_bad = false;
  constexpr bool ieee_s = std::is_same_v<S, double> || std::is_same_v<S, float>;
  constexpr bool ieee_q = std::is_same_v<Q, double> || std::is_same_v<Q, float>;
  std::size_t done = 0;
  if constexpr (ieee_s && ieee_q) {
    bool kernel_ran = false;
#if HAMILTON_AVX512_KERNELS
    if (avx512_kernels_active()) {
      done = m - m % 8;
      kernel_bad = avx512_georeference::run<tiny, S, Q>(k, t, pts, out, done, ahead);
      kernel_ran = true;
    }
#endif
#if HAMILTON_AVX2_KERNELS
    if (!kernel_ran && avx2_kernels_active()) {
      done = m - m % 4;
      kernel_bad = avx2_georeference::run<tiny, S, Q>(k, t, pts, out, done, ahead);
      kernel_ran = true;
    }
#endif
    (void)kernel_ran;
  }
  (void)ahead;
  t += done;
  pts += 3 * done;
  out += 3 * done;
  m -= done;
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

// The batch of georeference.hpp, forward or inverse, on points of scalar S into outputs of
// scalar Q, on a pose trajectory (PoseTrajectory: its types, span, segments and sampling; the
// batch does not include it, so that this body stays below the public headers) with
// parameters G (GeoreferenceParameters). Chunks of `chunk` points: times
// shifted (unless the offset is zero) and checked; then for sorted times inside the span
// with double attitudes (forward) the fused loop per segment run, which checks the points as
// it reads them; otherwise points checked, the trajectory sampled (one pass for sorted runs),
// then the equation in a vectorised loop.
template <bool inverse, typename Trajectory, typename G, typename S, typename Q>
class GeoreferenceBatch {
 public:
  using T = typename Trajectory::Scalar;
  using Time = typename Trajectory::TimeType;
  using P = typename Trajectory::PositionScalar;
  using Position = typename Trajectory::Position;
  using Point = Eigen::Matrix<S, 3, 1>;
  using Output = Eigen::Matrix<Q, 3, 1>;
  using Matrix3 = Eigen::Matrix<P, 3, 3>;

  // Chunks of 2048: the times' check and the trajectory's walk per chunk, then the loop over
  // its points (16 KiB of times in L1; 512 had cost 5% more on 10⁶ points).
  static constexpr std::size_t chunk = 2048;
  // The forward equation fused with the sampling (fused_forward_run): double attitudes and
  // times, sorted times inside the span.
  static constexpr bool fusable =
      !inverse && std::is_same_v<T, double> && std::is_same_v<Time, double> && std::is_same_v<P, double>;

  // Checks the parameters: finite, rotations unit to within 10⁻³ (then normalised).
  // (index_offset: the index of points[0] in the caller's arrays, for the messages.)
  GeoreferenceBatch(const char* who, const Trajectory& trajectory, const G& g, const Time* times,
                    const Point* points, std::size_t n, Output* out, std::size_t index_offset = 0)
      : who_(who), trajectory_(trajectory), g_(g), times_(times), points_(points), n_(n), out_(out),
        index_offset_(index_offset) {
    if (!finite3(g.lever_arm)) refuse("the lever arm is not finite");
    if (!finite3(g.origin)) refuse("the origin is not finite");
    if (!is_finite(g.time_offset)) refuse("the time offset is not finite");
    boresight_ = rotation(g.boresight, "boresight");
    navigation_to_mapping_ = rotation(g.navigation_to_mapping, "navigation_to_mapping rotation");
  }

  void run() {
    for (std::size_t base = 0; base < n_; base += chunk) {
      const std::size_t m = std::min(chunk, n_ - base);
      const Time* ts = chunk_times(base, m);
      const QueryScan scan = scan_queries(ts, m, trajectory_.start_time(), trajectory_.end_time());
      prefetch_next_times(base);
      if constexpr (fusable) {
        if (scan.inside && scan.sorted) {
          fused_chunk(base, m, ts);
          continue;
        }
      }
      general_chunk(base, m, ts, scan);
    }
  }

 private:
  // (For the parameters' vectors and the points alike.)
  template <typename V>
  static bool finite3(const V& v) {
    return is_finite(v.x()) && is_finite(v.y()) && is_finite(v.z());
  }

  [[noreturn]] void refuse(const std::string& what) const {
    throw std::invalid_argument(std::string("hamilton::") + who_ + ": " + what);
  }

  Matrix3 rotation(const Quaternion<P>& rot, const char* name) const {
    const P norm = rot.norm();
    if (!(is_finite(norm) && abs_value(P(norm - P(1))) <= P(1) / P(1000))) {
      std::ostringstream os;
      os.precision(17);
      os << "the " << name << " (" << rot.w() << ", " << rot.x() << ", " << rot.y() << ", " << rot.z()
         << ") is not a unit quaternion";
      refuse(os.str());
    }
    return Matrix3(to_rotation_matrix(Quaternion<P>(rot / norm)));
  }

  [[noreturn]] void fail(std::size_t i, const std::string& what, bool range) const {
    std::ostringstream os;
    os.precision(17);
    os << "hamilton::" << who_ << ": point " << index_offset_ + i << " (time " << times_[i] << "): " << what;
    if (range) throw std::out_of_range(os.str());
    throw std::invalid_argument(os.str());
  }

  [[noreturn]] void refuse_point(std::size_t base, std::size_t j) const {
    const Point* pts = points_ + base;
    std::ostringstream os;
    os.precision(17);
    os << "the point is not finite (" << pts[j].x() << ", " << pts[j].y() << ", " << pts[j].z() << ")";
    fail(base + j, os.str(), false);
  }

  // The sampled poses, for the general form, allocated on first use.
  void allocate_poses() {
    if (q_.empty()) {
      q_.resize(std::min(n_, chunk));
      r_.resize(std::min(n_, chunk));
    }
  }

  // The chunk's INS times: the sensor's, shifted into a buffer unless the offset is zero.
  const Time* chunk_times(std::size_t base, std::size_t m) {
    const Time offset = g_.time_offset;
    if (offset == Time(0)) return times_ + base;
    if (shifted_.empty()) shifted_.resize(std::min(n_, chunk));
    Time* HAMILTON_RESTRICT shifted = shifted_.data();
    const Time* HAMILTON_RESTRICT sensor_times = times_ + base;
    dispatched([&, m, offset]() HAMILTON_LAMBDA_INLINE {
      for (std::size_t j = 0; j < m; ++j) shifted[j] = Time(sensor_times[j] + offset);
    });
    return shifted_.data();
  }

  // The next chunk's times, requested now: read in a burst at its start, after a loop that
  // streams points and outputs, they would arrive one miss at a time.
  void prefetch_next_times(std::size_t base) const {
#if defined(__GNUC__)
    if (base + chunk < n_) {
      const char* next = reinterpret_cast<const char*>(times_ + base + chunk);
      const std::size_t bytes = std::min(chunk, n_ - base - chunk) * sizeof(Time);
      for (std::size_t b = 0; b < bytes; b += 64) __builtin_prefetch(next + b);
    }
#else
    (void)base;
#endif
  }

  // The equation on outputs [first, first + count) of the chunk at base from the attitudes
  // and positions sampled into q_ and r_: the general form (any order of times, any scalars,
  // the inverse, segments beyond the fused loop's series).
  void equation(std::size_t base, std::size_t first, std::size_t count) const {
    const Point* HAMILTON_RESTRICT pts = points_ + base;
    Output* HAMILTON_RESTRICT o = out_ + base;
    const Quaternion<T>* HAMILTON_RESTRICT qs = q_.data();
    const Position* HAMILTON_RESTRICT rs = r_.data();
    // R_s^b and R_n^m, the lever arm and the origin by value for the loop.
    const Matrix3& B = boresight_;
    const Matrix3& N = navigation_to_mapping_;
    const P b00 = B(0, 0), b01 = B(0, 1), b02 = B(0, 2), b10 = B(1, 0), b11 = B(1, 1), b12 = B(1, 2), b20 = B(2, 0),
            b21 = B(2, 1), b22 = B(2, 2);
    const P n00 = N(0, 0), n01 = N(0, 1), n02 = N(0, 2), n10 = N(1, 0), n11 = N(1, 1), n12 = N(1, 2), n20 = N(2, 0),
            n21 = N(2, 1), n22 = N(2, 2);
    const P ax = g_.lever_arm.x(), ay = g_.lever_arm.y(), az = g_.lever_arm.z();
    const P ox = g_.origin.x(), oy = g_.origin.y(), oz = g_.origin.z();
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
          o[j] = Output(x, y, z);
        } else {
          o[j] = Output(narrow_to<Q>(x), narrow_to<Q>(y), narrow_to<Q>(z));
        }
      }
    });
  }

  // The general form on [first, first + count) of a chunk whose times have passed the checks;
  // whether one of its points is not finite.
  bool general_run(std::size_t base, const Time* ts, std::size_t first, std::size_t count) {
    allocate_poses();
    trajectory_.sample_checked(ts + first, count, q_.data() + first, r_.data() + first, QueryScan{true, true});
    equation(base, first, count);
    bool bad = false;
    for (std::size_t j = first; j < first + count; ++j) bad = bad || !finite3(points_[base + j]);
    return bad;
  }

  // The fused loop's segment, set up once for all the chunks that fall in it: its class (0:
  // beyond the series, the general form; 1: θ ≤ 0.3; 2: θ ≤ 0.01) and constants.
  void select_segment(std::size_t k) {
    if (k == fused_k_) return;
    fused_k_ = k;
    const auto seg = trajectory_.segment(k);
    const P bound = scaled_norm(seg.a) + scaled_norm(seg.b) + scaled_norm(seg.c);
    fused_class_ = !(bound <= P(0.3)) ? 0 : bound <= P(0.01) ? 2 : 1;
    if (fused_class_ == 0) return;
    const Matrix3 NR = navigation_to_mapping_ * to_rotation_matrix(seg.attitude);
    const Matrix3 M = NR * boresight_;
    const Position l = NR * g_.lever_arm, ra = NR * seg.a, rb = NR * seg.b, rc = NR * seg.c;
    fused_.t0 = seg.start;
    fused_.inv = seg.inverse_duration;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) fused_.m[3 * i + j] = M(i, j);
      fused_.l[i] = l(i);
      fused_.ra[i] = ra(i);
      fused_.rb[i] = rb(i);
      fused_.rc[i] = rc(i);
      fused_.pa[i] = seg.c3(i);
      fused_.pb[i] = seg.c2(i);
      fused_.pc[i] = seg.c1(i);
      fused_.base[i] = seg.position(i) - g_.origin(i);
    }
  }

  // A chunk of sorted times inside the span: the fused loop per segment run. Points are
  // checked in the loop that reads them (the times have passed): the first non-finite one
  // is refused after the chunk, whose outputs are then partly written.
  void fused_chunk(std::size_t base, std::size_t m, const Time* ts) {
    // The points and outputs as flat arrays of 3m scalars (a fixed-size Eigen vector is its
    // three scalars, no padding): contiguous loops, where ones over the vectors' x, y and z
    // at stride 3 had vectorised by gathers.
    static_assert(sizeof(Point) == 3 * sizeof(S), "Eigen::Matrix<S, 3, 1> is three scalars");
    static_assert(sizeof(Output) == 3 * sizeof(Q), "Eigen::Matrix<Q, 3, 1> is three scalars");
    const S* HAMILTON_RESTRICT flat = points_[base].data();
    Q* HAMILTON_RESTRICT flat_out = out_[base].data();
    bool bad = false;
    const std::size_t rest = for_each_segment_run(
        trajectory_.times(), ts, 0, m, [&](std::size_t k, std::size_t first, std::size_t count) {
          if (count == 0) return;
          select_segment(k);
          if (fused_class_ == 0) {
            bad = general_run(base, ts, first, count) || bad;
            return;
          }
          const std::size_t ahead = n_ - (base + first);
          const bool b = fused_class_ == 2 ? fused_forward_run<true>(fused_, ts + first, flat + 3 * first,
                                                                     flat_out + 3 * first, count, ahead)
                                           : fused_forward_run<false>(fused_, ts + first, flat + 3 * first,
                                                                      flat_out + 3 * first, count, ahead);
          bad = bad || b;
        });
    if (rest < m) bad = general_run(base, ts, rest, m - rest) || bad;  // the end time
    if (bad) {
      for (std::size_t j = 0; j < m; ++j) {
        if (!finite3(points_[base + j])) refuse_point(base, j);
      }
    }
  }

  // The index in the chunk of its first non-finite point, m if none (a flag per non-finite
  // component, as wide as the points' scalar, so that the loop vectorises).
  std::size_t first_non_finite_point(std::size_t base, std::size_t m) const {
    using Flag = std::conditional_t<sizeof(S) == 8, std::uint64_t, std::uint32_t>;
    const S* HAMILTON_RESTRICT flat = points_[base].data();
    Flag not_finite = 0;
    dispatched([&, m, flat]() HAMILTON_LAMBDA_INLINE {
      Flag f = 0;
      for (std::size_t k = 0; k < 3 * m; ++k) f |= static_cast<Flag>(!is_finite(flat[k]));
      not_finite = f;
    });
    std::size_t bad_point = m;
    if (not_finite != 0) {
      for (bad_point = 0; bad_point < m; ++bad_point) {
        if (!finite3(points_[base + bad_point])) break;
      }
    }
    return bad_point;
  }

  // The times before the first bad point: inside the span, or what the trajectory's
  // extrapolation says of them (the first offender thrown).
  void check_times(std::size_t base, std::size_t count, const Time* ts) const {
    for (std::size_t j = 0; j < count; ++j) {
      if (is_nan(times_[base + j])) fail(base + j, "the time is NaN", false);
      if (is_nan(ts[j])) fail(base + j, "the time plus the offset is NaN", false);
      if (ts[j] >= trajectory_.start_time() && ts[j] <= trajectory_.end_time()) continue;
      std::ostringstream os;
      os.precision(17);
      os << "INS time " << ts[j] << " is outside the trajectory's span [" << trajectory_.start_time() << ", "
         << trajectory_.end_time() << "]";
      if (trajectory_.extrapolation() == Extrapolation::none) fail(base + j, os.str() + " and it does not extrapolate", true);
      try {
        (void)trajectory_.position(ts[j]);  // constant_velocity refuses a time too far out
      } catch (const std::out_of_range& e) {
        fail(base + j, e.what(), true);
      }
    }
  }

  // Any other chunk: points and times checked, the trajectory sampled, then the equation.
  void general_chunk(std::size_t base, std::size_t m, const Time* ts, const QueryScan& scan) {
    const std::size_t bad_point = first_non_finite_point(base, m);
    if (!scan.inside) check_times(base, std::min(m, bad_point), ts);
    if (bad_point < m) refuse_point(base, bad_point);
    // (Checked above, so the trajectory does not scan the times again.)
    allocate_poses();
    trajectory_.sample_checked(ts, m, q_.data(), r_.data(), scan);
    equation(base, 0, m);
  }

  const char* who_;
  const Trajectory& trajectory_;
  const G& g_;
  const Time* times_;
  const Point* points_;
  std::size_t n_;
  Output* out_;
  Matrix3 boresight_;              // R_s^b
  Matrix3 navigation_to_mapping_;  // R_n^m
  std::vector<Time> shifted_;      // the chunk's INS times, where the offset is not zero
  std::vector<Quaternion<T>> q_;   // the sampled poses, for the general form
  std::vector<Position> r_;
  std::size_t index_offset_;
  std::size_t fused_k_ = static_cast<std::size_t>(-1);
  int fused_class_ = 0;
  FusedSegment fused_{};
};

/// Runs the batch (see GeoreferenceBatch).
template <bool inverse, typename Trajectory, typename G, typename S, typename Q>
void georeference_batch(const char* who, const Trajectory& trajectory, const G& g,
                        const typename Trajectory::TimeType* times, const Eigen::Matrix<S, 3, 1>* points, std::size_t n,
                        Eigen::Matrix<Q, 3, 1>* out) {
  GeoreferenceBatch<inverse, Trajectory, G, S, Q>(who, trajectory, g, times, points, n, out).run();
}

/// The batch on up to threads.count threads: ranges of whole chunks (core/parallel.hpp), each
/// run as the serial batch runs its chunks, so the same results bit for bit; an exception is
/// the serial form's (the lowest range's first offender), but outputs of any range may have
/// been written by then.
template <bool inverse, typename Trajectory, typename G, typename S, typename Q>
void georeference_batch(Threads threads, const char* who, const Trajectory& trajectory, const G& g,
                        const typename Trajectory::TimeType* times, const Eigen::Matrix<S, 3, 1>* points, std::size_t n,
                        Eigen::Matrix<Q, 3, 1>* out) {
  using Batch = GeoreferenceBatch<inverse, Trajectory, G, S, Q>;
  parallel_ranges(threads, n, Batch::chunk, [&](std::size_t f, std::size_t m) {
    Batch(who, trajectory, g, times + f, points + f, m, out + f, f).run();
  });
}

}  // namespace detail
}  // namespace hamilton
