#include "sim/models.hpp"

#include "case/toml_reader.hpp"

namespace particula {

Models make_models(const Case& c) {
  Models m;
  m.dx = c.numerics.dx;
  m.h = c.numerics.h();
  if (!make_kernel(c.numerics.kernel, m.h, m.kernel))
    throw CaseError(c.source + ": numerics.kernel: unknown kernel '" + c.numerics.kernel + "'");
  m.support = support_radius(m.kernel);
  m.eos = c.fluid.eos();
  m.gravity = c.gravity;
  m.density = c.numerics.density;
  m.viscosity = ViscosityModels::index_of(c.numerics.viscosity);
  if (m.viscosity == ViscosityModels::size)
    throw CaseError(c.source + ": numerics.viscosity: unknown model '" + c.numerics.viscosity + "'");
  m.viscous = {c.fluid.mu, c.numerics.wall == WallCondition::no_slip, c.numerics.particle_scale_stabilisation};
  m.artificial = {c.numerics.alpha, c.numerics.beta, c.numerics.artificial_solid_factor, m.eos.c_s, m.h};
  m.diffusion_delta = c.numerics.density_diffusion;
  m.diffusion = DensityDiffusionModels::index_of(c.numerics.diffusion);
  if (m.diffusion == DensityDiffusionModels::size)
    throw CaseError(c.source + ": numerics.diffusion_model: unknown model '" + c.numerics.diffusion + "'");
  m.walls = {m.eos, m.gravity, m.viscous.no_slip};
  m.contact = {c.contact.stiffness, c.contact.distance, c.contact.restitution, c.contact.friction, m.dx, m.eos.c_s, m.h};
  m.film = {c.contact.wet_film, m.kernel, m.dx, m.eos, m.gravity, StaticFilmContact::face_shepard_sum(m.kernel, m.dx),
            c.contact.distance};
  m.steps = {c.numerics.cfl, c.numerics.cfl_viscous, c.numerics.cfl_force, c.numerics.dt_max, c.numerics.dt_min};
  m.density_ratio_max = c.limits.density_ratio_max;
  return m;
}

}  // namespace particula
