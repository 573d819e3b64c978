#pragma once
// One evaluation of the right-hand side: from the positions, velocities and densities in the
// state, compute densities (summation, or the continuity equation's update), pressures, ghost states of walls and bodies, stresses,
// fluid accelerations and density rates, body-particle forces, contact forces, and the bodies'
// accelerations. Every loop is a gather over one particle's neighbours, so the result does not
// depend on the thread count.
#include <cstdint>
#include <vector>

#include "core/domain.hpp"
#include "core/parallel.hpp"
#include "core/particle_fields.hpp"
#include "neighbours/cell_list.hpp"
#include "neighbours/pair_list.hpp"
#include "physics/pair_terms.hpp"
#include "sim/models.hpp"
#include "core/state.hpp"
#include "sim/step_times.hpp"

namespace particula {

// Cell lists of each set, and the pair lists every pass reads: fluid-fluid, fluid-wall,
// fluid-body (fluid queries) and wall-fluid, body-fluid (solid queries).
// fluid_blocks: the fluid's blocks for the threads (core/parallel.hpp); the fluid's pair lists
// are built, and the fluid passes run, in them.
struct Neighbours {
  CellList fluid, walls, bodies;
  PairList ff, fw, fb, wf, bf;
  Blocks fluid_blocks;
};

struct Scratch {
  std::vector<Vec> contact;    // contact force per body particle [N/m]
  std::vector<double> moment;  // per body particle: sum over its fluid pairs of (x_f - x_k) x f [N]
  std::vector<double> shepard_walls, shepard_bodies;  // sum of W over fluid neighbours
  std::vector<FilmContact> film_contacts;             // this step's (physics/static_film_contact.hpp)
  std::vector<Mat> grad_v;     // renormalised velocity gradient per fluid particle (particle-scale stabilisation)
  Reciprocals fluid_recip, wall_recip, body_recip;
  FluidParticles reorder;      // the buffers for sorting the fluid by cell (core/particle_fields.hpp)
  StepTimes times;             // accumulated by evaluate() and Simulation::step()
  // The fluid-fluid momentum terms of the catalogue's models eight pairs at a time where the
  // processor has AVX-512 (sim/full_stress_pair_terms.hpp; the same bits): a test may turn it off.
  bool avx512_pair_terms = true;
};

void build_neighbours(const Models& models, const Domain& domain, const State& state, Neighbours& n);

// Sorts the fluid particles by cell (neighbours close in memory), builds the neighbour lists and
// evaluates. With the continuity equation the density is advanced here by dt (rho^{n+1} = rho^n + dt D,
// D at the new positions with the half-step velocities); dt = 0 evaluates without advancing.
void evaluate(const Models& models, const Domain& domain, State& state, Neighbours& n, Scratch& scratch, double dt);

// The largest step the CFL, viscous, force and contact limits allow.
double stable_time_step(const Models& models, const State& state);

}  // namespace particula
