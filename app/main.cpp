// wingbeat: flapping-insect flow solver (Fourier pseudospectral, penalization, MPI).
// One table names every command, Wingbeat's and FLUSI's forms alike: its help, its usage
// errors, its options and its dispatch come from it (post's commands: post_commands.cpp).
#include <mpi.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "fft/runtime.hpp"
#include "io/ini_file.hpp"
#include "io/run_folder.hpp"
#include "io/schema.hpp"
#include "campaign_task.hpp"
#include "command_line.hpp"
#include "commands.hpp"
#include "flusi_command_line.hpp"
#include "run.hpp"
#include "version.hpp"

namespace wingbeat::app {

namespace {

std::string usage_text();

int print_schema(const Args&) {
  if (root()) std::printf("%s", io::schema_markdown().c_str());
  return 0;
}

int print_version(const Args&) {
  if (first_rank_by_environment()) std::printf("%s\n", version_text().c_str());
  return 0;
}

int print_help(const Args& args);

int flusi_form(const Args& args) { return flusi_command(args); }
int post_form(const Args& args) { return post_command(Args(args.begin() + 1, args.end())); }

}  // namespace

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {{"run"}, "run PARAMS.ini [--strict] [--restart FILE|auto] [--dry-run] [--force]",
       "a case: mpirun -np N wingbeat run PARAMS.ini",
       "  Writes its outputs in the current folder (FLUSI's file names), params_used.ini first.\n"
       "  --strict         refuse keys Wingbeat does not read (else each is a warning)\n"
       "  --restart FILE   resume from a checkpoint; auto: the newest complete one in this folder\n"
       "  --dry-run        draw the solids (masks) at the tsave times only, as FLUSI's --dry-run\n"
       "  --force          replace an earlier run's outputs in this folder (without it: exit 2)\n",
       {{"--strict", 0}, {"--restart", 1}, {"--dry-run", 0}, {"--force", 0}}, run_command, true, false},
      {{"check"}, "check PARAMS.ini [--strict] [--ranks N]", "validate a parameter file and print the effective parameters",
       "  Every key with its value and where it came from (the file or the default); exit 2 on bad input.\n"
       "  Then the memory per rank and the time step the run will take (estimates from measured constants,\n"
       "  docs/results/performance.md), and warnings where the grid is too coarse for an insect.\n"
       "  --strict   refuse keys Wingbeat does not read\n"
       "  --ranks N  the rank count of the memory estimate (default: this launch's)\n",
       {{"--strict", 0}, {"--ranks", 1}}, run_command, true, false},
      {{"schema"}, "schema", "the parameter table (Markdown; docs/reference/parameters.md holds it)", "", {}, print_schema, true, false},
      {{"post"}, "post COMMAND [ARGS...]", "post-processing of a run's files (wingbeat post --help lists them)", "",
       {}, post_form, true, false},
      {{"campaign"}, "campaign CAMPAIGN.ini [--dry-run] [--task ID | --stats]",
       "ensembles: HIT precursors, realizations, the laminar reference, statistics",
       "  Runs every unfinished task of the campaign with the launcher of its [Launcher] section, then its\n"
       "  statistics and figures (docs/guide/campaigns.md).\n"
       "  --dry-run  print the plan, what is finished, and the estimated core-hours; start nothing\n"
       "  --task ID  run one task (what the launchers start)\n"
       "  --stats    only the statistics and figures\n",
       {{"--dry-run", 0}, {"--task", 1}, {"--stats", 0}}, campaign_command, false, false},
      {{"case"}, "case (BASE.ini | NAME) (--resolution N | --dx R/N) [--beats B] [--free] [--insects 4] "
                 "[--turbulent UX.h5] [--out FILE] [--force] [--ranks N]",
       "a bee case at another grid, dx = R/N, by the project's rules",
       "  Writes BASE_rN.ini (or FILE): nx ny nz for dx = R/N, C_eta = (0.0739 dx)^2 / nu (the paper's\n"
       "  2.5e-4 at R/192), the sponge and the inlet layer at their thickness in R; lengths in dx follow.\n"
       "  Runs nothing; prints the new case's memory per rank (at 1 rank and at --ranks) and its time step.\n"
       "  NAME: bumblebee-tunnel (the tethered bee, app/cases/bumblebee_tethered_demo.ini), bumblebee-free\n"
       "  (bumblebee_free_demo.ini), bumblebee-four (four tethered bees, bumblebee_four_tethered_coarse.ini).\n"
       "  --resolution N  grid points per wing length R (or --dx R/N)\n"
       "  --beats B       the run's length in wing beats, Tmax = B (default: the base's Tmax)\n"
       "  --free          with bumblebee-tunnel: the free-flying bee (bumblebee-free)\n"
       "  --insects 4     with bumblebee-tunnel: the four-bee tunnel (bumblebee-four)\n"
       "  --turbulent UX.h5  a turbulent inlet (0.25 R of columns) fed by UX.h5 and its uy, uz; rescale 1\n"
       "  --out FILE      the new case's name (default BASE_rN.ini in the current folder)\n"
       "  --force         replace FILE if it exists\n"
       "  --ranks N       the rank count of the memory estimate (default 2)\n",
       {{"--resolution", 1}, {"--dx", 1}, {"--beats", 1}, {"--free", 0}, {"--insects", 1}, {"--turbulent", 1},
        {"--out", 1}, {"--force", 0}, {"--ranks", 1}},
       case_command, false, false},
      {{"help", "--help", "-h"}, "help [COMMAND [POST_COMMAND]]", "this list, or a command's usage", "", {},
       print_help, false, false},
      {{"--version"}, "--version", "the version and the git commit it was built from", "", {}, print_version, false,
       false},
      // FLUSI's forms (docs/flusi.md): a `flusi` link to wingbeat runs FLUSI's scripts unchanged.
      {{"PARAMS.ini"}, "PARAMS.ini", "FLUSI's form of run (writes FLUSI's 'return' file)",
       "  Any first argument with \".ini\" in it, alone, as flusi PARAMS.ini.\n", {}, flusi_form, true, true},
      {{"--dry-run"}, "--dry-run PARAMS.ini", "FLUSI's form of run --dry-run (writes FLUSI's 'return' file)", "", {},
       flusi_form, true, true},
      {{"--postprocess", "-p"}, "--postprocess --keyvalues F.h5 | --compare-keys A B | --compare-timeseries A B | --MODE ...",
       "FLUSI's judges and field modes (writes FLUSI's 'return' file)",
       "  --keyvalues, --compare-keys, --compare-timeseries: as wingbeat post keyvalues, compare-keys and\n"
       "  compare-timeseries. --vorticity UX UY UZ OX OY OZ, --vor-abs UX UY UZ OUT, --divergence UX UY UZ OUT,\n"
       "  --time-avg LIST.txt OUT: FLUSI's files (datasets named after the output, single precision).\n", {},
       flusi_form, true, true},
  };
  return table;
}

const Command* find_command(const std::string& first) {
  for (const auto& c : commands())
    for (const auto& name : c.names)
      if (name == first || (name == "PARAMS.ini" && first.find(".ini") != std::string::npos)) return &c;
  return nullptr;
}

std::string command_help(const Command& c) {
  if (c.names.front() == "post") return post_list_help();  // its usage line and every post command
  return std::string("usage: wingbeat ") + c.synopsis + "\n" + c.summary + "\n" + c.details;
}

std::string command_usage_hint(const std::string& name) {
  const Command* c = find_command(name);
  return std::string("usage: wingbeat ") + c->synopsis + "\n(wingbeat help " + c->names.front() + ": its usage)\n";
}

namespace {

std::string usage_text() {
  std::string s = "usage: wingbeat COMMAND [ARGS...]   (in MPI: mpirun -np N wingbeat run PARAMS.ini)\n"
                  "Flapping-insect flow solver: Fourier pseudospectral, penalization, MPI.\n"
                  "commands:\n";
  char line[320];
  bool flusi = false;
  for (const auto& c : commands()) {
    if (c.flusi && !flusi) s += "FLUSI's forms (docs/flusi.md):\n", flusi = true;
    std::snprintf(line, sizeof line, "  %-14s %s\n", c.names.front().c_str(), c.summary);
    s += line;
  }
  return s + "wingbeat help COMMAND (or wingbeat COMMAND --help): a command's usage; wingbeat post --help: post's commands\n";
}

std::vector<std::string> command_names() {
  std::vector<std::string> names;
  for (const auto& c : commands())
    if (c.names.front() != "PARAMS.ini") names.insert(names.end(), c.names.begin(), c.names.end());
  return names;
}

/// Before MPI starts: the message, and the list of commands, on stderr; exit 2.
int usage_error(const std::string& why) {
  if (first_rank_by_environment()) std::fprintf(stderr, "wingbeat: %s\n%s", why.c_str(), usage_text().c_str());
  return 2;
}

int print_help(const Args& args) {
  if (args.size() < 2) {
    if (first_rank_by_environment()) std::printf("%s", usage_text().c_str());
    return 0;
  }
  if (args.size() > 3) return usage_error("help takes a command, and for post a post command");
  const Command* c = find_command(args[1]);
  if (c == nullptr) return usage_error("unknown command '" + args[1] + "'" + did_you_mean(args[1], command_names()));
  if (args.size() == 3) {
    if (c->names.front() != "post") return usage_error("help " + args[1] + " takes no further command");
    return post_front_door({args[2], "--help"});
  }
  if (first_rank_by_environment()) std::printf("%s", command_help(*c).c_str());
  return 0;
}

bool asks_help(const Args& args) {
  for (std::size_t i = 1; i < args.size(); ++i)
    if (args[i] == "--help" || args[i] == "-h") return true;
  return false;
}

/// What is answered before MPI starts: help, a misspelt command or option. The exit code, or -1
/// where the command is to run.
int front_door(const Args& args, const Command& c) {
  if (c.names.front() == "post") return post_front_door(Args(args.begin() + 1, args.end()));
  if (c.handler == print_help || c.handler == print_version) return -1;
  if (asks_help(args)) {
    if (first_rank_by_environment()) std::printf("%s", command_help(c).c_str());
    return 0;
  }
  if (c.flusi) return -1;  // FLUSI's rules for its arguments, in flusi_command_line.cpp
  const std::string bad = unknown_option(args, c.options);
  if (bad.empty()) return -1;
  std::vector<std::string> names;
  for (const auto& o : c.options) names.emplace_back(o.name);
  if (first_rank_by_environment())
    std::fprintf(stderr, "wingbeat %s: unknown option '%s'%s\n%s", args[0].c_str(), bad.c_str(),
                 did_you_mean(bad, names).c_str(), command_usage_hint(args[0]).c_str());
  return 2;
}

}  // namespace

int run_command(const Args& args) {
  const std::string& command = args.at(0);
  RunOptions options;
  try {
    const Options o = parse(args, find_command(command)->options);
    if (o.positional.size() > 1) throw std::invalid_argument("unexpected argument '" + o.positional[1] + "'");
    if (o.positional.empty()) throw std::invalid_argument("no parameter file given");
    options.params = o.positional[0];
    options.strict = o.has("--strict");
    options.dry_run = o.has("--dry-run");
    options.restart = o.text("--restart", "");
    options.replace_outputs = o.has("--force");
    if (o.has("--ranks")) {
      const double r = o.real("--ranks");
      if (r < 1 || r != std::floor(r) || r > 1e6) throw std::invalid_argument("--ranks: allowed a whole number >= 1");
      options.ranks = static_cast<int>(r);
    }
  } catch (const std::invalid_argument& e) {
    if (root()) std::fprintf(stderr, "wingbeat %s: %s\n%s", command.c_str(), e.what(), command_usage_hint(command).c_str());
    return 2;
  }

  try {
    return command == "run" ? run(options) : check(options);
  } catch (const io::InputError& e) {
    if (root()) std::fprintf(stderr, "wingbeat: error in input:\n%s\n", e.what());
    return 2;
  } catch (const io::RunFolderError& e) {
    // Thrown on every rank alike: one message, no abort needed.
    if (root()) std::fprintf(stderr, "wingbeat: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wingbeat: %s\n", e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  return 1;
}

}  // namespace wingbeat::app

int main(int argc, char** argv) {
  using namespace wingbeat::app;
  // Past a file-size limit (ulimit -f, a quota-like limit) a write then fails with EFBIG, which
  // the I/O code reports with the file's name, instead of SIGXFSZ killing the run without a word.
  std::signal(SIGXFSZ, SIG_IGN);
  if (argc < 2) return usage_error("no command given");
  const std::vector<std::string> args(argv + 1, argv + argc);
  const Command* command = find_command(args[0]);
  if (command == nullptr) return usage_error("unknown command '" + args[0] + "'" + did_you_mean(args[0], command_names()));
  // Help and a misspelt option are answered before MPI starts; so is a campaign, which starts
  // runs with mpirun and must not be an MPI process itself (a singleton's environment would
  // leak into its children's mpirun).
  if (const int code = front_door(args, *command); code >= 0) return code;
  if (!command->mpi) return command->handler(args);
  wingbeat::fft::Runtime runtime(&argc, &argv);
  return command->handler(args);
}
