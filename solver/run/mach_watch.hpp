#pragma once
// The largest Mach number a run reaches, and a warning the first time it passes the limit of the
// weakly compressible model. Its density varies by the order of M^2 (Monaghan 1994, J. Comput.
// Phys. 110: the sound speed is chosen ten times the largest speed, M <= 0.1, for ~1 % density
// variation). Past M = 0.3 a flow is no longer taken as incompressible (the engineering bound,
// density changes of ~5 % there: Anderson, Fundamentals of Aerodynamics). Particula warns at
// that bound, not at the design target, since splashes and jets commonly pass M = 0.1 for a few
// particles in flows set up by the rule (the catalogue's dam breaks reach 0.2).
#include <cmath>
#include <cstdint>
#include <string>

#include "core/number_text.hpp"
#include "core/state.hpp"

namespace particula {

struct MachWatch {
  static constexpr double warn_above = 0.3;
  double c_s = 1.0;          // the case's reference sound speed [m/s]
  double largest = 0.0;      // the largest Mach number seen at the observed times
  bool warned = false;

  // Looks at the fluid's speeds; returns the warning to print the first time M passes the bound,
  // else an empty string.
  std::string observe(const State& s) {
    double v2 = 0.0;
    std::size_t at = 0;
    for (std::size_t i = 0; i < s.fluid.size(); ++i) {
      const double q = s.fluid.v[i].squaredNorm();
      if (q > v2) {
        v2 = q;
        at = i;
      }
    }
    const double mach = std::sqrt(v2) / c_s;
    if (mach > largest) largest = mach;
    if (warned || mach <= warn_above) return {};
    warned = true;
    return "warning: Mach number " + number_text(mach, 4) + " at step " + std::to_string(s.step) + ", t = " +
           number_text(s.time, 6) + " s (fluid particle " + std::to_string(s.fluid.id[at]) +
           "): above 0.3 the weakly compressible fluid is far from incompressible (its density varies by the order of M^2 = " +
           number_text(100.0 * mach * mach, 2) + " %); raise fluid.sound_speed to about 10 x the largest speed (Monaghan 1994)";
  }
};

}  // namespace particula
