// hamilton/kernels/from_rotation_matrix_batch_avx2.hpp — batch::from_rotation_matrix on AVX2:
// detail::quaternion_from_entries (rotation_matrix.hpp) across four double or eight float
// matrices at a time, one lane each, its selects as blends, so no branch whatever the order
// of the inputs. Each lane performs the plain code's operations in its order (the sums of
// the diagonal, the comparisons that choose the option, √(1 + t_k), 1 / (2 root), the
// products by it, the sign rule as a product by ±1), so the results are from_rotation_matrix's
// bit for bit (tests/test_batch.cpp). Why: the plain code's selects compile into branches,
// which a loop of from_rotation_matrix() takes at 4 ns per matrix where the predictor has
// learnt them (1024 matrices repeated) and 23 ns where it cannot (65536 in no particular
// order); GCC's vectorisation of the batch's loop kept the branches.
//
// Compiled where the build targets AVX2 and FMA, or as a clone for run-time dispatch
// (HAMILTON_AVX2_KERNELS, core/config.hpp); the AVX-512 level runs it too. GCC and Clang.
#pragma once

#include <hamilton/core/config.hpp>

#include <cstddef>

#if HAMILTON_AVX2_KERNELS
#include <immintrin.h>

namespace hamilton {
namespace detail {
namespace avx2_from_matrix {

/// The register of a scalar's lanes (a specialisation, not std::conditional: GCC drops a
/// vector type's attributes in a template argument, and says so).
template <typename S>
struct Register;
template <>
struct Register<double> {
  using type = __m256d;
};
template <>
struct Register<float> {
  using type = __m256;
};

/// The lane-wise operations, on __m256d (four doubles) and __m256 (eight floats).
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d add(__m256d a, __m256d b) { return _mm256_add_pd(a, b); }
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256 add(__m256 a, __m256 b) { return _mm256_add_ps(a, b); }
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d sub(__m256d a, __m256d b) { return _mm256_sub_pd(a, b); }
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256 sub(__m256 a, __m256 b) { return _mm256_sub_ps(a, b); }
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d mul(__m256d a, __m256d b) { return _mm256_mul_pd(a, b); }
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256 mul(__m256 a, __m256 b) { return _mm256_mul_ps(a, b); }
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d div(__m256d a, __m256d b) { return _mm256_div_pd(a, b); }
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256 div(__m256 a, __m256 b) { return _mm256_div_ps(a, b); }
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d root(__m256d a) { return _mm256_sqrt_pd(a); }
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256 root(__m256 a) { return _mm256_sqrt_ps(a); }
/// m ? b : a, lane by lane (m all ones or all zeros).
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d pick(__m256d m, __m256d b, __m256d a) {
  return _mm256_blendv_pd(a, b, m);
}
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256 pick(__m256 m, __m256 b, __m256 a) {
  return _mm256_blendv_ps(a, b, m);
}
/// a > b, a != b (true for NaN, as the plain code's !=), a < b.
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d greater(__m256d a, __m256d b) {
  return _mm256_cmp_pd(a, b, _CMP_GT_OQ);
}
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256 greater(__m256 a, __m256 b) {
  return _mm256_cmp_ps(a, b, _CMP_GT_OQ);
}
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d not_equal(__m256d a, __m256d b) {
  return _mm256_cmp_pd(a, b, _CMP_NEQ_UQ);
}
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256 not_equal(__m256 a, __m256 b) {
  return _mm256_cmp_ps(a, b, _CMP_NEQ_UQ);
}
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d less(__m256d a, __m256d b) {
  return _mm256_cmp_pd(a, b, _CMP_LT_OQ);
}
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256 less(__m256 a, __m256 b) {
  return _mm256_cmp_ps(a, b, _CMP_LT_OQ);
}
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d either(__m256d a, __m256d b) { return _mm256_or_pd(a, b); }
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256 either(__m256 a, __m256 b) { return _mm256_or_ps(a, b); }
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d both(__m256d a, __m256d b) { return _mm256_and_pd(a, b); }
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256 both(__m256 a, __m256 b) { return _mm256_and_ps(a, b); }
/// a and not b.
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d but_not(__m256d a, __m256d b) {
  return _mm256_andnot_pd(b, a);
}
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256 but_not(__m256 a, __m256 b) { return _mm256_andnot_ps(b, a); }
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d splat(double x, __m256d) { return _mm256_set1_pd(x); }
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256 splat(float x, __m256) { return _mm256_set1_ps(x); }
/// −a, exactly (the sign bit flipped, as the plain code's unary minus).
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d negate(__m256d a) {
  return _mm256_xor_pd(a, _mm256_castsi256_pd(_mm256_set1_epi64x(static_cast<long long>(0x8000000000000000ull))));
}
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256 negate(__m256 a) {
  return _mm256_xor_ps(a, _mm256_castsi256_ps(_mm256_set1_epi32(static_cast<int>(0x80000000u))));
}

/// Entry e (column-major, m[3c + r] = R(r, c)) of the lanes' matrices m, m + 9, m + 18, ….
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256d entry(const double* m, int e, __m256d) {
  return _mm256_setr_pd(m[e], m[e + 9], m[e + 18], m[e + 27]);
}
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) __m256 entry(const float* m, int e, __m256) {
  return _mm256_setr_ps(m[e], m[e + 9], m[e + 18], m[e + 27], m[e + 36], m[e + 45], m[e + 54], m[e + 63]);
}

/// The lanes' quaternions (w, x, y, z registers) stored in order as 4 scalars each.
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) void store(double* o, __m256d w, __m256d x, __m256d y, __m256d z) {
  const __m256d wx02 = _mm256_unpacklo_pd(w, x), wx13 = _mm256_unpackhi_pd(w, x);  // w0 x0 | w2 x2, w1 x1 | w3 x3
  const __m256d yz02 = _mm256_unpacklo_pd(y, z), yz13 = _mm256_unpackhi_pd(y, z);
  _mm256_storeu_pd(o, _mm256_permute2f128_pd(wx02, yz02, 0x20));
  _mm256_storeu_pd(o + 4, _mm256_permute2f128_pd(wx13, yz13, 0x20));
  _mm256_storeu_pd(o + 8, _mm256_permute2f128_pd(wx02, yz02, 0x31));
  _mm256_storeu_pd(o + 12, _mm256_permute2f128_pd(wx13, yz13, 0x31));
}
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) void store(float* o, __m256 w, __m256 x, __m256 y, __m256 z) {
  // Within each 128-bit half, the 4 × 4 transpose of (w, x, y, z) of four elements.
  const __m256 wx_lo = _mm256_unpacklo_ps(w, x), wx_hi = _mm256_unpackhi_ps(w, x);  // w0 x0 w1 x1, w2 x2 w3 x3
  const __m256 yz_lo = _mm256_unpacklo_ps(y, z), yz_hi = _mm256_unpackhi_ps(y, z);
  const __m256 q0 = _mm256_shuffle_ps(wx_lo, yz_lo, 0x44), q1 = _mm256_shuffle_ps(wx_lo, yz_lo, 0xEE);
  const __m256 q2 = _mm256_shuffle_ps(wx_hi, yz_hi, 0x44), q3 = _mm256_shuffle_ps(wx_hi, yz_hi, 0xEE);
  _mm256_storeu_ps(o, _mm256_permute2f128_ps(q0, q1, 0x20));
  _mm256_storeu_ps(o + 8, _mm256_permute2f128_ps(q2, q3, 0x20));
  _mm256_storeu_ps(o + 16, _mm256_permute2f128_ps(q0, q1, 0x31));
  _mm256_storeu_ps(o + 24, _mm256_permute2f128_ps(q2, q3, 0x31));
}

/// The quaternions of the lanes' matrices m (9 scalars each) into o (4 each): quaternion_from_entries,
/// lane by lane.
template <typename S>
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) void lanes(const S* m, S* o) {
  using V = typename Register<S>::type;
  const V like = V();
  const V r00 = entry(m, 0, like), r10 = entry(m, 1, like), r20 = entry(m, 2, like);
  const V r01 = entry(m, 3, like), r11 = entry(m, 4, like), r21 = entry(m, 5, like);
  const V r02 = entry(m, 6, like), r12 = entry(m, 7, like), r22 = entry(m, 8, like);
  const V t0 = add(add(r00, r11), r22);
  const V t1 = sub(sub(r00, r11), r22);
  const V t2 = sub(sub(r11, r00), r22);
  const V t3 = add(sub(negate(r00), r11), r22);
  const V b01 = greater(t1, t0);
  const V t01 = pick(b01, t1, t0);
  const V b23 = greater(t3, t2);
  const V t23 = pick(b23, t3, t2);
  const V hi = greater(t23, t01);
  const V tk = pick(hi, t23, t01);
  const V rt = root(add(splat(S(1), like), tk));
  const V qk = div(rt, splat(S(2), like));
  const V f = div(splat(S(1), like), mul(splat(S(2), like), rt));
  const V wx4 = sub(r21, r12), wy4 = sub(r02, r20), wz4 = sub(r10, r01);
  const V xy4 = add(r01, r10), xz4 = add(r02, r20), yz4 = add(r12, r21);
  // The option k as lane masks: 0 (neither hi nor b01), 1 (b01, not hi), 2 (hi, not b23), 3.
  const V is1 = but_not(b01, hi), is2 = but_not(hi, b23), is3 = both(hi, b23);
  const V not0 = either(hi, b01);
  const V w0 = pick(not0, mul(f, pick(is1, wx4, pick(is2, wy4, wz4))), qk);
  const V x0 = pick(is1, qk, mul(f, pick(not0, pick(is2, xy4, xz4), wx4)));
  const V y0 = pick(is2, qk, mul(f, pick(not0, pick(is1, xy4, yz4), wy4)));
  const V z0 = pick(is3, qk, mul(f, pick(not0, pick(is1, xz4, yz4), wz4)));
  const V zero = splat(S(0), like);
  const V lead = pick(not_equal(w0, zero), w0, pick(not_equal(x0, zero), x0, pick(not_equal(y0, zero), y0, z0)));
  const V sign = pick(less(lead, zero), splat(S(-1), like), splat(S(1), like));
  store(o, mul(sign, w0), mul(sign, x0), mul(sign, y0), mul(sign, z0));
}

/// The first n − n mod L of n matrices m (9 scalars each, column-major) into quaternions o (4
/// scalars each), L = 4 (double) or 8 (float); returns how many.
template <typename S>
HAMILTON_AVX2_KERNEL __attribute__((noinline)) std::size_t run(const S* m, std::size_t n, S* o) {
  constexpr std::size_t L = 32 / sizeof(S);
  std::size_t j = 0;
  for (; j + L <= n; j += L) lanes(m + 9 * j, o + 4 * j);
  return j;
}

}  // namespace avx2_from_matrix
}  // namespace detail
}  // namespace hamilton

#endif  // HAMILTON_AVX2_KERNELS
