#pragma once
// What the terms of the fused pair loop share: a particle of a pair as the terms see it, and the
// pair's geometry, computed once per pair for every term.
#include <cstdint>
#include <vector>

#include "core/dimension.hpp"

namespace particula {

// What a particle contributes to a pair: its mass as the fluid sees it (ghost mass rho V for a
// solid), density with its reciprocal and p / rho (read from per-pass arrays, so that no pair
// divides), stress, velocity gradient (a fluid particle under the stabilised full stress; zero
// otherwise), own velocity, the velocity the viscous terms see (the no-slip ghost velocity for a
// solid) and a solid's angular velocity (its rigid motion; 0 for fluid).
struct Side {
  double m, rho, inv_rho, p_rho;
  const Mat& tau;
  const Mat& grad_v;
  const Vec& v;
  const Vec& v_visc;
  double omega = 0.0;
};

inline const Mat zero_mat = Mat::Zero();

// 1/rho and p/rho per particle of one set, for the pair loops (no pair divides). For the fluid
// under the catalogue's models, also m, rho, 1/rho and p/rho side by side (4 per particle; empty
// otherwise), written with the new densities' reciprocals: the AVX-512 momentum terms load a
// neighbour's four as one row (sim/full_stress_pair_terms.hpp).
struct Reciprocals {
  std::vector<double> inv_rho, p_rho;
  std::vector<double> packed;
};

[[gnu::always_inline]] inline void set_reciprocals(Reciprocals& r, std::int64_t i, double rho, double p) {
  r.inv_rho[i] = 1.0 / rho;
  r.p_rho[i] = p * r.inv_rho[i];
}

// The pair quantities the terms share: 1 / (r^2 + eta^2) with eta^2 = 0.01 h^2, m_j / (rho_i
// rho_j), and the Morris et al. 1997 pair factor 2 mu m_j x_ij . grad_i W / (rho_i rho_j (r^2 + eta^2)).
struct PairGeometry {
  double inv_r2, mrr, morris;
};

[[gnu::always_inline]] inline PairGeometry pair_geometry(double h, double mu, const Side& i, const Side& j, const Vec& xij,
                                                          const Vec& gw) {
  const double eta2 = 0.01 * h * h;
  const double inv_r2 = 1.0 / (xij.squaredNorm() + eta2);
  const double mrr = j.m * i.inv_rho * j.inv_rho;
  return {inv_r2, mrr, 2.0 * mu * mrr * xij.dot(gw) * inv_r2};
}

// Eq. (16), the pressure term along grad_i W: -m_j (p_i + p_j) / (rho_i rho_j), written as
// -m_j ((p_i/rho_i)(1/rho_j) + (p_j/rho_j)(1/rho_i)).
[[gnu::always_inline]] inline double pressure_along(const Side& i, const Side& j) {
  return -(j.m * (i.p_rho * j.inv_rho + j.p_rho * i.inv_rho));
}

}  // namespace particula
