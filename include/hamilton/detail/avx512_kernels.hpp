// hamilton/detail/avx512_kernels.hpp — hand-vectorised kernels, where what the compiler makes
// of the plain C++ leaves hamilton slower than it should be. Compiled only for AVX-512
// targets (-march=native on such a CPU, or -mavx512f -mavx512vl -mfma); elsewhere the
// callers use their plain code. Each kernel computes the plain code's formula; results
// differ from it only where the compiler contracts a multiply and an add into an FMA
// differently (≤ 1 eps, tested by the *_native tests); quaternion_from_matrix performs the
// plain code's operations exactly and is bit-identical to it.
//  - multiply8 (batch::multiply, double): eight products in separate w, x, y, z registers.
//  - quaternion_from_matrix (from_rotation_matrix, double and float): the four-option
//    extraction without branches, in one vector register.
#pragma once

#if defined(__AVX512F__) && (defined(__GNUC__) || defined(__clang__))  // GCC and Clang builtins below
#include <hamilton/detail/avx2_kernels.hpp>

#include <immintrin.h>

#include <cstdint>

#define HAMILTON_HAVE_AVX512_KERNELS 1

namespace hamilton {
namespace detail {
namespace avx512 {

/// vunpcklpd / vunpckhpd. (The zero-masked forms with a full mask compile to the same
/// instruction; GCC 12's plain _mm512_unpack*_pd trip -Wmaybe-uninitialized in its own
/// header, GCC bug 105593.)
inline __m512d unpack_low(__m512d a, __m512d b) { return _mm512_maskz_unpacklo_pd(0xFF, a, b); }
inline __m512d unpack_high(__m512d a, __m512d b) { return _mm512_maskz_unpackhi_pd(0xFF, a, b); }

/// Eight double quaternions (w, x, y, z each, 32 bytes, contiguous) from p into four
/// registers of eight w, x, y and z. The lanes come out in the order 0 2 1 3 4 6 5 7;
/// store_quaternions8 undoes exactly that order.
inline void load_quaternions8(const double* p, __m512d& w, __m512d& x, __m512d& y, __m512d& z) {
  const __m512d a0 = _mm512_loadu_pd(p), a1 = _mm512_loadu_pd(p + 8);
  const __m512d a2 = _mm512_loadu_pd(p + 16), a3 = _mm512_loadu_pd(p + 24);
  // (w0 w2 y0 y2 w1 w3 y1 y3), (x0 x2 z0 z2 x1 x3 z1 z3), and the same for quaternions 4-7.
  const __m512d t0 = unpack_low(a0, a1), t1 = unpack_high(a0, a1);
  const __m512d t2 = unpack_low(a2, a3), t3 = unpack_high(a2, a3);
  const __m512i even = _mm512_setr_epi64(0, 1, 4, 5, 8, 9, 12, 13);
  const __m512i odd = _mm512_setr_epi64(2, 3, 6, 7, 10, 11, 14, 15);
  w = _mm512_permutex2var_pd(t0, even, t2);
  y = _mm512_permutex2var_pd(t0, odd, t2);
  x = _mm512_permutex2var_pd(t1, even, t3);
  z = _mm512_permutex2var_pd(t1, odd, t3);
}

/// The inverse of load_quaternions8.
inline void store_quaternions8(double* p, __m512d w, __m512d x, __m512d y, __m512d z) {
  const __m512i low = _mm512_setr_epi64(0, 1, 8, 9, 2, 3, 10, 11);
  const __m512i high = _mm512_setr_epi64(4, 5, 12, 13, 6, 7, 14, 15);
  const __m512d t0 = _mm512_permutex2var_pd(w, low, y), t2 = _mm512_permutex2var_pd(w, high, y);
  const __m512d t1 = _mm512_permutex2var_pd(x, low, z), t3 = _mm512_permutex2var_pd(x, high, z);
  _mm512_storeu_pd(p, unpack_low(t0, t1));
  _mm512_storeu_pd(p + 8, unpack_high(t0, t1));
  _mm512_storeu_pd(p + 16, unpack_low(t2, t3));
  _mm512_storeu_pd(p + 24, unpack_high(t2, t3));
}

/// out[i] = a[i] b[i] for eight double quaternions: the Hamilton product of
/// Quaternion::operator*, each component a0·b_k followed by the other three terms in the
/// operator's order.
inline void multiply8(const double* a, const double* b, double* out) {
  __m512d aw, ax, ay, az, bw, bx, by, bz;
  load_quaternions8(a, aw, ax, ay, az);
  load_quaternions8(b, bw, bx, by, bz);
  __m512d w = _mm512_mul_pd(aw, bw);
  w = _mm512_fnmadd_pd(ax, bx, w);
  w = _mm512_fnmadd_pd(ay, by, w);
  w = _mm512_fnmadd_pd(az, bz, w);
  __m512d x = _mm512_mul_pd(aw, bx);
  x = _mm512_fmadd_pd(ax, bw, x);
  x = _mm512_fmadd_pd(ay, bz, x);
  x = _mm512_fnmadd_pd(az, by, x);
  __m512d y = _mm512_mul_pd(aw, by);
  y = _mm512_fnmadd_pd(ax, bz, y);
  y = _mm512_fmadd_pd(ay, bw, y);
  y = _mm512_fmadd_pd(az, bx, y);
  __m512d z = _mm512_mul_pd(aw, bz);
  z = _mm512_fmadd_pd(ax, by, z);
  z = _mm512_fnmadd_pd(ay, bx, z);
  z = _mm512_fmadd_pd(az, bw, z);
  store_quaternions8(out, w, x, y, z);
}

#if defined(__AVX512VL__) && defined(__FMA__) && HAMILTON_HAVE_AVX2_KERNELS
#define HAMILTON_HAVE_AVX512VL_KERNELS 1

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
#else
#define HAMILTON_HAVE_AVX512VL_KERNELS 0
#endif

}  // namespace avx512
}  // namespace detail
}  // namespace hamilton

#else
#define HAMILTON_HAVE_AVX512_KERNELS 0
#define HAMILTON_HAVE_AVX512VL_KERNELS 0
#endif
