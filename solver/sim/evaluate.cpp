#include "sim/evaluate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/LU>

namespace particula {

namespace {

// What a neighbour j contributes to a fluid particle's sums: its mass as seen by the fluid
// (ghost mass rho V for solids), density, pressure, stress, own velocity and the velocity the
// viscous terms see (the no-slip ghost velocity for solids).
struct Side {
  double m, rho, p;
  const Mat& tau;
  const Vec& v;
  const Vec& v_visc;
};

// Acceleration of fluid particle i due to neighbour j (no gravity), Eqs. (16)-(17) with Monaghan's
// artificial viscosity or Morris 1997. xij = x_i - x_j, r = |xij|.
inline Vec pair_acceleration(const Models& M, const Side& i, const Side& j, const Vec& xij, const Vec& gw) {
  const double r2 = xij.squaredNorm();
  const double inv_rr = 1.0 / (i.rho * j.rho);
  // (16): -sum m_j (p_i + p_j)/(rho_i rho_j) grad_i W
  Vec a = -(j.m * (i.p + j.p) * inv_rr) * gw;
  const double eta2 = 0.01 * M.h * M.h;
  switch (M.numerics.viscosity) {
    case ViscosityModel::full_stress:
      // (17): sum m_j (tau_i + tau_j)/(rho_i rho_j) . grad_i W
      a += (j.m * inv_rr) * ((i.tau + j.tau) * gw);
      break;
    case ViscosityModel::morris1997:
      // Morris, Fox & Zhu 1997, Eq. (8) with equal viscosities
      a += (j.m * 2.0 * M.mu * inv_rr * xij.dot(gw) / (r2 + eta2)) * (i.v_visc - j.v_visc);
      break;
    case ViscosityModel::none: break;
  }
  if (M.numerics.alpha > 0.0 || M.numerics.beta > 0.0) {
    // Monaghan 1992: Pi_ij = (-alpha c mu_ij + beta mu_ij^2)/rho_bar for approaching pairs. With a
    // solid it sees the solid's own velocity: a stabiliser against interpenetration, not a wall
    // friction (the no-slip ghost velocity would make it one).
    const double vx = (i.v - j.v).dot(xij);
    if (vx < 0.0) {
      const double mu_ij = M.h * vx / (r2 + eta2);
      const double rho_bar = 0.5 * (i.rho + j.rho);
      const double Pi = (-M.numerics.alpha * M.eos.c_s * mu_ij + M.numerics.beta * mu_ij * mu_ij) / rho_bar;
      a -= (j.m * Pi) * gw;
    }
  }
  return a;
}

// Density rate of fluid particle i due to j: continuity sum m_j v_ij . grad W plus the diffusion
// term delta h c_s sum psi_ij x_ji . grad_i W / |x_ji|^2 V_j, with
//   Molteni & Colagrossi 2009:  psi_ij = 2 (rho_j - rho_i)
//   Antuono et al. 2010:        psi_ij = 2 (rho_j - rho_i) - (<grad rho>_i + <grad rho>_j) . x_ji
// (a solid neighbour has no gradient of its own: <grad rho>_i stands in for it).
inline double pair_density_rate(const Models& M, const Side& i, const Side& j, const Vec& xij, const Vec& gw,
                                const Vec& grad_i, const Vec& grad_j) {
  double d = j.m * (i.v - j.v).dot(gw);
  const double delta = M.numerics.density_diffusion;
  if (delta > 0.0) {
    const double eta2 = 0.01 * M.h * M.h;
    double psi = 2.0 * (j.rho - i.rho);
    if (M.numerics.diffusion == DensityDiffusion::antuono2010) psi += (grad_i + grad_j).dot(xij);  // x_ji = -x_ij
    d += delta * M.h * M.eos.c_s * psi * (-xij.dot(gw)) / (xij.squaredNorm() + eta2) * (j.m / j.rho);
  }
  return d;
}

// Renormalised density gradient (Antuono et al. 2010): <grad rho>_i = (M_i^T)^-1 sum_j V_j (rho_j - rho_i) grad_i W,
// M_i = sum_j V_j (x_j - x_i) (x) grad_i W (= I on a full support). Where M_i is near singular
// (an isolated particle) the plain sum is used.
void density_gradient(const Models& M, State& S, const Neighbours& N) {
  auto& F = S.fluid;
  const auto& Wl = S.walls;
  const auto& B = S.body_particles;
  const std::int64_t n = static_cast<std::int64_t>(F.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    Mat L = Mat::Zero();
    Vec g = Vec::Zero();
    const double rho_i = F.rho[i];
    auto add = [&](double V, double rho_j, const Vec& xij, const Vec& gw) {
      L -= (V * xij) * gw.transpose();
      g += (V * (rho_j - rho_i)) * gw;
    };
    N.ff.for_each(i, [&](std::uint32_t j, const Vec& xij, double, const Vec& gw) { add(F.m[j] / F.rho[j], F.rho[j], xij, gw); });
    N.fw.for_each(i, [&](std::uint32_t j, const Vec& xij, double, const Vec& gw) { add(Wl.volume[j], Wl.rho[j], xij, gw); });
    N.fb.for_each(i, [&](std::uint32_t j, const Vec& xij, double, const Vec& gw) { add(B.volume[j], B.rho[j], xij, gw); });
    const double det = L.determinant();
    F.grad_rho[i] = std::abs(det) > 0.1 ? Vec(L.transpose().inverse() * g) : g;
  }
}

void density_summation(const Models& M, State& S, const Neighbours& N) {
  auto& F = S.fluid;
  const auto& Wl = S.walls;
  const auto& B = S.body_particles;
  const std::int64_t n = static_cast<std::int64_t>(F.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    double rho = 0.0;
    N.ff.for_each(i, [&](std::uint32_t j, const Vec&, double w, const Vec&) { rho += F.m[j] * w; });
    N.fw.for_each(i, [&](std::uint32_t j, const Vec&, double w, const Vec&) { rho += Wl.rho[j] * Wl.volume[j] * w; });
    N.fb.for_each(i, [&](std::uint32_t j, const Vec&, double w, const Vec&) { rho += B.rho[j] * B.volume[j] * w; });
    F.rho[i] = rho;
  }
}

void equation_of_state(const Models& M, FluidParticles& F) {
  const std::int64_t n = static_cast<std::int64_t>(F.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) F.p[i] = M.eos.pressure(F.rho[i]);
}

// Adami, Hu & Adams 2012, Eqs. (27)-(28): p_w = [sum_f p_f W + (g - a_w) . sum_f rho_f (x_w - x_f) W] / sum_f W,
// and the no-slip ghost velocity v_g = 2 v_w - sum_f v_f W / sum_f W.
void extrapolate_ghosts(const Models& M, const FluidParticles& F, const PairList& to_fluid, SolidParticles& s,
                        std::vector<double>& shepard) {
  const std::int64_t n = static_cast<std::int64_t>(s.size());
  shepard.resize(s.size());
  const double p_floor = M.eos.negative == NegativePressure::clamp ? 0.0 : M.eos.background - 0.5 * M.eos.kappa();
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < n; ++k) {
    double sw = 0.0, sp = 0.0;
    Vec srr = Vec::Zero(), sv = Vec::Zero();
    to_fluid.for_each(k, [&](std::uint32_t j, const Vec& xkj, double w, const Vec&) {
      sw += w;
      sp += F.p[j] * w;
      srr += (F.rho[j] * w) * xkj;
      sv += w * F.v[j];
    });
    shepard[k] = sw;
    if (sw > 0.0) {
      const double p = (sp + (M.gravity - s.a_wall[k]).dot(srr)) / sw;
      s.p[k] = std::max(p, p_floor);
      const Vec vbar = sv / sw;
      s.v_ghost[k] = M.numerics.wall == WallCondition::no_slip ? Vec(2.0 * s.v[k] - vbar) : vbar;
    } else {
      s.p[k] = M.eos.background;
      s.v_ghost[k] = s.v[k];
    }
    s.rho[k] = M.eos.density(s.p[k]);
  }
}

// Eq. (18), grad v_i = sum_j V_j (v_j - v_i) (x) grad_i W (exact for linear fields on a full
// support, since sum_j V_j (x_j - x_i) (x) grad_i W = I), then tau = mu (grad v + grad v^T) = 2 mu D, the Newtonian stress (the paper's Eq. (13) carries a
// factor 1/2 that would halve the viscosity; see docs/method.md).
void fluid_stress(const Models& M, State& S, const Neighbours& N) {
  auto& F = S.fluid;
  const auto& Wl = S.walls;
  const auto& B = S.body_particles;
  const std::int64_t n = static_cast<std::int64_t>(F.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    Mat G = Mat::Zero();
    const Vec vi = F.v[i];
    N.ff.for_each(i, [&](std::uint32_t j, const Vec&, double, const Vec& gw) {
      G += ((F.m[j] / F.rho[j]) * (F.v[j] - vi)) * gw.transpose();
    });
    N.fw.for_each(i, [&](std::uint32_t j, const Vec&, double, const Vec& gw) {
      G += (Wl.volume[j] * (Wl.v_ghost[j] - vi)) * gw.transpose();
    });
    N.fb.for_each(i, [&](std::uint32_t j, const Vec&, double, const Vec& gw) {
      G += (B.volume[j] * (B.v_ghost[j] - vi)) * gw.transpose();
    });
    F.tau[i] = M.mu * (G + G.transpose());
  }
}

// Solid stress: the Shepard average of the fluid stress around the solid particle.
void extrapolate_stress(const FluidParticles& F, const PairList& to_fluid, SolidParticles& s,
                        const std::vector<double>& shepard) {
  const std::int64_t n = static_cast<std::int64_t>(s.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < n; ++k) {
    Mat t = Mat::Zero();
    to_fluid.for_each(k, [&](std::uint32_t j, const Vec&, double w, const Vec&) { t += w * F.tau[j]; });
    s.tau[k] = shepard[k] > 0.0 ? Mat(t / shepard[k]) : Mat::Zero();
  }
}

void fluid_rates(const Models& M, State& S, const Neighbours& N) {
  auto& F = S.fluid;
  const auto& Wl = S.walls;
  const auto& B = S.body_particles;
  const std::int64_t n = static_cast<std::int64_t>(F.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const Side si{F.m[i], F.rho[i], F.p[i], F.tau[i], F.v[i], F.v[i]};
    Vec a = M.gravity;
    N.ff.for_each(i, [&](std::uint32_t j, const Vec& xij, double, const Vec& gw) {
      if (j == static_cast<std::uint32_t>(i)) return;
      const Side sj{F.m[j], F.rho[j], F.p[j], F.tau[j], F.v[j], F.v[j]};
      a += pair_acceleration(M, si, sj, xij, gw);
    });
    auto ghost = [&](const SolidParticles& s) {
      return [&](std::uint32_t j, const Vec& xij, double, const Vec& gw) {
        const Side sj{s.rho[j] * s.volume[j], s.rho[j], s.p[j], s.tau[j], s.v[j], s.v_ghost[j]};
        a += pair_acceleration(M, si, sj, xij, gw);
      };
    };
    N.fw.for_each(i, ghost(Wl));
    N.fb.for_each(i, ghost(B));
    F.a[i] = a;
  }
}

// Continuity with diffusion: D_i at the new positions with the half-step velocities, then
// rho^{n+1} = rho^n + dt D_i. Density is drifted like position (leapfrog), which keeps the
// acoustic system stable up to the usual CFL bound.
void continuity_density(const Models& M, State& S, const Neighbours& N, double dt) {
  auto& F = S.fluid;
  const auto& Wl = S.walls;
  const auto& B = S.body_particles;
  const std::int64_t n = static_cast<std::int64_t>(F.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const Side si{F.m[i], F.rho[i], F.p[i], F.tau[i], F.v[i], F.v[i]};
    double d = 0.0;
    N.ff.for_each(i, [&](std::uint32_t j, const Vec& xij, double, const Vec& gw) {
      if (j == static_cast<std::uint32_t>(i)) return;
      const Side sj{F.m[j], F.rho[j], F.p[j], F.tau[j], F.v[j], F.v[j]};
      d += pair_density_rate(M, si, sj, xij, gw, F.grad_rho[i], F.grad_rho[j]);
    });
    auto ghost = [&](const SolidParticles& s) {
      return [&](std::uint32_t j, const Vec& xij, double, const Vec& gw) {
        const Side sj{s.rho[j] * s.volume[j], s.rho[j], s.p[j], s.tau[j], s.v[j], s.v_ghost[j]};
        d += pair_density_rate(M, si, sj, xij, gw, F.grad_rho[i], F.grad_rho[i]);
      };
    };
    N.fw.for_each(i, ghost(Wl));
    N.fb.for_each(i, ghost(B));
    F.drho[i] = d;
  }
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) F.rho[i] += dt * F.drho[i];
}

// Paper, section 5: a solid particle feels the fluid-force sums over real fluid neighbours only;
// the pair term is the fluid's own, so the coupling is exactly action-reaction.
void body_particle_forces(const Models& M, State& S, const Neighbours& N) {
  const auto& F = S.fluid;
  auto& B = S.body_particles;
  const std::int64_t n = static_cast<std::int64_t>(B.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < n; ++k) {
    const Side sk{B.rho[k] * B.volume[k], B.rho[k], B.p[k], B.tau[k], B.v[k], B.v_ghost[k]};
    Vec f = Vec::Zero();
    N.bf.for_each(k, [&](std::uint32_t j, const Vec& xkj, double, const Vec& gkj) {
      const Side sj{F.m[j], F.rho[j], F.p[j], F.tau[j], F.v[j], F.v[j]};
      f -= F.m[j] * pair_acceleration(M, sj, sk, Vec(-xkj), Vec(-gkj));
    });
    B.force[k] = f;
  }
}

// Normal spring-dashpot with Coulomb friction between a body particle and any solid particle of
// a wall or another body closer than dx (the particles' surfaces touch at dx).
void contact_forces(const Models& M, State& S, const Neighbours& N, std::vector<Vec>& contact) {
  auto& B = S.body_particles;
  const auto& Wl = S.walls;
  const double d0 = M.contact.distance * M.dx;
  const double e = M.contact.restitution;
  const double zeta = -std::log(e) / std::sqrt(std::numbers::pi * std::numbers::pi + std::log(e) * std::log(e));
  const double mu_f = M.contact.friction;
  contact.assign(B.size(), Vec::Zero());
  if (B.size() == 0) return;
  const std::int64_t n = static_cast<std::int64_t>(B.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < n; ++k) {
    Vec fc = Vec::Zero();
    const double k_n = contact_stiffness(M, B.m[k]);
    auto touch = [&](const Vec& xkj, double r, const Vec& vrel, double m_eff) {
      if (r <= 0.0 || r >= d0) return;
      const Vec nrm = xkj / r;
      const double c = 2.0 * zeta * std::sqrt(k_n * m_eff);
      const double vn = vrel.dot(nrm);
      const double fn = std::max(0.0, k_n * (d0 - r) - c * vn);
      const Vec vt = vrel - vn * nrm;
      const double vt_norm = vt.norm();
      Vec f = fn * nrm;
      if (vt_norm > 0.0) f -= std::min(mu_f * fn, c * vt_norm) / vt_norm * vt;
      fc += f;
    };
    N.walls.for_each_neighbour(B.x[k], d0, [&](std::uint32_t j, const Vec& xkj, double r) {
      touch(xkj, r, B.v[k] - Wl.v[j], B.m[k]);
    });
    N.bodies.for_each_neighbour(B.x[k], d0, [&](std::uint32_t j, const Vec& xkj, double r) {
      if (B.body[j] == B.body[k]) return;
      touch(xkj, r, B.v[k] - B.v[j], B.m[k] * B.m[j] / (B.m[k] + B.m[j]));
    });
    contact[k] = fc;
  }
}

void evaluate_passes(const Models& M, State& S, Neighbours& N, Scratch& X, double dt) {
  if (M.numerics.density == DensityModel::summation) {
    density_summation(M, S, N);
  } else {
    if (M.numerics.diffusion == DensityDiffusion::antuono2010 && M.numerics.density_diffusion > 0.0)
      density_gradient(M, S, N);
    continuity_density(M, S, N, dt);
  }
  equation_of_state(M, S.fluid);
  extrapolate_ghosts(M, S.fluid, N.wf, S.walls, X.shepard_walls);
  extrapolate_ghosts(M, S.fluid, N.bf, S.body_particles, X.shepard_bodies);
  if (M.numerics.viscosity == ViscosityModel::full_stress) {
    fluid_stress(M, S, N);
    extrapolate_stress(S.fluid, N.wf, S.walls, X.shepard_walls);
    extrapolate_stress(S.fluid, N.bf, S.body_particles, X.shepard_bodies);
  }
  fluid_rates(M, S, N);
  body_particle_forces(M, S, N);
  contact_forces(M, S, N, X.contact);
  for (auto& b : S.bodies) {
    gather_body_load(b, S.body_particles, X.contact);
    if (b.fixed) {
      b.A = Vec::Zero();
      b.alpha = 0.0;
    } else {
      b.A = M.gravity + (b.fluid_force + b.contact_force + b.external_force) / b.mass;
      b.alpha = (b.torque + b.external_torque) / b.inertia;
    }
  }
}

}  // namespace

double contact_stiffness(const Models& M, double particle_mass) {
  if (M.contact.stiffness > 0.0) return M.contact.stiffness;
  return particle_mass * (M.eos.c_s / M.h) * (M.eos.c_s / M.h);
}

void build_neighbours(const Models& M, const Domain& D, const State& S, Neighbours& N) {
  N.fluid.build(D, M.support, S.fluid.x);
  N.walls.build(D, M.support, S.walls.x);
  N.bodies.build(D, M.support, S.body_particles.x);
  std::visit(
      [&](const auto& W) {
        N.ff.build(W, N.fluid, S.fluid.x, M.support, false);
        N.fw.build(W, N.walls, S.fluid.x, M.support, false);
        N.fb.build(W, N.bodies, S.fluid.x, M.support, false);
        N.wf.build(W, N.fluid, S.walls.x, M.support, false);
        N.bf.build(W, N.fluid, S.body_particles.x, M.support, false);
      },
      M.kernel);
}

void evaluate(const Models& M, const Domain& D, State& S, Neighbours& N, Scratch& X, double dt) {
  build_neighbours(M, D, S, N);
  evaluate_passes(M, S, N, X, dt);
}

double stable_time_step(const Models& M, const State& S) {
  const auto& F = S.fluid;
  double v2 = 0.0, a2 = 0.0;
  const std::int64_t n = static_cast<std::int64_t>(F.size());
#pragma omp parallel for schedule(static) reduction(max : v2, a2)
  for (std::int64_t i = 0; i < n; ++i) {
    v2 = std::max(v2, F.v[i].squaredNorm());
    a2 = std::max(a2, F.a[i].squaredNorm());
  }
  for (const auto& b : S.bodies) {
    v2 = std::max(v2, b.V.squaredNorm());
    a2 = std::max(a2, b.A.squaredNorm());
  }
  const auto& num = M.numerics;
  double dt = num.dt_max;
  dt = std::min(dt, num.cfl * M.h / (M.eos.c_s + std::sqrt(v2)));
  const double nu = M.mu / M.eos.rho0;
  if (nu > 0.0 && num.viscosity != ViscosityModel::none) dt = std::min(dt, num.cfl_viscous * M.h * M.h / nu);
  if (a2 > 0.0) dt = std::min(dt, num.cfl_force * std::sqrt(M.h / std::sqrt(a2)));
  if (!S.bodies.empty() && M.contact.stiffness > 0.0) {
    double m_min = 1e300;
    for (double m : S.body_particles.m) m_min = std::min(m_min, m);
    dt = std::min(dt, 0.2 * std::sqrt(m_min / M.contact.stiffness));
  }
  return dt;
}

}  // namespace particula
