#pragma once
// How the particle loops are shared between threads. Every loop over a particle set, the pair
// list builds included, hands out the same chunks of consecutive particles round-robin
// (schedule(static, chunk_for(n))): with the same chunks everywhere a thread reads the pairs and
// particle fields it wrote itself, instead of pulling them from the other core's cache every
// step. Few, long chunks are faster than many short ones on this project's 2-core machine, for
// both reasons measured in docs/performance.md: every chunk boundary is a place where the two
// cores share cache lines, and memory bandwidth only scales with threads over long runs of
// consecutive addresses. The assignment never changes what a particle's sums are, so results do
// not depend on it or on the thread count.
#include <algorithm>
#include <cstdint>

#include <omp.h>

namespace particula {

// The largest chunk: 65536 particles (1 MB of a position array). Memory bandwidth on this
// project's 2-core machine scales with threads only for long runs of consecutive addresses: a
// triad over 256 MB arrays with round-robin chunks of 2048 doubles reached 36 GB/s on 2 threads
// as on 1; chunks of 32768 doubles 63 GB/s, 131072 and more 65-68 GB/s (docs/performance.md).
inline constexpr int particle_chunk = 65536;

// The chunk of a loop over n particles: two per thread, at most particle_chunk, at least 16.
// Measured (dam break, 2 threads, ms per step, two chunks per thread against eight):
// 12 k 1.77 against 1.97, 44 k 5.75 against 6.1, 168 k 25.5 against 25.3, 655 k 101 against 99.5
// (one per thread, contiguous halves, was as fast as two below 44 k).
inline int chunk_for(std::int64_t n) {
  const std::int64_t threads = std::max(1, omp_get_max_threads());
  return static_cast<int>(std::clamp<std::int64_t>(n / (2 * threads), 16, particle_chunk));
}

}  // namespace particula
