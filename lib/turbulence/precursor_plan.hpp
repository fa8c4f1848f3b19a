#pragma once
/// \file precursor_plan.hpp
/// Plans a HIT precursor (MODEL.md §7, the paper's §2.2) for a wanted inflow state: turbulence
/// intensity I = u_rms/u∞, integral scale Λ (in R) and, by dynamic similarity, the Reynolds
/// number Re_λ the state has at the tunnel's viscosity. The precursor runs in a 2π box with
/// u_rms = 1 and kaneda forcing; rescaled to insect units (box = the tunnel's lateral size L,
/// velocity × I u∞) its field has the wanted I and Λ, and the precursor's viscosity is chosen
/// so that its Re_λ is the tunnel's.
///
/// Two model relations, stated so that a measured row can prove them wrong:
///  - Λ·k_f = c_Λ in the 2π box (kaneda forcing on k_f − 0.5 <= |k| <= k_f + 1.5), c_Λ = 1.38
///    measured by the project's 64³ run (docs/results/turbulence.md); k_f below 1 would force the box
///    mode itself, so Λ is capped at c_Λ in the 2π box (c_Λ L/2π in R);
///  - the dissipation ε = C_ε u_rms³/Λ with C_ε(Re_λ) = A (1 + sqrt(1 + (B/Re_λ)²)), A = 0.2,
///    B = 92 (Donzis, Sreenivasan & Yeung 2005, J. Fluid Mech. 532:199, their fit to forced DNS;
///    0.71 at Re_λ = 40, where the 64³ run measured 0.76).
/// Then Re_λ = sqrt(15 u_rms Λ / (C_ε ν)) (from λ² = 15 ν u_rms²/ε), solved by iteration.

#include <string>

#include "turbulence/spectrum.hpp"

namespace wingbeat::turbulence {

struct InflowTarget {
  double intensity = 0.33;  ///< I = u_rms / u∞
  double integral = 0.77;   ///< Λ in R
  double u_inf = 1.246;     ///< mean flow, R f
  double nu = 5.9204e-4;    ///< the tunnel's viscosity, R² f
  int n = 128;              ///< precursor points per direction
  double box = 4.0;         ///< the tunnel's lateral size (the field's box in insect units), R
};

struct PrecursorPlan {
  double kf = 1.0;            ///< forced wavenumber in the 2π box
  double energy = 1.5;        ///< E = 3/2 u_rms², u_rms = 1 (omega1 of the Rogallo start)
  double nu = 0.0;            ///< precursor viscosity
  double rescale = 1.0;       ///< velocity factor into insect units ([TurbulentInlet] rescale)
  double length_scale = 1.0;  ///< R per precursor length unit, box / 2π
  bool integral_capped = false;  ///< the wanted Λ is larger than the box allows (k_f = 1 used)
  double c_epsilon = 0.0;     ///< the model's C_ε at the expected Re_λ
  HitStatistics precursor;    ///< expected statistics, precursor units (2π box)
  HitStatistics insect;       ///< the same in insect units (R, T): the Table-I row
};

/// Throws std::invalid_argument for a target outside the model's range (non-positive values,
/// I u∞ = 0, n < 16).
PrecursorPlan plan_precursor(const InflowTarget& target);

/// C_ε(Re_λ) of the model.
double dissipation_coefficient(double re_lambda);

/// The statistics of a field of the given E, ε, Λ at viscosity ν in a box of n points and
/// length L per direction (what hit_statistics gives for a field with these moments).
HitStatistics statistics_from_moments(double energy, double dissipation, double integral, double nu, int n, double box);

/// The planned precursor as a Wingbeat parameter file (2π box, n³, Rogallo start, kaneda
/// forcing, fields saved every `saves_apart` turnover times after a spin-up of as many).
std::string precursor_parameter_file(const InflowTarget& target, const PrecursorPlan& plan, int saves,
                                     double saves_apart);

}  // namespace wingbeat::turbulence
