// hamilton/kernels/rotation_matrix_sse2.hpp — q → |q|² R(q/|q|) for one double quaternion
// in baseline x86-64 builds (SSE2 without AVX, HAMILTON_SSE_PRODUCT in core/config.hpp): the
// operations of rotation_matrix.hpp's scalar form in pairs of lanes.
#pragma once

#include <hamilton/core/config.hpp>

#if HAMILTON_SSE_PRODUCT
#include <emmintrin.h>

namespace hamilton {
namespace detail {

/// scaled_rotation_matrix for one double quaternion in baseline x86-64 builds (SSE2, no
/// AVX), in pairs of lanes: the same operations on the same operands, so bit for bit the same
/// matrix, in 15 two-lane operations and 13 shuffles where the scalar form takes 26 operations
/// and 4 shuffles (GCC pairs the scalars for the stores). For per-element calls only: loops
/// over many quaternions (batch.hpp) vectorise the scalar form across elements.
/// Precondition: q holds w, x, y, z, 16-byte aligned; m has room for nine doubles.
HAMILTON_ALWAYS_INLINE void scaled_rotation_matrix_sse2(const double* q, double* HAMILTON_RESTRICT m) {
  const __m128d q01 = _mm_load_pd(q), q23 = _mm_load_pd(q + 2);  // (w, x), (y, z)
  const __m128d s01 = _mm_mul_pd(q01, q01), s23 = _mm_mul_pd(q23, q23);          // (ww, xx), (yy, zz)
  const __m128d h1 = _mm_unpacklo_pd(s01, s23), h2 = _mm_unpackhi_pd(s01, s23);  // (ww, yy), (xx, zz)
  const __m128d ab = _mm_add_pd(h1, h2), cd = _mm_sub_pd(h1, h2);  // (a, b), (c, d) as in the scalar form
  const __m128d ac = _mm_unpacklo_pd(ab, cd), bd = _mm_unpackhi_pd(ab, cd);
  const __m128d diag_minus = _mm_sub_pd(ac, bd);  // (a − b, c − d) = (r00, r22)
  const __m128d diag_plus = _mm_add_pd(ac, bd);   // lane 1: c + d = r11
  const __m128d d01 = _mm_add_pd(q01, q01), d23 = _mm_add_pd(q23, q23);  // (2w, 2x), (2y, 2z)
  // 2xz, 2xy; 2wy, 2wz; 2yz, 2wx (a product with one factor doubled is the same bits
  // whichever factor it is).
  const __m128d m1 = _mm_mul_pd(_mm_unpackhi_pd(d01, d01), _mm_shuffle_pd(q23, q23, 1));
  const __m128d m2 = _mm_mul_pd(_mm_unpacklo_pd(d01, d01), q23);
  const __m128d m3 = _mm_mul_pd(_mm_unpacklo_pd(d23, d01), _mm_unpackhi_pd(q23, q01));
  const __m128d sum = _mm_add_pd(m1, m2);  // (xz + wy, xy + wz) = (r02, r10)
  const __m128d dif = _mm_sub_pd(m1, m2);  // (xz − wy, xy − wz) = (r20, r01)
  const __m128d m3s = _mm_shuffle_pd(m3, m3, 1);
  const __m128d e = _mm_add_pd(m3, m3s);  // lane 0: yz + wx = r21
  const __m128d f = _mm_sub_pd(m3, m3s);  // lane 0: yz − wx = r12
  // Column-major: r00 r10 r20 | r01 r11 r21 | r02 r12 r22.
  _mm_storeu_pd(m, _mm_shuffle_pd(diag_minus, sum, 2));
  _mm_storeu_pd(m + 2, dif);
  _mm_storeu_pd(m + 4, _mm_shuffle_pd(diag_plus, e, 1));
  _mm_storeu_pd(m + 6, _mm_unpacklo_pd(sum, f));
  _mm_storeh_pd(m + 8, diag_minus);
}

}  // namespace detail
}  // namespace hamilton

#endif  // HAMILTON_SSE_PRODUCT
