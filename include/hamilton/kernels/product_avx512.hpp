// hamilton/kernels/product_avx512.hpp — batch::multiply for double in AVX-512 builds
// (-march=native on such a CPU, or -mavx512f -mfma): eight products in separate w, x, y, z
// registers, the formula of Quaternion::operator* with its multiply-adds contracted into FMA
// (≤ 1 eps from the plain loop, tests/test_batch.cpp's *_native build). Elsewhere batch.hpp
// uses its plain loop.
#pragma once

#include <hamilton/core/config.hpp>

#if HAMILTON_HAVE_AVX512_KERNELS
#include <immintrin.h>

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

}  // namespace avx512
}  // namespace detail
}  // namespace hamilton

#endif  // HAMILTON_HAVE_AVX512_KERNELS
