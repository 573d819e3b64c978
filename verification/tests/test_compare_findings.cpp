// The comparison's written conclusion (verification/report/compare_findings.hpp) states what the
// table holds: the counts of passing combinations and checks, per model choice, and the extremes.
#define BOOST_TEST_MODULE compare_findings
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>

#include "report/compare_findings.hpp"

using particula::report::ComparedCombination;
using particula::report::compare_findings;

namespace {

ComparedCombination combo(const std::string& kernel, const std::string& viscosity, std::vector<int> pass, double error,
                          double cost, bool stable = true) {
  ComparedCombination c;
  c.kernel = kernel;
  c.viscosity = viscosity;
  c.density = "continuity";
  c.label = kernel + "-" + viscosity + "-continuity";
  c.pass = std::move(pass);
  c.error = error;
  c.order = 1.0;
  c.us_per_particle_step = cost;
  c.stable = stable;
  return c;
}

bool has(const std::vector<std::string>& v, const std::string& s) {
  for (const auto& x : v)
    if (x.find(s) != std::string::npos) return true;
  return false;
}

}  // namespace

BOOST_AUTO_TEST_CASE(counts_and_extremes_come_from_the_rows) {
  const std::vector<ComparedCombination> rows{
      combo("wendland_c2", "full_stress", {1, 1}, 0.01, 0.5),
      combo("cubic_spline", "full_stress", {1, 1}, 0.02, 0.3),
      combo("wendland_c2", "morris1997", {1, 0}, 0.005, 0.4),
      combo("cubic_spline", "morris1997", {1, 1}, 0.001, 0.2, false),  // unstable: passes nothing
  };
  const auto f = compare_findings(rows, {"A", "B"}, "A");
  // Two pass all checks, the cheaper first; the unstable one does not count.
  BOOST_TEST(f.front().find("2 of 4 combinations pass all 2 checks, cheapest first: cubic_spline-full_stress") == 0);
  BOOST_TEST(has(f, "C1 (A): passed by 3 of 4 (full_stress 2/2, morris1997 1/2)."));
  BOOST_TEST(has(f, "C2 (B): passed by 2 of 4 (full_stress 2/2, morris1997 0/2)."));
  BOOST_TEST(has(f, "Viscosity full_stress: 2 of 2 combinations pass all checks"));
  BOOST_TEST(has(f, "Viscosity morris1997: 0 of 2 combinations pass all checks"));
  // The lowest error among the stable runs (the unstable 0.001 is not a result).
  BOOST_TEST(has(f, "Lowest error (A, finest level): wendland_c2-morris1997-continuity (error 0.005"));
  BOOST_TEST(has(f, "Unstable (stopped by the stability check): cubic_spline-morris1997-continuity."));
}

BOOST_AUTO_TEST_CASE(no_combination_passing_names_the_best) {
  const std::vector<ComparedCombination> rows{
      combo("wendland_c2", "full_stress", {1, 0, 0}, 0.01, 0.5),
      combo("wendland_c2", "morris1997", {1, 1, 0}, NAN, 0.4),
  };
  const auto f = compare_findings(rows, {"A", "B", "C"}, "A");
  BOOST_TEST(f.front() == "No combination passes all 3 checks. The most passed, 2 of 3, by: "
                          "wendland_c2-morris1997-continuity (error n/a, 0.4 us per particle-step).");
}
