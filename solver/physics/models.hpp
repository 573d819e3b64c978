#pragma once
// The named model choices of a case. Names, not integer codes, in case files.
#include <array>
#include <string_view>

namespace particula {

// Density: Eq. (20) summation, or the continuity equation with the density-diffusion term of
// Molteni & Colagrossi 2009 (coefficient delta).
enum class DensityModel { summation, continuity };
// Density diffusion for the continuity equation: Antuono et al. 2010 (delta-SPH, with the
// renormalised density gradient, consistent for a hydrostatic field up to a free surface) or
// Molteni & Colagrossi 2009 (no gradient correction: a spurious flux at free surfaces).
enum class DensityDiffusion { antuono2010, molteni2009 };
// Physical viscosity: the paper's divergence of the full stress tensor, Eqs. (17)-(18) with
// tau = mu (grad v + grad v^T); Morris, Fox & Zhu 1997 Laplacian form; or none.
enum class ViscosityModel { full_stress, morris1997, none };
// Wall condition for the physical viscosity: no-slip (ghost velocity mirrored, Adami et al. 2012)
// or free-slip (walls exert no viscous force).
enum class WallCondition { no_slip, free_slip };

template <class E>
struct NamedValue { std::string_view name; E value; };

inline constexpr std::array<NamedValue<DensityModel>, 2> density_model_names{{
    {"summation", DensityModel::summation}, {"continuity", DensityModel::continuity}}};
inline constexpr std::array<NamedValue<DensityDiffusion>, 2> density_diffusion_names{{
    {"antuono2010", DensityDiffusion::antuono2010}, {"molteni2009", DensityDiffusion::molteni2009}}};
inline constexpr std::array<NamedValue<ViscosityModel>, 3> viscosity_model_names{{
    {"full_stress", ViscosityModel::full_stress}, {"morris1997", ViscosityModel::morris1997},
    {"none", ViscosityModel::none}}};
inline constexpr std::array<NamedValue<WallCondition>, 2> wall_condition_names{{
    {"no_slip", WallCondition::no_slip}, {"free_slip", WallCondition::free_slip}}};

template <class E, std::size_t N>
constexpr std::string_view name_of(const std::array<NamedValue<E>, N>& table, E value) {
  for (const auto& entry : table)
    if (entry.value == value) return entry.name;
  return "?";
}

}  // namespace particula
