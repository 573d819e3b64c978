#include "verify/oscillation_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Dense>

namespace particula::verify {

namespace {

struct Trial {
  double residual = std::numeric_limits<double>::infinity();
  Eigen::Vector3d coef = Eigen::Vector3d::Zero();
};

// Least squares in (m, a, b) for one (omega, lambda).
Trial solve(const std::vector<double>& t, const std::vector<double>& y, double omega, double lambda) {
  const Eigen::Index n = static_cast<Eigen::Index>(t.size());
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd rhs(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double s = t[k] - t.front(), e = std::exp(-lambda * s);
    A(k, 0) = 1.0;
    A(k, 1) = e * std::cos(omega * s);
    A(k, 2) = e * std::sin(omega * s);
    rhs(k) = y[k];
  }
  Trial r;
  r.coef = A.colPivHouseholderQr().solve(rhs);
  r.residual = (A * r.coef - rhs).squaredNorm();
  return r;
}

}  // namespace

OscillationFit fit_damped_oscillation(const std::vector<double>& t, const std::vector<double>& y) {
  OscillationFit fit;
  const std::size_t n = std::min(t.size(), y.size());
  if (n == 0) return fit;
  double mean = 0.0;
  for (std::size_t k = 0; k < n; ++k) mean += y[k];
  fit.centre = mean / static_cast<double>(n);
  if (n < 6) return fit;
  const double span = t[n - 1] - t[0];
  if (!(span > 0.0)) return fit;
  const double dt = span / static_cast<double>(n - 1);
  const double w_lo = 0.75 * 2.0 * std::numbers::pi / span, w_hi = std::numbers::pi / dt;
  const double l_hi = 4.0 / span;
  if (!(w_hi > w_lo)) return fit;
  const std::vector<double> tt(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(n));
  const std::vector<double> yy(y.begin(), y.begin() + static_cast<std::ptrdiff_t>(n));
  // coarse grid, then two finer grids around the best point
  double best_w = w_lo, best_l = 0.0, dw = (w_hi - w_lo) / 200.0, dl = l_hi / 40.0;
  Trial best;
  for (int iw = 0; iw <= 200; ++iw)
    for (int il = 0; il <= 40; ++il) {
      const double w = w_lo + iw * dw, l = il * dl;
      const Trial r = solve(tt, yy, w, l);
      if (r.residual < best.residual) { best = r; best_w = w; best_l = l; }
    }
  for (int pass = 0; pass < 2; ++pass) {
    const double cw = best_w, cl = best_l;
    dw /= 10.0;
    dl /= 10.0;
    for (int iw = -20; iw <= 20; ++iw)
      for (int il = -20; il <= 20; ++il) {
        const double w = cw + iw * dw, l = cl + il * dl;
        if (w < w_lo || w > w_hi || l < 0.0 || l > l_hi) continue;
        const Trial r = solve(tt, yy, w, l);
        if (r.residual < best.residual) { best = r; best_w = w; best_l = l; }
      }
  }
  fit.centre = best.coef(0);
  fit.amplitude = std::hypot(best.coef(1), best.coef(2));
  fit.omega = best_w;
  fit.decay = best_l;
  fit.rms_residual = std::sqrt(best.residual / static_cast<double>(n));
  return fit;
}

}  // namespace particula::verify
