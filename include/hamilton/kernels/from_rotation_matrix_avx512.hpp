// hamilton/kernels/from_rotation_matrix_avx512.hpp — from_rotation_matrix (double and float)
// in AVX-512VL builds (-march=native on such a CPU, or -mavx512f -mavx512vl -mfma): the
// four-option extraction without branches, in one vector register, performing the plain
// code's operations exactly, so bit-identical to it (tests/test_rotation_matrix.cpp's
// *_native build). Elsewhere rotation_matrix.hpp takes the AVX2 kernel or its plain code.
#pragma once

#include <hamilton/core/config.hpp>

#if HAMILTON_HAVE_AVX512VL_KERNELS
#include <hamilton/kernels/from_rotation_matrix_avx2.hpp>

#include <immintrin.h>

#include <cstdint>

namespace hamilton {
namespace detail {
namespace avx512 {

// The diagonal, the choice of option and the last steps are the AVX2 kernel's
// (AVX-512F implies AVX2); only the lane permutations differ.
using avx2::finish_option;
using avx2::largest_option;

// from_rotation_matrix without branches. The plain code's selects become branches under GCC,
// which mispredict on rotations in no particular order: 2x Eigen's time once the inputs are
// too many for the branch predictor to have learnt them (65536 matrices: 20 ns against
// Eigen's 10.9), where this kernel takes 4 ns whatever the input. The method is the same:
//  - t = (t0, t1, t2, t3) = 4 (w², x², y², z²) − 1, from the diagonal, summed in the plain
//    code's order (bit-identical results on every path, see quaternion_from_entries);
//  - k = the first lane holding max t, the option with the largest component;
//  - the other three components are 4 q_k q_j / (4 q_k), from sums and differences of
//    opposite off-diagonal entries, picked for option k by a permutation from a table;
//    q_k = √(1 + max t) / 2; the sign rule w ≥ 0 as in the plain code.
// Input: the nine entries of a column-major 3×3 matrix, m[3c + r] = R(r, c).
// Output: w, x, y, z. Lane order of A and of the result: w, x, y, z.

/// For option k: which of D = (wx, wy, wz, 0) (indices 0-3) and S = (yz, xz, xy, ·)
/// (indices 4-7), the off-diagonal sums and differences, goes into lanes w, x, y, z; the
/// pivot's own lane takes D's 0 (finish_option puts q_k there).
alignas(32) inline constexpr std::int64_t from_matrix_lanes_d[4][4] = {
    {3, 0, 1, 2}, {0, 3, 6, 5}, {1, 6, 3, 4}, {2, 5, 4, 3}};
alignas(16) inline constexpr std::int32_t from_matrix_lanes_f[4][4] = {
    {3, 0, 1, 2}, {0, 3, 6, 5}, {1, 6, 3, 4}, {2, 5, 4, 3}};

inline void quaternion_from_matrix(const double* m, double* out) {
  // X = (m1 m2 m3 m4), Y = (m5 m6 m7 m8); U ± V = the off-diagonal differences and sums.
  const __m256d X = _mm256_loadu_pd(m + 1), Y = _mm256_loadu_pd(m + 5);
  const __m256d U = _mm256_permutex2var_pd(X, _mm256_setr_epi64x(4, 5, 0, 3), Y);  // m5 m6 m1 m4
  const __m256d V = _mm256_permutex2var_pd(X, _mm256_setr_epi64x(6, 1, 2, 3), Y);  // m7 m2 m3 m4
  const __m256d D = _mm256_sub_pd(U, V), S = _mm256_add_pd(U, V);
  unsigned k;
  const __m256d top = largest_option(m, k);
  const __m256d raw =
      _mm256_permutex2var_pd(D, _mm256_load_si256(reinterpret_cast<const __m256i*>(from_matrix_lanes_d[k])), S);
  finish_option(raw, top, k, out);
}

inline void quaternion_from_matrix(const float* m, float* out) {
  const __m128 X = _mm_loadu_ps(m + 1), Y = _mm_loadu_ps(m + 5);
  const __m128 U = _mm_permutex2var_ps(X, _mm_setr_epi32(4, 5, 0, 3), Y);
  const __m128 V = _mm_permutex2var_ps(X, _mm_setr_epi32(6, 1, 2, 3), Y);
  const __m128 D = _mm_sub_ps(U, V), S = _mm_add_ps(U, V);
  unsigned k;
  const __m128 top = largest_option(m, k);
  const __m128 raw =
      _mm_permutex2var_ps(D, _mm_load_si128(reinterpret_cast<const __m128i*>(from_matrix_lanes_f[k])), S);
  finish_option(raw, top, k, out);
}

}  // namespace avx512
}  // namespace detail
}  // namespace hamilton

#endif  // HAMILTON_HAVE_AVX512VL_KERNELS
