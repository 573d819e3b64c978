#pragma once
// The comparison matrix (particula compare): one catalogue case run at its level for every
// combination of kernel, viscosity variant and density model, each combination being the same
// verify run with three more overrides. Collects every check's value and the cost of the runs.
#include <filesystem>
#include <string>
#include <vector>

#include "verify/catalogue.hpp"
#include "verify/verifier.hpp"

namespace particula::compare {

// A viscosity variant: the physical model and the Monaghan alpha it runs with.
//   full_stress     the paper's divergence of the full stress tensor with the particle-scale
//                   stabilisation (docs/method.md; the solver's default), alpha 0
//   full_stress_plain  the paper's Eqs. (17)-(18) alone (numerics.particle_scale_stabilisation = 0)
//   morris1997      the Laplacian form of Morris, Fox & Zhu 1997, alpha 0
//   artificial      no physical viscosity, Monaghan 1992 artificial viscosity only
//   full_stress_av  full_stress plus a small artificial viscosity
struct ViscosityVariant {
  std::string name, model;
  double alpha = 0.0;
  bool stabilised = true;  // the full stress model's particle-scale stabilisation (its default)
};

struct Combination {
  std::string kernel, density;
  ViscosityVariant viscosity;
  std::string label() const;  // kernel/viscosity/density, file safe
  std::vector<std::string> overrides() const;
};

struct MatrixOptions {
  std::vector<std::string> kernels, viscosities, densities;
  double artificial_alpha = 0.1;   // alpha of `artificial`
  double small_alpha = 0.01;       // alpha of `full_stress_av`
  std::string level = "quick";
  std::filesystem::path out = "out/compare";  // runs in OUT/LEVEL/CASE/LABEL/CASE/dx_*
  std::filesystem::path reference_dir;
  std::vector<std::string> extra_overrides;
  std::string error_check;         // the check whose values are the error (empty: the first per-resolution check)
  bool reuse = false;
};

// Checks the names and builds the cross product, kernels outermost; throws on an unknown name.
std::vector<Combination> combinations(const MatrixOptions& o);

struct CombinationResult {
  Combination combination;
  std::vector<verify::CheckResult> checks;
  std::vector<double> order;           // per check: observed order of its per-resolution values (NaN: none)
  std::string unstable;                // the resolutions whose run went unstable (empty: none)
  std::vector<double> run_dx, run_wall_seconds;  // per run, in the level's order
  double wall_seconds = 0.0;           // all resolutions
  double seconds_per_particle_step = 0.0;  // the finest run
  double pairs_per_step = 0.0;         // the finest run: mean of its first and last state
  std::size_t particles = 0;           // the finest run
  std::uint64_t steps = 0;             // the finest run
  std::size_t passed() const;
};

struct MatrixResult {
  std::string case_name, level;
  std::size_t error_index = 0;         // which check is the error for order and plots
  bool has_error = false;
  std::vector<CombinationResult> rows;
};

MatrixResult run_matrix(const verify::CatalogueCase& c, const MatrixOptions& o);

}  // namespace particula::compare
