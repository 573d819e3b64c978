#pragma once
// Monaghan's artificial viscosity (Monaghan & Gingold 1983, Monaghan 1992, Annu. Rev. Astron.
// Astrophys. 30): for approaching pairs, Pi_ij = (-alpha c mu_ij + beta mu_ij^2) / rho_bar with
// mu_ij = h v_ij . x_ij / (r^2 + eta^2), added to the pressure term along grad_i W. With a solid
// neighbour it sees the solid's own velocity (a stabiliser against interpenetration, not a wall
// friction: the no-slip ghost velocity would make it one), scaled by solid_factor.
#include "physics/pair_terms.hpp"

namespace particula {

struct Monaghan1992 {
  double alpha = 0.0, beta = 0.0;
  double solid_factor = 1.0;  // on fluid-solid pairs (walls and bodies)
  double c_s = 0.0, h = 0.0;

  bool on() const { return alpha > 0.0 || beta > 0.0; }

  // Subtracts m_j Pi_ij from the pair's term along grad_i W.
  template <bool Solid>
  [[gnu::always_inline]] void add_to(double& along, const Side& i, const Side& j, const Vec& xij, double inv_r2) const {
    const double vx = (i.v - j.v).dot(xij);
    if (vx < 0.0) {
      const double mu_ij = h * vx * inv_r2;
      double Pi = (-alpha * c_s * mu_ij + beta * mu_ij * mu_ij) * 2.0 / (i.rho + j.rho);
      if constexpr (Solid) Pi *= solid_factor;
      along -= j.m * Pi;
    }
  }
};

}  // namespace particula
