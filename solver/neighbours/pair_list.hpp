#pragma once
// The pairs within the kernel support of each query particle, with the kernel data every pass of
// a step needs: built once per step from a cell list, then read by every pass in neighbour order
// (so results stay independent of the thread count). Stores, per pair: the neighbour index,
// x_ij = x_i - x_j, W(r) and f = (dW/dr)/r, so that grad_i W = f x_ij.
//
// One scan of the cells per build: each thread writes the pairs of its contiguous block of query
// particles into its own region of the arrays, sized from the previous build's pairs per
// particle with a 10 % margin. A region that would overflow is measured, enlarged and filled again,
// so the margin costs memory, never correctness. The pairs of one query do not depend on the
// thread count or on where its region lies.
#include <algorithm>
#include <cstdint>
#include <vector>

#include <omp.h>

#include "core/parallel.hpp"
#include "neighbours/cell_list.hpp"

namespace particula {

struct PairList {
  std::vector<std::uint32_t> begin, end;  // pairs of query i are [begin[i], end[i])
  std::vector<std::uint32_t> j;
  std::vector<Vec> xij;
  std::vector<double> w, f;

  std::size_t pairs() const { return count_; }
  std::size_t pairs_of(std::size_t i) const { return end[i] - begin[i]; }
  // Bytes held by the arrays (capacity, not use).
  std::size_t bytes() const {
    return (begin.capacity() + end.capacity() + j.capacity()) * sizeof(std::uint32_t) + xij.capacity() * sizeof(Vec) +
           (w.capacity() + f.capacity()) * sizeof(double);
  }

  template <class K>
  void build(const K& W, const CellList& cells, const std::vector<Vec>& x, double radius, bool skip_self);

  // fn(j, x_ij, W, grad_i W)
  template <class Fn>
  void for_each(std::size_t i, Fn&& fn) const {
    for (std::uint32_t k = begin[i]; k < end[i]; ++k) fn(j[k], xij[k], w[k], Vec(f[k] * xij[k]));
  }

 private:
  std::size_t count_ = 0;
  double per_query_ = 0.0;  // pairs per query particle at the last build
  bool has_history_ = false;
  std::vector<std::size_t> first_, base_, need_;  // per thread block: first query, region start, pairs
};

template <class K>
void PairList::build(const K& W, const CellList& cells, const std::vector<Vec>& x, double radius, bool skip_self) {
  const std::size_t n = x.size();
  begin.resize(n);
  end.resize(n);
  const int threads = std::max(1, omp_get_max_threads());
  // Blocks of consecutive queries handed out round-robin (cost per query varies along the set).
  const int blocks = static_cast<int>(std::clamp<std::size_t>(n / 64, 1, std::size_t(threads) * pair_blocks_per_thread));
  first_.assign(blocks + 1, 0);
  base_.assign(blocks + 1, 0);
  need_.assign(blocks, 0);
  auto& first = first_;
  auto& base = base_;
  auto& need = need_;
  for (int t = 0; t <= blocks; ++t) first[t] = n * static_cast<std::size_t>(t) / static_cast<std::size_t>(blocks);
  // Region sizes: the previous density of pairs with a 10 % margin; without history, a first
  // try that will be measured and corrected.
  auto plan = [&](auto region_size) {
    base[0] = 0;
    for (int t = 0; t < blocks; ++t) base[t + 1] = base[t] + region_size(t);
    const std::size_t total = base[blocks];
    // Grow when short; give memory back only when more than four times what is planned is
    // held (a set that shrank for good), so that steps do not alternate between sizes.
    if (j.size() < total) {
      const std::size_t grown = total + total / 8;  // headroom: the pair count drifts from step to step
      j.reserve(grown);  // exactly: resize alone would double the capacity
      xij.reserve(grown);
      w.reserve(grown);
      f.reserve(grown);
      j.resize(grown);
      xij.resize(grown);
      w.resize(grown);
      f.resize(grown);
    } else if (j.size() > 4 * total + 65536) {
      j.resize(total);
      xij.resize(total);
      w.resize(total);
      f.resize(total);
      j.shrink_to_fit();
      xij.shrink_to_fit();
      w.shrink_to_fit();
      f.shrink_to_fit();
    }
  };
  // Without history the first scan only measures (regions of size 0) and the second fills.
  plan([&](int t) {
    if (!has_history_) return std::size_t{0};
    return static_cast<std::size_t>(1.1 * per_query_ * static_cast<double>(first[t + 1] - first[t])) + 64;
  });
  for (;;) {  // at most twice: a second pass has the measured sizes
    bool overflow = false;
#pragma omp parallel num_threads(threads) reduction(|| : overflow)
    {
      const int t = omp_get_thread_num();
      const int nt = omp_get_num_threads();
      // The scan is written on raw arrays and scalars: Eigen's packet stores may alias anything,
      // which would make the compiler reload every pointer and counter after each store.
      const Vec* xs = cells.sorted_x();
      const std::uint32_t* index = cells.sorted_index();
      std::uint32_t* jp = j.data();
      double* xp = reinterpret_cast<double*>(xij.data());  // Vec is two contiguous doubles
      double* wp = w.data();
      double* fp = f.data();
      const double r2max = radius * radius;
      CellList::Range ranges[CellList::max_ranges];
      for (int b = t; b < blocks; b += nt) {
        const std::size_t cap_end = base[b + 1];
        std::size_t k = base[b];
        for (std::size_t i = first[b]; i < first[b + 1]; ++i) {
          begin[i] = static_cast<std::uint32_t>(std::min(k, cap_end));
          const double xi = x[i].x(), yi = x[i].y();
          const int nr = cells.ranges(x[i], ranges);
          for (int q = 0; q < nr; ++q) {
            const double ox = xi - ranges[q].sx, oy = yi - ranges[q].sy;
            for (std::uint32_t s = ranges[q].k0; s < ranges[q].k1; ++s) {
              const double dx = ox - xs[s].x(), dy = oy - xs[s].y();
              const double r2 = dx * dx + dy * dy;
              if (!(r2 < r2max)) continue;
              const std::uint32_t jj = index[s];
              if (skip_self && jj == static_cast<std::uint32_t>(i)) continue;
              if (k < cap_end) {
                jp[k] = jj;
                xp[2 * k] = dx;
                xp[2 * k + 1] = dy;
                W.W_and_f(std::sqrt(r2), wp[k], fp[k]);
              }
              ++k;
            }
          }
          end[i] = static_cast<std::uint32_t>(std::min(k, cap_end));
        }
        need[b] = k - base[b];
        if (k > cap_end) overflow = true;
      }
    }
    if (!overflow) break;
    // The measured sizes, exactly: the second pass cannot overflow.
    plan([&](int t) { return need[t]; });
  }
  count_ = 0;
  for (int t = 0; t < blocks; ++t) count_ += need[t];
  per_query_ = n > 0 ? static_cast<double>(count_) / static_cast<double>(n) : 0.0;
  has_history_ = true;
}

}  // namespace particula
