#pragma once
/// \file run_outputs.hpp
/// Everything a run writes, behind one object the run loop calls: the FLUSI `.t` files (ekin,
/// energy, dt, divu, timesteps_info), field snapshots with their XDMF, params_used.ini, and
/// the two alternating checkpoints. The solver never opens a file.

#include <memory>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "io/run_config.hpp"
#include "io/time_series.hpp"
#include "io/xdmf.hpp"
#include "penalization/mask_store.hpp"
#include "penalization/penalty_term.hpp"
#include "scalar/passive_scalar.hpp"
#include "solver/navier_stokes.hpp"

namespace wingbeat::io {

class RunOutputs {
 public:
  /// Opens the .t files: fresh, or continued after a restart at t_restart (rows after it are
  /// dropped). Writes params_used.ini. Collective.
  /// mask and penalization are null without solids.
  RunOutputs(const RunConfig& c, const std::string& effective_params, const grid::Grid& g,
             const fft::Transform& fft, bool restarted, double t_restart,
             const penal::MaskStore* mask = nullptr, const penal::Penalization* penalization = nullptr);

  /// The schedule (next snapshot and .t row times), restored from a checkpoint or fresh.
  RunSchedule& schedule() { return schedule_; }

  /// One row of every .t file for the current state; dt/cfl from the last step (0 at start).
  void write_series(solver::NavierStokes& ns, const solver::StepInfo& last, double seconds_per_step);
  /// Fields of the current state as selected by iSave*, plus the XDMF. Collective (the
  /// pressure needs an extra right-hand side, hence the non-const solver).
  void write_snapshot(solver::NavierStokes& ns);
  /// One row of forces.t, forces_partN.t, u_residual.t, mask_volume.t (and, with series_row,
  /// kinematics.t; in free flight the free-flight files): the loads of the last right-hand side.
  /// File conventions of FLUSI: a single insect has forces_part1..3.t, zero for a colour it lacks
  /// (a wingless coin); kinematics.t's row at t_{n+1} holds the insect's state at t_n, the start
  /// of the step just taken (at t = 0, the state then); rigidsolidsolver.t and insect_state.t
  /// hold STATE(t_{n+1}) under the label t_n, one row per step and none for the initial state.
  void write_loads(bool series_row);
  /// Before each step from time t: keeps what FLUSI's conventions above write after it.
  void before_step(double t);
  /// After a step: the time of its last right-hand side (NavierStokes::last_stage_time()),
  /// whose insect a tethered kinematics.t row shows, as in FLUSI.
  void after_step(double last_stage_time) { kinematics_at_ = last_stage_time; }
  /// After each step: ekin.t's row, ½∫|u|² at the new time (FLUSI writes it every step).
  void write_kinetic_energy(const solver::NavierStokes& ns);
  /// With insects, their files. One insect keeps FLUSI's names: kinematics.t (FLUSI's 26
  /// columns); in free flight also FLUSI's rigidsolidsolver.t and insect_state.t and Wingbeat's
  /// body.t (angles, Ω_b in deg/s). With several, insect K writes forces_insectK.t (its
  /// loads, moments about its centre), forces_insectK_partN.t (N = 1 body, 2 left, 3 right
  /// wing), kinematics_insectK.t and, free, rigidsolidsolver_insectK.t, insect_state_insectK.t
  /// and body_insectK.t; forces.t stays the sum over every solid.
  /// A dry run's series is kinematics.dry-run.t, FLUSI's name.
  void set_insects(const std::vector<const insect::InsectTerm*>& insects, bool restarted, double t_restart,
                   bool dry_run = false);
  /// With passive scalars: scalarJ.t (FLUSI's t, ∫φ(1 − χ) dV, max φ, without a header, as FLUSI
  /// writes it) with the other series, scalarJ_NNNNNN.h5 at every snapshot, and the scalars in
  /// the checkpoints.
  void set_scalars(scalar::PassiveScalars* scalars, bool restarted, double t_restart);
  /// Dry run (FLUSI --dry-run): the solid's mask and velocity at time t, number as the
  /// snapshots', with their XDMF, and a kinematics.dry-run.t row.
  void write_solid_snapshot(double t, long number);
  /// Writes the next of the two checkpoint files (and flushes the .t files first).
  std::string write_checkpoint(solver::NavierStokes& ns);
  void flush();

  /// max|∇·u| of the current state (one backward FFT, and one more to refill the solver's
  /// buffer it borrows), also used by the progress line.
  double max_divergence(solver::NavierStokes& ns);

  /// The file a run writes first, so its presence marks a folder that holds a run.
  static constexpr const char* parameters_used_name() { return "params_used.ini"; }
  static std::vector<std::string> checkpoint_names() { return {"runtime_backup0.h5", "runtime_backup1.h5"}; }
  /// After a restart from `file`: the next checkpoint goes to the other name, so the state the
  /// run restarted from survives until a newer one is complete.
  void continue_after_checkpoint(const std::string& file);

 private:
  /// spectrum_NNNNNN.t: k, E(k) (density), shell number, of the current state. Collective.
  void write_spectrum(const solver::NavierStokes& ns, long number);
  /// Counts a written snapshot and rewrites its .xmf and the series' fields.xmf.
  void record_snapshot(const XdmfSnapshot& snapshot, long number);

  const RunConfig& c_;
  std::string params_;
  const grid::Grid& g_;
  const fft::Transform& fft_;
  RunSchedule schedule_;
  std::unique_ptr<TimeSeriesFile> ekin_, meanflow_, energy_, dt_, divu_, steps_;
  std::unique_ptr<TimeSeriesFile> turbulence_;  // HIT statistics (docs/guide/hit_precursor.md)
  const penal::MaskStore* mask_;
  const penal::Penalization* penalization_;
  std::unique_ptr<TimeSeriesFile> forces_, residual_, volume_;
  std::vector<std::unique_ptr<TimeSeriesFile>> parts_;
  struct InsectFiles {
    const insect::InsectTerm* term = nullptr;
    double frequency_hz = 152.0;  // body.t's deg/s
    std::unique_ptr<TimeSeriesFile> forces;  // several insects only
    std::vector<std::unique_ptr<TimeSeriesFile>> parts;  // several insects only
    std::unique_ptr<TimeSeriesFile> kinematics;
    std::vector<double> step_start_kinematics;  // a free insect's kinematics row at the step's start
    std::unique_ptr<TimeSeriesFile> rigid_solid, insect_state, body;  // free flight
  };
  double step_start_ = 0.0;  // t_n of the step just taken
  double kinematics_at_ = 0.0;  // the time of its last right-hand side
  bool stepped_ = false;     // before_step has been called (not at the initial output)
  std::vector<InsectFiles> insects_;
  double u_inf_ = 0.0;  // |mean flow|, for body.t's |u_b|/u_inf
  scalar::PassiveScalars* scalars_ = nullptr;
  std::vector<std::unique_ptr<TimeSeriesFile>> scalar_series_;
  // No work field of its own: snapshots, checkpoints and the divergence check borrow the
  // solver's (NavierStokes::WorkLoan), 8 B per point of peak memory.
  int next_checkpoint_ = 0;
};

}  // namespace wingbeat::io
