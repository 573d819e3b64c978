#pragma once
// The cost measures of a comparison: pair interactions per step, counted from a run's states with
// the solver's own neighbour search (the pairs every pass of a step reads).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "case/case.hpp"

namespace particula::compare {

// Fluid-fluid + fluid-wall + fluid-body + wall-fluid + body-fluid pairs of the run's initial state
// and of its last checkpoint, averaged: the pairs one step reads (the count varies little).
double pairs_per_step(const Case& resolved, const std::filesystem::path& run_dir);

}  // namespace particula::compare
