#pragma once
// What the planner benchmarks (trrt_vs_ompl, trrt_grid) share: the heap settling before a timed
// run and the median.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

namespace proxemics::benchmarks {

// Untimed, before every timed run: one allocation of 64 KiB (above glibc's small-bin sizes,
// below its mmap threshold) and its release. glibc defers merging the small blocks a run frees
// (its fast bins) to the next large allocation, so without this the first large allocation of a
// run pays for the previous run's frees: OMPL's planners free thousands of small motions and
// states, and our trees allocate k-d buckets, so our first solve after OMPL's paid for OMPL's
// frees (compare trrt_vs_ompl --no-settle; docs/benchmarks.md, "Heap"). Every planner gets it,
// whatever ran before.
inline void settle_heap() {
  void* volatile block = std::malloc(std::size_t(64) << 10);
  std::free(block);
}

inline double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace proxemics::benchmarks
