#pragma once
// The models a simulation is built from, as values derived from the case: kernel, equation of
// state, viscosity and density choices, contact. Rebuilt whenever a parameter changes.
#include "case/case.hpp"
#include "kernels/kernels.hpp"

namespace particula {

struct Models {
  Kernel kernel = WendlandC2(1.0);
  double dx = 0.0, h = 0.0, support = 0.0;
  TaitEOS eos{1000.0, 10.0, 7.0};
  double mu = 0.0;
  Vec gravity = Vec::Zero();
  Numerics numerics;
  ContactModel contact;
  double density_ratio_max = 1.3;
};

// Throws CaseError if the kernel name is unknown.
Models make_models(const Case& c);

}  // namespace particula
