// The table of `wingbeat post`'s commands, their help, and their dispatch. A command's name,
// synopsis, summary, help and options are written here alone; its file parses against them.
#include <mpi.h>

#include <cstdio>
#include <stdexcept>

#include "command_line.hpp"
#include "commands.hpp"
#include "post.hpp"
#include "post_campaign.hpp"
#include "post_fields.hpp"
#include "post_files.hpp"
#include "post_run.hpp"
#include "post_turbulence.hpp"

namespace wingbeat::app {

const std::vector<PostCommand>& post_commands() {
  static const std::vector<PostCommand> table = {
      {"cycle-average", "cycle-average FILE.t [--period T] [--t0 T] [--out OUT.t] [--force]",
       "per-wing-beat means of a .t file; of forces.t in mg, mgR and W/kg",
       "  Per-beat means (trapezoidal, beats [t0 + kT, t0 + (k+1)T], default T = 1, t0 = 0) of every column;\n"
       "  for forces.t / forces_partN.t also (F + F_unst)/mg, (M + M_unst)/(mgR) and powers in W/kg.\n"
       "  Writes OUT.t (default FILE_cycles.t).\n",
       {{"--period", 1}, {"--t0", 1}, {"--out", 1}, {"--force", 0}}, post_cycle_average, false},
      {"bee-units", "bee-units [--rho KG_M3] [--mass-mg M] [--R-mm R] [--f-hz F]",
       "the bee's mass, inertia and gravity as FLUSI's [Insects] keys",
       "  Default: the paper's bumblebee in air of density 1.225 kg/m^3 (units rho R^3, rho R^5, R f^2).\n",
       {{"--rho", 1}, {"--mass-mg", 1}, {"--R-mm", 1}, {"--f-hz", 1}}, post_bee_units, false},
      {"hit-plan", "hit-plan --I I --Lambda L --u-inf U --nu NU --n N --L BOX [--saves K] [--out FILE.ini] [--force]",
       "plans the HIT precursor of a turbulent inflow (intensity I, integral scale L)",
       "  Plans a HIT precursor whose field, rescaled to insect units (box BOX = the tunnel's lateral size),\n"
       "  has intensity I, integral scale L (R) and the tunnel's Re_lambda; writes FILE.ini (default\n"
       "  hit_precursor.ini, K = 3 fields 10 T0 apart) and prints the Table-I row it expects.\n",
       {{"--I", 1}, {"--Lambda", 1}, {"--u-inf", 1}, {"--nu", 1}, {"--n", 1}, {"--L", 1}, {"--saves", 1}, {"--out", 1}, {"--force", 0}},
       post_hit_plan, true},
      {"turbulence", "turbulence UX.h5... [--u-inf U --nu NU [--L BOX] [--rescale S]] [--nu-field NU]",
       "the Table-I statistics of saved velocity fields",
       "  In the field's units (its viscosity attribute, or --nu-field) and, given u-inf and nu (and L, S), in\n"
       "  insect units; with several files also their mean.\n",
       {{"--u-inf", 1}, {"--nu", 1}, {"--L", 1}, {"--rescale", 1}, {"--nu-field", 1}}, post_turbulence_stats, true},
      {"upsample", "upsample UX_IN.h5 UX_OUT.h5 --n NX NY NZ [--rescale S] [--force]",
       "a velocity field on another grid (spectral zero padding or truncation)",
       "  The velocity (uy, uz beside ux) on the new grid, times S; e.g. `post upsample ux_000039.h5\n"
       "  ux_turb.h5 --n 256 256 256` writes ux_turb.h5, uy_turb.h5, uz_turb.h5.\n",
       {{"--n", 3}, {"--rescale", 1}, {"--force", 0}}, post_upsample, true},
      {"pressure", "pressure PARAMS.ini (UX.h5 | --checkpoint CHECKPOINT.h5) [--out P.h5] [--force]",
       "the pressure of a saved state, with the run's right-hand side",
       "  p = Pi - |u|^2/2 of the saved velocity (uy, uz beside the ux file) or of a checkpoint's state, with the\n"
       "  right-hand side of the run PARAMS.ini describes (its params_used.ini): solids drawn at the field's time.\n"
       "  Default output p_NNNNNN.h5 (NNNNNN = 1000 t). From field files only where the time is all the terms\n"
       "  need (no free flight, no turbulent inlet); a checkpoint holds every term's state.\n",
       {{"--checkpoint", 1}, {"--out", 1}, {"--force", 0}}, post_pressure, true},
      {"to-body-frame",
       "to-body-frame PARAMS.ini FIELD.h5 [--checkpoint CHECKPOINT.h5] [--insect K] [--n NX NY NZ] [--L LX LY LZ] "
       "[--out OUT.h5] [--force]",
       "a scalar field resampled on a box of an insect's body frame",
       "  Trilinear, periodic, at the field's time, centred on the insect's body centre (default: the field's\n"
       "  n and L); default output NAME_body_NNNNNN.h5. A free flight or a turbulent inlet needs the\n"
       "  checkpoint written at the field's time.\n",
       {{"--checkpoint", 1}, {"--out", 1}, {"--insect", 1}, {"--n", 3}, {"--L", 3}, {"--force", 0}}, post_to_body_frame, true},
      {"campaign-stats",
       "campaign-stats DIR [--beats FIRST LAST] [--last-cycles FIRST LAST] [--period T] [--out OUT_DIR] [--force]",
       "the ensemble statistics of a campaign folder (docs/guide/campaigns.md)",
       "  DIR/laminar/forces.t (the reference) and DIR/STATE/state.ini + DIR/STATE/RUN/forces.t (one folder per\n"
       "  state, one per realization). Per realization and beat FIRST..LAST (default: the campaign's\n"
       "  stats_beats, from DIR/statistics.ini, else 3 6, the paper's) the\n"
       "  cycle means of Fx Fy Fz (mg), Mx My Mz (mgR), P_aero (W/kg); per state their box-plot statistics.\n"
       "  Writes OUT_DIR (default DIR/stats): beats.csv, states.csv, states.md. Free flight (runs with a\n"
       "  body.t): |Omega_b|(t) ensemble mean +- std, the means over beats --last-cycles (default 7 8) per\n"
       "  component, |u_b|/u_inf and the body angles at the end: free_flight_*.csv, free_flight.md.\n"
       "  No beat found is exit 2, and tables with fewer beats than OUT_DIR's are not written without --force.\n",
       {{"--beats", 2}, {"--last-cycles", 2}, {"--period", 1}, {"--out", 1}, {"--force", 0}}, post_campaign, false},
      {"vorticity", "vorticity UX.h5 [--out VORX.h5] [--force]", "the vorticity vorx, vory, vorz of a saved velocity",
       "  Files beside the ux file with its number (vorx_NNNNNN.h5, ...); --out names vorx's file, vory's and\n"
       "  vorz's beside it.\n"
       "  uy and uz are read beside the ux file (its last \"ux\" replaced); each output gets an .xmf.\n",
       {{"--out", 1}, {"--force", 0}}, post_velocity_derived, true},
      {"vorabs", "vorabs UX.h5 [--out FILE.h5] [--force]", "the vorticity's magnitude |omega| of a saved velocity",
       "  Default output vorabs_NNNNNN.h5 beside the ux file.\n"
       "  uy and uz are read beside the ux file (its last \"ux\" replaced); each output gets an .xmf.\n", {{"--out", 1}, {"--force", 0}}, post_velocity_derived, true},
      {"q-criterion", "q-criterion UX.h5 [--out FILE.h5] [--force]", "the Q criterion of a saved velocity",
       "  Default output Q_NNNNNN.h5 beside the ux file; prints Q's mean, std, min and max.\n"
       "  uy and uz are read beside the ux file (its last \"ux\" replaced); each output gets an .xmf.\n", {{"--out", 1}, {"--force", 0}},
       post_velocity_derived, true},
      {"divergence", "divergence UX.h5 [--out FILE.h5] [--force]", "the divergence div u of a saved velocity",
       "  Default output divu_NNNNNN.h5 beside the ux file.\n"
       "  uy and uz are read beside the ux file (its last \"ux\" replaced); each output gets an .xmf.\n", {{"--out", 1}, {"--force", 0}}, post_velocity_derived, true},
      {"stats", "stats FILE.h5...", "mean, std, min and max of each field file", "", {}, post_stats, true},
      {"difference", "difference A.h5 B.h5 OUT.h5 [--force]", "the difference of two fields, OUT = A - B (e.g. p_turb - p_lam)",
       "", {{"--force", 0}}, post_difference, true},
      {"time-average", "time-average FILE.h5... --out OUT.h5 [--force]", "the mean of a series of one field",
       "  OUT.h5 holds the time of the last file.\n", {{"--out", 1}, {"--force", 0}}, post_time_average, true},
      {"spectrum", "spectrum UX.h5 [--out FILE.t] [--force]", "the energy spectrum E(k) per shell of a saved velocity",
       "  E(k) as a density (its integral over k is the energy); default output spectrum_NNNNNN.t; plot with\n"
       "  app/scripts/plot_spectrum.py.\n",
       {{"--out", 1}, {"--force", 0}}, post_spectrum, true},
      {"keyvalues", "keyvalues FILE.h5", "FLUSI's key values of a field, written to FILE.key",
       "  time, max, min, mean, mean square and FLUSI's Q (FLUSI: flusi --postprocess --keyvalues).\n", {},
       post_keyvalues, true},
      {"compare-keys", "compare-keys PRESENT.key REFERENCE.key", "FLUSI's comparison of key files; exit 1 if they differ",
       "  FLUSI's rule: every error below 1e-4, relative where |reference| >= 1e-7.\n", {}, post_compare_keys, true},
      {"compare-timeseries", "compare-timeseries PRESENT.t REFERENCE.t",
       "FLUSI's comparison of .t files; exit 1 if they differ",
       "  FLUSI's rule: relative errors up to 1e-4 where |reference| > 1e-4 and |diff| > 1e-7.\n", {},
       post_compare_timeseries, true},
  };
  return table;
}

const PostCommand& post_command_named(const std::string& name) {
  for (const auto& c : post_commands())
    if (name == c.name) return c;
  throw std::out_of_range("no post command '" + name + "'");
}

std::string post_help(const PostCommand& c) {
  return std::string("usage: wingbeat post ") + c.synopsis + "\n" + c.summary + "\n" + c.details;
}

std::string post_list_help() {
  std::string s = "usage: wingbeat post COMMAND [ARGS...]\n"
                  "Post-processing of a run's files; `wingbeat post COMMAND --help` shows a command's usage.\n"
                  "commands:\n";
  char line[256];
  for (const auto& c : post_commands()) std::snprintf(line, sizeof line, "  %-20s %s\n", c.name, c.summary), s += line;
  return s;
}

std::string post_usage_hint(const std::string& name) {
  return std::string("usage: wingbeat post ") + post_command_named(name).synopsis + "\n(wingbeat post " + name +
         " --help: its usage)\n";
}

namespace {

std::vector<std::string> post_names() {
  std::vector<std::string> names;
  for (const auto& c : post_commands()) names.emplace_back(c.name);
  return names;
}

bool asks_help(const Args& args) {
  for (std::size_t i = 1; i < args.size(); ++i)
    if (args[i] == "--help" || args[i] == "-h") return true;
  return false;
}

int refuse(const std::string& why) {
  if (first_rank_by_environment()) std::fprintf(stderr, "wingbeat post: %s\n%s", why.c_str(), post_list_help().c_str());
  return 2;
}

}  // namespace

int post_front_door(const Args& post_args) {
  const bool print = first_rank_by_environment();
  if (post_args.empty()) return refuse("no post command given");
  const std::string& name = post_args[0];
  if (name == "--help" || name == "-h" || name == "help") {
    if (post_args.size() > 1 && name == "help") return post_front_door({post_args[1], "--help"});
    if (print) std::printf("%s", post_list_help().c_str());
    return 0;
  }
  const PostCommand* c = nullptr;
  for (const auto& row : post_commands())
    if (name == row.name) c = &row;
  if (c == nullptr) return refuse("unknown post command '" + name + "'" + did_you_mean(name, post_names()));
  if (asks_help(post_args)) {
    if (print) std::printf("%s", post_help(*c).c_str());
    return 0;
  }
  const std::string bad = unknown_option(post_args, c->options);
  if (!bad.empty()) {
    std::vector<std::string> names;
    for (const auto& o : c->options) names.emplace_back(o.name);
    if (print)
      std::fprintf(stderr, "wingbeat post %s: unknown option '%s'%s\n%s", name.c_str(), bad.c_str(),
                   did_you_mean(bad, names).c_str(), post_usage_hint(name).c_str());
    return 2;
  }
  return -1;
}

int post_command(const Args& post_args) {
  const PostCommand& c = post_command_named(post_args.at(0));
  if (c.collective) return run_collective(c.name, [&] { return c.handler(post_args); });
  int code = 0;
  if (root()) code = c.handler(post_args);
  MPI_Bcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return code;
}

}  // namespace wingbeat::app
