#pragma once
/// \file forcing.hpp
/// Negative-viscosity forcing of homogeneous isotropic turbulence (MODEL.md §7.1, FLUSI's
/// add_forcing_term): N̂ += c û on the band k_f − 0.5 <= |k| <= k_f + upper of physical
/// wavenumbers, with c = ε / (2 E_band) so that the power fed in, 2 c E_band, is
///  - kaneda: the current dissipation ε(t) = 2ν Σ|k|² ½|û|² (the energy stays constant);
///  - machiels: the prescribed ε = eps_forcing (the mean dissipation is set).
/// FLUSI divides by E(k_f) + E(k_f + 1), the two shells of its 2π box the band covers; Wingbeat
/// divides by the energy of the band itself, which is the same in FLUSI's 2π box (up to modes
/// exactly on a shell edge) and stays right in any other box or with another upper edge.

#include <string>

#include "grid/grid.hpp"
#include "solver/term.hpp"

namespace wingbeat::turbulence {

enum class ForcingType { kaneda, machiels };

struct ForcingParameters {
  ForcingType type = ForcingType::kaneda;
  double kf = 1.0;           ///< centre shell (physical wavenumber)
  double upper = 1.5;        ///< band upper edge k_f + upper (FLUSI's code 1.5; the paper writes 2.5)
  double eps = 0.0;          ///< machiels: the prescribed dissipation rate
  double nu = 0.0;           ///< kaneda: the fluid's viscosity, for ε(t)
};

class HitForcing : public solver::Term {
 public:
  HitForcing(const grid::Grid& g, ForcingParameters p);
  std::string name() const override;
  void add_spectral(const fft::VectorField& uhat, fft::VectorField& nhat, double t) override;
  /// The power fed in at the last right-hand side (2 c E_band) and c itself.
  double power() const { return power_; }
  double factor() const { return factor_; }

 private:
  const grid::Grid& g_;
  ForcingParameters p_;
  double factor_ = 0.0, power_ = 0.0;
};

}  // namespace wingbeat::turbulence
