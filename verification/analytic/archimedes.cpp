#include "analytic/archimedes.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace particula::analytic {

namespace {
void require_floating(const FloatingBox& box) {
  if (!(box.width > 0.0) || !(box.height > 0.0))
    throw std::invalid_argument("FloatingBox: width and height must be positive");
  if (!(box.density_ratio > 0.0) || !(box.density_ratio < 1.0))
    throw std::invalid_argument("FloatingBox: density ratio must lie in (0, 1) to float");
}
}  // namespace

double draft(const FloatingBox& box) {
  require_floating(box);
  // Weight = buoyancy: rho_b B Hb g = rho_w B d g.
  return box.density_ratio * box.height;
}

double metacentric_height(const FloatingBox& box) {
  const double d = draft(box);
  // BM = B^2/(12 d) (waterplane second moment over displaced area); KG - KB = (Hb - d)/2.
  return box.width * box.width / (12.0 * d) - 0.5 * (box.height - d);
}

double heave_period(const FloatingBox& box, double g, double Ca) {
  if (!(g > 0.0)) throw std::invalid_argument("heave_period: g must be positive");
  if (!(1.0 + Ca > 0.0)) throw std::invalid_argument("heave_period: 1 + Ca must be positive");
  // omega^2 = k/(m + m_a) = rho_w g B / (rho_w B d (1 + Ca)) = g / (d (1 + Ca)).
  return 2.0 * std::numbers::pi * std::sqrt(draft(box) * (1.0 + Ca) / g);
}

}  // namespace particula::analytic
