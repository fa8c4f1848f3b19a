#pragma once
/// \file campaign_config.hpp
/// A campaign file (docs/guide/campaigns.md): one base run, the states of inflow turbulence (the
/// paper's Table I rows), N_R realizations each, the laminar reference, the launcher. Read and
/// checked as a whole before anything runs: every error names the file, line, key and what is
/// allowed, including what only the base file reveals (a grid the launcher cannot split).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "io/ini_edit.hpp"

namespace wingbeat::campaign {

struct StateSpec {
  std::string name;           ///< [State NAME]: the state's folder
  std::string series = "-";   ///< A (intensity series), B (integral-scale series) or -
  double intensity = 0.0;     ///< I = u_rms / u_inf
  double integral = 0.0;      ///< Λ in R
  std::string fields;         ///< a finished precursor's folder to take the fields from ("": plan one)
  std::vector<std::string> field_files;  ///< fields: its ux_*.h5 after t = 0, in time order
  int precursor_n = 0;        ///< [State] precursor_n: this state's precursor grid (0: [Precursor] n)
  int line = 0;               ///< of the section header, for messages
};

struct LauncherSpec {
  std::string type = "local";  ///< local | slurm
  int runs_at_once = 1;        ///< local: runs started side by side
  std::string mpirun = "mpirun -np {ranks} --oversubscribe";  ///< how one run is started on {ranks} ranks
  std::string partition, account, time_limit, sbatch_options;  ///< slurm
};

struct CostModel {
  /// Core-seconds per grid point and time step, measured (docs/results/campaigns.md): the coarse
  /// tethered bee at 2 ranks and the 128³ precursor at 2 ranks on the project's 2-core machine.
  double run = 8.7e-8, precursor = 1.0e-7;
  /// The largest velocity the CFL rule sees, for the step count: the coarse bee's (R f) and the
  /// precursor's (u_rms = 1), both measured; a turbulent inflow adds `inflow_factor` I u_inf.
  double run_u_max = 7.2, precursor_u_max = 5.4, inflow_factor = 3.0;
};

/// What a campaign needs to know of its base run (read from the base file).
struct BaseRun {
  std::string path;               ///< absolute
  std::array<long, 3> n{};        ///< the campaign's grid (the base's or [Campaign] grid)
  std::array<double, 3> length{};
  double nu = 0.0, u_inf = 0.0, cfl = 0.1, dt_fixed = 0.0;
  bool free_flight = false;
};

struct CampaignConfig {
  std::string file;     ///< the campaign file, absolute
  std::string folder;   ///< where it runs, absolute
  BaseRun base;
  std::string flight = "tethered";  ///< tethered | free (must be the base's)
  int realizations = 3;             ///< N_R
  double beats = 6.0;               ///< Tmax of every run, in wing beats
  std::optional<std::array<long, 3>> grid;
  int resolution = 0;  ///< [Campaign] resolution = N: the base moved to dx = R/N by wingbeat case's rules (0: none)
  std::vector<io::IniOverride> resolution_overrides;  ///< what those rules change in the base
  int ranks_per_run = 1;
  std::array<int, 2> stats_beats{3, 6};
  std::array<int, 2> last_cycles{7, 8};  ///< free flight: the beats whose mean |Ω_b| is reported
  bool laminar = true;
  int inlet_thickness = 0;          ///< grid columns; 0: 0.25 R as the paper's 48 points at R/192
  long checkpoint_every = 0;        ///< it_checkpoint of the runs; 0: the base's
  int precursor_n = 0;              ///< 0: the tunnel's ny
  /// A state's precursor grid: its own precursor_n, else [Precursor] n, else the tunnel's ny.
  long precursor_grid(const StateSpec& s) const {
    return s.precursor_n > 0 ? s.precursor_n : precursor_n > 0 ? precursor_n : base.n[1];
  }
  int precursor_ranks = 0;          ///< 0: ranks_per_run
  double saves_apart = 10.0;        ///< turnover times between the fields of one precursor
  int seed = 2019;
  LauncherSpec launcher;
  CostModel cost;
  std::vector<StateSpec> states;
};

/// Reads and checks a campaign file; throws io::InputError listing every error found.
CampaignConfig read_campaign(const std::string& path);

/// The fields of a finished precursor folder: its ux_NNNNNN.h5 (with uy, uz beside) after t = 0,
/// in time order.
std::vector<std::string> precursor_fields(const std::string& folder);

}  // namespace wingbeat::campaign
