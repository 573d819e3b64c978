#pragma once
#include <array>

#include "core/dimension.hpp"

namespace particula {

// The box that holds every particle. Periodic directions wrap; the others are closed by walls,
// and a particle found outside the box stops the run.
struct Domain {
  Vec lo = Vec::Zero();
  Vec hi = Vec::Ones();
  std::array<bool, dim> periodic{};

  Vec length() const { return hi - lo; }
  bool contains(const Vec& x) const {
    for (int d = 0; d < dim; ++d)
      if (!periodic[d] && (x[d] < lo[d] || x[d] > hi[d])) return false;
    return true;
  }
  // Maps a position back into the box along periodic directions.
  Vec wrap(Vec x) const {
    for (int d = 0; d < dim; ++d) {
      if (!periodic[d]) continue;
      const double L = hi[d] - lo[d];
      while (x[d] < lo[d]) x[d] += L;
      while (x[d] >= hi[d]) x[d] -= L;
    }
    return x;
  }
  // x_i - x_j with the nearest periodic image of j.
  Vec separation(const Vec& xi, const Vec& xj) const {
    Vec r = xi - xj;
    for (int d = 0; d < dim; ++d) {
      if (!periodic[d]) continue;
      const double L = hi[d] - lo[d];
      if (r[d] > 0.5 * L) r[d] -= L;
      else if (r[d] < -0.5 * L) r[d] += L;
    }
    return r;
  }
};

}  // namespace particula
