#pragma once
// Everything that evolves in time: the particle sets, the rigid bodies and the clock. A
// checkpoint is this struct written whole; restarting from it gives the same bits.
#include <cstdint>
#include <vector>

#include "core/particles.hpp"
#include "core/rigid_body.hpp"

namespace particula {

struct State {
  double time = 0.0;
  std::uint64_t step = 0;
  double dt = 0.0;  // the step the limits allow next
  FluidParticles fluid;
  WallParticles walls;
  BodyParticles body_particles;
  std::vector<RigidBody> bodies;
};

// The fluid particle of largest speed: its index (0 when there is none) and its speed squared.
struct FastestParticle {
  std::size_t index = 0;
  double speed2 = 0.0;
};
inline FastestParticle fastest_fluid_particle(const State& s) {
  FastestParticle f;
  for (std::size_t i = 0; i < s.fluid.size(); ++i) {
    const double q = s.fluid.v[i].squaredNorm();
    if (q > f.speed2) f = {i, q};
  }
  return f;
}

// The box that holds every particle of every set (lo > hi when there is none).
struct ParticleBounds {
  Vec lo = Vec::Constant(1e300), hi = Vec::Constant(-1e300);
};
inline ParticleBounds particle_bounds(const State& s) {
  ParticleBounds b;
  for (const auto* xs : {&s.fluid.x, &s.walls.x, &s.body_particles.x})
    for (const auto& x : *xs) { b.lo = b.lo.cwiseMin(x); b.hi = b.hi.cwiseMax(x); }
  return b;
}

}  // namespace particula
