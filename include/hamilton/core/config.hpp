// hamilton/core/config.hpp — every configuration macro of hamilton, in one place: what the
// compiler and target offer, which kernels are compiled in, and the precondition hook.
// Nothing else in hamilton defines a HAMILTON_* macro, except version.hpp (the version) and
// a kernel's local helpers, which it #undefs at its end. docs/internals.md says which header
// uses which.
//
// A user may define, before including hamilton:
//  - HAMILTON_ASSERT(condition, message): the check of a documented precondition (default:
//    assert, so off under NDEBUG); a replacement may throw, log or abort, and must not
//    return normally when the condition is false if the caller relies on the check;
//  - HAMILTON_DISABLE_DISPATCH: compile only the build's own target (no AVX2 / AVX-512
//    clones; hamilton/dispatch.hpp);
//  - HAMILTON_DISABLE_SSE_PRODUCT: keep the written-out product and SLERP formulas in
//    baseline x86-64 builds instead of the SSE2 kernels;
//  - HAMILTON_BATCH_STREAMING_BYTES: the output size above which batch loops write with
//    non-temporal stores (default 8 MiB; a very large value turns streaming off).
#pragma once

#include <cassert>
#include <cstddef>

// ---- Compiler attributes -------------------------------------------------------------

/// Forces inlining of the small hot-path functions, so that loops over them vectorise
/// (GCC otherwise stops inlining slerp's ~100 operations into a caller's loop).
#if defined(__GNUC__) || defined(__clang__)
#define HAMILTON_ALWAYS_INLINE inline __attribute__((always_inline))
#elif defined(_MSC_VER)
#define HAMILTON_ALWAYS_INLINE __forceinline
#else
#define HAMILTON_ALWAYS_INLINE inline
#endif

/// Keeps a function out of line: compiled for the build's own target even where a dispatched
/// clone calls it.
#if defined(__GNUC__) || defined(__clang__)
#define HAMILTON_NOINLINE __attribute__((noinline))
#elif defined(_MSC_VER)
#define HAMILTON_NOINLINE __declspec(noinline)
#else
#define HAMILTON_NOINLINE
#endif

/// Marks the arrays of hamilton's batch loops as not overlapping.
#if defined(__GNUC__) || defined(__clang__)
#define HAMILTON_RESTRICT __restrict__
#elif defined(_MSC_VER)
#define HAMILTON_RESTRICT __restrict
#else
#define HAMILTON_RESTRICT
#endif

/// For lambdas run inside the dispatched clones: inlined, so that they are compiled for the
/// clone's target rather than the build's.
#if defined(__GNUC__) || defined(__clang__)
#define HAMILTON_LAMBDA_INLINE __attribute__((always_inline))
#else
#define HAMILTON_LAMBDA_INLINE
#endif

// ---- Floating-point model -------------------------------------------------------------

/// 1 where the compiler may assume that no value is NaN or infinite (-ffinite-math-only, part
/// of -ffast-math; GCC and Clang define __FINITE_MATH_ONLY__ to 1 then) and folds
/// isfinite(x), isnan(x) and x != x to constants.
#if defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__
#define HAMILTON_FINITE_MATH_ONLY 1
#else
#define HAMILTON_FINITE_MATH_ONLY 0
#endif

/// 1 where std::sqrt of a negative number must set errno (GCC's and Clang's default
/// -fmath-errno; they define __NO_MATH_ERRNO__ under -fno-math-errno and -ffast-math). There
/// the compilers keep a call to sqrt behind a branch and do not vectorise a loop containing one.
#if defined(__NO_MATH_ERRNO__)
#define HAMILTON_SQRT_SETS_ERRNO 0
#else
#define HAMILTON_SQRT_SETS_ERRNO 1
#endif

// ---- Kernels for the build's own target ------------------------------------------------

/// The SSE2 kernels of the product, q → R and SLERP (kernels/*_sse2.hpp) where the target
/// has SSE2 and not AVX (baseline x86-64, as distributions and CMake's Release build): the
/// written-out formulas compile there to scalar code (1.2x Eigen's SSE product in double and
/// 2.2x in float at -O2). With AVX and above the compiler vectorises loops across elements,
/// better than a fixed lane layout.
#if defined(__SSE2__) && !defined(__AVX__) && !defined(HAMILTON_DISABLE_SSE_PRODUCT) && \
    (defined(__GNUC__) || defined(__clang__))
#define HAMILTON_SSE_PRODUCT 1
#define HAMILTON_SSE_SLERP 1
#else
#define HAMILTON_SSE_PRODUCT 0
#define HAMILTON_SSE_SLERP 0
#endif

/// The branch-free R → q kernels compiled for the build's own target
/// (kernels/from_rotation_matrix_avx2.hpp, _avx512.hpp) and the AVX-512 product
/// (kernels/product_avx512.hpp): -march=native on such a CPU, or -mavx2 -mfma.
#if defined(__AVX2__) && defined(__FMA__) && (defined(__GNUC__) || defined(__clang__))
#define HAMILTON_HAVE_AVX2_KERNELS 1
#else
#define HAMILTON_HAVE_AVX2_KERNELS 0
#endif
#if defined(__AVX512F__) && (defined(__GNUC__) || defined(__clang__))
#define HAMILTON_HAVE_AVX512_KERNELS 1
#else
#define HAMILTON_HAVE_AVX512_KERNELS 0
#endif
#if HAMILTON_HAVE_AVX512_KERNELS && defined(__AVX512VL__) && HAMILTON_HAVE_AVX2_KERNELS
#define HAMILTON_HAVE_AVX512VL_KERNELS 1
#else
#define HAMILTON_HAVE_AVX512VL_KERNELS 0
#endif

/// Non-temporal stores for the batch loops (core/batch_loop.hpp).
#if defined(__SSE2__) || defined(_M_X64)
#define HAMILTON_HAVE_STREAMING_STORES 1
#else
#define HAMILTON_HAVE_STREAMING_STORES 0
#endif
#ifndef HAMILTON_BATCH_STREAMING_BYTES
#define HAMILTON_BATCH_STREAMING_BYTES (std::size_t(8) << 20)
#endif

// ---- Run-time dispatch (core/dispatch.hpp) ---------------------------------------------

#if !defined(HAMILTON_DISABLE_DISPATCH) && (defined(__x86_64__) || defined(__i386__)) && \
    (defined(__GNUC__) || defined(__clang__))
#define HAMILTON_DISPATCH 1
#else
#define HAMILTON_DISPATCH 0
#endif

/// The clones that can add something to the build's own target.
#if HAMILTON_DISPATCH && !defined(__AVX512F__)
#define HAMILTON_DISPATCH_AVX512 1
#else
#define HAMILTON_DISPATCH_AVX512 0
#endif
#if HAMILTON_DISPATCH && !(defined(__AVX2__) && defined(__FMA__)) && !defined(__AVX512F__)
#define HAMILTON_DISPATCH_AVX2 1
#else
#define HAMILTON_DISPATCH_AVX2 0
#endif

/// The target attributes of the clones. GCC also gets, as optimize attributes:
/// -fno-trapping-math (it changes no result of hamilton's code, which never tests the
/// floating-point exception flags; with it GCC if-converts the selects of the loops for
/// AVX2, which has no masked arithmetic), -ffp-contract=off (so that the clones round as a
/// baseline build does: their results equal the build's own loop's to within 1 eps), and
/// -O3's vectoriser (so that a -O2 build, whose cost model vectorises almost nothing,
/// dispatches as well). Clang does not model traps in its vectoriser and vectorises at -O2.
#if defined(__clang__)
#define HAMILTON_TARGET_AVX2 __attribute__((target("avx2,fma")))
#define HAMILTON_TARGET_AVX512 __attribute__((target("avx512f,avx512vl,avx512dq,avx512bw,avx2,fma")))
#else
#define HAMILTON_CLONE_OPTIMIZE \
  optimize("no-trapping-math", "fp-contract=off", "tree-vectorize", "vect-cost-model=dynamic", "peel-loops")
#define HAMILTON_TARGET_AVX2 __attribute__((target("avx2,fma"), HAMILTON_CLONE_OPTIMIZE))
#define HAMILTON_TARGET_AVX512 \
  __attribute__((target("avx512f,avx512vl,avx512dq,avx512bw,avx2,fma"), HAMILTON_CLONE_OPTIMIZE))
#endif

/// The hand-written AVX-512 kernels (kernels/slerp_chord_avx512.hpp,
/// kernels/georeference_avx512.hpp): compiled where the build targets AVX-512 (F, VL, DQ,
/// BW), or as clones for run-time dispatch; HAMILTON_AVX512_KERNEL marks their functions
/// (plain inline in an AVX-512 build, the clone's target attribute otherwise), and
/// detail::avx512_kernels_active() says whether they run now.
#if (defined(__GNUC__) || defined(__clang__)) && \
    ((defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512DQ__) && defined(__AVX512BW__)) || \
     HAMILTON_DISPATCH_AVX512)
#define HAMILTON_AVX512_KERNELS 1
#if defined(__AVX512F__)
#define HAMILTON_AVX512_KERNEL inline
#else
#define HAMILTON_AVX512_KERNEL HAMILTON_TARGET_AVX512 inline
#endif
#else
#define HAMILTON_AVX512_KERNELS 0
#endif

/// The hand-written AVX2 + FMA kernels (kernels/slerp_chord_avx2.hpp): compiled where the
/// build targets AVX2 and FMA, or as clones for run-time dispatch; HAMILTON_AVX2_KERNEL marks
/// their functions, and detail::avx2_kernels_active() says whether they run now (where the
/// AVX-512 kernels do not).
#if (defined(__GNUC__) || defined(__clang__)) && ((defined(__AVX2__) && defined(__FMA__)) || HAMILTON_DISPATCH_AVX2)
#define HAMILTON_AVX2_KERNELS 1
#if defined(__AVX2__) && defined(__FMA__)
#define HAMILTON_AVX2_KERNEL inline
#else
#define HAMILTON_AVX2_KERNEL HAMILTON_TARGET_AVX2 inline
#endif
#else
#define HAMILTON_AVX2_KERNELS 0
#endif

// ---- Preconditions --------------------------------------------------------------------

/// Checks a documented precondition of a hot-path function: by default assert (on unless
/// NDEBUG), with the message in the expression so that it is printed. Define it before
/// including hamilton to replace it (as Eigen's eigen_assert and Sophus's SOPHUS_ENSURE).
#ifndef HAMILTON_ASSERT
#define HAMILTON_ASSERT(condition, message) assert((condition) && message)
#endif
