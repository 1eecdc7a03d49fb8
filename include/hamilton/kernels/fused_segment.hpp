// hamilton/kernels/fused_segment.hpp — the constants of georeference.hpp's fused loop for one
// segment of a trajectory, shared by the plain loop and the AVX-512 and AVX2 kernels, and the
// kernels' lane layer and formula, one text for both.
#pragma once

#include <algorithm>
#include <cstddef>

namespace hamilton {
namespace detail {

// The forward equation fused with the sampling of one segment of the trajectory, for
// double attitudes and times: on segment k, R_b^n(t) = R_k E(r(s)) with E(r) the rotation
// of the rotation vector r = ((a s + b) s + c) s (PoseSegment), and R E(r) = E(R r) R, so
//     r_m = (p_k − o) + Δp(s) + E(r_m(s)) u,   u = M r_s + l,
// with M = R_n^m R_k R_s^b, l = R_n^m R_k a_b and r_m(s) = R_n^m R_k r(s) (its cubic's
// coefficients rotated once per segment): per point one matrix-vector product, E by
// Rodrigues, u + (sin θ/θ) r_m × u + ((1 − cos θ)/θ²) r_m × (r_m × u), both coefficients
// Taylor series in θ² (no square root, division or branch), and the two cubics. Degree 2
// for θ ≤ 1/100 (tiny = true: 100 Hz keys turning 1 rad/s), 6 and 5 for θ ≤ 0.3: the first
// neglected term times θ or θ², as the terms it scales, is below 2^-55 of |u| (0.3) and
// 2^-58 (1/100). Any θ ≤ 0.3 of segment k bounded by |a| + |b| + |c|.
struct FusedSegment {
  double t0, inv;
  double m[9], l[3];            // M (row-major) and l
  double ra[3], rb[3], rc[3];   // r_m's cubic: s³, s², s coefficients
  double pa[3], pb[3], pc[3];   // Δp's cubic
  double base[3];               // p_k − o
};

}  // namespace detail
}  // namespace hamilton

/// The kernels' lane layer (kernels/georeference_avx512.hpp, kernels/georeference_avx2.hpp):
/// defines, in the namespace where it is expanded, with the kernel's target ATTRIBUTE,
/// Lanes<G> (G registers REGISTER: G groups of points, each operation applied to every group
/// before the next), lane(x, i) (group i of an operand: a register of Lanes, or a double
/// broadcast by SET1), and the operations fused_points uses, on Lanes or doubles: mul, add,
/// sub (MUL, ADD, SUB), fma (a b + c, FMADD) and fms (a b − c, FMSUB), each rounded once.
#define HAMILTON_DEFINE_FUSED_LANES(ATTRIBUTE, REGISTER, SET1, MUL, ADD, SUB, FMADD, FMSUB)                          \
  template <std::size_t G>                                                                                          \
  struct Lanes {                                                                                                    \
    REGISTER v[G];                                                                                                  \
  };                                                                                                                \
  template <std::size_t G>                                                                                          \
  ATTRIBUTE __attribute__((always_inline)) REGISTER lane(const Lanes<G>& x, std::size_t i) {                        \
    return x.v[i];                                                                                                  \
  }                                                                                                                 \
  ATTRIBUTE __attribute__((always_inline)) REGISTER lane(double x, std::size_t) { return SET1(x); }                 \
  template <typename X>                                                                                             \
  struct width_of {                                                                                                 \
    static constexpr std::size_t value = 0;                                                                         \
  };                                                                                                                \
  template <std::size_t G>                                                                                          \
  struct width_of<Lanes<G>> {                                                                                       \
    static constexpr std::size_t value = G;                                                                         \
  };                                                                                                                \
  template <typename... X>                                                                                          \
  inline constexpr std::size_t width = std::max({width_of<X>::value...});                                          \
  HAMILTON_FUSED_LANES_BINARY(ATTRIBUTE, mul, MUL)                                                                  \
  HAMILTON_FUSED_LANES_BINARY(ATTRIBUTE, add, ADD)                                                                  \
  HAMILTON_FUSED_LANES_BINARY(ATTRIBUTE, sub, SUB)                                                                  \
  HAMILTON_FUSED_LANES_TERNARY(ATTRIBUTE, fma, FMADD)                                                               \
  HAMILTON_FUSED_LANES_TERNARY(ATTRIBUTE, fms, FMSUB)
#define HAMILTON_FUSED_LANES_BINARY(ATTRIBUTE, name, intrinsic)                                                     \
  template <typename A, typename B, std::size_t G = width<A, B>>                                                    \
  ATTRIBUTE __attribute__((always_inline)) Lanes<G> name(A a, B b) {                                                \
    Lanes<G> r;                                                                                                     \
    for (std::size_t i = 0; i < G; ++i) r.v[i] = intrinsic(lane(a, i), lane(b, i));                                 \
    return r;                                                                                                       \
  }
#define HAMILTON_FUSED_LANES_TERNARY(ATTRIBUTE, name, intrinsic)                                                    \
  template <typename A, typename B, typename C, std::size_t G = width<A, B, C>>                                     \
  ATTRIBUTE __attribute__((always_inline)) Lanes<G> name(A a, B b, C c) {                                           \
    Lanes<G> r;                                                                                                     \
    for (std::size_t i = 0; i < G; ++i) r.v[i] = intrinsic(lane(a, i), lane(b, i), lane(c, i));                    \
    return r;                                                                                                       \
  }

/// The fused loop's formula on registers of points, for the kernels
/// (kernels/georeference_avx512.hpp, kernels/georeference_avx2.hpp): defines, in the namespace
/// where it is expanded, with the kernel's target ATTRIBUTE,
///     template <bool tiny, typename L>
///     void fused_points(const FusedSegment& k, const L& tv, const L& px, const L& py,
///                       const L& pz, L& X, L& Y, L& Z)
/// over that namespace's mul, add, sub, fma (a b + c) and fms (a b − c), whose operands are
/// registers L or doubles (broadcast): the plain loop's formula (fused_forward_run,
/// impl/georeference_batch.hpp) with each product that feeds a sum contracted into FMA. One
/// text for every kernel, written as a macro because a function with one target cannot
/// inline another target's intrinsics.
#define HAMILTON_DEFINE_FUSED_POINTS(ATTRIBUTE)                                                                     \
  template <bool tiny, typename L>                                                                                  \
  ATTRIBUTE __attribute__((always_inline)) void fused_points(const ::hamilton::detail::FusedSegment& k, const L& tv, \
                                                             const L& px, const L& py, const L& pz, L& X, L& Y,     \
                                                             L& Z) {                                                \
    const L s = mul(sub(tv, k.t0), k.inv);                                                                          \
    const L ux = fma(k.m[0], px, fma(k.m[1], py, fma(k.m[2], pz, k.l[0])));                                         \
    const L uy = fma(k.m[3], px, fma(k.m[4], py, fma(k.m[5], pz, k.l[1])));                                         \
    const L uz = fma(k.m[6], px, fma(k.m[7], py, fma(k.m[8], pz, k.l[2])));                                         \
    const L s2 = mul(s, s);                                                                                         \
    const L rx = fma(fma(k.ra[0], s, k.rb[0]), s2, mul(k.rc[0], s));                                                \
    const L ry = fma(fma(k.ra[1], s, k.rb[1]), s2, mul(k.rc[1], s));                                                \
    const L rz = fma(fma(k.ra[2], s, k.rb[2]), s2, mul(k.rc[2], s));                                                \
    const L z = fma(rx, rx, fma(ry, ry, mul(rz, rz)));                                                              \
    L sa, sb; /* sin θ/θ − 1, (1 − cos θ)/θ² */                                                                     \
    if constexpr (tiny) {                                                                                           \
      sa = mul(fma(z, 1.0 / 120.0, -1.0 / 6.0), z);                                                                 \
      sb = fma(mul(z, z), 1.0 / 720.0, fma(z, -1.0 / 24.0, 0.5));                                                   \
    } else {                                                                                                        \
      sa = fma(z, 1.0 / 6227020800.0, -1.0 / 39916800.0);                                                           \
      sa = fma(sa, z, 1.0 / 362880.0);                                                                              \
      sa = fma(sa, z, -1.0 / 5040.0);                                                                               \
      sa = fma(sa, z, 1.0 / 120.0);                                                                                 \
      sa = mul(fma(sa, z, -1.0 / 6.0), z);                                                                          \
      sb = fma(z, -1.0 / 479001600.0, 1.0 / 3628800.0);                                                             \
      sb = fma(sb, z, -1.0 / 40320.0);                                                                              \
      sb = fma(sb, z, 1.0 / 720.0);                                                                                 \
      sb = fma(sb, z, -1.0 / 24.0);                                                                                 \
      sb = fma(sb, z, 0.5);                                                                                         \
    }                                                                                                               \
    const L cx = fms(ry, uz, mul(rz, uy)), cy = fms(rz, ux, mul(rx, uz)), cz = fms(rx, uy, mul(ry, ux));            \
    const L dx = fms(ry, cz, mul(rz, cy)), dy = fms(rz, cx, mul(rx, cz)), dz = fms(rx, cy, mul(ry, cx));            \
    const L gx = add(cx, fma(fma(k.pa[0], s, k.pb[0]), s2, mul(k.pc[0], s)));                                       \
    const L gy = add(cy, fma(fma(k.pa[1], s, k.pb[1]), s2, mul(k.pc[1], s)));                                       \
    const L gz = add(cz, fma(fma(k.pa[2], s, k.pb[2]), s2, mul(k.pc[2], s)));                                       \
    const L hx = fma(sa, cx, mul(sb, dx)), hy = fma(sa, cy, mul(sb, dy)), hz = fma(sa, cz, mul(sb, dz));            \
    X = add(k.base[0], add(add(ux, gx), hx));                                                                       \
    Y = add(k.base[1], add(add(uy, gy), hy));                                                                       \
    Z = add(k.base[2], add(add(uz, gz), hz));                                                                       \
  }
