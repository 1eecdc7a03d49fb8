// hamilton/impl/batch_slerp_kernels.hpp — batch::slerp by the kernels of slerp()'s baseline
// forms: float by the chord polynomial on AVX-512 in blocks of sixteen
// (kernels/slerp_chord_avx512.hpp) and on AVX2 in blocks of eight (kernels/slerp_chord_avx2.hpp),
// double by its A/B form four at a time on AVX2 (kernels/slerp_chord_double_avx2.hpp) and
// eight at a time on AVX-512 (kernels/slerp_chord_double_avx512.hpp, two blocks at a time); the
// elements outside their range (t ∉ [0, 1], attitudes more than 90° apart, non-finite input) by
// the general form (slerp_vectorisable) on AVX-512, and on AVX2 by the far forms four at a time
// (kernels/slerp_far_avx2.hpp: double's far form, float's wide form), then slerp() for the rest. One driver, defined for each kernel by the
// macro below (each definition carries its kernel's target attribute, which a template
// could not).
#pragma once

#include <hamilton/core/batch_loop.hpp>
#include <hamilton/core/config.hpp>
#include <hamilton/kernels/slerp_chord_avx2.hpp>
#include <hamilton/kernels/slerp_chord_avx512.hpp>
#include <hamilton/kernels/slerp_chord_double_avx2.hpp>
#include <hamilton/kernels/slerp_chord_double_avx512.hpp>
#include <hamilton/kernels/slerp_far_avx2.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/slerp.hpp>

#include <cstddef>
#include <cstdint>
#include <type_traits>

/// slerp_partial: up to BLOCK elements through KERNEL by way of padded copies (identity
/// quaternions, t = 0), then the ones outside its range by ONE (a per-element slerp).
/// slerp_batch: the elements before the output's first 64-byte boundary, blocks of BLOCK
/// (stores on whole cache lines), the rest. The elements of a block outside the kernel's
/// range take ONE, except where MANY_VECTORISED and more than two of them: then the general
/// form for all BLOCK in one vectorised loop (AVX-512's is fast), kept where needed.
#define HAMILTON_DEFINE_SLERP_BATCH(ATTRIBUTE, T, KERNEL, BLOCK, ALL, ONE, MANY_VECTORISED)                     \
  ATTRIBUTE void slerp_partial(const Quaternion<T>* a, const Quaternion<T>* b, const T* t,           \
                               Quaternion<T>* out, std::size_t count) {                                      \
    alignas(64) Quaternion<T> qa[BLOCK], qb[BLOCK], qr[BLOCK];                                                   \
    alignas(64) T tt[BLOCK];                                                                                       \
    for (std::size_t j = 0; j < BLOCK; ++j) {                                                                    \
      qa[j] = j < count ? a[j] : Quaternion<T>::identity();                                                  \
      qb[j] = j < count ? b[j] : Quaternion<T>::identity();                                                  \
      tt[j] = j < count ? t[j] : T(0);                                                                            \
    }                                                                                                            \
    const std::uint32_t outside = KERNEL(qa[0].data(), qb[0].data(), tt, qr[0].data());                          \
    for (std::size_t j = 0; j < count; ++j) {                                                                    \
      out[j] = ((outside >> j) & 1u) ? ONE(a[j], b[j], t[j]) : qr[j];                                            \
    }                                                                                                            \
  }                                                                                                              \
  ATTRIBUTE __attribute__((noinline)) void slerp_batch(const Quaternion<T>* a, const Quaternion<T>* b,   \
                                                       const T* t, Quaternion<T>* out, std::size_t n) {  \
    const std::size_t head = elements_before_cache_line(out, n);                                                 \
    if (head > 0) slerp_partial(a, b, t, out, head);                                                             \
    std::size_t i = head;                                                                                        \
    for (; i + BLOCK <= n; i += BLOCK) {                                                                         \
      const std::uint32_t outside = KERNEL(a[i].data(), b[i].data(), t + i, out[i].data());                      \
      if (outside == 0) continue;                                                                                \
      if (!(MANY_VECTORISED) || __builtin_popcount(outside) <= 2) {                                              \
        for (std::uint32_t rest = outside; rest != 0; rest &= rest - 1) {                                        \
          const std::size_t j = i + static_cast<std::size_t>(__builtin_ctz(rest));                               \
          out[j] = ONE(a[j], b[j], t[j]);                                                                        \
        }                                                                                                        \
      } else if (outside == (ALL)) {                                                                             \
        for (std::size_t j = 0; j < BLOCK; ++j) out[i + j] = slerp_vectorisable(a[i + j], b[i + j], t[i + j]);   \
      } else {                                                                                                   \
        alignas(64) Quaternion<T> general[BLOCK];                                                            \
        for (std::size_t j = 0; j < BLOCK; ++j) general[j] = slerp_vectorisable(a[i + j], b[i + j], t[i + j]);   \
        for (std::size_t j = 0; j < BLOCK; ++j) {                                                                \
          if ((outside >> j) & 1u) out[i + j] = general[j];                                                      \
        }                                                                                                        \
      }                                                                                                          \
    }                                                                                                            \
    if (i < n) slerp_partial(a + i, b + i, t + i, out + i, n - i);                                               \
  }

namespace hamilton {
namespace detail {

#if HAMILTON_AVX512_KERNELS
namespace avx512_slerp {
HAMILTON_DEFINE_SLERP_BATCH(HAMILTON_AVX512_KERNEL, float, slerp16, 16, 0xFFFFu, slerp_vectorisable, true)
#if HAMILTON_AVX2_KERNELS
/// Sixteen double slerps by the AVX-512 double kernel, twice (kernels/slerp_chord_double_avx512.hpp):
/// blocks of sixteen, so that the general form's loop for a block's other elements is long
/// enough for GCC to vectorise (in blocks of eight it ran them one by one: 2.1x the time).
HAMILTON_AVX512_KERNEL __attribute__((always_inline)) std::uint32_t slerp16d(const double* a, const double* b,
                                                                             const double* t, double* out) {
  return slerp8d(a, b, t, out) | (slerp8d(a + 32, b + 32, t + 8, out + 32) << 8);
}
HAMILTON_DEFINE_SLERP_BATCH(HAMILTON_AVX512_KERNEL, double, slerp16d, 16, 0xFFFFu, slerp_vectorisable, true)
#endif
}  // namespace avx512_slerp
#endif

#if HAMILTON_AVX2_KERNELS
namespace avx2_slerp {

/// Four double quaternions' components (lane j: element j) from four quaternions in memory, and
/// back.
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) void load4(const Quaternion<double>* q, __m256d& w, __m256d& x,
                                                               __m256d& y, __m256d& z) {
  transpose4d(_mm256_loadu_pd(q[0].data()), _mm256_loadu_pd(q[1].data()), _mm256_loadu_pd(q[2].data()),
              _mm256_loadu_pd(q[3].data()), w, x, y, z);
}
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) void store4(__m256d w, __m256d x, __m256d y, __m256d z,
                                                                Quaternion<double>* q) {
  __m256d r0, r1, r2, r3;
  transpose4d(w, x, y, z, r0, r1, r2, r3);
  _mm256_storeu_pd(q[0].data(), r0);
  _mm256_storeu_pd(q[1].data(), r1);
  _mm256_storeu_pd(q[2].data(), r2);
  _mm256_storeu_pd(q[3].data(), r3);
}

/// The double elements j of the four at a, b, t with bit j of `which` set, by the far form
/// (kernels/slerp_far_avx2.hpp), or by slerp() outside its range (out of line: slerp()'s own bits
/// under Clang too).
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) void far_or_slerp(const Quaternion<double>* a,
                                                                      const Quaternion<double>* b, const double* t,
                                                                      Quaternion<double>* out, std::uint32_t which) {
  __m256d aw, ax, ay, az, bw, bx, by, bz;
  __m256d rw = _mm256_setzero_pd(), rx = rw, ry = rw, rz = rw;  // (set by slerp_far4 where it applies)
  load4(a, aw, ax, ay, az);
  load4(b, bw, bx, by, bz);
  const std::uint32_t outside = slerp_far4(aw, ax, ay, az, bw, bx, by, bz, _mm256_loadu_pd(t),
                                           arc_dot4(aw, ax, ay, az, bw, bx, by, bz), rw, rx, ry, rz);
  alignas(32) Quaternion<double> far[4];
  if ((which & ~outside) != 0) store4(rw, rx, ry, rz, far);
  for (std::uint32_t j = 0; j < 4; ++j) {
    if ((which >> j) & 1u) out[j] = ((outside >> j) & 1u) ? slerp_out_of_line(a[j], b[j], t[j]) : far[j];
  }
}

/// The float elements j of the four at a, b, t with bit j of `which` set, by the wide form
/// (kernels/slerp_far_avx2.hpp: slerp()'s baseline bits), or by slerp() outside its range.
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) void far_or_slerp(const Quaternion<float>* a,
                                                                      const Quaternion<float>* b, const float* t,
                                                                      Quaternion<float>* out, std::uint32_t which) {
  alignas(32) Quaternion<float> wide[4];
  const std::uint32_t outside = slerp_wide4(a[0].data(), b[0].data(), t, wide[0].data());
  for (std::uint32_t j = 0; j < 4; ++j) {
    if ((which >> j) & 1u) out[j] = ((outside >> j) & 1u) ? slerp_out_of_line(a[j], b[j], t[j]) : wide[j];
  }
}

/// The chord kernel of T on a block: float slerp8 (eight), double slerp4 (four).
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) std::uint32_t chord_block(const Quaternion<float>* a,
                                                                              const Quaternion<float>* b,
                                                                              const float* t, Quaternion<float>* out) {
  return slerp8(a[0].data(), b[0].data(), t, out[0].data());
}
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) std::uint32_t chord_block(const Quaternion<double>* a,
                                                                              const Quaternion<double>* b,
                                                                              const double* t,
                                                                              Quaternion<double>* out) {
  return slerp4(a[0].data(), b[0].data(), t, out[0].data());
}

/// One block (8 float or 4 double elements at a, b, t, out): the chord kernel, then the far
/// form or slerp() for the elements it leaves, four at a time.
template <typename T>
HAMILTON_AVX2_KERNEL __attribute__((always_inline)) void slerp_block(const Quaternion<T>* a, const Quaternion<T>* b,
                                                                     const T* t, Quaternion<T>* out) {
  const std::uint32_t outside = chord_block(a, b, t, out);
  if ((outside & 0xFu) != 0) far_or_slerp(a, b, t, out, outside & 0xFu);
  if constexpr (std::is_same_v<T, float>) {
    if ((outside >> 4) != 0) far_or_slerp(a + 4, b + 4, t + 4, out + 4, outside >> 4);
  }
}

/// Fewer than a block's elements, by way of padded copies (identity quaternions, t = 0).
template <typename T>
HAMILTON_AVX2_KERNEL void slerp_partial(const Quaternion<T>* a, const Quaternion<T>* b, const T* t, Quaternion<T>* out,
                                        std::size_t count) {
  constexpr std::size_t block = std::is_same_v<T, float> ? 8 : 4;
  alignas(64) Quaternion<T> qa[block], qb[block], qr[block];
  alignas(64) T tt[block];
  for (std::size_t j = 0; j < block; ++j) {
    qa[j] = j < count ? a[j] : Quaternion<T>::identity();
    qb[j] = j < count ? b[j] : Quaternion<T>::identity();
    tt[j] = j < count ? t[j] : T(0);
  }
  slerp_block(qa, qb, tt, qr);
  for (std::size_t j = 0; j < count; ++j) out[j] = qr[j];
}

/// batch::slerp on AVX2: the elements before the output's first 64-byte boundary, blocks, the
/// rest. Every element as slerp() in a baseline build computes it, bit for bit.
template <typename T>
HAMILTON_AVX2_KERNEL __attribute__((noinline)) void slerp_batch(const Quaternion<T>* a, const Quaternion<T>* b,
                                                                const T* t, Quaternion<T>* out, std::size_t n) {
  constexpr std::size_t block = std::is_same_v<T, float> ? 8 : 4;
  const std::size_t head = elements_before_cache_line(out, n);
  if (head > 0) slerp_partial(a, b, t, out, head);
  std::size_t i = head;
  for (; i + block <= n; i += block) slerp_block(a + i, b + i, t + i, out + i);
  if (i < n) slerp_partial(a + i, b + i, t + i, out + i, n - i);
}

}  // namespace avx2_slerp
#endif

}  // namespace detail
}  // namespace hamilton

#undef HAMILTON_DEFINE_SLERP_BATCH
