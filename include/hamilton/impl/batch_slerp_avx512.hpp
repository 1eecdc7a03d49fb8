// hamilton/impl/batch_slerp_avx512.hpp — batch::slerp<float> on AVX-512: blocks of sixteen
// through the chord-polynomial kernel (kernels/slerp_chord_avx512.hpp), and the elements
// outside its range (t ∉ [0, 1], attitudes more than 90° apart, non-finite input) by the
// general form (slerp_vectorisable), the one every element takes on the other paths.
#pragma once

#include <hamilton/core/batch_loop.hpp>
#include <hamilton/core/config.hpp>
#include <hamilton/kernels/slerp_chord_avx512.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/slerp.hpp>

#include <cstddef>
#include <cstdint>

#if HAMILTON_AVX512_KERNELS

namespace hamilton {
namespace detail {
namespace avx512_slerp {

/// Up to sixteen elements through slerp16 by way of padded copies (identity quaternions, t = 0),
/// then the ones outside its range by the general form.
HAMILTON_AVX512_KERNEL void slerp_partial(const Quaternion<float>* a, const Quaternion<float>* b, const float* t,
                                                Quaternion<float>* out, std::size_t count) {
  alignas(64) Quaternion<float> qa[16], qb[16], qr[16];
  alignas(64) float tt[16];
  for (std::size_t j = 0; j < 16; ++j) {
    qa[j] = j < count ? a[j] : Quaternion<float>::identity();
    qb[j] = j < count ? b[j] : Quaternion<float>::identity();
    tt[j] = j < count ? t[j] : 0.0f;
  }
  const std::uint32_t outside = slerp16(qa[0].data(), qb[0].data(), tt, qr[0].data());
  for (std::size_t j = 0; j < count; ++j) {
    out[j] = ((outside >> j) & 1u) ? slerp_vectorisable(a[j], b[j], t[j]) : qr[j];
  }
}

/// batch::slerp<float>: the elements before the output's first 64-byte boundary, blocks of
/// sixteen (stores on whole cache lines), the rest.
HAMILTON_AVX512_KERNEL __attribute__((noinline)) void slerp_batch(const Quaternion<float>* a,
                                                                        const Quaternion<float>* b, const float* t,
                                                                        Quaternion<float>* out, std::size_t n) {
  const std::size_t head = elements_before_cache_line(out, n);
  if (head > 0) slerp_partial(a, b, t, out, head);
  std::size_t i = head;
  for (; i + 16 <= n; i += 16) {
    const std::uint32_t outside = slerp16(a[i].data(), b[i].data(), t + i, out[i].data());
    if (outside == 0) continue;
    if (__builtin_popcount(outside) <= 2) {
      for (std::uint32_t rest = outside; rest != 0; rest &= rest - 1) {
        const std::size_t j = i + static_cast<std::size_t>(__builtin_ctz(rest));
        out[j] = slerp_vectorisable(a[j], b[j], t[j]);
      }
    } else if (outside == 0xFFFFu) {
      for (std::size_t j = 0; j < 16; ++j) out[i + j] = slerp_vectorisable(a[i + j], b[i + j], t[i + j]);
    } else {
      // Many: the general form for all sixteen in one vectorised loop, then kept where needed.
      alignas(64) Quaternion<float> general[16];
      for (std::size_t j = 0; j < 16; ++j) general[j] = slerp_vectorisable(a[i + j], b[i + j], t[i + j]);
      for (std::size_t j = 0; j < 16; ++j) {
        if ((outside >> j) & 1u) out[i + j] = general[j];
      }
    }
  }
  if (i < n) slerp_partial(a + i, b + i, t + i, out + i, n - i);
}

}  // namespace avx512_slerp
}  // namespace detail
}  // namespace hamilton

#endif  // HAMILTON_AVX512_KERNELS
