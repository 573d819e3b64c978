#pragma once
// Reordering a particle set in place by a permutation (new position k holds old particle
// order[k]), through buffers kept between calls so that a step allocates nothing.
#include <cstdint>
#include <utility>
#include <vector>

#include "core/particles.hpp"

namespace particula {

struct ReorderBuffers {
  std::vector<Vec> vec;
  std::vector<double> scalar;
  std::vector<Mat> mat;
  std::vector<std::int32_t> id;
};

template <class T>
void permute(std::vector<T>& field, const std::vector<std::uint32_t>& order, std::vector<T>& buffer) {
  buffer.resize(field.size());
  const std::int64_t n = static_cast<std::int64_t>(field.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < n; ++k) buffer[k] = field[order[k]];
  std::swap(field, buffer);
}

// Every per-particle field of the fluid set, so that any field read before it is recomputed
// (accelerations for the first kick, pressures for output) stays with its particle.
inline void reorder(FluidParticles& F, const std::vector<std::uint32_t>& order, ReorderBuffers& b) {
  permute(F.x, order, b.vec);
  permute(F.v, order, b.vec);
  permute(F.a, order, b.vec);
  permute(F.grad_rho, order, b.vec);
  permute(F.m, order, b.scalar);
  permute(F.rho, order, b.scalar);
  permute(F.drho, order, b.scalar);
  permute(F.p, order, b.scalar);
  permute(F.tau, order, b.mat);
  permute(F.id, order, b.id);
}

}  // namespace particula
