#pragma once
/// \file penalty_term.hpp
/// Volume penalization −χ/C_η (u − u_s), added in physical space before the forward transform
/// of the right-hand side (no extra FFT), and the loads it exerts, per colour, from the same
/// pass (MODEL.md §4): force F = Σ χ/C_η (u − u_s) dV (fluid on solid), moment about a centre
/// with the periodized lever, unsteady corrections d/dt ∫ χ u_s dV and d/dt ∫ r × χ u_s dV
/// (backward differences), penalization power, mask volume and the residual min |u − u_s|.

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "penalization/mask_store.hpp"
#include "solver/term.hpp"

namespace wingbeat::penal {

using Vec = std::array<double, 3>;

struct PartLoads {
  Vec force{}, force_unst{}, moment{}, moment_unst{};   ///< moments about the part's centre
  Vec moment_c{}, moment_c_unst{};                      ///< the same about the insect centre
  double aero_power = 0.0, inertial_power = 0.0;
  double penal_power = 0.0;  ///< Σ u_s · [−χ/C_η (u − u_s)] dV
  double volume = 0.0;       ///< Σ χ dV
  Vec chi_us{};              ///< Σ χ u_s dV
  Vec r_chi_us{};            ///< Σ r × χ u_s dV (about the part's centre)
  Vec rc_chi_us{};           ///< the same about the insect centre
  double residual = std::numeric_limits<double>::infinity();  ///< min |u − u_s| where χ > 0
};

/// What the solids hide from the box integrals, for FLUSI's "fluid" columns of energy.t, which
/// weight u and ω by (1 − χ): E_fluid = ½Σ(1−χ)²u² dV = E − ½Σ(2χ − χ²)u² dV (same for ω).
struct MaskedIntegrals {
  Vec u2{};           ///< ½ Σ (2χ − χ²) u_c² dV per component
  Vec omega2{};       ///< Σ (2χ − χ²) ω_c² dV per component
  Vec penal_power{};  ///< Σ u_s,c [−χ/C_η (u_c − u_s,c)] dV per component, every colour
};

class Penalization : public solver::Term {
 public:
  /// c_eta: C_η; cfl_eta: dt <= cfl_eta C_η; centre: the point moments are taken about.
  Penalization(const MaskStore& store, double c_eta, double cfl_eta, Vec centre, bool unsteady_corrections);

  std::string name() const override;
  void observe_vorticity(const fft::VectorField& u, const fft::VectorField& omega, double t) override;
  void add_physical(solver::PhysicalRhs& rhs) override;
  double dt_limit() const override { return cfl_eta_ * c_eta_; }

  /// Loads of colour c (0 .. 5) at the time of the last right-hand side.
  const PartLoads& part(int c) const { return parts_[c]; }
  /// Sum over the solid colours 1 .. 5 (FLUSI's forces.t; colour 0, walls and inlet, excluded).
  PartLoads total() const;
  /// Force on everything, walls and inlet included (what the fluid's mean momentum feels).
  Vec total_force_all_colours() const;
  double time() const { return t_; }
  /// What a restart needs to continue the backward differences exactly: the time of the last
  /// right-hand side and, per colour, its ∫χu_s, ∫r×χu_s (both centres) and the corrections.
  std::string state_name() const override { return "penalization"; }
  std::vector<double> save_state() const override;
  /// Restores save_state(); throws std::invalid_argument when the size does not match.
  void restore_state(const std::vector<double>& h) override;
  /// The masked integrals at the time of the last right-hand side.
  const MaskedIntegrals& masked() const { return masked_; }
  double c_eta() const { return c_eta_; }
  /// The point the moments of colour c are taken about (default: the centre): FLUSI takes the
  /// wings' about their hinges. The totals are always about the centre.
  void set_part_centre(int colour, Vec c) { part_centre_[colour] = c; }
  void set_centre(Vec c) { centre_ = c; }
  /// Powers of a part, which only the model that moves it knows (the insect's wings).
  void set_power(int colour, double aero, double inertial) {
    parts_[colour].aero_power = aero, parts_[colour].inertial_power = inertial;
  }

 private:
  const MaskStore& store_;
  double c_eta_, cfl_eta_;
  Vec centre_;
  std::array<Vec, kColours> part_centre_;
  bool unsteady_;
  std::array<PartLoads, kColours> parts_{};
  MaskedIntegrals masked_;
  Vec omega2_local_{};  // this rank's Σ(2χ − χ²)ω² of the current right-hand side
  double t_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace wingbeat::penal
