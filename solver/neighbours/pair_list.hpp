#pragma once
// The pairs within the kernel support of each query particle, with the kernel data every pass of
// a step needs: built once per step from a cell list, then read by every pass in neighbour order
// (so results stay independent of the thread count). Stores, per pair: the neighbour index, W(r)
// and f = (dW/dr)/r, so that grad_i W = f x_ij; the separation x_ij = x_i - x_j (nearest periodic
// image) is recomputed from the positions when the pair is read, which saves 16 of 36 bytes per
// pair of memory and of memory traffic in every pass. The positions must therefore stay as they
// were at the build while the list is read (they do: a step builds its lists after the drift and
// moves nothing until its next build).
//
// One scan of the cells per build: each thread writes the pairs of its blocks of consecutive query
// particles into their own regions of the arrays, each sized from that block's pairs at the
// previous build with a 10 % margin. A region that would overflow is measured, enlarged and filled again,
// so the margin costs memory, never correctness. The pairs of one query do not depend on the
// thread count or on where its region lies.
//
// The scan's two loops, the distance tests over the candidates and the kernel over the kept pairs,
// are in neighbours/pair_scan.hpp, in a baseline and an AVX-512 version with the same bits.
//
// A list whose queries are the neighbours of another list's queries (solid particles seeing the
// fluid, once the fluid sees the solids) is its transpose: transpose_of() builds it from the
// other list's pairs, with no search, in the order of the other set's indices.
#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <cstdint>
#include <vector>

#include <omp.h>

#include "core/parallel.hpp"
#include "neighbours/cell_list.hpp"
#include "neighbours/pair_scan.hpp"

namespace particula {

struct PairList {
  std::vector<std::uint32_t> begin, end;  // pairs of query i are [begin[i], end[i])
  std::vector<std::uint32_t> j;
  std::vector<double> w, f;

  std::size_t pairs() const { return count_; }
  std::size_t pairs_of(std::size_t i) const { return end[i] - begin[i]; }
  // Bytes held by the arrays (capacity, not use).
  std::size_t bytes() const {
    return (begin.capacity() + end.capacity() + j.capacity()) * sizeof(std::uint32_t) +
           (w.capacity() + f.capacity()) * sizeof(double);
  }

  // The pairs of each query x[i] with the particles of `cells` within radius; `neighbours` are
  // the positions of the set the cells were built from, by particle index.
  // with_w = false stores no kernel values W, only f (the gradient): a list read only through
  // gradients (the fluid's own pairs with the continuity equation) then streams 12 bytes per pair
  // through every pass instead of 20. for_each then hands out W = NaN, so that a pass that reads
  // it by mistake poisons its result and the step's stability check stops the run.
  // `blocks` (optional): the blocks of the queries that the passes reading the list hand out to
  // the threads (Blocks::for_each); without it, chunk_for's chunks.
  template <class K>
  void build(const K& W, const CellList& cells, const std::vector<Vec>& x, const std::vector<Vec>& neighbours,
             double radius, bool skip_self, bool with_w = true, const Blocks* blocks = nullptr);

  // build() in three stages, so that several lists can be built in one parallel region with no
  // barrier between them: start_build (one thread, before the region; build's arguments but the
  // kernel), scan (every thread of the region; no barrier at the end), finish_build (one thread,
  // after the region: it scans again, in a region of its own, the rare build whose room was
  // short).
  void start_build(const CellList& cells, const std::vector<Vec>& x, const std::vector<Vec>& neighbours,
                   double radius, bool skip_self, bool with_w = true, const Blocks* blocks = nullptr);
  template <class K>
  void scan(const K& W);
  template <class K>
  void finish_build(const K& W);

  // The pairs of `other` seen from its neighbours: query k of this list holds every pair (i, k)
  // of `other` as (i, W, f), with x_ki = -x_ik, in increasing i. `queries` is the size of the set
  // `other` found as neighbours.
  void transpose_of(const PairList& other, std::size_t queries);

  bool has_w() const { return with_w_; }

  // The pairs of query i as arrays, for a pass that computes its pair terms several pairs at a
  // time (sim/evaluate.cpp): the neighbours j and the factors f, n of them; query_positions(),
  // neighbour_positions() and period() give the separations as for_each() does.
  struct Row {
    const std::uint32_t* j;
    const double* f;
    std::uint32_t n;
  };
  Row row(std::size_t i) const { return {j.data() + begin[i], f.data() + begin[i], end[i] - begin[i]}; }
  const Vec* query_positions() const { return xq_; }
  const Vec* neighbour_positions() const { return xn_; }
  bool periodic() const { return periodic_; }
  const Vec& period() const { return period_; }

  // Whether the scan runs its AVX-512 loops (pair_scan.hpp; the same pairs and bits as the
  // baseline loops): by default where the processor has them; a test may turn them off.
  void use_avx512(bool on) { avx512_ = on && pair_scan_avx512_available(); }

  // fn(j, x_ij, W, grad_i W)
  template <class Fn>
  void for_each(std::size_t i, Fn&& fn) const {
    if (periodic_) visit<true>(i, fn);
    else visit<false>(i, fn);
  }

 private:
  template <bool Periodic, class Fn>
  void visit(std::size_t i, Fn& fn) const {
    const Vec xi = xq_[i];
    const double* wk = with_w_ ? w.data() : nullptr;
    for (std::uint32_t k = begin[i]; k < end[i]; ++k) {
      Vec xij = xi - xn_[j[k]];
      if constexpr (Periodic) xij = nearest_image(xij);
      fn(j[k], xij, wk ? wk[k] : std::numeric_limits<double>::quiet_NaN(), Vec(f[k] * xij));
    }
  }

  // x_ij folded into (-L/2, L/2] along the periodic directions (a pair is within the support,
  // less than L/2: the cell list refuses a shorter periodic direction).
  Vec nearest_image(Vec d) const {
    for (int a = 0; a < dim; ++a) {
      if (period_[a] == 0.0) continue;
      if (d[a] > 0.5 * period_[a]) d[a] -= period_[a];
      else if (d[a] < -0.5 * period_[a]) d[a] += period_[a];
    }
    return d;
  }

  // Region sizes from region_size(block): base_ and the arrays' lengths.
  template <class RegionSize>
  void plan(RegionSize&& region_size);

  const CellList* cells_ = nullptr;  // the build in progress (start_build to finish_build)
  double radius_ = 0.0;
  bool skip_self_ = false;
  int blocks_ = 0;
  std::vector<char> spilled_;  // per block: the scan found its region short
  const Vec* xq_ = nullptr;  // query positions at the build
  const Vec* xn_ = nullptr;  // neighbour positions at the build, by index
  Vec period_ = Vec::Zero();  // the domain's length along periodic directions, 0 along the others
  bool periodic_ = false;
  bool with_w_ = true;
  bool avx512_ = pair_scan_avx512_available();
  std::size_t count_ = 0;
  double per_query_ = 0.0;  // pairs per query particle at the last build
  bool has_history_ = false;
  std::size_t tail_ = 0;  // most candidates of one query at the last build: the scan's writing room
  std::vector<std::size_t> first_, base_, need_, most_;  // per thread block: first query, region start, pairs, most candidates
  std::vector<std::size_t> last_need_;  // pairs per block at the last build
  std::size_t last_n_ = 0;              // queries at the last build
};

template <class K>
void PairList::build(const K& W, const CellList& cells, const std::vector<Vec>& x, const std::vector<Vec>& neighbours,
                     double radius, bool skip_self, bool with_w, const Blocks* query_blocks) {
  start_build(cells, x, neighbours, radius, skip_self, with_w, query_blocks);
#pragma omp parallel
  scan(W);
  finish_build(W);
}

template <class RegionSize>
void PairList::plan(RegionSize&& region_size) {
  const int blocks = blocks_;
  base_[0] = 0;
  for (int t = 0; t < blocks; ++t) base_[t + 1] = base_[t] + region_size(t);
  const std::size_t total = base_[blocks];
  // Grow when short; give memory back only when more than four times what is planned is
  // held (a set that shrank for good), so that steps do not alternate between sizes.
  if (j.size() < total) {
    const std::size_t grown = total + total / 8;  // headroom: the pair count drifts from step to step
    j.reserve(grown);  // exactly: resize alone would double the capacity
    f.reserve(grown);
    j.resize(grown);
    f.resize(grown);
  } else if (j.size() > 4 * total + 65536) {
    j.resize(total);
    f.resize(total);
    j.shrink_to_fit();
    f.shrink_to_fit();
  }
  // W only where it is kept, in step with j
  if (!with_w_) {
    w.clear();
    w.shrink_to_fit();
  } else if (w.size() != j.size()) {
    w.reserve(j.size());
    w.resize(j.size());
    w.shrink_to_fit();
  }
}

inline void PairList::start_build(const CellList& cells, const std::vector<Vec>& x,
                                  const std::vector<Vec>& neighbours, double radius, bool skip_self,
                                  bool with_w, const Blocks* query_blocks) {
  const std::size_t n = x.size();
  with_w_ = with_w;
  xq_ = x.data();
  xn_ = neighbours.data();
  cells_ = &cells;
  radius_ = radius;
  skip_self_ = skip_self;
  const Domain& domain = cells.domain();
  periodic_ = false;
  for (int a = 0; a < dim; ++a) {
    period_[a] = domain.periodic[a] ? domain.hi[a] - domain.lo[a] : 0.0;
    periodic_ = periodic_ || domain.periodic[a];
  }
  begin.resize(n);
  end.resize(n);
  // Blocks of consecutive queries handed out round-robin (cost per query varies along the set):
  // the blocks of the passes that read the pairs (query_blocks, else the chunks of
  // schedule(static, chunk_for(n))), so that a thread reads the pairs it wrote. Pairs written by
  // one core and read by another cross between the cores' caches every step, and on this
  // project's 2-core machine that made the build of a few hundred queries no faster on 2
  // threads than on 1. A set without cells (a case without bodies) has nothing to find: no
  // blocks, no scan.
  const std::size_t chunk = static_cast<std::size_t>(chunk_for(static_cast<std::int64_t>(n)));
  const bool given = query_blocks && query_blocks->first.back() == n;
  blocks_ = cells.size() == 0 ? 0
            : given          ? static_cast<int>(query_blocks->count())
                             : static_cast<int>(std::max<std::size_t>(1, (n + chunk - 1) / chunk));
  const int blocks = blocks_;
  first_.assign(blocks + 1, 0);
  base_.assign(blocks + 1, 0);
  need_.assign(blocks, 0);
  most_.assign(blocks, 0);
  spilled_.assign(blocks, 0);
  for (int t = 0; t <= blocks; ++t)
    first_[t] = given ? query_blocks->first[t] : std::min(n, chunk * static_cast<std::size_t>(t));
  if (blocks == 0) {
    std::fill(begin.begin(), begin.end(), 0);
    std::fill(end.begin(), end.end(), 0);
    return;
  }
  // Region sizes: the previous density of pairs with a 10 % margin, plus room for the candidates
  // of one query (the scan writes every candidate before it keeps or drops it); without history,
  // a first try that will be measured and corrected.
  // Without history the first scan only measures (regions of size 0) and the second fills. With
  // the same blocks as the last build, each block is sized from its own last count (the set is
  // sorted by cell, so a block keeps to one part of the domain: a block at the free surface or
  // far from any wall needs far fewer pairs than the average, one next to a wall far more).
  const bool same_blocks = has_history_ && last_need_.size() == static_cast<std::size_t>(blocks) && last_n_ == n;
  plan([&](int t) {
    if (!has_history_) return std::size_t{0};
    const double expected = same_blocks ? static_cast<double>(last_need_[t])
                                        : per_query_ * static_cast<double>(first_[t + 1] - first_[t]);
    return static_cast<std::size_t>(1.1 * expected) + 64 + tail_;
  });
}

template <class K>
void PairList::scan(const K& W) {
  const int blocks = blocks_;
  if (blocks == 0) return;
  const int t = omp_get_thread_num();
  const int nt = omp_get_num_threads();
  for (int b = t; b < blocks; b += nt) {
    const ScanBlock block{cells_, xq_, first_[b], first_[b + 1], base_[b], base_[b + 1], radius_ * radius_,
                          skip_self_, j.data(), f.data(), begin.data(), end.data()};
    const ScanBlockResult r = scan_block(block, avx512_);
    need_[b] = r.end - base_[b];
    most_[b] = r.most;
    spilled_[b] = r.spilled;
    if (r.spilled) continue;
    double* fp = f.data() + base_[b];
    double* wp = with_w_ ? w.data() + base_[b] : nullptr;
    const std::size_t kept = r.end - base_[b];
    if constexpr (std::is_same_v<K, WendlandC2>) {
      wendland_c2_pairs(W, fp, wp, kept, avx512_);
    } else {
      for (std::size_t p = 0; p < kept; ++p) {
        double wv;
        W.W_and_f(std::sqrt(fp[p]), wv, fp[p]);
        if (wp) wp[p] = wv;
      }
    }
  }
}

template <class K>
void PairList::finish_build(const K& W) {
  const int blocks = blocks_;
  const std::size_t n = begin.size();
  if (blocks == 0) {
    count_ = 0;
    per_query_ = 0.0;
    last_need_.clear();
    has_history_ = false;
    cells_ = nullptr;
    return;
  }
  if (std::find(spilled_.begin(), spilled_.end(), 1) != spilled_.end()) {
    // The measured sizes with room for the largest query's candidates: the second scan cannot
    // overflow.
    plan([&](int t) { return need_[t] + most_[t]; });
#pragma omp parallel
    scan(W);
  }
  count_ = 0;
  for (int t = 0; t < blocks; ++t) count_ += need_[t];
  per_query_ = n > 0 ? static_cast<double>(count_) / static_cast<double>(n) : 0.0;
  tail_ = *std::max_element(most_.begin(), most_.end());
  last_need_.assign(need_.begin(), need_.end());
  last_n_ = n;
  has_history_ = true;
  cells_ = nullptr;
}

inline void PairList::transpose_of(const PairList& other, std::size_t queries) {
  const std::size_t n = other.begin.size();
  const std::size_t total = other.count_;
  begin.assign(queries, 0);
  end.assign(queries, 0);
  xq_ = other.xn_;
  xn_ = other.xq_;
  period_ = other.period_;
  periodic_ = other.periodic_;
  count_ = total;
  per_query_ = queries > 0 ? static_cast<double>(total) / static_cast<double>(queries) : 0.0;
  last_need_.clear();
  has_history_ = true;
  with_w_ = true;
  if (total == 0) return;
  if (!other.with_w_) throw std::logic_error("PairList::transpose_of: the list has no kernel values to transpose");
  // Pairs per query, then each query's start; a stable fill in increasing i keeps the order
  // fixed. The arrays only grow (a short list after a long one keeps its capacity).
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = other.begin[i]; k < other.end[i]; ++k) ++end[other.j[k]];
  std::uint32_t start = 0;
  for (std::size_t q = 0; q < queries; ++q) {
    begin[q] = start;
    start += end[q];
    end[q] = begin[q];
  }
  if (j.size() < total) {
    j.resize(total + total / 8);
    w.resize(j.size());
    f.resize(j.size());
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = other.begin[i]; k < other.end[i]; ++k) {
      const std::uint32_t q = other.j[k];
      const std::uint32_t slot = end[q]++;
      j[slot] = static_cast<std::uint32_t>(i);
      w[slot] = other.w[k];
      f[slot] = other.f[k];
    }
}

}  // namespace particula
