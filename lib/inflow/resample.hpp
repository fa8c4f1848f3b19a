#pragma once
/// \file resample.hpp
/// Spectral resampling of a periodic field onto another grid of the same box (MODEL.md §7.4,
/// FLUSI's upsample): each Fourier coefficient (normalized forward transform, so amplitudes
/// carry over without a factor) goes to the mode of the same wavenumber on the new grid; modes
/// the new grid lacks are dropped (downsampling truncates), modes it adds are zero (zero
/// padding). Nyquist modes of either grid are left out: a real field's Nyquist coefficient
/// stands for cos(π x/h) on its own grid and for nothing on a finer one, so copying it would
/// change the energy; a dealiased field (every field a run saves) has none. The energy and
/// the spectrum of the modes both grids hold are therefore preserved to round-off, and
/// upsampling then downsampling gives the original field back.

#include "fft/field.hpp"
#include "grid/grid.hpp"

namespace wingbeat::inflow {

/// from_hat: a spectral field on `from`; to_hat (on `to`) receives the resampled spectrum.
/// Collective over the grids' common communicator (they may distribute the modes differently).
/// Returns ½ Σ|û|² of the Nyquist modes of `from` that were left out (0 for a dealiased field).
double resample_spectrum(const grid::Grid& from, const fft::Field& from_hat, const grid::Grid& to, fft::Field& to_hat);

/// ½⟨f²⟩ of a spectral field, from its half spectrum (collective).
double spectral_energy(const grid::Grid& g, const fft::Field& f_hat);

}  // namespace wingbeat::inflow
