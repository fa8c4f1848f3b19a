#pragma once
/// \file rogallo.hpp
/// FLUSI's `inicond=turbulence_rogallo` (MODEL.md §7.2, Rogallo 1981): a random solenoidal
/// field with the spectrum E(k) = 100 k⁴/k_p⁵ exp(−2 (k/k_p)²), k = nint(|k|) (physical
/// wavenumbers, as FLUSI), scaled to a given mean energy ½⟨|u|²⟩.
///
/// The random angles of a mode come from a hash of the seed and the mode's global numbers, not
/// from a stream, so the same seed gives the same field at any rank count; the two modes of a
/// conjugate pair in the kx = 0 plane get mirrored angles, which makes the spectrum Hermitian by
/// construction (FLUSI symmetrizes with an inverse and a forward transform instead). Nyquist
/// modes are zero.

#include <cstdint>

#include "fft/transform.hpp"

namespace wingbeat::turbulence {

struct RogalloParameters {
  std::uint64_t seed = 1;
  double energy = 1.0;  ///< target ½⟨|u|²⟩ (FLUSI's omega1)
  double kp = 2.0;      ///< peak wavenumber (FLUSI: 2)
};

/// Fills u (physical space) with the field.
void rogallo_field(const grid::Grid& g, const fft::Transform& fft, const RogalloParameters& p, fft::VectorField& u);

}  // namespace wingbeat::turbulence
