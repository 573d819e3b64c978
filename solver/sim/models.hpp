#pragma once
// The models a simulation is built from, each a value built from the case's parameters: the
// kernel, the equation of state (Tait), the physical viscosity (a model of
// physics/viscosity_models.hpp), Monaghan's artificial viscosity, the density diffusion (a model
// of physics/density_diffusion.hpp), the walls (Adami et al. 2012), the contact (spring-dashpot)
// and the film through it.
// Rebuilt whenever a parameter changes.
#include <cstddef>

#include "case/case.hpp"
#include "kernels/kernels.hpp"
#include "physics/adami2012_walls.hpp"
#include "physics/density_diffusion.hpp"
#include "physics/monaghan1992.hpp"
#include "physics/spring_dashpot_contact.hpp"
#include "physics/static_film_contact.hpp"
#include "physics/tait.hpp"
#include "physics/viscosity_models.hpp"

namespace particula {

// The time-step factors and bounds (sim/evaluate.cpp, stable_time_step).
struct TimeStepRule {
  double cfl = keys::cfl.fallback, cfl_viscous = keys::cfl_viscous.fallback, cfl_force = keys::cfl_force.fallback;
  double dt_max = keys::dt_max.fallback, dt_min = keys::dt_min.fallback;
};

struct Models {
  Kernel kernel = WendlandC2(1.0);
  double dx = 0.0, h = 0.0, support = 0.0;
  TaitEOS eos{1000.0, 10.0, 7.0};
  Vec gravity = Vec::Zero();
  DensityModel density = DensityModel::continuity;
  std::size_t viscosity = 0;  // the position of the case's model in ViscosityModels
  ViscousParameters viscous;
  Monaghan1992 artificial;
  // the density diffusion: its delta, and the position of its model in DensityDiffusionModels
  // (delta <= 0: none)
  double diffusion_delta = 0.0;
  std::size_t diffusion = 0;
  Adami2012Walls walls;
  SpringDashpotContact contact;
  StaticFilmContact film;
  TimeStepRule steps;
  double density_ratio_max = 1.3;
};

// Throws CaseError if a model's name is unknown.
Models make_models(const Case& c);

}  // namespace particula
