// hamilton/impl/sorted_queries.hpp — the batch sampling shared by the trajectories:
// which segment a time falls in, one pass that checks a batch of query times, and the
// walk that splits sorted queries into runs inside one segment.
#pragma once

#include <hamilton/core/dispatch.hpp>
#include <hamilton/core/parallel.hpp>
#include <hamilton/core/scalar.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace hamilton {

/// What one pass over a batch of query times found: the result of a trajectory's
/// checked_queries(), which its sample_checked() takes so that a caller that has already
/// checked a batch does not check it again.
struct QueryScan {
  bool inside;  ///< every time lies in the trajectory's span (NaN does not)
  bool sorted;  ///< the times never decrease
};

namespace detail {

/// The index i of the segment [t_i, t_{i+1}] of `knots` used for time t: the last i with
/// t_i ≤ t, clamped to [0, size − 2] (the first or last segment outside the span; a time
/// equal to the last knot uses the last segment). Precondition: at least two sorted knots.
template <typename Time>
std::size_t segment_of(const std::vector<Time>& knots, const Time& t) {
  const auto it = std::upper_bound(knots.begin(), knots.end(), t);
  const std::size_t i = it == knots.begin() ? 0 : static_cast<std::size_t>(it - knots.begin()) - 1;
  return std::min(i, knots.size() - 2);
}

using hamilton::QueryScan;

/// Scans n query times against the span [lo, hi] without a branch per time, vectorised
/// on the instructions simd_level() picks for float and double (a branch or a flag kept in
/// memory per time had cost as much as the evaluation the check guards). NaN is outside,
/// under -ffinite-math-only too. Sorted times without NaN, the usual case, take one
/// comparison per time: they lie in [lo, hi] when the first and the last do.
template <typename Time>
QueryScan scan_queries(const Time* HAMILTON_RESTRICT t, std::size_t n, const Time& lo, const Time& hi) {
  if constexpr (std::is_same_v<Time, double> || std::is_same_v<Time, float>) {
    // Flags as wide as the times, so that a vector of comparisons is a vector of flags.
    using Flag = std::conditional_t<std::is_same_v<Time, double>, std::uint64_t, std::uint32_t>;
    if (n == 0) return QueryScan{true, true};
    // Sorted and without NaN: !(t[i] ≥ t[i − 1]) is true for a descent and for a NaN on
    // either side, where NaN is honoured; under -ffinite-math-only the bits say NaN.
    Flag unordered = 0;
    dispatched([&]() HAMILTON_LAMBDA_INLINE {
      Flag u = 0;
      for (std::size_t i = 1; i < n; ++i) {
#if HAMILTON_FINITE_MATH_ONLY
        u |= static_cast<Flag>(t[i] < t[i - 1]) | static_cast<Flag>(is_nan(t[i]));
#else
        u |= static_cast<Flag>(!(t[i] >= t[i - 1]));
#endif
      }
      unordered = u;
    });
    if (unordered == 0 && !is_nan(t[0])) return QueryScan{t[0] >= lo && t[n - 1] <= hi, true};
    // Otherwise each time against the span, and the order again.
    Flag outside = 0, descending = 0;
    dispatched([&, l = lo, h = hi]() HAMILTON_LAMBDA_INLINE {
      Flag o = 0, d = 0;
      for (std::size_t i = 0; i < n; ++i) {
        o |= static_cast<Flag>(!(t[i] >= l)) | static_cast<Flag>(!(t[i] <= h)) | static_cast<Flag>(is_nan(t[i]));
      }
      for (std::size_t i = 1; i < n; ++i) d |= static_cast<Flag>(t[i] < t[i - 1]);
      outside = o;
      descending = d;
    });
    return QueryScan{outside == 0, descending == 0};
  } else {
    bool inside = true, sorted = true;
    for (std::size_t i = 0; i < n; ++i) {
      inside = inside && !is_nan(t[i]) && t[i] >= lo && t[i] <= hi;
      if (i > 0) sorted = sorted && !(t[i] < t[i - 1]);
    }
    return QueryScan{inside, sorted};
  }
}

/// scan_queries, and where it finds a time outside [lo, hi] or NaN, at()'s checks time by
/// time in order: on_nan() for a NaN, on_outside(t) for a time outside the span, each
/// throwing (or, for on_outside under an extrapolating policy, returning), so that a batch
/// reports its first offending time before it writes anything.
template <typename Time, typename OnNan, typename OnOutside>
QueryScan checked_queries(const Time* t, std::size_t n, const Time& lo, const Time& hi, OnNan&& on_nan,
                          OnOutside&& on_outside) {
  const QueryScan scan = scan_queries(t, n, lo, hi);
  if (!scan.inside) {
    for (std::size_t i = 0; i < n; ++i) {
      if (is_nan(t[i])) on_nan();
      if (!(t[i] >= lo && t[i] <= hi)) on_outside(t[i]);
    }
  }
  return scan;
}

/// The first index at or after b where a sorted batch of n query times starts a new run of
/// for_each_segment_run over these knots, or b itself where t[b] lies outside the span (those
/// times are taken one by one): a range that starts there is split into the serial form's runs.
template <typename Time>
std::size_t next_run_start(const std::vector<Time>& knots, const Time* t, std::size_t n, std::size_t b) {
  if (b >= n || !(t[b] >= knots.front()) || t[b] >= knots.back()) return b;
  const Time& end = knots[segment_of(knots, t[b]) + 1];
  return static_cast<std::size_t>(std::lower_bound(t + b, t + n, end) - t);
}

/// A trajectory's sample() on up to threads.count threads (core/parallel.hpp): the times checked
/// in ranges of multiples of 2048 (check(times, count) → QueryScan, throwing as the serial check
/// does; the lowest range's exception is the one rethrown) and the scans combined into the whole
/// batch's (sorted also across the ranges' ends); then sample(first, count, scan) by range,
/// sorted batches split where a run of one segment starts (next_run_start), so that every run
/// is the serial form's and every time is computed as it computes it.
template <typename Time, typename Check, typename Sample>
void parallel_sample(Threads threads, const std::vector<Time>& knots, const Time* t, std::size_t n, Check&& check,
                     Sample&& sample) {
  if (n == 0) return;
  constexpr std::size_t grain = 2048;
  std::vector<QueryScan> scans(n / grain + 1, QueryScan{true, true});
  parallel_ranges(threads, n, grain, [&](std::size_t f, std::size_t m) { scans[f / grain] = check(t + f, m); });
  QueryScan whole{true, true};
  for (const QueryScan& s : scans) {
    whole.inside = whole.inside && s.inside;
    whole.sorted = whole.sorted && s.sorted;
  }
  for (std::size_t b = grain; b < n && whole.sorted; b += grain) whole.sorted = t[b - 1] <= t[b];
  parallel_ranges_at(
      threads, n, [&](std::size_t b) { return whole.sorted ? next_run_start(knots, t, n, b) : b; },
      [&](std::size_t f, std::size_t m) { sample(f, m, whole); });
}

/// Splits the sorted queries t[i, n) that lie in the knots' span into runs inside one
/// segment [t_k, t_{k+1}) and calls run(k, first, count) for each (count may be 0 for
/// the last segment); the end of a run is found by galloping, segments without a query are skipped by a
/// binary search. Returns
/// the index of the first query not handed over: n, or the first time ≥ the last knot.
/// Preconditions: t[i] ≥ knots.front(), t sorted, at least two knots.
template <typename Time, typename Run>
std::size_t for_each_segment_run(const std::vector<Time>& knots, const Time* t, std::size_t i, std::size_t n,
                                 Run&& run) {
  const std::size_t segments = knots.size() - 1;
  for (std::size_t k = i < n ? segment_of(knots, t[i]) : 0; k < segments && i < n; ++k) {
    const Time& end = knots[k + 1];
    if (t[i] >= end && k + 1 < segments) {
      k = segment_of(knots, t[i]) - 1;  // no query in this segment: jump ahead
      continue;
    }
    // The first j with t[j] ≥ end: galloping from i, then a binary search in the last step.
    std::size_t j = i;
    if (t[i] < end) {
      std::size_t below = i, step = 1;  // t[below] < end
      while (below + step < n && t[below + step] < end) {
        below += step;
        step *= 2;
      }
      const std::size_t limit = std::min(below + step, n);  // limit = n or t[limit] ≥ end
      j = static_cast<std::size_t>(std::lower_bound(t + below + 1, t + limit, end) - t);
    }
    run(k, i, j - i);
    i = j;
  }
  return i;
}

}  // namespace detail
}  // namespace hamilton
