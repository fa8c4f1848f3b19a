#pragma once
/// \file fluid_scheme.hpp
/// The fluid's time schemes behind one interface: AB2 with the integrating factor (FLUSI's AB2),
/// exponential AB2 (Wingbeat's AB2_ETD), FLUSI's RK2 with the integrating factor and FLUSI's RK4
/// with explicit diffusion. A scheme advances û by one step; the solver owns the state, the
/// right-hand side and the dt rule, and lends them to the scheme through a SchemeStep. Each
/// scheme is its own file (scheme_*.cpp); fluid_schemes() lists them all, once, and the
/// parameter schema's allowed names come from that list.

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fft/field.hpp"
#include "grid/grid.hpp"
#include "operators/dealias.hpp"
#include "operators/spectral_loop.hpp"
#include "time/integrating_factor.hpp"

namespace wingbeat::solver {

/// Three components of spectral modes stored on the solver's box rows only ([row.box][i < nk]):
/// what a pruned run keeps (0.3 of a spectrum per component).
using BoxStorage = std::array<std::vector<fft::Complex>, 3>;

/// One step lent to a scheme. On entry û (uhat) is the state at t and rhs holds N̂(û, t): the
/// normalized right-hand side, not yet projected, not yet damped, on the box rows at least.
struct SchemeStep {
  const grid::Grid& grid;
  const ops::BoxRows& rows;
  double nu;
  double t, dt;
  double last_dt;                     ///< the step before this one; 0 before the first
  fft::VectorField& uhat;
  const fft::VectorField& rhs;
  BoxStorage& history;                ///< kept between steps and in the checkpoint (AB2's N̂ⁿ⁻¹)
  time::IntegratingFactor& factor_now;   ///< free for this step: set_dt() it
  time::IntegratingFactor& factor_prev;  ///< E(last_dt), kept for the AB2 schemes
  /// N̂(û, t_stage) into rhs, for a later stage of the step: the terms add as usual and keep
  /// their per-step bookkeeping (loads written to .t, unsteady corrections, a free body's loads)
  /// at the step's first evaluation.
  std::function<void(double)> evaluate;
  /// û rebuilt from the physical velocity of the last evaluation (the AB2 schemes' undo: their
  /// only evaluation is at the step's start).
  std::function<void()> rebuild_from_physical;
};

class FluidScheme {
 public:
  virtual ~FluidScheme() = default;
  /// Shown in the start-up list of terms.
  virtual std::string description() const = 0;
  /// Advances û from t to t + dt. Returns false if the result is not finite, with û put back
  /// to the step's start (the history untouched).
  virtual bool advance(SchemeStep& step) = 0;
  /// Largest stable dt on this grid (explicit diffusion); <= 0: none.
  virtual double dt_limit(const grid::Grid& /*g*/, double /*nu*/) const { return 0.0; }
  /// Whether the next step reads SchemeStep::history and last_dt (a restart restores them).
  virtual bool uses_history() const = 0;
  /// Bytes the scheme keeps of its own between calls (stage storage on the box rows).
  virtual std::size_t bytes() const { return 0; }
};

/// One registered scheme: its [Time] iTimeMethodFluid name, its order, and its factory.
struct FluidSchemeEntry {
  std::string key;
  int order;
  std::string summary;  ///< one line for the parameter reference
  std::function<std::unique_ptr<FluidScheme>()> make;
  /// FLUSI's AB2 shortens its last step to end at Tmax; its RK2 and RK4 stop after the first
  /// step that passes it (unless intelligent_dt lands every scheme there).
  bool ends_at_tmax;
};

/// Every scheme, in the order the parameter reference lists them.
const std::vector<FluidSchemeEntry>& fluid_schemes();
/// The registered scheme named key; throws std::invalid_argument listing the names otherwise.
const FluidSchemeEntry& fluid_scheme(const std::string& key);

/// The factories, one per scheme file (called by fluid_schemes() only).
std::unique_ptr<FluidScheme> make_ab2_integrating_factor();
std::unique_ptr<FluidScheme> make_ab2_etd();
std::unique_ptr<FluidScheme> make_rk2_integrating_factor();
std::unique_ptr<FluidScheme> make_rk4_explicit_diffusion();

// ---- helpers the schemes share ---------------------------------------------------------------

/// Leray projection of one mode, in place (kk = |k|²; the mean mode is left alone).
inline void project_mode(double kx, double ky, double kz, double kk, fft::Complex& sx, fft::Complex& sy,
                         fft::Complex& sz) {
  if (kk <= 0.0) return;
  const fft::Complex kdots = (kx * sx + ky * sy + kz * sz) / kk;
  sx -= kx * kdots, sy -= ky * kdots, sz -= kz * kdots;
}

/// The AB2 schemes' step around their fused update: E(dt) set, the update, then the new
/// right-hand side kept as the history with this step's factor; a non-finite update is undone
/// from the physical u of the step's start (the history untouched).
bool advance_ab2(SchemeStep& step, const std::function<bool(SchemeStep&)>& update);

/// Copies û's box rows into store (sized on first use).
void save_box_rows(const SchemeStep& step, const fft::VectorField& from, BoxStorage& store);
/// Puts store back into û's box rows.
void load_box_rows(const SchemeStep& step, const BoxStorage& store, fft::VectorField& to);
/// Σ|û|² over the box rows, summed over the ranks: not finite where any mode is not.
double box_norm2(const SchemeStep& step, const fft::VectorField& v);

}  // namespace wingbeat::solver
