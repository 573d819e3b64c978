#pragma once
// The momentum pair terms of the catalogue's models, eight pairs at a time: the pressure term of
// Eq. (16), the stabilised full stress of Eqs. (17)-(18) (physics/full_stress_limache2012.hpp)
// and Monaghan's artificial viscosity (physics/monaghan1992.hpp), for the fluid-fluid pairs of
// one fluid particle. It is the hottest loop of a catalogue step (42 % of neutral_body's step on
// one thread, perf, before this file), and one pair at a time it is scalar arithmetic with two
// divisions per pair.
//
// The AVX-512 version (full_stress_pair_terms_avx512.cpp) computes each pair's term with the same
// IEEE operations in the same order as pair_acceleration<PairModels<FullStressTerm<true>, true>>
// for that pair, with no fused multiply-add, so that the terms are the same bits; the pass sums
// them in the list's order, as before. unit.test_full_stress_pair_terms checks the bits against
// pair_acceleration pair by pair. Where the processor lacks AVX-512 the pass takes its scalar
// loop, the same numbers.
#include <cstdint>

#include "core/dimension.hpp"
#include "sim/models.hpp"

namespace particula {

// What the pair terms of one query particle i read.
struct FullStressRow {
  // the pass's constants, as the scalar terms compute them
  double eta2 = 0.0;           // 0.01 h^2
  double two_mu = 0.0;         // 2 mu
  double stabilisation = 0.0;  // the full stress's particle-scale stabilisation coefficient
  double av_h = 0.0;           // the artificial viscosity's h
  double minus_alpha_cs = 0.0; // -alpha c_s
  double beta = 0.0;
  // particle i
  Vec xi = Vec::Zero(), vi = Vec::Zero();
  double rho_i = 0.0, inv_rho_i = 0.0, p_rho_i = 0.0;
  Mat tau_i = Mat::Zero(), grad_v_i = Mat::Zero();
  // the neighbours' arrays, by index: positions, velocities, m, rho, 1/rho and p/rho side by side
  // (Reciprocals::packed), stresses and velocity gradients
  const Vec* x = nullptr;
  const Vec* v = nullptr;
  const double* scalars = nullptr;
  const Mat* tau = nullptr;
  const Mat* grad_v = nullptr;
  // the nearest periodic image along the directions whose period is not 0
  Vec period = Vec::Zero();
  bool periodic = false;
};

// A row with the pass's constants of the models M, computed as the scalar terms compute them.
inline FullStressRow full_stress_row(const Models& M) {
  FullStressRow r;
  r.eta2 = 0.01 * M.h * M.h;
  r.two_mu = 2.0 * M.viscous.mu;
  r.stabilisation = M.viscous.stabilisation;
  r.av_h = M.artificial.h;
  r.minus_alpha_cs = -M.artificial.alpha * M.artificial.c_s;
  r.beta = M.artificial.beta;
  return r;
}

// Whether this processor runs the AVX-512 version.
bool full_stress_pair_terms_avx512_available();

// The term of pair (i, j[l]) into (ax[l], ay[l]) for l < n; f[l] = (dW/dr)/r of the pair.
void full_stress_pair_terms_avx512(const FullStressRow& r, const std::uint32_t* j, const double* f,
                                   std::uint32_t n, double* ax, double* ay);

}  // namespace particula
