// hamilton/kernels/fused_segment.hpp — the constants of georeference.hpp's fused loop for one
// segment of a trajectory, shared by the plain loop and the AVX-512 kernel.
#pragma once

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
