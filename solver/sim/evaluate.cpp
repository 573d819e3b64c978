#include "sim/evaluate.hpp"
#include "sim/full_stress_pair_terms.hpp"
#include "sim/pair_acceleration.hpp"

#include "bodies/rigid_motion.hpp"
#include "core/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/LU>

namespace particula {

namespace {

// Density rate of fluid particle i due to j: continuity sum m_j v_ij . grad W plus the diffusion
// term delta h c_s sum psi_ij x_ji . grad_i W / |x_ji|^2 V_j of the model D
// (physics/density_diffusion.hpp).
template <class D>
[[gnu::always_inline]] inline double pair_density_rate(const Models& M, const Side& i, const Side& j, const Vec& xij, const Vec& gw,
                                const Vec& grad_i, const Vec& grad_j) {
  double d = j.m * (i.v - j.v).dot(gw);
  if constexpr (D::diffuses) {
    const double eta2 = 0.01 * M.h * M.h;
    const double psi = D::psi(i.rho, j.rho, grad_i, grad_j, xij);
    d += M.diffusion_delta * M.h * M.eos.c_s * psi * (-xij.dot(gw)) / (xij.squaredNorm() + eta2) *
         (j.m * j.inv_rho);
  }
  return d;
}

// The reciprocals of a particle set: a work-shared loop, called inside a parallel region.
void fill_reciprocals(const std::vector<double>& rho, const std::vector<double>& p, Reciprocals& r) {
  const std::int64_t n = static_cast<std::int64_t>(rho.size());
#pragma omp for schedule(static, chunk_for(n)) nowait
  for (std::int64_t i = 0; i < n; ++i) set_reciprocals(r, i, rho[i], p[i]);
}

// The reciprocals of the fluid, walls and bodies (work-shared, no barrier at the end).
void reciprocals(const State& S, Scratch& X) {
  fill_reciprocals(S.fluid.rho, S.fluid.p, X.fluid_recip);
  fill_reciprocals(S.walls.rho, S.walls.p, X.wall_recip);
  fill_reciprocals(S.body_particles.rho, S.body_particles.p, X.body_recip);
}

// p, 1/rho and p/rho of fluid particle i from its density: the equation of state and the
// reciprocals in the loop that sets the density.
[[gnu::always_inline]] inline void set_pressure(const Models& M, FluidParticles& F, Reciprocals& R, std::int64_t i) {
  F.p[i] = M.eos.pressure(F.rho[i]);
  set_reciprocals(R, i, F.rho[i], F.p[i]);
  if (!R.packed.empty()) {
    double* packed = R.packed.data() + 4 * i;
    packed[0] = F.m[i];
    packed[1] = F.rho[i];
    packed[2] = R.inv_rho[i];
    packed[3] = R.p_rho[i];
  }
}

// Renormalised density gradient (Antuono et al. 2010): <grad rho>_i = (M_i^T)^-1 sum_j V_j (rho_j - rho_i) grad_i W,
// M_i = sum_j V_j (x_j - x_i) (x) grad_i W (= I on a full support). Where M_i is near singular
// (an isolated particle) the plain sum is used.
void density_gradient(const Models& /*M*/, State& S, const Neighbours& N, const Scratch& X) {
  auto& F = S.fluid;
  const double* inv_rho = X.fluid_recip.inv_rho.data();
  const auto& Wl = S.walls;
  const auto& B = S.body_particles;
  N.fluid_blocks.for_each([&](std::int64_t i) {
    Mat L = Mat::Zero();
    Vec g = Vec::Zero();
    const double rho_i = F.rho[i];
    auto add = [&](double V, double rho_j, const Vec& xij, const Vec& gw) {
      L -= (V * xij) * gw.transpose();
      g += (V * (rho_j - rho_i)) * gw;
    };
    N.ff.for_each(i, [&](std::uint32_t j, const Vec& xij, double, const Vec& gw) __attribute__((always_inline)) { add(F.m[j] * inv_rho[j], F.rho[j], xij, gw); });
    N.fw.for_each(i, [&](std::uint32_t j, const Vec& xij, double, const Vec& gw) __attribute__((always_inline)) { add(Wl.volume[j], Wl.rho[j], xij, gw); });
    N.fb.for_each(i, [&](std::uint32_t j, const Vec& xij, double, const Vec& gw) __attribute__((always_inline)) { add(B.volume[j], B.rho[j], xij, gw); });
    const double det = L.determinant();
    F.grad_rho[i] = std::abs(det) > 0.1 ? Vec(L.transpose().inverse() * g) : g;
  });
}

void density_summation(const Models& M, State& S, const Neighbours& N, Reciprocals& R) {
  auto& F = S.fluid;
  const auto& Wl = S.walls;
  const auto& B = S.body_particles;
  N.fluid_blocks.for_each([&](std::int64_t i) {
    double rho = 0.0;
    N.ff.for_each(i, [&](std::uint32_t j, const Vec&, double w, const Vec&) { rho += F.m[j] * w; });
    N.fw.for_each(i, [&](std::uint32_t j, const Vec&, double w, const Vec&) { rho += Wl.rho[j] * Wl.volume[j] * w; });
    N.fb.for_each(i, [&](std::uint32_t j, const Vec&, double w, const Vec&) { rho += B.rho[j] * B.volume[j] * w; });
    F.rho[i] = rho;
    set_pressure(M, F, R, i);
  });
}

// Eq. (18), grad v_i = sum_j V_j (v_j - v_i) (x) grad_i W (exact for linear fields on a full
// support, since sum_j V_j (x_j - x_i) (x) grad_i W = I), then tau = mu (grad v + grad v^T) = 2 mu D, the Newtonian stress (the paper's Eq. (13) carries a
// factor 1/2 that would halve the viscosity; see docs/method.md).
// With the particle-scale stabilisation (Renormalised), grad_v receives the renormalised gradient
// grad v_i L_i^-1, L_i = sum_j V_j (x_j - x_i) (x) grad_i W, exact for a linear field on any
// particle arrangement, so that the stabilisation vanishes exactly for a rigid rotation also
// where the support is not full (a free surface); where L_i is near singular (an isolated
// particle) the plain sum is used. The stress keeps the paper's plain sum.
template <bool Renormalised>
void fluid_stress_with(const Models& M, State& S, const Neighbours& N, const Scratch& X, std::vector<Mat>& grad_v) {
  auto& F = S.fluid;
  const double* inv_rho = X.fluid_recip.inv_rho.data();
  const auto& Wl = S.walls;
  const auto& B = S.body_particles;
  N.fluid_blocks.for_each([&](std::int64_t i) {
    Mat G = Mat::Zero();
    Mat L = Mat::Zero();
    const Vec vi = F.v[i];
    auto add = [&](double V, const Vec& vj, const Vec& xij, const Vec& gw) {
      G += (V * (vj - vi)) * gw.transpose();
      if constexpr (Renormalised) L -= (V * xij) * gw.transpose();
    };
    N.ff.for_each(i, [&](std::uint32_t j, const Vec& xij, double, const Vec& gw) __attribute__((always_inline)) { add(F.m[j] * inv_rho[j], F.v[j], xij, gw); });
    N.fw.for_each(i, [&](std::uint32_t j, const Vec& xij, double, const Vec& gw) __attribute__((always_inline)) { add(Wl.volume[j], Wl.v_ghost[j], xij, gw); });
    N.fb.for_each(i, [&](std::uint32_t j, const Vec& xij, double, const Vec& gw) __attribute__((always_inline)) { add(B.volume[j], B.v_ghost[j], xij, gw); });
    if constexpr (Renormalised) {
      const double det = L.determinant();
      grad_v[i] = std::abs(det) > 0.1 ? Mat(G * L.inverse()) : G;
    }
    F.tau[i] = M.viscous.mu * (G + G.transpose());
  });
}

// The stress pass of the full stress model, with the renormalised velocity gradient where its
// stabilisation reads it.
template <class Term>
void fluid_stress(const Models& M, State& S, const Neighbours& N, Scratch& X) {
  fluid_stress_with<Term::velocity_gradient>(M, S, N, X, X.grad_v);
}

// Solid stress: the Shepard average of the fluid stress around the solid particle.
void extrapolate_stress(const FluidParticles& F, const PairList& to_fluid, SolidParticles& s,
                        const std::vector<double>& shepard) {
  const std::int64_t n = static_cast<std::int64_t>(s.size());
#pragma omp for schedule(static, chunk_for(n)) nowait
  for (std::int64_t k = 0; k < n; ++k) {
    Mat t = Mat::Zero();
    to_fluid.for_each(k, [&](std::uint32_t j, const Vec&, double w, const Vec&) { t += w * F.tau[j]; });
    s.tau[k] = shepard[k] > 0.0 ? Mat(t / shepard[k]) : Mat::Zero();
  }
}

// The catalogue's models, whose fluid-fluid terms have an AVX-512 version (sim/full_stress_pair_terms.hpp).
template <class PM>
inline constexpr bool has_avx512_pair_terms = std::is_same_v<PM, PairModels<FullStressTerm<true>, true>>;

// Whether this step's momentum pass takes the AVX-512 terms: the models have them, the run has not
// turned them off and the processor runs them. size_scratch sizes their packed rows by it.
template <class PM>
bool uses_avx512_pair_terms(const Scratch& X) {
  return has_avx512_pair_terms<PM> && X.avx512_pair_terms && full_stress_pair_terms_avx512_available();
}

// a += the fluid-fluid terms of particle i, eight pairs at a time, summed in the list's order; r
// holds the pass's constants (full_stress_row).
void add_full_stress_pair_terms(FullStressRow r, const FluidParticles& F, const Reciprocals& RF, const Mat* grad_v,
                                const PairList& L, std::int64_t i, Vec& a) {
  r.xi = L.query_positions()[i];
  r.vi = F.v[i];
  r.rho_i = F.rho[i];
  r.inv_rho_i = RF.inv_rho[i];
  r.p_rho_i = RF.p_rho[i];
  r.tau_i = F.tau[i];
  r.grad_v_i = grad_v[i];
  r.x = L.neighbour_positions();
  r.v = F.v.data();
  r.scalars = RF.packed.data();
  r.tau = F.tau.data();
  r.grad_v = grad_v;
  r.periodic = L.periodic();
  r.period = L.period();
  constexpr std::uint32_t chunk = 64;
  alignas(64) double ax[chunk], ay[chunk];
  const PairList::Row row = L.row(static_cast<std::size_t>(i));
  for (std::uint32_t k0 = 0; k0 < row.n; k0 += chunk) {
    const std::uint32_t n = std::min(chunk, row.n - k0);
    full_stress_pair_terms_avx512(r, row.j + k0, row.f + k0, n, ax, ay);
    for (std::uint32_t l = 0; l < n; ++l) {
      if (row.j[k0 + l] == static_cast<std::uint32_t>(i)) continue;
      a[0] += ax[l];
      a[1] += ay[l];
    }
  }
}

template <class PM>
void fluid_rates_with(const Models& M, State& S, const Neighbours& N, const Scratch& X) {
  auto& F = S.fluid;
  const auto& Wl = S.walls;
  const auto& B = S.body_particles;
  const auto& RF = X.fluid_recip;
  // The fluid's velocity gradients, where the stabilisation reads them (filled by fluid_stress)
  constexpr bool with_grad_v = PM::Viscosity::velocity_gradient;
  const Mat* G = with_grad_v ? X.grad_v.data() : nullptr;
  auto grad_v = [&](std::int64_t k) -> const Mat& { return with_grad_v ? G[k] : zero_mat; };
  // the fluid-fluid terms eight at a time where the models have that version and the processor runs it
  const bool avx512 = uses_avx512_pair_terms<PM>(X);
  const FullStressRow constants = full_stress_row(M);
  N.fluid_blocks.for_each([&](std::int64_t i) {
    const Side si{F.m[i], F.rho[i], RF.inv_rho[i], RF.p_rho[i], F.tau[i], grad_v(i), F.v[i], F.v[i]};
    Vec a = M.gravity;
    if (avx512) {
      if constexpr (has_avx512_pair_terms<PM>) add_full_stress_pair_terms(constants, F, RF, G, N.ff, i, a);
    } else {
      N.ff.for_each(i, [&](std::uint32_t j, const Vec& xij, double, const Vec& gw) __attribute__((always_inline)) {
        if (j == static_cast<std::uint32_t>(i)) return;
        const Side sj{F.m[j], F.rho[j], RF.inv_rho[j], RF.p_rho[j], F.tau[j], grad_v(j), F.v[j], F.v[j]};
        a += pair_acceleration<PM>(M, si, sj, xij, gw);
      });
    }
    auto ghost = [&](const SolidParticles& s, const Reciprocals& R) {
      return [&](std::uint32_t j, const Vec& xij, double, const Vec& gw) __attribute__((always_inline)) {
        const Side sj{s.rho[j] * s.volume[j], s.rho[j], R.inv_rho[j], R.p_rho[j], s.tau[j], zero_mat, s.v[j], s.v_ghost[j], s.omega[j]};
        a += pair_acceleration<PM, true>(M, si, sj, xij, gw);
      };
    };
    N.fw.for_each(i, ghost(Wl, X.wall_recip));
    N.fb.for_each(i, ghost(B, X.body_recip));
    F.a[i] = a;
  });
}

void fluid_rates(const Models& M, State& S, const Neighbours& N, const Scratch& X) {
  with_pair_models(M, [&](auto pm) { fluid_rates_with<decltype(pm)>(M, S, N, X); });
}

template <class D>
void continuity_density_with(const Models& M, State& S, const Neighbours& N, Scratch& X, double dt) {
  auto& F = S.fluid;
  const auto& Wl = S.walls;
  const auto& B = S.body_particles;
  auto& RF = X.fluid_recip;
  N.fluid_blocks.for_each([&](std::int64_t i) {
    const Side si{F.m[i], F.rho[i], RF.inv_rho[i], 0.0, F.tau[i], zero_mat, F.v[i], F.v[i]};
    double d = 0.0;
    N.ff.for_each(i, [&](std::uint32_t j, const Vec& xij, double, const Vec& gw) __attribute__((always_inline)) {
      if (j == static_cast<std::uint32_t>(i)) return;
      const Side sj{F.m[j], F.rho[j], RF.inv_rho[j], 0.0, F.tau[j], zero_mat, F.v[j], F.v[j]};
      d += pair_density_rate<D>(M, si, sj, xij, gw, F.grad_rho[i], F.grad_rho[j]);
    });
    auto ghost = [&](const SolidParticles& s, const Reciprocals& R) {
      return [&](std::uint32_t j, const Vec& xij, double, const Vec& gw) __attribute__((always_inline)) {
        const Side sj{s.rho[j] * s.volume[j], s.rho[j], R.inv_rho[j], 0.0, s.tau[j], zero_mat, s.v[j], s.v_ghost[j]};
        d += pair_density_rate<D>(M, si, sj, xij, gw, F.grad_rho[i], F.grad_rho[i]);
      };
    };
    N.fw.for_each(i, ghost(Wl, X.wall_recip));
    N.fb.for_each(i, ghost(B, X.body_recip));
    F.drho[i] = d;
  });
#pragma omp barrier  // every rho_j is read before any density changes
  N.fluid_blocks.for_each([&](std::int64_t i) {
    F.rho[i] += dt * F.drho[i];
    set_pressure(M, F, RF, i);
  });
}

// Continuity with diffusion: D_i at the new positions with the half-step velocities, then
// rho^{n+1} = rho^n + dt D_i. Density is drifted like position (leapfrog), which keeps the
// acoustic system stable up to the usual CFL bound.
// Reads the reciprocals of the old densities (fluid) and of the solids' last ghost state, and
// leaves p and the reciprocals of the new densities.
void continuity_density(const Models& M, State& S, const Neighbours& N, Scratch& X, double dt) {
  if (M.diffusion_delta <= 0.0) return continuity_density_with<NoDiffusion>(M, S, N, X, dt);
  DensityDiffusionModels::visit(M.diffusion, [&](auto model) {
    continuity_density_with<decltype(model)>(M, S, N, X, dt);
  });
}

template <class PM>
void body_particle_forces_with(const Models& M, State& S, const Neighbours& N, Scratch& X) {
  const auto& F = S.fluid;
  auto& B = S.body_particles;
  const auto& RF = X.fluid_recip;
  const auto& RB = X.body_recip;
  const std::int64_t n = static_cast<std::int64_t>(B.size());
#pragma omp for schedule(static, chunk_for(n)) nowait
  for (std::int64_t k = 0; k < n; ++k) {
    const Side sk{B.rho[k] * B.volume[k], B.rho[k], RB.inv_rho[k], RB.p_rho[k], B.tau[k], zero_mat, B.v[k], B.v_ghost[k], B.omega[k]};
    Vec f = Vec::Zero();
    double moment = 0.0;
    N.bf.for_each(k, [&](std::uint32_t j, const Vec& xkj, double, const Vec& gkj) __attribute__((always_inline)) {
      const Side sj{F.m[j], F.rho[j], RF.inv_rho[j], RF.p_rho[j], F.tau[j], zero_mat, F.v[j], F.v[j]};
      const Vec fkj = -F.m[j] * pair_acceleration<PM, true>(M, sj, sk, Vec(-xkj), Vec(-gkj));
      f += fkj;
      moment += cross_scalar(Vec(-xkj), fkj);
    });
    B.force[k] = f;
    X.moment[k] = moment;
  }
}

// Paper, section 5: a solid particle feels the fluid-force sums over real fluid neighbours only;
// the pair term is the fluid's own, so the coupling is exactly action-reaction. The pair forces
// are not central (viscous terms, and the pressure term against a ghost), so a pair's force acts
// on the body with the fluid particle's lever arm (X.moment): the torque on the body is then
// exactly minus the torque the body exerts on the fluid, and fluid and body together keep their
// angular momentum (with the body particle's own lever arm they would not).
void body_particle_forces(const Models& M, State& S, const Neighbours& N, Scratch& X) {
  with_pair_models(M, [&](auto pm) { body_particle_forces_with<decltype(pm)>(M, S, N, X); });
}

// The solids' fluid neighbours are the fluid's solid neighbours, seen from the other side.
void transpose_solid_pairs(const State& S, Neighbours& N) {
  N.wf.transpose_of(N.fw, S.walls.size());
  N.bf.transpose_of(N.fb, S.body_particles.size());
}

// The scratch arrays the passes write, sized before the parallel region (a pass only fills them).
void size_scratch(const Models& M, const State& S, Scratch& X) {
  const std::pair<const std::size_t, Reciprocals*> sets[] = {
      {S.fluid.size(), &X.fluid_recip}, {S.walls.size(), &X.wall_recip}, {S.body_particles.size(), &X.body_recip}};
  for (auto [n, r] : sets) {
    r->inv_rho.resize(n);
    r->p_rho.resize(n);
  }
  X.shepard_walls.resize(S.walls.size());
  X.shepard_bodies.resize(S.body_particles.size());
  with_pair_models(M, [&](auto pm) {
    if constexpr (decltype(pm)::Viscosity::velocity_gradient) X.grad_v.resize(S.fluid.size());
    // the AVX-512 momentum terms' rows of m, rho, 1/rho, p/rho (written by set_pressure)
    X.fluid_recip.packed.resize(uses_avx512_pair_terms<decltype(pm)>(X) ? 4 * S.fluid.size() : 0);
  });
  X.moment.resize(S.body_particles.size());
  X.contact.assign(S.body_particles.size(), Vec::Zero());
}

// Every pass of a step in one parallel region: each pass is a work-shared loop without a
// barrier of its own, and the barriers below are the passes' dependencies (a pass reads what
// the one before wrote for other particles). One region instead of one per pass saves a start
// and an end of a thread team per pass; the sums and their order are the same.
void evaluate_passes(const Models& M, State& S, Neighbours& N, Scratch& X, double dt, PhaseClock& clock) {
  size_scratch(M, S, X);
  const bool summation = M.density == DensityModel::summation;
  const bool gradient = M.diffusion_delta > 0.0 &&
                        DensityDiffusionModels::visit(M.diffusion, [](auto d) { return decltype(d)::density_gradient; });
  bool stress_pass = false;
  with_pair_models(M, [&](auto pm) { stress_pass = decltype(pm)::Viscosity::stress_pass; });
#pragma omp parallel
  {
    // The solids' lists, first read by the ghost states, as one task: the thread that reaches a
    // barrier of the density passes first builds them while the other finishes its blocks.
#pragma omp single nowait
    {
#pragma omp task
      transpose_solid_pairs(S, N);
    }
    if (summation) {
      density_summation(M, S, N, X.fluid_recip);  // with p, 1/rho and p/rho
    } else {
      // 1/rho of the fluid at the old densities and of the solids at their last ghost state
      reciprocals(S, X);
#pragma omp barrier
      if (gradient) {
        density_gradient(M, S, N, X);
#pragma omp barrier
      }
      continuity_density(M, S, N, X, dt);  // with p, 1/rho and p/rho of the new densities
    }
#pragma omp barrier
#pragma omp masked
    clock.lap(X.times.density);
    // the ghost states, with their 1/rho and p/rho
    M.walls.ghost_states(S.fluid, N.wf, S.walls, X.shepard_walls, X.wall_recip);
    M.walls.ghost_states(S.fluid, N.bf, S.body_particles, X.shepard_bodies, X.body_recip);
#pragma omp barrier
    // the film's pressure in the contacts (one thread; the single's barrier ends it)
#pragma omp single
    X.film_contacts = M.film.film_pressures(S.body_particles, S.walls, N.walls, N.bodies, N.bf, X.shepard_bodies,
                                            X.shepard_walls, X.body_recip, X.wall_recip);
    if (stress_pass) {
      with_pair_models(M, [&](auto pm) { fluid_stress<typename decltype(pm)::Viscosity>(M, S, N, X); });
#pragma omp barrier
      extrapolate_stress(S.fluid, N.wf, S.walls, X.shepard_walls);
      extrapolate_stress(S.fluid, N.bf, S.body_particles, X.shepard_bodies);
#pragma omp barrier
    }
    // each writes only its own particles' arrays
    fluid_rates(M, S, N, X);
    body_particle_forces(M, S, N, X);
    M.contact.forces(S.body_particles, S.walls, N.walls, N.bodies, X.contact);
  }
  M.film.add_solid_pressure_forces(S.body_particles, S.walls, N.walls, N.bodies, X.film_contacts);
  for (auto& b : S.bodies) {
    gather_body_load(b, S.body_particles, X.contact, X.moment);
    if (b.fixed) {
      b.A = Vec::Zero();
      b.alpha = 0.0;
    } else {
      b.A = M.gravity + (b.fluid_force + b.contact_force + b.external_force) / b.mass;
      b.alpha = (b.torque + b.external_torque) / b.inertia;
    }
  }
  clock.lap(X.times.forces);
}

}  // namespace

namespace {
// with_transposes = false leaves the solids' lists (wf, bf) to evaluate_passes.
void build_solid_cells_and_pairs(const Models& M, const Domain& D, const State& S, Neighbours& N,
                                 bool with_transposes) {
  // Cells of a whole support for the solids: most fluid queries find no solid near, and for
  // them the smaller grid is the cheaper one to skip through.
  N.walls.build(D, M.support, S.walls.x, 2);
  N.bodies.build(D, M.support, S.body_particles.x, 2);
  N.fluid_blocks.split(S.fluid.size());  // the fluid's blocks for this step (core/parallel.hpp)
  std::visit(
      [&](const auto& W) {
        // The fluid's own pairs are read only through gradients, except by density summation.
        // The three lists in one parallel region with no barrier between them: a thread that
        // finishes its blocks of one list goes on with the next.
        // A particle's pair with itself (r = 0) is kept only for density summation, the one
        // pass with a self term (m_i W(0)); in every other pass it adds exact zeros.
        const Blocks* blocks = &N.fluid_blocks;
        const bool summation = M.density == DensityModel::summation;
        N.ff.start_build(N.fluid, S.fluid.x, S.fluid.x, M.support, !summation, summation, blocks);
        N.fw.start_build(N.walls, S.fluid.x, S.walls.x, M.support, false, true, blocks);
        N.fb.start_build(N.bodies, S.fluid.x, S.body_particles.x, M.support, false, true, blocks);
#pragma omp parallel
        {
          N.ff.scan(W);
          N.fw.scan(W);
          N.fb.scan(W);
        }
        N.ff.finish_build(W);
        N.fw.finish_build(W);
        N.fb.finish_build(W);
      },
      M.kernel);
  if (with_transposes) transpose_solid_pairs(S, N);
}
}  // namespace

void build_neighbours(const Models& M, const Domain& D, const State& S, Neighbours& N) {
  N.fluid.build(D, M.support, S.fluid.x);
  build_solid_cells_and_pairs(M, D, S, N, true);
}

void evaluate(const Models& M, const Domain& D, State& S, Neighbours& N, Scratch& X, double dt) {
  PhaseClock clock;
  N.fluid.build(D, M.support, S.fluid.x);
  if (!N.fluid.in_order()) {
    reorder_set(S.fluid, N.fluid.order(), X.reorder);
    N.fluid.adopt_order();
  }
  build_solid_cells_and_pairs(M, D, S, N, false);
  clock.lap(X.times.neighbours);
  evaluate_passes(M, S, N, X, dt, clock);  // with the solids' lists
  X.times.pairs += N.ff.pairs() + N.fw.pairs() + N.fb.pairs() + N.wf.pairs() + N.bf.pairs();
}

double stable_time_step(const Models& M, const State& S) {
  const auto& F = S.fluid;
  double v2 = 0.0, a2 = 0.0;
  const std::int64_t n = static_cast<std::int64_t>(F.size());
#pragma omp parallel for if (team_for_light_loop(n)) schedule(static, chunk_for(n)) reduction(max : v2, a2)
  for (std::int64_t i = 0; i < n; ++i) {
    v2 = std::max(v2, F.v[i].squaredNorm());
    a2 = std::max(a2, F.a[i].squaredNorm());
  }
  for (const auto& b : S.bodies) {
    v2 = std::max(v2, b.V.squaredNorm());
    a2 = std::max(a2, b.A.squaredNorm());
  }
  const TimeStepRule& num = M.steps;
  double dt = num.dt_max;
  dt = std::min(dt, num.cfl * M.h / (M.eos.c_s + std::sqrt(v2)));
  const double nu = M.viscous.mu / M.eos.rho0;
  bool viscous = false;
  with_pair_models(M, [&](auto pm) { viscous = decltype(pm)::Viscosity::viscous; });
  if (nu > 0.0 && viscous) dt = std::min(dt, num.cfl_viscous * M.h * M.h / nu);
  if (a2 > 0.0) dt = std::min(dt, num.cfl_force * std::sqrt(M.h / std::sqrt(a2)));
  if (!S.bodies.empty()) dt = std::min(dt, M.contact.time_step_limit(S.body_particles));
  return dt;
}

}  // namespace particula
