#pragma once
/// \file run_config.hpp
/// The typed configuration of a run, read from checked Parameters, with the checks that span
/// several keys (every failure an InputError naming file, line, key and value).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "fft/transform.hpp"
#include "grid/grid.hpp"
#include "io/field_file.hpp"
#include "io/inlet_files.hpp"
#include "io/insect_config.hpp"
#include "io/parameters.hpp"
#include "scalar/passive_scalar.hpp"
#include "solver/initial_conditions.hpp"
#include "solver/navier_stokes.hpp"
#include "time/dt_rule.hpp"
#include "turbulence/forcing.hpp"
#include "turbulence/rogallo.hpp"

namespace wingbeat::io {

struct SavingConfig {
  double tsave = 1.0, tsave_first = 0.0, tintegral = 0.01;
  double truntime_hours = 1.0, wtimemax_hours = 100.0;
  bool naming_by_time = true;
  Precision precision = Precision::single;
  bool backups = true, velocity = false, vorticity = false, vorticity_magnitude = false, xmf = true;
  bool pressure = false, mask = false, solid_velocity = false;
  int striding = 1;  ///< fields keep every striding-th point per direction
  long it_log = 10, it_checkpoint = 0, it_flush = 50, itdrag = 1;
};

struct PhysicsConfig {
  bool penalization = false;
  std::string mask = "none";  ///< none | sphere | cylinder
  double c_eta = 1e-2, cfl_eta = 0.99, smoothing_dx = 1.5;
  bool forces = true, unsteady_corrections = false;
  std::string channel = "no";  ///< no | xz | xy
  double thick_wall = 0.2, pos_wall = 0.3;
  std::array<double, 3> centre{};
  double size = 1.0;
  std::array<std::string, 3> mean_flow_modes{"free", "free", "free"};
  double m_fluid = 1.0;
  bool sponge = false;
  std::string sponge_type = "xmin_xmax";
  double c_sponge = 0.1;
  int sponge_thickness = 32;
  bool laminar_inlet = false;
  int inlet_thickness = 48;
  InletConfig inlet;                  ///< [TurbulentInlet]: the turbulent inlet
  bool insect = false;                 ///< iMask=Insect
  std::vector<InsectConfig> insects;   ///< [Insects], [Insects2], …
  /// True if any insect flies free (the loads are then needed every step).
  bool free_flight() const;
};

/// Homogeneous isotropic turbulence: the forcing and the statistics (docs/guide/hit_precursor.md).
struct TurbulenceConfig {
  std::optional<turbulence::ForcingParameters> forcing;  ///< [Forcing] forcing_type != none
  turbulence::RogalloParameters rogallo;                 ///< inicond=turbulence_rogallo
  bool statistics = false;  ///< turbulence.t and spectrum_NNNNNN.t (iSaveTurbulence, or forcing)
};

struct RunConfig {
  std::string source;  ///< the parameter file, for messages about what only the grid reveals
  grid::Box box;
  solver::FluidParameters fluid;
  double tmax = 0.0;
  long nt = 0;  ///< 0: no step limit
  double cfl = 0.1, dt_fixed = 0.0, dt_max = 0.0;
  bool intelligent_dt = false;
  std::string inicond;
  std::array<std::string, 3> infiles;
  solver::VortexRing vortex_ring;  ///< inicond=VortexRing
  std::string backup;              ///< inicond=backup::FILE: FILE; inicond=backup: "auto"
  std::array<double, 3> mean_flow{};
  SavingConfig saving;
  PhysicsConfig physics;
  TurbulenceConfig turbulence;
  /// FLUSI's passive scalars ([PassiveScalar] use_passive_scalar=1; io/scalar_config.hpp).
  std::optional<scalar::PassiveScalarParameters> scalars;
  fft::Planner planner = fft::Planner::measure;
  std::string wisdom_file;
  bool prune = true;  ///< pruned dealiased transforms ([FFT] prune)

  time::DtRule dt_rule() const;
  static RunConfig from(const Parameters& p);

 private:
  static RunConfig from_checked(const Parameters& p);
};

/// The grid of a run on comm; a box the decomposition cannot take becomes an InputError naming
/// [Resolution] and the file.
grid::Grid make_grid(const RunConfig& c, const Parameters& p, MPI_Comm comm);

/// Checks the field files a run reads (infile: the initial velocity; use_turbulent_inlet: the
/// frozen field) without reading their values.
void check_initial_condition(const RunConfig& c, const Parameters& p, const grid::Grid& g);
/// Fills u (physical) with the initial condition of the run.
void initial_velocity(const RunConfig& c, const grid::Grid& g, const fft::Transform& fft, fft::VectorField& u);

}  // namespace wingbeat::io
