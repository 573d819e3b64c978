// Measures of a fluid in rigid rotation (the objectivity cases): how much of the fluid's angular
// momentum and kinetic energy a run keeps. Rigid rotation has no strain, so an objective viscous
// term exerts no stress on it and neither quantity may change; a formulation whose pair forces
// are not central, or that sees strain where there is none, changes both.
#include <algorithm>
#include <cmath>

#include "verify/measures.hpp"

namespace particula::verify {

namespace {

struct Totals {
  double angular_momentum = 0.0;  // sum m (x - c) x v  [kg m^2/s per m]
  double kinetic_energy = 0.0;    // sum m |v|^2 / 2    [J/m]
};

Totals fluid_totals(const Snapshot& s, const Vec& c) {
  Totals t;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    const Vec r = s.x[i] - c;
    t.angular_momentum += s.m[i] * (r.x() * s.v[i].y() - r.y() * s.v[i].x());
    t.kinetic_energy += 0.5 * s.m[i] * s.v[i].squaredNorm();
  }
  return t;
}

// The largest |1 - Q(t)/Q(0)| over the snapshots in the window, for Q the angular momentum
// (which = 0) or the kinetic energy (which = 1) of the fluid. Args: centre_of_rotation
// (default [0, 0]), window (default: the whole run). Emits t, L/L0, KE/KE0 for the report.
double relative_change(MeasureInput& in, int which) {
  const Vec c = in.args.vec("centre_of_rotation", Vec::Zero());
  const Window w = read_window(in.args);
  const RunOutput& run = in.run();
  if (run.snapshot_count() < 2) throw std::runtime_error(run.dir().string() + ": needs at least two snapshots");
  const Totals t0 = fluid_totals(run.snapshot(0), c);
  const double q0 = which == 0 ? t0.angular_momentum : t0.kinetic_energy;
  if (!(std::abs(q0) > 0.0)) throw std::runtime_error("the fluid starts with no angular momentum or kinetic energy");
  double worst = 0.0;
  std::vector<std::vector<double>> rows;
  for (std::size_t k = 0; k < run.snapshot_count(); ++k) {
    const Totals t = fluid_totals(run.snapshot(k), c);
    rows.push_back({run.snapshot_time(k), t.angular_momentum / t0.angular_momentum, t.kinetic_energy / t0.kinetic_energy});
    if (!w.contains(run.snapshot_time(k))) continue;
    const double q = which == 0 ? t.angular_momentum : t.kinetic_energy;
    worst = std::max(worst, std::abs(1.0 - q / q0));
  }
  in.emit({"time", "L_over_L0", "KE_over_KE0"}, rows);
  return worst;
}

}  // namespace

double angular_momentum_change(MeasureInput& in) { return relative_change(in, 0); }
double kinetic_energy_change(MeasureInput& in) { return relative_change(in, 1); }

}  // namespace particula::verify
