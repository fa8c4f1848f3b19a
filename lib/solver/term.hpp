#pragma once
/// \file term.hpp
/// A physics term that adds to the right-hand side N of ∂t û = N̂ − ν|k|²û (penalization,
/// sponge, inlet, forcing ...). The solver calls every term of its list at fixed points of
/// the step, so adding physics never edits the solver.

#include <string>
#include <vector>

#include "fft/field.hpp"

namespace wingbeat::solver {

/// What a term sees in physical space, at the time level t of the right-hand side.
struct PhysicalRhs {
  const fft::VectorField& u;  ///< velocity u(t)
  fft::VectorField& n;        ///< the right-hand side so far (starts as u × ω)
  /// n is stored pre-multiplied by the forward-FFT normalization 1/N (so the transform lands
  /// normalized without an extra pass): a term adds scale × its contribution.
  double scale;
  double t;
  /// True for an extra evaluation that only reads the right-hand side (pressure output):
  /// terms add as usual but must not advance their own bookkeeping (forces, differences).
  bool diagnostic = false;
};

class Term {
 public:
  virtual ~Term() = default;
  /// Shown in the start-up list of active terms.
  virtual std::string name() const = 0;
  /// At the start of each right-hand side at time t (moving solids redraw their mask here).
  virtual void before_rhs(double /*t*/) {}
  /// Whether observe_vorticity_plane is wanted (asked once, when the solver is built).
  virtual bool observes_vorticity_planes() const { return false; }
  /// Each local z plane of vorticity component c ([y][padded x]) as its backward transform
  /// makes it, before observe_vorticity: a term that needs a few points of every plane reads
  /// them while the plane is in cache. Called from several threads at once (distinct planes).
  virtual void observe_vorticity_plane(int /*c*/, int /*z_local*/, const double* /*plane*/) {}
  /// Before u × ω overwrites the vorticity: a term that needs ω copies what it needs here.
  virtual void observe_vorticity(const fft::VectorField& /*u*/, const fft::VectorField& /*omega*/,
                                 double /*t*/) {}
  /// Adds the term in physical space (after u × ω, before the forward transform).
  virtual void add_physical(PhysicalRhs& /*rhs*/) {}
  /// Adds the term to the normalized spectral right-hand side, before the Leray projection.
  virtual void add_spectral(const fft::VectorField& /*uhat*/, fft::VectorField& /*nhat*/,
                            double /*t*/) {}
  /// Largest stable step this term allows (e.g. CFL_eta·C_eta); <= 0: no limit.
  virtual double dt_limit() const { return 0.0; }
  /// After each completed step, on the new û (constraints such as a fixed mean flow; a
  /// free-flying body advances its own state here, from the loads at the step's start).
  virtual void after_step(fft::VectorField& /*uhat*/, double /*t*/) {}

  /// What an exact restart needs of the term's own state (a rigid body's STATE and AB2 history,
  /// the penalization's backward differences), kept in the checkpoint's `layers` group under
  /// state_name(); "" for a term without state. Every term saves and restores its own, so the
  /// run loop has no special case per physics.
  virtual std::string state_name() const { return ""; }
  virtual std::vector<double> save_state() const { return {}; }
  /// Throws std::invalid_argument if the values cannot be this term's state.
  virtual void restore_state(const std::vector<double>& /*values*/) {}
};

}  // namespace wingbeat::solver
