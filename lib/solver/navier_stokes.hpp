#pragma once
/// \file navier_stokes.hpp
/// The incompressible Navier–Stokes equations in rotational form on the periodic box,
///   ∂t u = u × ω − ∇Π + ν∇²u + (terms),  ∇·u = 0,
/// Fourier pseudospectral in space; in time one of the schemes of fluid_scheme.hpp (AB2 with the
/// exact viscous integrating factor by default, MODEL.md §6). One right-hand side costs 9 FFTs:
/// 6 backward (u, ω), 3 forward (N); AB2 takes one per step, RK2 two, RK4 four.

#include <mpi.h>

#include <array>
#include <exception>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "fft/field.hpp"
#include "fft/transform.hpp"
#include "grid/grid.hpp"
#include "operators/dealias.hpp"
#include "operators/spectral_loop.hpp"
#include "solver/fluid_scheme.hpp"
#include "solver/term.hpp"
#include "time/ab2.hpp"
#include "time/dt_rule.hpp"
#include "time/integrating_factor.hpp"

namespace wingbeat::solver {

struct FluidParameters {
  double nu = 1e-2;    ///< kinematic viscosity
  bool dealias = true; ///< 2/3 rule (FLUSI iDealias)
  /// The time scheme, by its [Time] iTimeMethodFluid name (fluid_schemes() lists them).
  std::string scheme = "AB2";
};

enum class StepStatus {
  ok,
  cfl_exceeded,  ///< dt·max|u|/dx above the limit: nothing was advanced
  non_finite,    ///< the update produced NaN/Inf: the state was put back to the start of the step
};

/// Wall seconds of the phases of one step (this rank).
struct StepTimings {
  double fft = 0.0, nonlinear = 0.0, update = 0.0, terms = 0.0;
};

/// What one step reports (for logs and the CFL check).
struct StepInfo {
  StepStatus status = StepStatus::ok;
  double dt = 0.0;
  double umax = 0.0;  ///< max|u| at the start of the step (the one the CFL rule used)
  double cfl = 0.0;   ///< dt·umax/min(dx)
  StepTimings timings;
};

class NavierStokes {
 public:
  NavierStokes(const grid::Grid& g, const fft::Transform& fft, const FluidParameters& p);

  /// Sets û from a physical velocity field (projected, dealiased) and resets the history.
  void set_velocity(fft::VectorField&& u_physical, double t = 0.0);
  /// A zeroed physical work field of the solver to fill with the initial velocity and pass to
  /// set_velocity(std::move(...)): no second set of three fields at start-up (24 B per point
  /// of peak memory).
  fft::VectorField& initial_velocity_buffer() {
    for (auto& f : u_) f.fill_zero();
    return u_;
  }
  void add_term(std::unique_ptr<Term> term) { terms_.push_back(std::move(term)); }
  std::vector<std::string> term_names() const;
  /// Wall seconds this rank has spent in each added term's right-hand-side hooks so far (in the
  /// order of adding; term_names() lists the nonlinear term first, then these), for the
  /// per-term timers of the run.
  const std::vector<double>& term_seconds() const { return term_seconds_; }

  /// Advances by one step of the scheme (AB2: Euler on the first) with the dt the rule picks,
  /// capped by every term's dt_limit() and the scheme's (RK4's explicit diffusion). A step whose
  /// CFL number would exceed max_cfl is not taken; one whose update is not finite is undone
  /// (û is put back to the step's start: AB2 rebuilds it from the physical u of its start,
  /// exact to round-off; the Runge–Kutta schemes keep a copy).
  StepInfo step(const time::DtRule& rule, double max_cfl = 1.0);

  /// Evaluates the right-hand side at the current time now (the terms' loads, masks and
  /// diagnostics then describe the current state, for the outputs); the next step() uses it
  /// instead of evaluating it again, so preparing costs nothing extra.
  void prepare_rhs();

  /// For restart: the caller has filled velocity_hat() and, with set_rhs_history(), the
  /// history from a checkpoint; this restores the clock and the integrating factor of the last
  /// step.
  void restore(const time::Ab2Clock& clock);
  /// Sets component c of the history N̂^{n−1} from a full spectral field (its modes outside
  /// the stored rows are not needed: the update never reads them).
  void set_rhs_history(int c, const fft::Field& in);
  /// The state of every term that has one (Term::state_name), by name, for the checkpoint.
  std::map<std::string, std::vector<double>> term_states() const;
  /// Gives each term with state its entry of `states`; throws std::invalid_argument naming the
  /// term when an entry is missing or does not fit.
  void restore_term_states(const std::map<std::string, std::vector<double>>& states);

  const fft::VectorField& velocity_hat() const { return uhat_; }
  fft::VectorField& velocity_hat() { return uhat_; }
  /// Physical velocity at the time level of the last right-hand side (start of the last step),
  /// or at the current time after vorticity_magnitude(), which refills it.
  const fft::VectorField& velocity_physical() const { return u_; }
  /// Component c of the stored right-hand side N̂^{n−1} (normalized, not yet projected, not
  /// yet damped) as a full spectral field: zero outside the rows the solver keeps.
  void rhs_history(int c, fft::Field& out) const;
  /// Physical velocity at the current time (costs 3 backward FFTs into out).
  void velocity_now(fft::VectorField& out) const;
  /// Component c of the physical velocity alone.
  void velocity_now(int c, fft::Field& out) const;
  /// |ω| at the current time, dealiased as the right-hand side sees it. The three components
  /// are transformed in the solver's physical-velocity buffer, which is then refilled with u
  /// at the current time (6 pruned backward transforms, no extra field: a snapshot of |ω| adds
  /// nothing to the peak memory). `out` may be a WorkLoan's field.
  void vorticity_magnitude(fft::Field& out);
  /// Pressure p = Π − |u|²/2 at the current time, Π̂ = −i k·N̂/|k|² from the right-hand side
  /// before projection and before the 2/3 rule, on every mode FLUSI holds (with dealiasing its
  /// transforms are pruned along x: kx up to ⌈3 nx/4⌉/2), as FLUSI saves it (save_fields.f90).
  /// Costs one right-hand side with every mode transformed (terms evaluate in diagnostic mode:
  /// their bookkeeping does not advance); then one backward FFT, and the
  /// physical-velocity buffer is refilled after holding |u|²/2 (2 more). `out` may be a
  /// WorkLoan's field.
  void pressure(fft::Field& out);

  /// Component x of the physical-velocity buffer lent as a work field for the outputs
  /// (snapshots, checkpoints, the divergence check), which then need no field of their own
  /// (8 B per point of peak memory). Between steps that buffer is needed only when a
  /// right-hand side is prepared, and then it can be recomputed: the loan's end refills it with
  /// u at the current time, bit for bit as evaluate_rhs leaves it (one pruned backward
  /// transform). One loan at a time; no step while it lasts.
  class WorkLoan {
   public:
    /// Throws std::logic_error if the buffer is lent already.
    explicit WorkLoan(NavierStokes& ns);
    /// Not while an exception unwinds: the refill is collective, and a rank that throws must
    /// not wait in it for ranks that do not.
    ~WorkLoan();
    WorkLoan(const WorkLoan&) = delete;
    WorkLoan& operator=(const WorkLoan&) = delete;
    fft::Field& field() { return ns_.u_[0]; }

   private:
    NavierStokes& ns_;
    int exceptions_ = std::uncaught_exceptions();
  };

  /// Bytes of the history and of the scheme's stage storage on the box rows (the solver's
  /// fields are fft::Field allocations and counted by fft::field_bytes_allocated(); these are not).
  std::size_t history_bytes() const { return 3 * history_[0].size() * sizeof(fft::Complex) + scheme_->bytes(); }
  /// Whether the scheme reads the history (AB2): a checkpoint's history and last dt matter then.
  bool scheme_uses_history() const { return scheme_->uses_history(); }
  const time::Ab2Clock& clock() const { return clock_; }
  /// The time of the last right-hand side the last step evaluated: its start for AB2, t + dt
  /// for RK2 and RK4 (FLUSI's kinematics.t row shows the insect as that evaluation drew it).
  double last_stage_time() const { return last_stage_time_; }
  double time() const { return clock_.time(); }
  long step_count() const { return clock_.step(); }
  const grid::Grid& grid() const { return g_; }
  const FluidParameters& parameters() const { return p_; }

 private:
  /// rhs_ = N̂(û, t), u_, umax_; every_mode: N̂ beyond the 2/3 rule's box too (the pressure).
  void evaluate_rhs(double t, StepTimings& timings, bool diagnostic = false, bool every_mode = false);

  const grid::Grid& g_;
  const fft::Transform& fft_;
  FluidParameters p_;
  ops::DealiasMask dealias_;
  ops::BoxRows box_rows_;  // the modes the spectral passes touch: the pruned transforms' box, or all
  time::IntegratingFactor factor_now_, factor_prev_;
  time::Ab2Clock clock_;
  fft::VectorField uhat_;       // û, the state
  std::unique_ptr<FluidScheme> scheme_;
  // AB2's N̂^{n−1} (the Runge–Kutta schemes' scratch) on box_rows_ only ([row.box][i < nk]): the
  // update reads nothing else, so a pruned run keeps 0.3 of a spectrum per component (a
  // history in full fields cost 17 B per point).
  BoxStorage history_;
  fft::VectorField u_;          // physical u (after the backward transforms)
  fft::VectorField rhs_;        // ω̂ -> ω -> N (physical) -> N̂
  double umax_ = 0.0;
  double last_stage_time_ = 0.0;
  bool rhs_fresh_ = false;       // rhs_, u_, umax_ are those of û at the current time
  bool lent_ = false;            // u_[0] is a WorkLoan's field (it does not hold u_x)
  StepTimings fresh_timings_;    // what prepare_rhs() spent, reported by the step using it
  std::vector<std::unique_ptr<Term>> terms_;
  std::vector<double> term_seconds_;

  /// ω̂ -> ω in rhs_, each plane shown to the terms that observe vorticity planes as it is
  /// made; returns the seconds they spent (counted in term_seconds_).
  double backward_vorticity();
  /// Calls f on every term, adding the time each takes to term_seconds_.
  template <class F>
  void for_each_term(F&& f) {
    term_seconds_.resize(terms_.size(), 0.0);
    for (std::size_t k = 0; k < terms_.size(); ++k) {
      const double t0 = MPI_Wtime();
      f(*terms_[k]);
      term_seconds_[k] += MPI_Wtime() - t0;
    }
  }
};

}  // namespace wingbeat::solver
