#pragma once
// A simulation: the state, the models it is advanced with and the box, passed around as a value.
// step() advances by one kick-drift-kick step (velocity Verlet; for rigid bodies this is Newmark
// with beta = 0, gamma = 1/2). See docs/method.md for the scheme.
#include <vector>

#include "case/case.hpp"
#include "sim/evaluate.hpp"
#include "sim/models.hpp"
#include "core/state.hpp"

namespace particula {

struct ProbeSample {
  double p = 0.0;
  Vec v = Vec::Zero();
  bool wet = false;  // a fluid particle lies within the support
};

struct Energy {
  double kinetic = 0.0;    // fluid + bodies [J/m]
  double potential = 0.0;  // -m g.x, fluid + bodies [J/m]
};

class Simulation {
 public:
  // fresh: the state of a new scene (scene/build_scene.hpp), evaluated once before the first step;
  // restored: a saved state (a checkpoint of the same case), taken as it is.
  enum class Start { fresh, restored };
  // The case's models act on the given box and state; run/start.hpp builds both from a case.
  Simulation(const Case& c, Domain domain, State state, Start start = Start::fresh);

  // One step of at most dt_limit (to land on output times); checks stability afterwards.
  void step(double dt_limit = 1e300);

  // Parameter changes between steps (the live viewer, studies): models are rebuilt from the case.
  void update_case(const Case& c);

  const Case& config() const { return case_; }
  const Models& models() const { return models_; }
  const Domain& domain() const { return domain_; }
  const State& state() const { return state_; }
  State& mutable_state() { return state_; }

  // Wall time per phase and pair interactions, summed over the steps since the last reset.
  const StepTimes& step_times() const { return scratch_.times; }
  void reset_step_times() { scratch_.times = StepTimes{}; }
  // Whether the catalogue's fluid-fluid momentum terms run eight pairs at a time where the
  // processor has AVX-512 (the default; the same bits either way, sim/full_stress_pair_terms.hpp).
  void use_avx512_pair_terms(bool on) { scratch_.avx512_pair_terms = on; }
  // Pair interactions within the support at the last evaluation (all pair lists).
  std::size_t pair_interactions() const;
  // Bytes held by the particle stores, cell lists and pair lists (capacity).
  std::size_t memory_bytes() const;

  Energy energy() const;
  // The Shepard average of the fluid at x (pressure and velocity).
  ProbeSample sample(const Vec& x) const;
  // A probe of the case: its points sampled and averaged (case/case.hpp, ProbeSpec).
  ProbeSample sample(const ProbeSpec& probe) const;

 private:
  void initialise();

  Case case_;
  Models models_;
  Domain domain_;
  State state_;
  Neighbours neighbours_;
  Scratch scratch_;
};

}  // namespace particula
