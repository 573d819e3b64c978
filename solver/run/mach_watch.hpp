#pragma once
// The largest Mach number of the fluid at the times the run samples its series, and a warning
// the first time it passes the bound of the weakly compressible model. Such a fluid's density
// varies with the square of the Mach number: Monaghan 1994 (J. Comput. Phys. 110) takes
// delta rho / rho ~ M^2 and chooses the sound speed ten times the largest speed (M <= 0.1, ~1 %);
// for steady isentropic flow it is M^2 / 2, about 5 % at M = 0.3, the usual engineering bound of
// the incompressible approximation (Anderson, Fundamentals of Aerodynamics). Particula warns at
// that bound, not at the design target, since splashes and jets commonly pass M = 0.1 for a few
// particles in flows set up by the rule (the dam_break_pressure run at H/80 of the full level
// reaches 0.20, the falling rectangle at dx = 0.01 0.28). A speed between two samples is not seen.
#include <cmath>
#include <cstdint>
#include <string>

#include "core/number_text.hpp"
#include "core/state.hpp"

namespace particula {

struct MachWatch {
  static constexpr double warn_above = 0.3;
  double c_s = 1.0;      // the case's reference sound speed [m/s]
  double largest = 0.0;  // the largest Mach number seen at the observed times
  bool warned = false;

  // A restarted run goes on from the largest value before its checkpoint (warned once already
  // if that passed the bound).
  void resume(double largest_before) {
    largest = largest_before;
    warned = largest > warn_above;
  }

  // Looks at the fluid's speeds; returns the warning to print the first time M passes the bound,
  // else an empty string.
  std::string observe(const State& s) {
    const FastestParticle fastest = fastest_fluid_particle(s);
    const double mach = std::sqrt(fastest.speed2) / c_s;
    if (mach > largest) largest = mach;
    if (warned || mach <= warn_above) return {};
    warned = true;
    return "warning: Mach number " + number_text(mach, 4) + " at step " + std::to_string(s.step) + ", t = " +
           number_text(s.time, 6) + " s (fluid particle " + std::to_string(s.fluid.id[fastest.index]) + "), above " +
           number_text(warn_above, 3) + ": the weakly compressible fluid's density varies there by M^2/2 to M^2 (" +
           number_text(50.0 * mach * mach, 2) + "-" + number_text(100.0 * mach * mach, 2) +
           " %); raise fluid.sound_speed to about 10 x the largest speed (Monaghan 1994)";
  }
};

}  // namespace particula
