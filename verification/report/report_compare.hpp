#pragma once
// The comparison pages of the report (particula report --compare DIR): from the folder that
// `particula compare` wrote for one case (DIR/compare.csv, compare_checks.csv), a table of every
// combination's checks, observed order and cost, the error against dx of every combination on one
// log-log figure, and the error against the wall time of each run. Nothing is recomputed.
#include <filesystem>
#include <string>
#include <vector>

#include "report/gnuplot.hpp"

namespace particula::report {

// Writes OUT/compare/<name>/{table*,error_dx,error_cost}.{png,pdf}; returns the PDF pages.
// `name` is the folder under OUT/compare (the case name, made unique by the caller).
std::vector<fs::path> make_compare_pages(const fs::path& compare_dir, const fs::path& out, const std::string& name,
                                         const Gnuplot& g, const std::string& footer);

}  // namespace particula::report
