#pragma once
// Wall time of a simulation's steps split by phase, for `particula bench`. A plain value owned by
// the simulation's scratch space; nothing global. The clock is read a handful of times per step.
#include <chrono>
#include <cstdint>

namespace particula {

struct StepTimes {
  double neighbours = 0.0;   // cell lists, reordering, pair lists [s]
  double density = 0.0;      // density summation or continuity (with its gradient), EOS [s]
  double forces = 0.0;       // ghost states, stresses, accelerations, body and contact forces [s]
  double integration = 0.0;  // kicks, drift, bodies, time step, stability checks [s]
  std::uint64_t pairs = 0;   // pair interactions within the support, summed over the steps

  double total() const { return neighbours + density + forces + integration; }
};

// Adds the time since the last lap (or construction) to a phase: lap(times.density).
class PhaseClock {
 public:
  PhaseClock() : last_(std::chrono::steady_clock::now()) {}
  void lap(double& phase) {
    const auto now = std::chrono::steady_clock::now();
    phase += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

 private:
  std::chrono::steady_clock::time_point last_;
};

}  // namespace particula
