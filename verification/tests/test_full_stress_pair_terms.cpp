// The AVX-512 momentum pair terms (sim/full_stress_pair_terms.hpp) give, pair by pair, the same
// bits as pair_acceleration for the catalogue's models (the stabilised full stress with Monaghan's
// artificial viscosity), on random particles with random fields, with and without a periodic
// direction, with approaching and receding pairs and rows of every length modulo 8.
#define BOOST_TEST_MODULE full_stress_pair_terms
#include <boost/test/unit_test.hpp>

#include <cstring>
#include <random>
#include <vector>

#include "kernels/kernels.hpp"
#include "neighbours/cell_list.hpp"
#include "neighbours/pair_list.hpp"
#include "sim/full_stress_pair_terms.hpp"
#include "sim/pair_acceleration.hpp"

using namespace particula;

BOOST_AUTO_TEST_CASE(eight_at_a_time_gives_the_scalar_terms_bits) {
  if (!full_stress_pair_terms_avx512_available()) {
    BOOST_TEST_MESSAGE("this processor has no AVX-512: the pass takes its scalar loop, nothing to compare");
    return;
  }
  using PM = PairModels<FullStressTerm<true>, true>;
  std::mt19937 gen(7);
  auto u = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); };
  std::size_t compared = 0, approaching = 0, folded = 0;
  for (const bool periodic : {false, true}) {
    Domain d;
    d.hi = Vec(0.6, 0.4);
    d.periodic = {periodic, false};
    const double dx = 0.01, h = 2.0 * dx, radius = 2.0 * h;
    const WendlandC2 W(h);
    const std::size_t n = 2400;
    std::vector<Vec> x(n), v(n);
    std::vector<double> m(n), rho(n), inv_rho(n), p_rho(n);
    std::vector<Mat> tau(n), grad_v(n);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = Vec(u(d.lo.x(), d.hi.x()), u(d.lo.y(), d.hi.y()));
      v[i] = Vec(u(-2.0, 2.0), u(-2.0, 2.0));
      m[i] = u(0.09, 0.11);
      rho[i] = u(990.0, 1010.0);
      inv_rho[i] = 1.0 / rho[i];
      p_rho[i] = u(-50.0, 4000.0) * inv_rho[i];
      tau[i] << u(-1e-2, 1e-2), u(-1e-2, 1e-2), u(-1e-2, 1e-2), u(-1e-2, 1e-2);
      grad_v[i] << u(-30.0, 30.0), u(-30.0, 30.0), u(-30.0, 30.0), u(-30.0, 30.0);
    }
    CellList cells;
    cells.build(d, radius, x, 2);
    PairList L;
    L.build(W, cells, x, x, radius, true, false);

    Models M;
    M.h = h;
    M.viscous.mu = 1.0e-3;
    M.viscous.stabilisation = 1.0;
    M.artificial.alpha = 0.05;
    M.artificial.beta = 0.3;  // the catalogue's is 0; a non-zero one covers the quadratic term
    M.artificial.c_s = 19.8;
    M.artificial.h = h;

    // m, rho, 1/rho, p/rho side by side, as Reciprocals::packed holds them
    std::vector<double> packed(4 * n);
    for (std::size_t i = 0; i < n; ++i) {
      packed[4 * i] = m[i];
      packed[4 * i + 1] = rho[i];
      packed[4 * i + 2] = inv_rho[i];
      packed[4 * i + 3] = p_rho[i];
    }
    FullStressRow r = full_stress_row(M);
    r.x = L.neighbour_positions();
    r.v = v.data();
    r.scalars = packed.data();
    r.tau = tau.data();
    r.grad_v = grad_v.data();
    r.periodic = L.periodic();
    r.period = L.period();
    BOOST_TEST(r.periodic == periodic);

    std::vector<double> ax, ay;
    std::vector<std::uint32_t> lengths_mod_8(8, 0);
    bool same = true;
    for (std::size_t i = 0; i < n && same; ++i) {
      const PairList::Row row = L.row(i);
      r.xi = x[i];
      r.vi = v[i];
      r.rho_i = rho[i];
      r.inv_rho_i = inv_rho[i];
      r.p_rho_i = p_rho[i];
      r.tau_i = tau[i];
      r.grad_v_i = grad_v[i];
      ax.assign(row.n, 0.0);
      ay.assign(row.n, 0.0);
      full_stress_pair_terms_avx512(r, row.j, row.f, row.n, ax.data(), ay.data());
      ++lengths_mod_8[row.n % 8];
      const Side si{m[i], rho[i], inv_rho[i], p_rho[i], tau[i], grad_v[i], v[i], v[i]};
      std::uint32_t l = 0;
      L.for_each(i, [&](std::uint32_t j, const Vec& xij, double, const Vec& gw) {
        const Side sj{m[j], rho[j], inv_rho[j], p_rho[j], tau[j], grad_v[j], v[j], v[j]};
        const Vec t = pair_acceleration<PM>(M, si, sj, xij, gw);
        const double wide[2] = {ax[l], ay[l]};
        if (std::memcmp(t.data(), wide, sizeof(wide)) != 0) {
          same = false;
          BOOST_TEST_MESSAGE("pair " << i << "-" << j << ": scalar " << t.transpose() << ", AVX-512 " << wide[0] << " "
                                     << wide[1]);
        }
        approaching += (v[i] - v[j]).dot(xij) < 0.0;
        folded += std::abs((x[i] - x[j]).x()) > 0.5 * d.hi.x();
        ++compared;
        ++l;
      });
    }
    BOOST_TEST(same, "periodic " << periodic);
    for (std::uint32_t k = 0; k < 8; ++k) BOOST_TEST(lengths_mod_8[k] > 0u, "no row of length " << k << " mod 8");
  }
  // The comparison saw the cases it is meant to: both signs of v_ij . x_ij, and folded images.
  BOOST_TEST(compared > 100000u);
  BOOST_TEST(approaching > compared / 4);
  BOOST_TEST(approaching < 3 * compared / 4);
  BOOST_TEST(folded > 1000u);
}
