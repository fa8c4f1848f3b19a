#pragma once
/// \file passive_scalar.hpp
/// FLUSI's passive scalars (passive_scalar.f90, init_scalar.f90): up to nine concentrations φ
/// carried by the fluid and diffusing, each penalized inside the solids,
///   ∂t φ = −((1 − χ) u + χ u_s)·∇φ + ∇·(D ∇φ),   D = κ (1 − χ) + ε χ,
/// with ∇·(D∇φ) written ∇D·∇φ + D ∇²φ. Finite differences on the grid, not spectral (no FFT):
/// ∂ by Tam & Webb's optimized 7-point stencil (4th order), ∂² by the 5-point 4th-order one,
/// χ differentiated with the same ∂; periodic, three ghost planes along z (ZHalo). In time
/// FLUSI's AB2 without integrating factor, Euler on the first step, from the velocity and the
/// mask of each step's start: the scalar never acts on the fluid.
///
/// One solver::Term: add_physical sees u(tₙ) and the mask the solids drew for tₙ and evaluates
/// the right-hand side Rₙ (not in diagnostic evaluations); after_step advances
/// φ ← φ + b₁₀ Rₙ + b₁₁ Rₙ₋₁ with b₁₀ = Δt(1 + Δt/(2Δt₀)), b₁₁ = −Δt²/(2Δt₀).
/// The fields are too big for Term::save_state (replicated doubles): checkpoint_fields() gives
/// them to the checkpoint, which stores them as physical datasets.

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "fft/field.hpp"
#include "grid/grid.hpp"
#include "penalization/mask_store.hpp"
#include "scalar/z_halo.hpp"
#include "solver/term.hpp"

namespace wingbeat::scalar {

/// How ∇D enters ∇·(D∇φ) = ∇D·∇φ + D∇²φ.
enum class DiffusivityGradient {
  exact,  ///< ∂D = (ε − κ) ∂χ per direction (Wingbeat's default)
  flusi,  ///< FLUSI's κ (1 − ∂χ) + ε ∂χ: the exact one plus κ, an advection by −κ (1, 1, 1)
};

/// The initial conditions of FLUSI's init_passive_scalar (x = ix dx, from the box's origin).
enum class Inicond {
  right_left_discontinuous,  ///< 1 where y > yl/2, else 0; times (1 − χ(0))
  right_left_smooth,         ///< smooth step in |y − yl/2| at yl/4, half-width 4 dy; times (1 − χ(0))
  right_left_smooth2,        ///< the same in |z − zl/2| at zl/4, half-width 2 dz
  cosine,                    ///< cos(π x') + cos(4π x'), x' = x − xl/2
  kadoch2012,                ///< cos(π z')(cos(4π y') + cos(π y')), y' = y − 1 − Size, z' likewise
  empty,                     ///< 0
};

struct ScalarParameters {
  double kappa = 0.1;  ///< diffusivity κ in the fluid
  double eps = 1e-2;   ///< diffusivity ε in the solid (FLUSI's [ScalarN] eps; its default is C_η)
  Inicond inicond = Inicond::right_left_discontinuous;
  /// FLUSI's gauss_blob: −exp(−|x − x₀|²/w)(φ − 1)/C_η where exp(·) > 1e-4 (x not periodized).
  bool gauss_blob = false;
  std::array<double, 4> blob{};  ///< x₀, y₀, z₀, w
};

struct PassiveScalarParameters {
  std::vector<ScalarParameters> scalars;  ///< 1 .. 9
  /// FLUSI's stop_on_fail: a scalar above 1e4 (or not finite) ends the run; otherwise every
  /// scalar is frozen from then on and the run goes on.
  bool stop_on_fail = false;
  DiffusivityGradient gradient = DiffusivityGradient::exact;
  double c_eta = 1e-2;  ///< the fluid's C_η, the gauss_blob source's rate (FLUSI's eps)
  double size = 0.0;    ///< [Geometry] Size, Kadoch2012's offset
};

/// Thrown (on every rank) when a scalar fails with stop_on_fail.
struct ScalarFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The finite-difference right-hand side of one scalar (FLUSI's cal_nlk_scalar).
class ScalarOperator {
 public:
  ScalarOperator(const grid::Grid& g, DiffusivityGradient gradient);
  /// Ghost planes of a physical field (collective).
  void exchange(const fft::Field& f, std::vector<double>& halo) const { halo_.exchange(f.real(), halo); }
  /// rhs (physical layout) at every local point from φ and its ghosts, the velocity u, and χ with
  /// its ghosts (null: no solid); store (may be null) adds −χ u_s·∇φ at the solid points.
  void evaluate(const ScalarParameters& p, const fft::Field& phi, const std::vector<double>& phi_halo,
                const fft::VectorField& u, const fft::Field* chi, const std::vector<double>* chi_halo,
                const penal::MaskStore* store, double c_eta, fft::Field& rhs) const;
  const ZHalo& halo() const { return halo_; }

 private:
  const grid::Grid& g_;
  DiffusivityGradient gradient_;
  ZHalo halo_;
  std::vector<int> xwrap_, ywrap_;  // (offset + 3) * n + i -> (i + offset) mod n, offsets −3 .. 3
};

class PassiveScalars : public solver::Term {
 public:
  /// store: the solids (null without penalization).
  PassiveScalars(const grid::Grid& g, PassiveScalarParameters p, const penal::MaskStore* store);

  std::string name() const override;
  void add_physical(solver::PhysicalRhs& rhs) override;
  void after_step(fft::VectorField& uhat, double t) override;

  /// last Δt, whether the scalars failed, whether they hold their initial condition, count.
  std::string state_name() const override { return "passive_scalar"; }
  std::vector<double> save_state() const override;
  void restore_state(const std::vector<double>& values) override;

  int count() const { return static_cast<int>(phi_.size()); }
  /// FLUSI's name of scalar j (0-based): scalar1, scalar2, …
  static std::string field_name(int j) { return "scalar" + std::to_string(j + 1); }
  const fft::Field& field(int j) const { return phi_.at(static_cast<std::size_t>(j)); }
  /// False once a scalar failed without stop_on_fail (FLUSI then writes no scalarJ.t rows).
  bool active() const { return !failed_; }
  /// FLUSI's scalarJ.t row: t, ∫φ(1 − χ) dV with χ of the last right-hand side, max φ (collective).
  std::vector<double> series_row(int j, double t) const;
  /// The fields a restart needs, by dataset name: φ and the last right-hand side of each scalar.
  std::vector<std::pair<std::string, fft::Field*>> checkpoint_fields();
  /// Sets the initial condition from the mask as it is drawn now (at t = 0; FLUSI draws it for
  /// the scalar). Called by the first right-hand side when no checkpoint restored the scalars.
  void set_initial_condition();

 private:
  const grid::Grid& g_;
  PassiveScalarParameters p_;
  const penal::MaskStore* store_;
  ScalarOperator op_;
  std::vector<fft::Field> phi_, rhs_now_, rhs_prev_;
  fft::Field chi_;                        // dense χ of the last right-hand side (zero without solids)
  std::vector<double> phi_halo_, chi_halo_;
  double t_rhs_ = 0.0, last_dt_ = 0.0;
  bool pending_ = false, failed_ = false, initialized_ = false;
};

/// The key word of FLUSI's inicond, or throws std::invalid_argument listing them.
Inicond parse_inicond(const std::string& name);
const std::vector<std::string>& inicond_names();

}  // namespace wingbeat::scalar
