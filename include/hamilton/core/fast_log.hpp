// hamilton/core/fast_log.hpp — a branch-free log1p and exp for double, written as
// core/fast_trig.hpp's functions are, so that loops over them vectorise: no calls, no branches,
// only arithmetic, divisions (two in log1p), and bit operations on the 64-bit representation (the
// exponent read off by a shift and converted through int32). For the batch transverse Mercator
// (hamilton/impl/transverse_mercator_batch.hpp), where asinh x = log1p(x + x²/(1 + √(1 + x²)))
// gives the spherical projection's η', and exp the hyperbolic functions of the inverse.
//
// Method: u = 1 + x rounded, with its rounding error e (Knuth's TwoSum) kept as the
// first-order correction e/u; u = 2^k m with m ∈ [√2/2, √2) from the bits; f = m − 1 (exact),
// s = f/(2 + f), log m = 2 atanh s = f − f²/2 + s (f²/2 + R(s²)), R the atanh series
// 2z/3 + 2z²/5 + … + 2z¹⁰/21 (z = s² ≤ 0.0295: the first neglected term is below 2^-60 of
// log m); log u = k ln 2 + log m with ln 2 in two parts (the first has 20 significant bits, so
// k·ln2_hi is exact). Accuracy (tests/test_fast_trig.cpp, against long double): within 1 ulp.
// Under -ffast-math the correction e may be folded to 0: log1p(x) is then log(1 + x) to
// rounding, accurate to 1 ulp of 1 absolutely rather than relatively for tiny x.
#pragma once

#include <hamilton/core/fast_trig.hpp>  // nearest_int32
#include <hamilton/core/scalar.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>

namespace hamilton {
namespace detail {

/// log(1 + x), branch-free. Precondition: x finite, with 1 + x a normal double (x > −1 + 2^-1022);
/// NaN gives NaN (unless -ffinite-math-only).
HAMILTON_ALWAYS_INLINE double fast_log1p(double x) {
  const double u = 1.0 + x;
  const double bv = u - 1.0;
  const double rounding = (1.0 - (u - bv)) + (x - bv);  // 1 + x − u exactly (TwoSum)
  std::uint64_t bits;
  std::memcpy(&bits, &u, sizeof bits);
  // Adding 2^62 − bits(√2/2) moves the exponent's boundary from 1 to √2/2 and biases it by
  // 1024, so that the shift below gives k + 1024 ≥ 0 for every normal u.
  const std::uint64_t t = bits + 0x00195F619980C433ull;
  const std::uint64_t m_bits = (t & 0x000FFFFFFFFFFFFFull) + 0x3FE6A09E667F3BCDull;
  double m;
  std::memcpy(&m, &m_bits, sizeof m);
  // k by an int32 conversion: through the 2^52 trick (a double 2^52 + k less 2^52) -ffast-math
  // would distribute k·ln 2 over that difference and lose k's digits.
  const double k = static_cast<double>(static_cast<std::int32_t>(t >> 52) - 1024);
  const double f = m - 1.0;                         // exact (Sterbenz's lemma, m ∈ [0.7, 1.5))
  const double s = f / (2.0 + f);
  const double z = s * s;
  // R(z) = Σ_{j=1}^{10} 2 z^j/(2j + 1) by Estrin's scheme.
  const double z2 = z * z;
  const double z4 = z2 * z2;
  const double z8 = z4 * z4;
  const double r12 = 0.6666666666666666 + z * 0.4;
  const double r34 = 0.2857142857142857 + z * 0.2222222222222222;
  const double r56 = 0.18181818181818182 + z * 0.15384615384615385;
  const double r78 = 0.13333333333333333 + z * 0.11764705882352941;
  const double r910 = 0.10526315789473684 + z * 0.09523809523809523;
  const double R = z * (((r12 + z2 * r34) + z4 * (r56 + z2 * r78)) + z8 * r910);
  const double hfsq = 0.5 * f * f;
  constexpr double ln2_hi = 0.6931467056274414;       // 0x3FE62E4200000000
  constexpr double ln2_lo = 4.7493250390316726e-07;   // ln 2 − ln2_hi
  return k * ln2_hi + (f - (hfsq - (s * (hfsq + R) + (k * ln2_lo + rounding / u))));
}

/// eˣ, branch-free: x = k ln 2 + r with k the integer nearest x/ln 2 (|r| ≤ ln 2 / 2, ln 2 in the
/// two parts of fast_log1p, k·ln2_hi exact), e^r by its Taylor series to r¹³ (the first neglected
/// term below 2^-57 of e^r) by Estrin's scheme, and 2^k from the bits. 0.98 ulp measured for
/// |x| ≤ 700 (tests/test_fast_trig.cpp, whose bound is 1.5); beyond 708, e^±708 (x is clamped first, so that the
/// conversion to k is defined for every input); NaN and ±∞ give NaN (unless -ffinite-math-only).
HAMILTON_ALWAYS_INLINE double fast_exp(double x) {
  constexpr double ln2_hi = 0.6931467056274414;
  constexpr double ln2_lo = 4.7493250390316726e-07;
  // (copysign rather than a constant arm: core/fast_trig.hpp's rule for selects in loops. NaN
  // fails the test and takes ±708.)
  const double xc = std::fabs(x) < 708.0 ? x : std::copysign(708.0, x);
  const std::int32_t k = nearest_int32(xc * 1.4426950408889634);  // x / ln 2
  const double kd = static_cast<double>(k);
  const double r = (xc - kd * ln2_hi) - kd * ln2_lo;
  const double r2 = r * r;
  const double r4 = r2 * r2;
  const double r8 = r4 * r4;
  // e^r − 1 − r = r² Q(r), Q's coefficients 1/n! for n = 2 … 13.
  const double q01 = 1.0 / 2 + r * (1.0 / 6);
  const double q23 = 1.0 / 24 + r * (1.0 / 120);
  const double q45 = 1.0 / 720 + r * (1.0 / 5040);
  const double q67 = 1.0 / 40320 + r * (1.0 / 362880);
  const double q89 = 1.0 / 3628800 + r * (1.0 / 39916800);
  const double q1011 = 1.0 / 479001600 + r * (1.0 / 6227020800);
  const double q = ((q01 + r2 * q23) + r4 * (q45 + r2 * q67)) + r8 * (q89 + r2 * q1011);
  const double er = 1.0 + (r + r2 * q);
  const std::uint64_t scale_bits = static_cast<std::uint64_t>(static_cast<std::int64_t>(k) + 1023) << 52;
  double scale;
  std::memcpy(&scale, &scale_bits, sizeof scale);
  return er * scale + (x - x);  // NaN for NaN and ±∞
}

}  // namespace detail
}  // namespace hamilton
