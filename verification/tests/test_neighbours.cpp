// The cell list finds exactly the pairs a brute-force search finds, with the same separation
// vectors, on random sets with and without periodic directions.
#define BOOST_TEST_MODULE neighbours
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "neighbours/cell_list.hpp"

using namespace particula;

namespace {
void compare_with_brute_force(const Domain& d, std::size_t n, double radius, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> ux(d.lo.x(), d.hi.x()), uy(d.lo.y(), d.hi.y());
  std::vector<Vec> x(n);
  for (auto& p : x) p = Vec(ux(gen), uy(gen));
  CellList cells;
  cells.build(d, radius, x);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::set<std::uint32_t> expected;
    for (std::size_t j = 0; j < n; ++j)
      if (d.separation(x[i], x[j]).norm() < radius) expected.insert(static_cast<std::uint32_t>(j));
    std::set<std::uint32_t> found;
    cells.for_each_neighbour(x[i], radius, [&](std::uint32_t j, const Vec& xij, double r) {
      BOOST_TEST(found.insert(j).second, "pair found twice");
      BOOST_TEST((xij - d.separation(x[i], x[j])).norm() < 1e-12);
      BOOST_TEST(std::abs(r - xij.norm()) < 1e-14);
    });
    BOOST_TEST((found == expected), "particle " << i << ": " << found.size() << " found, " << expected.size() << " expected");
    pairs += found.size();
  }
  BOOST_TEST(pairs > n);  // the test exercised real neighbours
}
}  // namespace

BOOST_AUTO_TEST_CASE(open_box) {
  Domain d;
  d.lo = Vec(-1.0, 0.5);
  d.hi = Vec(2.0, 2.0);
  compare_with_brute_force(d, 1500, 0.13, 1);
}

BOOST_AUTO_TEST_CASE(periodic_x) {
  Domain d;
  d.lo = Vec(0.0, 0.0);
  d.hi = Vec(1.0, 0.7);
  d.periodic = {true, false};
  compare_with_brute_force(d, 1200, 0.11, 2);
}

BOOST_AUTO_TEST_CASE(periodic_both) {
  Domain d;
  d.lo = Vec(0.0, 0.0);
  d.hi = Vec(0.9, 0.6);
  d.periodic = {true, true};
  compare_with_brute_force(d, 1000, 0.15, 3);
}

BOOST_AUTO_TEST_CASE(too_short_periodic_direction_is_rejected) {
  Domain d;
  d.hi = Vec(0.2, 1.0);
  d.periodic = {true, false};
  CellList cells;
  BOOST_CHECK_THROW(cells.build(d, 0.1, {Vec(0.1, 0.1)}), std::invalid_argument);
}

// A NaN, an infinite or a huge coordinate (a run that blew up, before its stability check) is
// binned without an out-of-range float-to-int cast (undefined behaviour; the sanitizer build
// reports it with -fsanitize=float-cast-overflow) and the finite particles keep their neighbours.
BOOST_AUTO_TEST_CASE(non_finite_and_far_positions_are_binned) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const bool periodic : {false, true}) {
    Domain d;
    d.hi = Vec(1.0, 1.0);
    d.periodic = {periodic, periodic};
    const std::vector<Vec> x{Vec(0.5, 0.5), Vec(0.55, 0.5), Vec(nan, 0.5), Vec(0.5, nan),
                             Vec(inf, -inf), Vec(1e300, -1e300), Vec(-3e9, 4e9)};
    CellList cells;
    cells.build(d, 0.2, x);
    std::set<std::uint32_t> found;
    cells.for_each_neighbour(x[0], 0.2, [&](std::uint32_t j, const Vec&, double) { found.insert(j); });
    BOOST_TEST(found.count(0) == 1u);
    BOOST_TEST(found.count(1) == 1u);
  }
}
