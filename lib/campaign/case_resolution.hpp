#pragma once
/// \file case_resolution.hpp
/// The project's rules for moving a bee case to another grid (docs/results/reproduction.md),
/// which the hand-made cases (_demo R/16, _coarse R/32, _medium, _paper R/192) follow:
///   - dx = R/N in every direction: n = N L for each axis (even);
///   - C_η = (K_η dx)²/ν with the paper's K_η = sqrt(2.5e-4 ν_paper)/(6/1152) = 0.0739 (its C_η =
///     2.5e-4 at 1152 × 768 × 768, ν_paper = 5.9204e-4), so that the penalization's boundary
///     layer √(ν C_η) stays K_η dx: 2.5e-4 (1152/nx)² for the paper's ν;
///   - the sponge and an inlet in use keep their thickness in R (their keys count grid points);
///   - lengths given in grid spacings (WingThickness=4.0*dx, smoothing) follow dx by themselves;
///   - the time step follows from CFL and CFL_eta·C_η, as in every run.
/// A case whose file gives an inflow field must have that field resampled to the new ny × nz.

#include <array>
#include <string>
#include <vector>

#include "io/ini_edit.hpp"
#include "io/parameters.hpp"

namespace wingbeat::campaign {

/// The paper's grid (Engels et al. 2019, Table I): C_η = 2.5e-4 at dx = R/192 with ν = 5.9204e-4.
inline constexpr double kPaperCEta = 2.5e-4, kPaperDx = 1.0 / 192, kPaperNu = 5.9204e-4;

struct CaseAtResolution {
  std::vector<io::IniOverride> overrides;  ///< what changes in the base file
  std::vector<std::string> notes;          ///< one line each: what changed, and what the user must still do
  long points = 0;                         ///< nx ny nz of the new case
  std::array<long, 3> n{};                 ///< nx, ny, nz of the new case
};

/// The base case at dx = R/points_per_R. Throws io::InputError naming the key where the base's
/// box does not hold a whole even number of points per axis at that spacing, or the base has
/// no viscosity.
CaseAtResolution case_at_resolution(const io::Parameters& base, int points_per_R);

}  // namespace wingbeat::campaign
