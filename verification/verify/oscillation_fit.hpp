#pragma once
// The centre of a decaying oscillation sampled over a short window: the least-squares fit of
//   y(t) = m + exp(-lambda (t - t0)) (a cos omega (t - t0) + b sin omega (t - t0))
// by variable projection (m, a, b linear for each (omega, lambda) on a grid, the grid point of
// least residual refined by a finer grid around it). A floating body still heaving at the end
// of a run has its equilibrium at m; the plain mean over a window that holds a non-integer
// number of periods keeps part of the oscillation (a residual up to ~A / (pi N) for N periods of
// amplitude A).
#include <vector>

namespace particula::verify {

struct OscillationFit {
  double centre = 0.0;     // m
  double amplitude = 0.0;  // sqrt(a^2 + b^2) at t0
  double omega = 0.0;      // [rad/s]; 0 when no oscillation was fitted (too few samples)
  double decay = 0.0;      // lambda [1/s]
  double rms_residual = 0.0;
};

// t increasing, at least 6 samples for a fit (fewer: the plain mean, omega = 0). omega is
// searched from 0.75 periods per window up to the samples' Nyquist frequency, lambda from 0 to 4
// e-foldings per window.
OscillationFit fit_damped_oscillation(const std::vector<double>& t, const std::vector<double>& y);

}  // namespace particula::verify
