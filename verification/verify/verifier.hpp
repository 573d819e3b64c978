#pragma once
// Runs catalogue cases at every resolution of a level and evaluates their checks.
#include <filesystem>
#include <string>
#include <vector>

#include "verify/catalogue.hpp"

namespace particula::verify {

struct CheckResult {
  std::string case_name, check, measure, metric, compare, reason, reference, where;
  double tolerance = 0.0;
  double measured = 0.0;
  std::vector<double> dx, values;  // per resolution (coarsest first), where the metric has them
  bool pass = false;
  std::string error;               // why the check could not be evaluated
};

struct VerifyOptions {
  std::string level = "quick";
  std::filesystem::path out = "out/verify";
  std::filesystem::path reference_dir;
  std::vector<std::string> extra_overrides;  // e.g. variants from `compare`
  bool reuse = false;       // keep finished runs with the same input
  bool progress = true;
};

struct CaseRuns {
  std::vector<double> dx;
  std::vector<double> wall_seconds;
  std::vector<std::uint64_t> steps;
  std::vector<std::size_t> particles;
};

std::vector<CheckResult> verify_case(const CatalogueCase& c, const VerifyOptions& o, CaseRuns* runs = nullptr);

// Prints the table; writes results.csv and results.json into the folder.
void print_table(const std::vector<CheckResult>& results);
void write_results(const std::filesystem::path& folder, const std::vector<CheckResult>& results);

// Least-squares slope of log(value) against log(dx): the observed order of convergence.
double observed_order(const std::vector<double>& dx, const std::vector<double>& values);

}  // namespace particula::verify
