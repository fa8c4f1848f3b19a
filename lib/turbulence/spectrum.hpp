#pragma once
/// \file spectrum.hpp
/// Statistics of homogeneous isotropic turbulence from û (MODEL.md §7.3, FLUSI's
/// compute_spectrum and turbulence_analysis): the shell spectrum E(k), the energy in a band of
/// wavenumbers, and the one-point statistics of the paper's Table I. Wavenumbers are physical
/// (2π m / L per axis); the shells are dk = min(2π/L) wide, shell s holding nint(|k|/dk) = s,
/// which in FLUSI's 2π box is k = s. Sums use the r2c half spectrum's weights, so Σ_s E_s is
/// the mean kinetic energy ½⟨|u|²⟩. Every function is collective (the result on every rank).

#include <vector>

#include "fft/field.hpp"
#include "grid/grid.hpp"

namespace wingbeat::turbulence {

/// Width of a shell: the smallest wavenumber of the box, min(2π/L_i).
double shell_width(const grid::Grid& g);

/// E_s, s = 0 .. (largest shell present): ½ Σ |û|² over the modes of shell s.
std::vector<double> shell_spectrum(const grid::Grid& g, const fft::VectorField& uhat);

/// ½ Σ |û|² over the modes with k_low <= |k| <= k_high (physical wavenumbers).
double band_energy(const grid::Grid& g, const fft::VectorField& uhat, double k_low, double k_high);

/// The paper's Table-I quantities of a field (units of the box it lives in).
struct HitStatistics {
  double energy = 0;        ///< E = ½⟨|u|²⟩
  double dissipation = 0;   ///< ε = 2ν Σ |k|² ½|û|²
  double u_rms = 0;         ///< sqrt(2E/3)
  double integral = 0;      ///< Λ = π/(2 u_rms²) Σ_{s>=1} E_s/k_s, k_s = s dk
  double taylor = 0;        ///< λ = sqrt(15 ν u_rms²/ε)
  double kolmogorov = 0;    ///< η = (ν³/ε)^(1/4)
  double turnover = 0;      ///< T0 = Λ/u_rms
  double re_lambda = 0;     ///< u_rms λ/ν
  double kmax_eta = 0;      ///< k_max η, k_max = (2/3)(n/2 − 1) dk_i, the smallest over the axes
};

HitStatistics hit_statistics(const grid::Grid& g, const fft::VectorField& uhat, double nu);
/// The same from a spectrum already computed (ε and E given), for saved spectra.
HitStatistics hit_statistics(const grid::Grid& g, const std::vector<double>& spectrum, double dissipation, double nu);

/// The statistics the same field has in other units: lengths × l (the box and every scale),
/// velocities × S, at viscosity nu (a precursor's field in insect units: l = L/L_hit, S the
/// inlet's rescale, nu the tunnel's). Collective.
HitStatistics rescaled_statistics(const grid::Grid& g, const fft::VectorField& uhat, double l, double S, double nu);

/// The mean of each quantity over rows (the paper's Table I averages over time).
HitStatistics mean_statistics(const std::vector<HitStatistics>& rows);

/// Column names of turbulence.t and a row at time t.
std::vector<std::string> statistics_columns();
std::vector<double> statistics_row(double t, const HitStatistics& s);

}  // namespace wingbeat::turbulence
