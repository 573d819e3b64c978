#pragma once
// The comparison table: printed, and written as CSV (one row per combination, and one row per
// combination and check), JSON, and the data files the report's figures read.
#include <filesystem>

#include "compare/compare_matrix.hpp"

namespace particula::compare {

void print_matrix(const MatrixResult& m);

// Writes into the folder:
//   compare.csv         one row per combination: variant, checks passed, the error check's value
//                       at the finest resolution and its observed order, the cost, then each
//                       check's value and PASS/FAIL
//   compare_checks.csv  one row per combination and check (value, tolerance, order, per-resolution values)
//   compare.json        the same as compare_checks.csv, grouped by combination
void write_matrix(const std::filesystem::path& folder, const MatrixResult& m);

}  // namespace particula::compare
