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
  /// c_eta: C_η; cfl_eta: dt <= cfl_eta C_η; centre: the point moments are taken about;
  /// colours: how many colours the loads are kept for (colour_count(insects)).
  Penalization(const MaskStore& store, double c_eta, double cfl_eta, Vec centre, bool unsteady_corrections,
               int colours = kColours);

  std::string name() const override;
  void observe_vorticity(const fft::VectorField& u, const fft::VectorField& omega, double t) override;
  void add_physical(solver::PhysicalRhs& rhs) override;
  double dt_limit() const override { return cfl_eta_ * c_eta_; }

  /// Loads of colour c (0 .. colours() − 1) at the time of the last right-hand side.
  const PartLoads& part(int c) const { return parts_.at(static_cast<std::size_t>(c)); }
  int colours() const { return static_cast<int>(parts_.size()); }
  /// Sum over the solid colours 1 .. colours() − 1 (FLUSI's forces.t; colour 0, walls and
  /// inlet, excluded), moments of each colour about its owner's centre.
  PartLoads total() const;
  /// Sum over the colours first .. first + count − 1 (one insect's block).
  PartLoads total(int first, int count) const;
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
  const MaskStore& store() const { return store_; }
  /// The point the moments of colour c are taken about (default: the centre): FLUSI takes the
  /// wings' about their hinges. The totals are about the owner's centre.
  void set_part_centre(int colour, Vec c) { part_centre_.at(static_cast<std::size_t>(colour)) = c; }
  /// The centre of the solid colour c belongs to (an insect's body centre, for its totals).
  void set_owner_centre(int colour, Vec c) { owner_centre_.at(static_cast<std::size_t>(colour)) = c; }
  /// Every colour's owner centre at once (one solid).
  void set_centre(Vec c) { owner_centre_.assign(owner_centre_.size(), c); }
  /// Powers of a part, which only the model that moves it knows (the insect's wings).
  void set_power(int colour, double aero, double inertial) {
    parts_[colour].aero_power = aero, parts_[colour].inertial_power = inertial;
  }

 private:
  const MaskStore& store_;
  double c_eta_, cfl_eta_;
  std::vector<Vec> owner_centre_, part_centre_;  // per colour
  bool unsteady_;
  std::vector<PartLoads> parts_;
  MaskedIntegrals masked_;
  Vec omega2_local_{};  // this rank's Σ(2χ − χ²)ω² of the current right-hand side
  double t_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace wingbeat::penal
