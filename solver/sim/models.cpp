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
  m.mu = c.fluid.mu;
  m.gravity = c.gravity;
  m.numerics = c.numerics;
  m.contact = c.contact;
  m.density_ratio_max = c.limits.density_ratio_max;
  return m;
}

}  // namespace particula
