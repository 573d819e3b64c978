#include "analytic/free_fall.hpp"

#include <cmath>
#include <stdexcept>

namespace particula::analytic {

double free_fall_position(double y0, double v0, double g, double t) {
  // Integrate y'' = -g twice with y(0) = y0, y'(0) = v0.
  return y0 + v0 * t - 0.5 * g * t * t;
}

double free_fall_velocity(double v0, double g, double t) {
  return v0 - g * t;
}

double sinking_initial_acceleration_ratio(double s, double Ca) {
  if (!(s > 0.0)) throw std::invalid_argument("sinking: density ratio s must be positive");
  if (!(s + Ca > 0.0)) throw std::invalid_argument("sinking: s + Ca must be positive");
  // Divide (rho_s + Ca rho) V a0 = (rho_s - rho) V g by rho V g.
  return (s - 1.0) / (s + Ca);
}

double sinking_terminal_speed(double s, double g, double a, double Cd) {
  if (!(s >= 1.0)) throw std::invalid_argument("sinking_terminal_speed: needs s >= 1 (a sinking body)");
  if (!(g > 0.0) || !(a > 0.0) || !(Cd > 0.0))
    throw std::invalid_argument("sinking_terminal_speed: g, a and Cd must be positive");
  // Net weight (s - 1) rho g A equals drag 1/2 rho Cd D U^2; a = A/D.
  return std::sqrt(2.0 * (s - 1.0) * g * a / Cd);
}

}  // namespace particula::analytic
