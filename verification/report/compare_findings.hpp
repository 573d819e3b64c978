#pragma once
// The written conclusion of a comparison (report, `particula report --compare`): sentences stated
// from the comparison table alone (which combinations pass which checks, how the error and the
// cost vary with the viscosity variant, the kernel and the density model), so that the report's
// conclusion is the table's and not an expectation.
#include <string>
#include <vector>

namespace particula::report {

// One combination of the table, as the comparison wrote it (compare.csv).
struct ComparedCombination {
  std::string label;  // kernel-viscosity-density
  std::string kernel, viscosity, density;
  bool stable = true;
  std::vector<int> pass;  // per check: 1 PASS, 0 FAIL, -1 not evaluated
  double error = 0.0;     // the error check at the finest resolution (NaN if none)
  double order = 0.0;     // its observed order (NaN if none)
  double us_per_particle_step = 0.0;  // cost of the finest run
};

// The findings, one sentence (or short paragraph) each, in a fixed order: all checks, each
// check, each viscosity variant, kernel and density model, the extremes, the unstable runs.
std::vector<std::string> compare_findings(const std::vector<ComparedCombination>& rows,
                                          const std::vector<std::string>& check_names, const std::string& error_check);

}  // namespace particula::report
