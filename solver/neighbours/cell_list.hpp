#pragma once
// Cell-linked list: particles binned into square cells no smaller than the kernel support and
// sorted by cell with a stable counting sort, so that a query visits the 3^dim cells around a
// point. O(N) to build, periodic aware, and free of global state: a list describes one particle
// set inside one box, so a box can later be one rank's subdomain.
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "core/domain.hpp"

namespace particula {

class CellList {
 public:
  // Bins x into cells of at least min_cell_size. Throws std::invalid_argument if a periodic
  // direction is shorter than three cells (images would be counted twice).
  void build(const Domain& domain, double min_cell_size, const std::vector<Vec>& x);

  // Calls f(j, x_ij, r) for every particle j with r = |x_ij| < radius, x_ij = xi - x_j with the
  // nearest periodic image. Order: by cell, then by index within a cell (deterministic).
  // radius must not exceed the cell size given to build().
  template <class F>
  void for_each_neighbour(const Vec& xi, double radius, F&& f) const;

  std::size_t size() const { return index_.size(); }

 private:
  // Cell index of coordinate x along d; outside the box: the edge cell, or the wrapped cell when
  // d is periodic. Only values that fit an int are cast (a cast of a NaN or of a coordinate far
  // outside the box is undefined): a NaN goes to cell 0, and the step's stability check then stops
  // the run naming the particle.
  int coord(double x, int d) const {
    double s = (x - domain_.lo[d]) * inv_cell_[d];
    constexpr double cast_limit = 1.0e9;
    if (std::isnan(s)) {
      s = 0.0;
    } else if (!(std::abs(s) < cast_limit)) {
      if (!domain_.periodic[d]) s = s < 0.0 ? -1.0 : n_[d];
      else s = std::isfinite(s) ? std::fmod(s, static_cast<double>(n_[d])) : 0.0;
    }
    int c = static_cast<int>(s);
    if (c < 0) c = domain_.periodic[d] ? (c % n_[d] + n_[d]) % n_[d] : 0;
    if (c >= n_[d]) c = domain_.periodic[d] ? c % n_[d] : n_[d] - 1;
    return c;
  }

  Domain domain_;
  std::array<int, dim> n_{};
  Vec inv_cell_ = Vec::Ones();
  std::vector<std::uint32_t> start_;  // size cells+1
  std::vector<std::uint32_t> index_;  // particle indices sorted by cell
  std::vector<Vec> sorted_x_;         // positions in sorted order (contiguous for the queries)
  std::vector<std::uint32_t> cell_of_;
};

template <class F>
void CellList::for_each_neighbour(const Vec& xi, double radius, F&& f) const {
  static_assert(dim == 2, "the cell stencil below is written for 2D");
  const double r2max = radius * radius;
  const int cx = coord(xi.x(), 0), cy = coord(xi.y(), 1);
  const Vec L = domain_.length();
  for (int oy = -1; oy <= 1; ++oy) {
    int ny = cy + oy;
    double sy = 0.0;
    if (ny < 0 || ny >= n_[1]) {
      if (!domain_.periodic[1]) continue;
      sy = ny < 0 ? -L.y() : L.y();
      ny = ny < 0 ? ny + n_[1] : ny - n_[1];
    }
    for (int ox = -1; ox <= 1; ++ox) {
      int nx = cx + ox;
      double sx = 0.0;
      if (nx < 0 || nx >= n_[0]) {
        if (!domain_.periodic[0]) continue;
        sx = nx < 0 ? -L.x() : L.x();
        nx = nx < 0 ? nx + n_[0] : nx - n_[0];
      }
      const std::size_t cell = static_cast<std::size_t>(ny) * n_[0] + nx;
      const Vec shift(sx, sy);
      for (std::uint32_t k = start_[cell]; k < start_[cell + 1]; ++k) {
        const Vec xij = xi - (sorted_x_[k] + shift);
        const double r2 = xij.squaredNorm();
        if (r2 < r2max) f(index_[k], xij, std::sqrt(r2));
      }
    }
  }
}

}  // namespace particula
