// hamilton/batch.hpp — the hot operations over contiguous arrays.
//
// Each function is a plain loop over non-aliasing arrays (n elements, pointers to the
// first; the inputs, then n, then the output, as a trajectory's sample() takes them), written so that the compiler can vectorise across elements: no calls, no branches,
// only arithmetic, square roots that cannot set errno (detail::sqrt_normal), divisions and
// selects that GCC can if-convert. Each loop is compiled for the build's own target and, on
// x86-64, again for AVX2 + FMA and AVX-512 where those are above it; the CPU picks one at
// run time (hamilton/dispatch.hpp), so a baseline build runs them with AVX2 or AVX-512 on CPUs
// that have them, whatever its math flags. Checked with GCC 12 (-fopt-info-vec): multiply,
// both rotates and slerp vectorise in the clones at -O2 and -O3; to_rotation_matrix does not
// (nine-strided stores); from_rotation_matrix has its own AVX2 kernel (GCC kept the
// branches of its choice of option). Results equal the scalar
// functions' (the same formulas, element by element): from_rotation_matrix bit for bit, the
// others within 1 eps (multiply, to_rotation_matrix), 2 eps (rotate), 3 eps (slerp) and
// 8 eps (rotate(q, v[]), through R(q)); in Clang's dispatched clones, which contract
// multiplies and adds, 2 eps for the product and the matrix, 6 for rotate and 4 for slerp
// (docs/conventions.md, tests/test_batch.cpp).
//
// Every loop runs under detail::batch_loop (hamilton/core/batch_loop.hpp): the few
// elements before the output's first 64-byte boundary first, so that vector stores do not
// straddle cache lines; for the product and the rotations, outputs larger than 8 MiB
// written with non-temporal stores. On AVX-512F targets the double product runs a
// hand-vectorised kernel (hamilton/kernels/product_avx512.hpp); on AVX-512 CPUs,
// dispatched or built for, float slerp runs sixteen at a time by the chord polynomial
// (hamilton/kernels/slerp_chord_avx512.hpp: the same bits as slerp() in a baseline build, 5× the
// speed of the compiler's loop for t ∈ [0, 1] and attitudes within 90°; other elements by the
// general form); double runs four at a time by the A/B form of slerp()'s baseline kernel
// (hamilton/kernels/slerp_chord_double_avx2.hpp, also on AVX-512), and on AVX2 float eight at a
// time by the chord polynomial (kernels/slerp_chord_avx2.hpp). At the baseline level of a
// baseline x86-64 build batch::slerp is a loop of slerp() (its SSE2 kernels, the same bits).
//
// Preconditions, as for the scalar functions (unit quaternions, rotation matrices), are
// not checked here. Output arrays must not overlap the inputs.
#pragma once

#include <hamilton/kernels/from_rotation_matrix_batch_avx2.hpp>
#include <hamilton/kernels/product_avx512.hpp>
#include <hamilton/core/batch_loop.hpp>
#include <hamilton/core/parallel.hpp>
#include <hamilton/core/scalar.hpp>
#include <hamilton/impl/batch_slerp_kernels.hpp>
#include <hamilton/dispatch.hpp>
#include <hamilton/quaternion.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/rotation_matrix.hpp>
#include <hamilton/slerp.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <type_traits>

namespace hamilton {
namespace batch {

/// out[i] = a[i] b[i], the Hamilton product.
template <typename T>
void multiply(const Quaternion<T>* HAMILTON_RESTRICT a, const Quaternion<T>* HAMILTON_RESTRICT b, std::size_t n,
              Quaternion<T>* HAMILTON_RESTRICT out) {
  // At the baseline level of a baseline x86-64 build, operator*'s SSE2 kernel, one product
  // at a time: GCC's vectorisation of the written-out product for SSE2 shuffles the
  // interleaved components and was 1.3x a loop of operator* (double; 1.1x float).
#if HAMILTON_SSE_PRODUCT
  constexpr bool sse_kernel = std::is_same_v<T, double> || std::is_same_v<T, float>;
  const bool by_sse_kernel = sse_kernel && simd_level() == SimdLevel::baseline;
#endif
  detail::dispatched([&]() HAMILTON_LAMBDA_INLINE {
    const auto fill = [&](Quaternion<T>* HAMILTON_RESTRICT dst, std::size_t first, std::size_t count) HAMILTON_LAMBDA_INLINE {
#if HAMILTON_SSE_PRODUCT
      if constexpr (sse_kernel) {
        if (by_sse_kernel) {
          for (std::size_t j = 0; j < count; ++j) dst[j] = detail::product_sse2(a[first + j], b[first + j]);
          return;
        }
      }
#endif
      std::size_t done = 0;
#if HAMILTON_HAVE_AVX512_KERNELS
      // Double: GCC's own vectorisation of the loop below shuffles the interleaved
      // components of each pair of quaternions (0.55-0.6x Eigen's loop); eight at a time in
      // separate w, x, y, z registers reaches the FMA units' limit (0.45-0.5x).
      if constexpr (std::is_same_v<T, double>) {
        done = count - count % 8;
        for (std::size_t j = 0; j < done; j += 8) {
          detail::avx512::multiply8(a[first + j].data(), b[first + j].data(), dst[j].data());
        }
      }
#endif
      for (std::size_t j = done; j < count; ++j) dst[j] = detail::product_by_components(a[first + j], b[first + j]);
    };
    detail::batch_loop<detail::stream_large_outputs>(out, n, fill);
  });
}

/// out[i] = q v[i] q*, one unit quaternion and many vectors: through R(q) once, 9
/// multiplications and 6 additions a vector.
template <typename T>
void rotate(const Quaternion<T>& q, const Eigen::Matrix<T, 3, 1>* HAMILTON_RESTRICT v, std::size_t n,
            Eigen::Matrix<T, 3, 1>* HAMILTON_RESTRICT out) {
  const Eigen::Matrix<T, 3, 3> R = to_rotation_matrix(q);
  const T r00 = R(0, 0), r01 = R(0, 1), r02 = R(0, 2);
  const T r10 = R(1, 0), r11 = R(1, 1), r12 = R(1, 2);
  const T r20 = R(2, 0), r21 = R(2, 1), r22 = R(2, 2);
  detail::dispatched([&]() HAMILTON_LAMBDA_INLINE {
    const auto fill = [&](Eigen::Matrix<T, 3, 1>* HAMILTON_RESTRICT dst, std::size_t first, std::size_t count) HAMILTON_LAMBDA_INLINE {
      for (std::size_t j = 0; j < count; ++j) {
        const T x = v[first + j](0), y = v[first + j](1), z = v[first + j](2);
        dst[j](0) = T(r00 * x + r01 * y + r02 * z);
        dst[j](1) = T(r10 * x + r11 * y + r12 * z);
        dst[j](2) = T(r20 * x + r21 * y + r22 * z);
      }
    };
    detail::batch_loop<detail::stream_large_outputs>(out, n, fill);
  });
}

/// out[i] = q[i] v[i] q[i]*, many unit quaternions and as many vectors (rotate()).
template <typename T>
void rotate(const Quaternion<T>* HAMILTON_RESTRICT q, const Eigen::Matrix<T, 3, 1>* HAMILTON_RESTRICT v,
            std::size_t n, Eigen::Matrix<T, 3, 1>* HAMILTON_RESTRICT out) {
  detail::dispatched([&]() HAMILTON_LAMBDA_INLINE {
    const auto fill = [&](Eigen::Matrix<T, 3, 1>* HAMILTON_RESTRICT dst, std::size_t first, std::size_t count) HAMILTON_LAMBDA_INLINE {
      for (std::size_t j = 0; j < count; ++j) dst[j] = hamilton::rotate(q[first + j], v[first + j]);
    };
    detail::batch_loop<detail::stream_large_outputs>(out, n, fill);
  });
}

/// out[i] = R(q[i]) for unit quaternions (to_rotation_matrix()).
template <typename T>
void to_rotation_matrix(const Quaternion<T>* HAMILTON_RESTRICT q, std::size_t n,
                        Eigen::Matrix<T, 3, 3>* HAMILTON_RESTRICT out) {
  // At the baseline level of a baseline x86-64 build, double takes to_rotation_matrix()'s own
  // SSE2 kernel (the same bits), as a loop of to_rotation_matrix() does: the plain formula
  // there was 1.09-1.13x that loop.
#if HAMILTON_SSE_PRODUCT
  const bool by_sse_kernel = std::is_same_v<T, double> && simd_level() == SimdLevel::baseline;
#endif
  detail::dispatched([&]() HAMILTON_LAMBDA_INLINE {
    const auto fill = [&](Eigen::Matrix<T, 3, 3>* HAMILTON_RESTRICT dst, std::size_t first, std::size_t count) HAMILTON_LAMBDA_INLINE {
#if HAMILTON_SSE_PRODUCT
      if constexpr (std::is_same_v<T, double>) {
        if (by_sse_kernel) {
          for (std::size_t j = 0; j < count; ++j) dst[j] = detail::scaled_rotation_matrix_sse2(q[first + j]);
          return;
        }
      }
#endif
      for (std::size_t j = 0; j < count; ++j) dst[j] = detail::scaled_rotation_matrix(q[first + j]);
    };
    detail::batch_loop<detail::keep_outputs_cached>(out, n, fill);
  });
}

/// out[i] = the quaternion of rotation matrix R[i] (from_rotation_matrix(), w ≥ 0), bit for
/// bit. Where the CPU has AVX2 (and at the AVX-512 level), four double or eight float
/// matrices at a time without a branch (kernels/from_rotation_matrix_batch_avx2.hpp), the
/// rest by from_rotation_matrix(), whose choice of option compiles into branches: fast where
/// the predictor learns the inputs, slow where they come in no particular order.
template <typename T>
void from_rotation_matrix(const Eigen::Matrix<T, 3, 3>* HAMILTON_RESTRICT R, std::size_t n,
                          Quaternion<T>* HAMILTON_RESTRICT out) {
  std::size_t done = 0;
#if HAMILTON_AVX2_KERNELS
  if constexpr (std::is_same_v<T, double> || std::is_same_v<T, float>) {
    static_assert(sizeof(Eigen::Matrix<T, 3, 3>) == 9 * sizeof(T) && sizeof(Quaternion<T>) == 4 * sizeof(T),
                  "matrices and quaternions as arrays of their scalars");
    if (n > 0 && detail::avx2_kernels_active()) done = detail::avx2_from_matrix::run(R[0].data(), n, out[0].data());
  }
#endif
  for (std::size_t j = done; j < n; ++j) out[j] = hamilton::from_rotation_matrix(R[j]);
}

/// out[i] = slerp(a[i], b[i], t[i]).
template <typename T>
void slerp(const Quaternion<T>* HAMILTON_RESTRICT a, const Quaternion<T>* HAMILTON_RESTRICT b,
           const T* HAMILTON_RESTRICT t, std::size_t n, Quaternion<T>* HAMILTON_RESTRICT out) {
  constexpr bool by_kernels = std::is_same_v<T, float> || std::is_same_v<T, double>;
#if HAMILTON_AVX512_KERNELS
  // On AVX-512, float sixteen at a time by the chord polynomial (kernels/slerp_chord_avx512.hpp)
  // and double sixteen at a time, four blocks of four, by its A/B form
  // (kernels/slerp_chord_double_avx2.hpp): the same bits as slerp() in a baseline build where
  // they apply; the others by the general form, vectorised.
  if constexpr (by_kernels) {
    if (detail::avx512_kernels_active()) {
      detail::avx512_slerp::slerp_batch(a, b, t, out, n);
      return;
    }
  }
#endif
#if HAMILTON_AVX2_KERNELS
  // On AVX2, float eight and double four at a time by the same forms (kernels/slerp_chord_avx2.hpp,
  // kernels/slerp_chord_double_avx2.hpp), the others by slerp(): the same bits as slerp() in a
  // baseline build.
  if constexpr (by_kernels) {
    if (detail::avx2_kernels_active()) {
      detail::avx2_slerp::slerp_batch(a, b, t, out, n);
      return;
    }
  }
#endif
#if HAMILTON_SSE_SLERP
  // At the baseline level of a baseline x86-64 build, slerp()'s own SSE2 kernels one element at
  // a time (the same bits as slerp()): GCC's vectorisation of the general form for SSE2 was
  // 4.6x a loop of slerp() on ends within 90° and 1.5x on random ends.
  if constexpr (by_kernels) {
    for (std::size_t i = 0; i < n; ++i) out[i] = hamilton::slerp(a[i], b[i], t[i]);
    return;
  }
#endif
  (void)by_kernels;
  detail::dispatched([&]() HAMILTON_LAMBDA_INLINE {
    const auto fill = [&](Quaternion<T>* HAMILTON_RESTRICT dst, std::size_t first, std::size_t count)
                          HAMILTON_LAMBDA_INLINE {
                            for (std::size_t j = 0; j < count; ++j) {
                              dst[j] = detail::slerp_vectorisable(a[first + j], b[first + j], t[first + j]);
                            }
                          };
    detail::batch_loop<detail::keep_outputs_cached>(out, n, fill);
  });
}

/// out[i] = slerp(a, b, t[i]): one pair of ends, many parameters; the great circle is set
/// up once.
template <typename T>
void slerp(const Quaternion<T>& a, const Quaternion<T>& b, const T* HAMILTON_RESTRICT t, std::size_t n,
           Quaternion<T>* HAMILTON_RESTRICT out) {
  // The circle as the scalar slerp builds it, so that the results are slerp(a, b, t[i])'s
  // (to within the 1 eps of a dispatched loop).
  const detail::GreatCircle<T, true> arc(a, b);
  detail::dispatched([&]() HAMILTON_LAMBDA_INLINE {
    const auto fill = [&](Quaternion<T>* HAMILTON_RESTRICT dst, std::size_t first, std::size_t count) HAMILTON_LAMBDA_INLINE {
      for (std::size_t j = 0; j < count; ++j) dst[j] = detail::slerp_on(arc, t[first + j]);
    };
    detail::batch_loop<detail::keep_outputs_cached>(out, n, fill);
  });
}

// ---- The thread-parallel forms --------------------------------------------------------
// Each takes Threads first (core/parallel.hpp) and splits the elements into contiguous ranges
// of multiples of 64 from the output's first 64-byte boundary, one per thread, each computed by
// the serial form: the same results bit for bit (tests/test_parallel.cpp). Below 16384 elements per thread, fewer threads.

/// multiply() on up to threads.count threads.
template <typename T>
void multiply(Threads threads, const Quaternion<T>* HAMILTON_RESTRICT a, const Quaternion<T>* HAMILTON_RESTRICT b,
              std::size_t n, Quaternion<T>* HAMILTON_RESTRICT out) {
  detail::parallel_ranges(
      threads, n, 64, [&](std::size_t f, std::size_t m) { multiply(a + f, b + f, m, out + f); },
      detail::elements_before_cache_line(out, n));
}

/// rotate(q, v, n, out) on up to threads.count threads.
template <typename T>
void rotate(Threads threads, const Quaternion<T>& q, const Eigen::Matrix<T, 3, 1>* HAMILTON_RESTRICT v, std::size_t n,
            Eigen::Matrix<T, 3, 1>* HAMILTON_RESTRICT out) {
  detail::parallel_ranges(
      threads, n, 64, [&](std::size_t f, std::size_t m) { rotate(q, v + f, m, out + f); },
      detail::elements_before_cache_line(out, n));
}

/// rotate(q[], v[], n, out) on up to threads.count threads.
template <typename T>
void rotate(Threads threads, const Quaternion<T>* HAMILTON_RESTRICT q, const Eigen::Matrix<T, 3, 1>* HAMILTON_RESTRICT v,
            std::size_t n, Eigen::Matrix<T, 3, 1>* HAMILTON_RESTRICT out) {
  detail::parallel_ranges(
      threads, n, 64, [&](std::size_t f, std::size_t m) { rotate(q + f, v + f, m, out + f); },
      detail::elements_before_cache_line(out, n));
}

/// to_rotation_matrix(q[], n, out) on up to threads.count threads.
template <typename T>
void to_rotation_matrix(Threads threads, const Quaternion<T>* HAMILTON_RESTRICT q, std::size_t n,
                        Eigen::Matrix<T, 3, 3>* HAMILTON_RESTRICT out) {
  detail::parallel_ranges(
      threads, n, 64, [&](std::size_t f, std::size_t m) { to_rotation_matrix(q + f, m, out + f); },
      detail::elements_before_cache_line(out, n));
}

/// from_rotation_matrix(R[], n, out) on up to threads.count threads.
template <typename T>
void from_rotation_matrix(Threads threads, const Eigen::Matrix<T, 3, 3>* HAMILTON_RESTRICT R, std::size_t n,
                          Quaternion<T>* HAMILTON_RESTRICT out) {
  detail::parallel_ranges(
      threads, n, 64, [&](std::size_t f, std::size_t m) { from_rotation_matrix(R + f, m, out + f); },
      detail::elements_before_cache_line(out, n));
}

/// slerp(a[], b[], t[], n, out) on up to threads.count threads.
template <typename T>
void slerp(Threads threads, const Quaternion<T>* HAMILTON_RESTRICT a, const Quaternion<T>* HAMILTON_RESTRICT b,
           const T* HAMILTON_RESTRICT t, std::size_t n, Quaternion<T>* HAMILTON_RESTRICT out) {
  detail::parallel_ranges(
      threads, n, 64, [&](std::size_t f, std::size_t m) { slerp(a + f, b + f, t + f, m, out + f); },
      detail::elements_before_cache_line(out, n));
}

/// slerp(a, b, t[], n, out) on up to threads.count threads.
template <typename T>
void slerp(Threads threads, const Quaternion<T>& a, const Quaternion<T>& b, const T* HAMILTON_RESTRICT t, std::size_t n,
           Quaternion<T>* HAMILTON_RESTRICT out) {
  detail::parallel_ranges(
      threads, n, 64, [&](std::size_t f, std::size_t m) { slerp(a, b, t + f, m, out + f); },
      detail::elements_before_cache_line(out, n));
}

// The orders of the first release (output before count), kept one release.

/// Deprecated: batch::multiply(a, b, n, out).
template <typename T>
[[deprecated("use batch::multiply(a, b, n, out): inputs, count, output")]] void multiply(
    const Quaternion<T>* a, const Quaternion<T>* b, Quaternion<T>* out, std::size_t n) {
  multiply(a, b, n, out);
}
/// Deprecated: batch::rotate(q, v, n, out).
template <typename T>
[[deprecated("use batch::rotate(q, v, n, out): inputs, count, output")]] void rotate(
    const Quaternion<T>& q, const Eigen::Matrix<T, 3, 1>* v, Eigen::Matrix<T, 3, 1>* out, std::size_t n) {
  rotate(q, v, n, out);
}
/// Deprecated: batch::rotate(q, v, n, out).
template <typename T>
[[deprecated("use batch::rotate(q, v, n, out): inputs, count, output")]] void rotate(
    const Quaternion<T>* q, const Eigen::Matrix<T, 3, 1>* v, Eigen::Matrix<T, 3, 1>* out, std::size_t n) {
  rotate(q, v, n, out);
}
/// Deprecated: batch::to_rotation_matrix(q, n, out).
template <typename T>
[[deprecated("use batch::to_rotation_matrix(q, n, out): inputs, count, output")]] void to_rotation_matrix(
    const Quaternion<T>* q, Eigen::Matrix<T, 3, 3>* out, std::size_t n) {
  to_rotation_matrix(q, n, out);
}
/// Deprecated: batch::from_rotation_matrix(R, n, out).
template <typename T>
[[deprecated("use batch::from_rotation_matrix(R, n, out): inputs, count, output")]] void from_rotation_matrix(
    const Eigen::Matrix<T, 3, 3>* R, Quaternion<T>* out, std::size_t n) {
  from_rotation_matrix(R, n, out);
}
/// Deprecated: batch::slerp(a, b, t, n, out).
template <typename T>
[[deprecated("use batch::slerp(a, b, t, n, out): inputs, count, output")]] void slerp(
    const Quaternion<T>* a, const Quaternion<T>* b, const T* t, Quaternion<T>* out, std::size_t n) {
  slerp(a, b, t, n, out);
}
/// Deprecated: batch::slerp(a, b, t, n, out).
template <typename T>
[[deprecated("use batch::slerp(a, b, t, n, out): inputs, count, output")]] void slerp(
    const Quaternion<T>& a, const Quaternion<T>& b, const T* t, Quaternion<T>* out, std::size_t n) {
  slerp(a, b, t, n, out);
}

}  // namespace batch
}  // namespace hamilton
