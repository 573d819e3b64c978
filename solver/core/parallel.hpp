#pragma once
// How the particle loops are shared between threads. The pair loops hand out fixed chunks of
// consecutive particles round-robin: the set is sorted by cell, so the cost per particle varies
// with position (full supports inside the fluid, half supports at the free surface), and
// contiguous halves would leave one thread idle while the other finishes. The assignment never
// changes what a particle's sums are, so results do not depend on it or on the thread count.
namespace particula {

inline constexpr int particle_chunk = 256;

// Blocks per thread of a pair-list build (each block fills its own region of the pair arrays).
inline constexpr int pair_blocks_per_thread = 16;

}  // namespace particula
