#pragma once
// From a case to the initial particle sets, bodies and box.
#include "case/case.hpp"
#include "sim/models.hpp"
#include "sim/state.hpp"

namespace particula {

struct Scene {
  State state;
  Domain domain;
};

// Throws CaseError when the set-up is inconsistent (no fluid left, a body outside the box, ...).
Scene build_scene(const Case& c, const Models& models);

}  // namespace particula
