#include "neighbours/cell_list.hpp"

#include <cmath>
#include <string>

namespace particula {

void CellList::build(const Domain& domain, double min_cell_size, const std::vector<Vec>& x) {
  domain_ = domain;
  const Vec L = domain.length();
  std::size_t cells = 1;
  for (int d = 0; d < dim; ++d) {
    n_[d] = std::max(1, static_cast<int>(std::floor(L[d] / min_cell_size)));
    if (domain.periodic[d] && n_[d] < 3)
      throw std::invalid_argument("periodic direction " + std::to_string(d) + " is " +
                                  std::to_string(L[d]) + " m long, less than three kernel supports (" +
                                  std::to_string(3 * min_cell_size) + " m)");
    inv_cell_[d] = n_[d] / L[d];
    cells *= static_cast<std::size_t>(n_[d]);
  }
  const std::size_t n = x.size();
  cell_of_.resize(n);
  start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t c = static_cast<std::size_t>(coord(x[i].y(), 1)) * n_[0] + coord(x[i].x(), 0);
    cell_of_[i] = static_cast<std::uint32_t>(c);
    ++start_[c + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  index_.resize(n);
  sorted_x_.resize(n);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t k = fill[cell_of_[i]]++;
    index_[k] = static_cast<std::uint32_t>(i);
    sorted_x_[k] = x[i];
  }
}

}  // namespace particula
