#pragma once
// How the particle loops are shared between threads. Every loop over a particle set, the pair
// list builds included, hands out the same chunks of consecutive particles round-robin
// (schedule(static, chunk_for(n))): the set is sorted by cell, so the cost per particle varies
// with position (full supports inside the fluid, half supports at the free surface), and
// contiguous halves would leave one thread idle while the other finishes; and with the same
// chunks everywhere a thread reads the pairs and particle fields it wrote itself, instead of
// pulling them from the other core's cache every step. The assignment never changes what a
// particle's sums are, so results do not depend on it or on the thread count.
#include <algorithm>
#include <cstdint>

#include <omp.h>

namespace particula {

// The largest chunk: 65536 particles (1 MB of a position array). Memory bandwidth on this
// project's 2-core machine scales with threads only for long runs of consecutive addresses: a
// triad over 256 MB arrays with round-robin chunks of 2048 doubles reached 36 GB/s on 2 threads
// as on 1; chunks of 32768 doubles 63 GB/s, 131072 and more 65-68 GB/s (docs/performance.md).
// Below 1 M particles the eight chunks per thread of chunk_for set the size.
inline constexpr int particle_chunk = 65536;

// The chunk of a loop over n particles: particle_chunk, or less for a small set, so that every
// thread gets at least eight chunks (800 particles on 2 threads: chunks of 50, not one of 800
// that would leave the other thread idle).
inline int chunk_for(std::int64_t n) {
  const std::int64_t threads = std::max(1, omp_get_max_threads());
  return static_cast<int>(std::clamp<std::int64_t>(n / (8 * threads), 16, particle_chunk));
}

}  // namespace particula
