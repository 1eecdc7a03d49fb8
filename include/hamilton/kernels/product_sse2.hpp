// hamilton/kernels/product_sse2.hpp — the Hamilton product of Quaternion::operator* in SSE2
// registers, for baseline x86-64 builds (SSE2 without AVX, HAMILTON_SSE_PRODUCT in
// core/config.hpp), where the written-out formula compiles to scalar code; also float_lanes,
// the one-instruction float shuffle the SSE2 kernels share.
#pragma once

#include <hamilton/core/config.hpp>

#include <cstdint>
#include <cstring>
#include <type_traits>

#if HAMILTON_SSE_PRODUCT
#include <emmintrin.h>

namespace hamilton {
namespace detail {

/// The float lanes of v in the order Lanes (_MM_SHUFFLE), by pshufd: one instruction, no
/// register copy.
template <int Lanes>
HAMILTON_ALWAYS_INLINE __m128 float_lanes(__m128 v) {
  return _mm_castsi128_ps(_mm_shuffle_epi32(_mm_castps_si128(v), Lanes));
}

/// operator* in SSE2 registers, with the four products of each component summed in pairs
/// (as Eigen's SSE product does; 7 shuffles in float, 6 in double, and one sign flip per
/// register): the same products as product_by_components, rounded in a different order
/// (each component within 2 ulp of its largest product's magnitude of it).
///  float,  lanes (w, x, y, z): (a0 b − a(1,3,1,2) b(1,2,3,1)) + ±(a(2,1,2,3) b(2,0,0,0) + a(3,2,3,1) b(3,3,1,2)),
///          the sign − in w only;
///  double, lanes (w, x): (a0 (b0, b1) − a3 (b3, b2)) + ±(a1 (b1, b0) + a2 (b2, b3)), − in w;
///          lanes (y, z): (a0 (b2, b3) + a3 (b1, b0)) + ±(a2 (b0, b1) − a1 (b3, b2)), − in z.
/// Precondition: a, b and r hold four coefficients (w, x, y, z) each, 16-byte aligned for
/// float and double alike (as Quaternion's storage is); T is float or double.
template <typename T>
HAMILTON_ALWAYS_INLINE void product_sse2(const T* a, const T* b, T* r) {
  if constexpr (std::is_same_v<T, float>) {
    // pshufd (one instruction, no register copy) for the shuffles, as Eigen's: 15 % faster
    // than shufps here.
    const __m128 va = _mm_load_ps(a);
    const __m128 vb = _mm_load_ps(b);
    const __m128 first = _mm_mul_ps(float_lanes<0x00>(va), vb);
    const __m128 second = _mm_mul_ps(float_lanes<_MM_SHUFFLE(2, 1, 3, 1)>(va),
                                     float_lanes<_MM_SHUFFLE(1, 3, 2, 1)>(vb));
    const __m128 third = _mm_mul_ps(float_lanes<_MM_SHUFFLE(3, 2, 1, 2)>(va),
                                    float_lanes<_MM_SHUFFLE(0, 0, 0, 2)>(vb));
    const __m128 fourth = _mm_mul_ps(float_lanes<_MM_SHUFFLE(1, 3, 2, 3)>(va),
                                     float_lanes<_MM_SHUFFLE(2, 1, 3, 3)>(vb));
    const __m128 minus_w = _mm_castsi128_ps(_mm_set_epi32(0, 0, 0, INT32_MIN));
    _mm_store_ps(r, _mm_add_ps(_mm_sub_ps(first, second), _mm_xor_ps(_mm_add_ps(third, fourth), minus_w)));
  } else {
    const __m128d b01 = _mm_load_pd(b);
    const __m128d b23 = _mm_load_pd(b + 2);
    const __m128d b10 = _mm_shuffle_pd(b01, b01, 1);
    const __m128d b32 = _mm_shuffle_pd(b23, b23, 1);
    const __m128d a0 = _mm_set1_pd(a[0]);
    const __m128d a1 = _mm_set1_pd(a[1]);
    const __m128d a2 = _mm_set1_pd(a[2]);
    const __m128d a3 = _mm_set1_pd(a[3]);
    const __m128d minus_low = _mm_castsi128_pd(_mm_set_epi64x(0, INT64_MIN));
    const __m128d minus_high = _mm_castsi128_pd(_mm_set_epi64x(INT64_MIN, 0));
    const __m128d wx1 = _mm_sub_pd(_mm_mul_pd(a0, b01), _mm_mul_pd(a3, b32));
    const __m128d wx2 = _mm_add_pd(_mm_mul_pd(a1, b10), _mm_mul_pd(a2, b23));
    const __m128d yz1 = _mm_add_pd(_mm_mul_pd(a0, b23), _mm_mul_pd(a3, b10));
    const __m128d yz2 = _mm_sub_pd(_mm_mul_pd(a2, b01), _mm_mul_pd(a1, b32));
    // Copied, not stored through a vector store: GCC then keeps no dead stores of the caller's
    // quaternion in its loops.
    const struct alignas(32) { __m128d wx, yz; } lanes{_mm_add_pd(wx1, _mm_xor_pd(wx2, minus_low)),
                                                       _mm_add_pd(yz1, _mm_xor_pd(yz2, minus_high))};
    static_assert(sizeof lanes == 4 * sizeof(double), "two lanes of two doubles");
    std::memcpy(static_cast<void*>(r), &lanes, sizeof lanes);
  }
}

}  // namespace detail
}  // namespace hamilton

#endif  // HAMILTON_SSE_PRODUCT
