#pragma once
/// \file diagnostics.hpp
/// Global (MPI-reduced) integral quantities of a velocity field. Volume means: E = ½⟨|u|²⟩,
/// Z = ½⟨|ω|²⟩, ε = 2ν Σ_k |k|² E_k (E_k the modal energy, so ε = 2νZ for smooth fields).

#include <array>
#include <vector>

#include "fft/field.hpp"
#include "fft/transform.hpp"
#include "grid/grid.hpp"

namespace wingbeat::ops {

/// Mean kinetic energy ½⟨u_c²⟩ per component c, from spectral û (Parseval).
std::array<double, 3> kinetic_energy_components(const grid::Grid& g, const fft::VectorField& uhat);
double kinetic_energy(const grid::Grid& g, const fft::VectorField& uhat);
/// Viscous dissipation rate ε = 2ν Σ |k|² E_k, per component and in total.
std::array<double, 3> dissipation_components(const grid::Grid& g, const fft::VectorField& uhat, double nu);
double dissipation(const grid::Grid& g, const fft::VectorField& uhat, double nu);
/// ν⟨ω_c²⟩ per vorticity component (FLUSI's energy.t split); the same total as above.
std::array<double, 3> vorticity_dissipation_components(const grid::Grid& g, const fft::VectorField& uhat, double nu);
/// The box mean of u (the k = 0 coefficients), on every rank.
std::array<double, 3> mean_velocity(const grid::Grid& g, const fft::VectorField& uhat);
/// Enstrophy Z = ½⟨|ω|²⟩ with ω̂ = i k × û.
double enstrophy(const grid::Grid& g, const fft::VectorField& uhat);
/// max over the box of |u| for a physical vector field.
double max_magnitude(const grid::Grid& g, const fft::VectorField& u);
/// max |∇·u| in physical space; work is a scratch field (overwritten). inside_box: û lies in
/// the transform's truncation box (a solver's dealiased û does), so the pruned backward
/// transform serves: the full FFTW-MPI plans are then never executed in a run's step loop.
double max_divergence(const grid::Grid& g, const fft::Transform& t, const fft::VectorField& uhat,
                      fft::Field& work, bool inside_box = false);
/// Mean ½⟨f²⟩ of a physical scalar field (for Parseval checks).
double physical_half_mean_square(const grid::Grid& g, const fft::Field& f);

/// Shell-summed spectrum E(k), shell index nint(|k|/dk) with dk = min(2π/L) (FLUSI
/// compute_spectrum); Σ_k E(k) = kinetic_energy. Entry s is the shell of wavenumber s dk.
std::vector<double> energy_spectrum(const grid::Grid& g, const fft::VectorField& uhat);

}  // namespace wingbeat::ops
