#pragma once
// The pairs within the kernel support of each query particle, with the kernel data every pass of
// a step needs: built once per step from a cell list, then read by every pass in neighbour order
// (so results stay independent of the thread count). Stores, per pair: the neighbour index,
// x_ij = x_i - x_j, W(r) and f = (dW/dr)/r, so that grad_i W = f x_ij.
#include <cstdint>
#include <vector>

#include "neighbours/cell_list.hpp"

namespace particula {

struct PairList {
  std::vector<std::uint32_t> offset;  // pairs of query i are [offset[i], offset[i+1])
  std::vector<std::uint32_t> j;
  std::vector<Vec> xij;
  std::vector<double> w, f;

  std::size_t pairs() const { return j.size(); }

  template <class K>
  void build(const K& W, const CellList& cells, const std::vector<Vec>& x, double radius, bool skip_self);

  // fn(j, x_ij, W, grad_i W)
  template <class Fn>
  void for_each(std::size_t i, Fn&& fn) const {
    for (std::uint32_t k = offset[i]; k < offset[i + 1]; ++k) fn(j[k], xij[k], w[k], Vec(f[k] * xij[k]));
  }
};

template <class K>
void PairList::build(const K& W, const CellList& cells, const std::vector<Vec>& x, double radius, bool skip_self) {
  const std::int64_t n = static_cast<std::int64_t>(x.size());
  offset.assign(x.size() + 1, 0);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    std::uint32_t c = 0;
    cells.for_each_neighbour(x[i], radius, [&](std::uint32_t jj, const Vec&, double) {
      if (!(skip_self && jj == static_cast<std::uint32_t>(i))) ++c;
    });
    offset[i + 1] = c;
  }
  for (std::size_t i = 0; i < x.size(); ++i) offset[i + 1] += offset[i];
  const std::size_t total = offset.back();
  j.resize(total);
  xij.resize(total);
  w.resize(total);
  f.resize(total);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    std::uint32_t k = offset[i];
    cells.for_each_neighbour(x[i], radius, [&](std::uint32_t jj, const Vec& d, double r) {
      if (skip_self && jj == static_cast<std::uint32_t>(i)) return;
      j[k] = jj;
      xij[k] = d;
      w[k] = W.W(r);
      f[k] = r > 0.0 ? W.dW_dr(r) / r : 0.0;
      ++k;
    });
  }
}

}  // namespace particula
