// hamilton/core/parallel.hpp — the thread-parallel forms of the batch operations: how many
// threads to use (hamilton::Threads), and the split of n elements into contiguous ranges, one
// per thread (std::thread; header-only, no pool: a call starts its threads and joins them).
//
// Every parallel form computes each element as the serial form does, so the results are the
// serial ones bit for bit: the ranges start where the serial form's own blocks start (for
// to_mapping_frame its chunks of 2048 points; for the batch functions multiples of 64 elements
// from the output's first 64-byte boundary, where their vector loops start; for sorted
// trajectory samples where a segment's run starts). Below min_parallel elements per thread,
// fewer threads.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <utility>
#include <vector>

namespace hamilton {

/// How many threads a batch operation may use, as its first argument:
/// `batch::slerp(Threads{4}, a, b, t, n, out)`, `Threads::all()` for every hardware thread.
/// Threads{1} (or 0) is the serial form. Below 16384 elements per thread the operation uses
/// fewer threads (one below 32768 elements): starting a thread costs about as much as
/// computing a few thousand elements.
struct Threads {
  unsigned count = 1;  ///< the most threads to use, the calling one included

  /// Every hardware thread (std::thread::hardware_concurrency(), 1 where it is unknown).
  static Threads all() {
    const unsigned n = std::thread::hardware_concurrency();
    return Threads{n == 0 ? 1u : n};
  }
};

namespace detail {

/// The fewest elements a thread is given.
inline constexpr std::size_t min_parallel = 16384;

/// Calls f(first, count) over [0, n) in contiguous ranges, one per thread; the calling thread
/// takes the first range. Range i > 0 starts at boundary(n i / k), which must not decrease with
/// its argument nor exceed n. An exception from any range is rethrown after every thread has
/// finished: the one of the lowest range, so that the first offender by index is the one
/// named, as in the serial form.
template <typename Boundary, typename F>
void parallel_ranges_at(Threads threads, std::size_t n, Boundary&& boundary, F&& f) {
  const std::size_t most = std::max<std::size_t>(1, n / min_parallel);
  const std::size_t k = std::min<std::size_t>(std::max(1u, threads.count), most);
  if (k <= 1) {
    f(std::size_t(0), n);
    return;
  }
  std::vector<std::size_t> start(k + 1);
  for (std::size_t i = 0; i <= k; ++i) {
    start[i] = i == 0 ? 0 : i == k ? n : std::max(start[i - 1], boundary(n / k * i + (n % k) * i / k));
  }
  std::vector<std::exception_ptr> errors(k);
  std::vector<std::thread> workers;
  workers.reserve(k - 1);
  const auto run = [&](std::size_t i) {
    try {
      if (start[i + 1] > start[i]) f(start[i], start[i + 1] - start[i]);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  };
  for (std::size_t i = 1; i < k; ++i) {
    try {
      workers.emplace_back(run, i);
    } catch (...) {  // no thread to be had: run the range here
      run(i);
    }
  }
  run(0);
  for (std::thread& w : workers) w.join();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

/// parallel_ranges_at with the ranges starting at offset + a multiple of grain (the first at
/// 0): where the serial form blocks its elements from an offset (the batch functions' vector
/// loops start at the output's first 64-byte boundary), every range then blocks them alike.
template <typename F>
void parallel_ranges(Threads threads, std::size_t n, std::size_t grain, F&& f, std::size_t offset = 0) {
  parallel_ranges_at(
      threads, n,
      [&](std::size_t s) { return std::min(n, s < offset ? offset : offset + (s - offset) / grain * grain); },
      std::forward<F>(f));
}

}  // namespace detail
}  // namespace hamilton
