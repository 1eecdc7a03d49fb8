// hamilton/kernels/from_rotation_matrix_avx2.hpp — the branch-free from_rotation_matrix kernel of
// kernels/from_rotation_matrix_avx512.hpp for AVX2 + FMA targets without AVX-512VL (-march=native on
// Haswell … Zen 3, or -mavx2 -mfma). The same method and results; AVX2 has no two-source
// permute, so each lane choice takes two one-source permutes and a blend instead of one
// vpermt2pd. GCC and Clang only.
#pragma once

#include <hamilton/core/config.hpp>

#if HAMILTON_HAVE_AVX2_KERNELS
#include <hamilton/core/scalar.hpp>

#include <immintrin.h>

#include <cstdint>
#include <limits>


namespace hamilton {
namespace detail {
namespace avx2 {

// For option k (the pivot: 0 w, 1 x, 2 y, 3 z), lane by lane: the element of
// D = (wx, wy, wz, 0) or of S = (yz, xz, xy, ·) that goes there (see avx512_kernels.hpp), as
// a one-source permute of D, one of S, and a mask taking S. 32-bit indices, two per double.
alignas(32) inline constexpr std::int32_t from_d_index_d[4][8] = {
    {6, 7, 0, 1, 2, 3, 4, 5}, {0, 1, 6, 7, 0, 1, 0, 1}, {2, 3, 0, 1, 6, 7, 0, 1}, {4, 5, 0, 1, 0, 1, 6, 7}};
alignas(32) inline constexpr std::int32_t from_s_index_d[4][8] = {
    {0, 1, 0, 1, 0, 1, 0, 1}, {0, 1, 0, 1, 4, 5, 2, 3}, {0, 1, 4, 5, 0, 1, 0, 1}, {0, 1, 2, 3, 0, 1, 0, 1}};
alignas(32) inline constexpr std::int64_t take_s_d[4][4] = {{0, 0, 0, 0}, {0, 0, -1, -1}, {0, -1, 0, -1}, {0, -1, -1, 0}};
alignas(16) inline constexpr std::int32_t from_d_index_f[4][4] = {{3, 0, 1, 2}, {0, 3, 0, 0}, {1, 0, 3, 0}, {2, 0, 0, 3}};
alignas(16) inline constexpr std::int32_t from_s_index_f[4][4] = {{0, 0, 0, 0}, {0, 0, 2, 1}, {0, 2, 0, 0}, {0, 1, 0, 0}};
alignas(16) inline constexpr std::int32_t take_s_f[4][4] = {{0, 0, 0, 0}, {0, 0, -1, -1}, {0, -1, 0, -1}, {0, -1, -1, 0}};
/// All ones in lane k.
alignas(32) inline constexpr std::int64_t pivot_lane_d[4][4] = {
    {-1, 0, 0, 0}, {0, -1, 0, 0}, {0, 0, -1, 0}, {0, 0, 0, -1}};
alignas(16) inline constexpr std::int32_t pivot_lane_f[4][4] = {
    {-1, 0, 0, 0}, {0, -1, 0, 0}, {0, 0, -1, 0}, {0, 0, 0, -1}};

/// The index of the first set bit of a 4-bit lane mask; 0 for an empty mask (NaN input).
inline unsigned first_lane(int mask) {
  return static_cast<unsigned>(__builtin_ctz(static_cast<unsigned>(mask) | 16u)) & 3u;
}

// The steps both R -> q kernels (this one and the AVX-512 one) share. Lanes: w, x, y, z.

/// t = (t0, t1, t2, t3) from the diagonal, each (±r00 ± r11) ± r22 summed in the plain
/// code's order (the products by ±1 are exact, so each multiply-add rounds once, as the
/// plain code's add does); returns 1 + max t in every lane (= 4 q_k²) and sets k to the
/// first lane holding max t, the option with the largest component. The same operations as
/// detail::quaternion_from_entries, so the results are bit-identical to the plain code's.
HAMILTON_ALWAYS_INLINE __m256d largest_option(const double* m, unsigned& k) {
  __m256d t = _mm256_mul_pd(_mm256_broadcast_sd(m), _mm256_setr_pd(1, 1, -1, -1));
  t = _mm256_fmadd_pd(_mm256_broadcast_sd(m + 4), _mm256_setr_pd(1, -1, 1, -1), t);
  t = _mm256_fmadd_pd(_mm256_broadcast_sd(m + 8), _mm256_setr_pd(1, -1, -1, 1), t);
  __m256d top = _mm256_max_pd(t, _mm256_permute_pd(t, 0x5));
  top = _mm256_max_pd(top, _mm256_permute2f128_pd(top, top, 0x1));
  k = first_lane(_mm256_movemask_pd(_mm256_cmp_pd(t, top, _CMP_EQ_OQ)));
  return _mm256_add_pd(top, _mm256_set1_pd(1));
}

/// The sign rule on the four lanes (w, x, y, z) of a mask of non-zero (or NaN) lanes and a
/// mask of negative ones: flip every component when the first non-zero lane is negative.
inline bool flip_for_sign_rule(int nonzero, int negative) {
  const unsigned first = static_cast<unsigned>(__builtin_ctz(static_cast<unsigned>(nonzero) | 16u));
  return ((static_cast<unsigned>(negative) >> first) & 1u) != 0;
}

/// From option k's raw row (4 q_k q_j, 0 in the pivot's lane) and 1 + max t: q_k = √(1 + max t) / 2,
/// the others raw / (4 q_k), then the sign rule (the first non-zero component positive).
HAMILTON_ALWAYS_INLINE void finish_option(__m256d raw, __m256d top, unsigned k, double* out) {
  const __m256d pivot = _mm256_castsi256_pd(_mm256_load_si256(reinterpret_cast<const __m256i*>(pivot_lane_d[k])));
  const __m128d a = _mm256_castpd256_pd128(top);
  const __m128d root = _mm_sqrt_sd(a, a);                              // 2 |q_k|
  const __m128d f = _mm_div_sd(_mm_set_sd(1), _mm_add_sd(root, root));  // 1 / (4 q_k)
  const __m256d qk = _mm256_broadcastsd_pd(_mm_mul_sd(root, _mm_set_sd(0.5)));
  const __m256d q = _mm256_blendv_pd(_mm256_mul_pd(raw, _mm256_broadcastsd_pd(f)), qk, pivot);
  const __m256d zero = _mm256_setzero_pd();
  const bool flip = flip_for_sign_rule(_mm256_movemask_pd(_mm256_cmp_pd(q, zero, _CMP_NEQ_UQ)),
                                       _mm256_movemask_pd(_mm256_cmp_pd(q, zero, _CMP_LT_OQ)));
  // The sign bits as an integer constant: -ffast-math (no signed zeros) may treat −0.0 as 0.
  const __m256i sign_bits = _mm256_set1_epi64x(flip ? std::numeric_limits<std::int64_t>::min() : 0);
  _mm256_storeu_pd(out, _mm256_xor_pd(q, _mm256_castsi256_pd(sign_bits)));
}

HAMILTON_ALWAYS_INLINE __m128 largest_option(const float* m, unsigned& k) {
  __m128 t = _mm_mul_ps(_mm_broadcast_ss(m), _mm_setr_ps(1, 1, -1, -1));
  t = _mm_fmadd_ps(_mm_broadcast_ss(m + 4), _mm_setr_ps(1, -1, 1, -1), t);
  t = _mm_fmadd_ps(_mm_broadcast_ss(m + 8), _mm_setr_ps(1, -1, -1, 1), t);
  __m128 top = _mm_max_ps(t, _mm_permute_ps(t, 0xB1));
  top = _mm_max_ps(top, _mm_permute_ps(top, 0x4E));
  k = first_lane(_mm_movemask_ps(_mm_cmp_ps(t, top, _CMP_EQ_OQ)));
  return _mm_add_ps(top, _mm_set1_ps(1));
}

HAMILTON_ALWAYS_INLINE void finish_option(__m128 raw, __m128 top, unsigned k, float* out) {
  const __m128 pivot = _mm_castsi128_ps(_mm_load_si128(reinterpret_cast<const __m128i*>(pivot_lane_f[k])));
  const __m128 root = _mm_sqrt_ss(top);
  const __m128 f = _mm_div_ss(_mm_set_ss(1), _mm_add_ss(root, root));
  const __m128 qk = _mm_permute_ps(_mm_mul_ss(root, _mm_set_ss(0.5f)), 0);
  const __m128 q = _mm_blendv_ps(_mm_mul_ps(raw, _mm_permute_ps(f, 0)), qk, pivot);
  const __m128 zero = _mm_setzero_ps();
  const bool flip = flip_for_sign_rule(_mm_movemask_ps(_mm_cmp_ps(q, zero, _CMP_NEQ_UQ)),
                                       _mm_movemask_ps(_mm_cmp_ps(q, zero, _CMP_LT_OQ)));
  const __m128i sign_bits = _mm_set1_epi32(flip ? std::numeric_limits<std::int32_t>::min() : 0);
  _mm_storeu_ps(out, _mm_xor_ps(q, _mm_castsi128_ps(sign_bits)));
}

inline void quaternion_from_matrix(const double* m, double* out) {
  // X = (m1 m2 m3 m4), Y = (m5 m6 m7 m8); U = (m5 m6 m1 m4), V = (m7 m2 m3 m4).
  const __m256d X = _mm256_loadu_pd(m + 1), Y = _mm256_loadu_pd(m + 5);
  const __m256d U = _mm256_blend_pd(Y, _mm256_permute4x64_pd(X, 0xC0), 0xC);  // X lanes (0, 0, 0, 3)
  const __m256d V = _mm256_blend_pd(X, _mm256_permute4x64_pd(Y, 0x02), 0x1);  // Y lane 2 first
  const __m256d D = _mm256_sub_pd(U, V), S = _mm256_add_pd(U, V);
  unsigned k;
  const __m256d top = largest_option(m, k);
  const auto load = [](const void* p) { return _mm256_load_si256(static_cast<const __m256i*>(p)); };
  const __m256d from_d = _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(D), load(from_d_index_d[k])));
  const __m256d from_s = _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(S), load(from_s_index_d[k])));
  finish_option(_mm256_blendv_pd(from_d, from_s, _mm256_castsi256_pd(load(take_s_d[k]))), top, k, out);
}

inline void quaternion_from_matrix(const float* m, float* out) {
  const __m128 X = _mm_loadu_ps(m + 1), Y = _mm_loadu_ps(m + 5);
  const __m128 U = _mm_blend_ps(Y, _mm_permute_ps(X, 0xC0), 0xC);
  const __m128 V = _mm_blend_ps(X, _mm_permute_ps(Y, 0x02), 0x1);
  const __m128 D = _mm_sub_ps(U, V), S = _mm_add_ps(U, V);
  unsigned k;
  const __m128 top = largest_option(m, k);
  const auto load = [](const void* p) { return _mm_load_si128(static_cast<const __m128i*>(p)); };
  const __m128 from_d = _mm_permutevar_ps(D, load(from_d_index_f[k]));
  const __m128 from_s = _mm_permutevar_ps(S, load(from_s_index_f[k]));
  finish_option(_mm_blendv_ps(from_d, from_s, _mm_castsi128_ps(load(take_s_f[k]))), top, k, out);
}

}  // namespace avx2
}  // namespace detail
}  // namespace hamilton

#endif  // HAMILTON_HAVE_AVX2_KERNELS
