// wingbeat: flapping-insect flow solver (Fourier pseudospectral, penalization, MPI).
// One table names every command, Wingbeat's and FLUSI's forms alike: its usage text and its
// dispatch come from it.
#include <mpi.h>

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
#include "post.hpp"
#include "post_campaign.hpp"
#include "post_fields.hpp"
#include "post_run.hpp"
#include "post_turbulence.hpp"
#include "run.hpp"

namespace wingbeat::app {

namespace {

using Args = std::vector<std::string>;

int usage_error(const std::string& why);

int print_schema(const Args&) {
  if (root()) std::printf("%s", io::schema_markdown().c_str());
  return 0;
}

int print_version(const Args&) {
  if (root()) std::printf("wingbeat %s\n", WINGBEAT_VERSION);
  return 0;
}

int print_usage(const Args&);

struct Command {
  std::vector<std::string> names;  ///< what argv[1] is; "PARAMS.ini" stands for any *.ini
  const char* usage;
  int (*handler)(const Args& args);  ///< args: argv[1..]
};

int flusi_form(const Args& args) { return flusi_command(args); }
int post_form(const Args& args) { return post_command(Args(args.begin() + 1, args.end())); }

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {{"run"}, "run PARAMS.ini [--strict] [--restart FILE|auto] [--dry-run]   a case (mpirun -np N ...)", run_command},
      {{"check"}, "check PARAMS.ini [--strict]     validate and print the effective parameters", run_command},
      {{"schema"}, "schema                          the parameter table (Markdown)", print_schema},
      {{"post"},
       "post cycle-average FILE.t [--period T] [--t0 T] [--out OUT.t]   per-wing-beat means of forces.t\n"
       "       wingbeat post bee-units [--rho KG_M3]    the bee's mass, inertia, gravity as FLUSI keys\n"
       "       wingbeat post hit-plan | turbulence | upsample ...   the turbulence chain (docs/usage.md)\n"
       "       wingbeat post pressure PARAMS.ini UX.h5 | --checkpoint FILE   p with the run's right-hand side\n"
       "       wingbeat post to-body-frame PARAMS.ini FIELD.h5 [--checkpoint FILE]   a field in the body frame\n"
       "       wingbeat post campaign-stats DIR [--beats FIRST LAST]   ensemble statistics (docs/campaigns.md)\n"
       "       wingbeat post vorticity | vorabs | q-criterion | divergence | stats | difference | time-average |\n"
       "                     spectrum | keyvalues | compare-keys | compare-timeseries ...   fields (docs/usage.md)",
       post_form},
      {{"campaign"}, "campaign CAMPAIGN.ini [--dry-run]   ensembles: precursors, realizations, statistics", nullptr},
      {{"--help", "-h"}, "--help | --version", print_usage},
      {{"--version"}, nullptr, print_version},
      // FLUSI's forms (docs/flusi.md): a `flusi` link to wingbeat runs FLUSI's scripts unchanged.
      {{"PARAMS.ini"}, "PARAMS.ini                      FLUSI's form of run (writes FLUSI's 'return' file)", flusi_form},
      {{"--dry-run"}, "--dry-run PARAMS.ini            FLUSI's form of run --dry-run", flusi_form},
      {{"--postprocess", "-p"},
       "--postprocess --keyvalues F.h5 | --compare-keys A B | --compare-timeseries A B   FLUSI's judges", flusi_form},
  };
  return table;
}

std::string usage_text() {
  std::string u;
  for (const auto& c : commands())
    if (c.usage) u += std::string(u.empty() ? "usage: " : "       ") + "wingbeat " + c.usage + "\n";
  return u + "Run with MPI as: mpirun -np N wingbeat run PARAMS.ini\n";
}

int print_usage(const Args&) {
  if (root()) std::printf("%s", usage_text().c_str());
  return 0;
}

int usage_error(const std::string& why) {
  if (root()) std::fprintf(stderr, "wingbeat: %s\n%s", why.c_str(), usage_text().c_str());
  return 2;
}

const Command* find_command(const std::string& first) {
  for (const auto& c : commands())
    for (const auto& name : c.names)
      if (name == first || (name == "PARAMS.ini" && first.find(".ini") != std::string::npos)) return &c;
  return nullptr;
}

}  // namespace

int post_command(const Args& post_args) {
  if (is_turbulence_post(post_args)) return post_turbulence(post_args);
  if (is_field_post(post_args)) return post_fields(post_args);
  if (is_run_post(post_args)) return post_run(post_args);
  const bool campaign = !post_args.empty() && post_args[0] == "campaign-stats";
  int code = 0;
  if (root()) code = campaign ? post_campaign(post_args) : post(post_args);
  MPI_Bcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return code;
}

int run_command(const Args& args) {
  const std::string& command = args.at(0);
  RunOptions options;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--strict") options.strict = true;
    else if (a == "--dry-run" && command == "run") options.dry_run = true;
    else if (a == "--restart" && command == "run" && i + 1 < args.size()) options.restart = args[++i];
    else if (!a.empty() && a[0] != '-' && options.params.empty()) options.params = a;
    else return usage_error("unexpected argument '" + a + "'");
  }
  if (options.params.empty()) return usage_error("no parameter file given");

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
  // Past a file-size limit (ulimit -f, a quota-like limit) a write then fails with EFBIG, which
  // the I/O code reports with the file's name, instead of SIGXFSZ killing the run without a word.
  std::signal(SIGXFSZ, SIG_IGN);
  // A campaign starts runs with mpirun; it must not be an MPI process itself (a singleton's
  // environment would leak into its children's mpirun).
  if (argc >= 2 && std::string(argv[1]) == "campaign") return wingbeat::app::campaign_command(argc, argv);
  wingbeat::fft::Runtime runtime(&argc, &argv);
  if (argc < 2) return wingbeat::app::usage_error("no command given");
  const std::vector<std::string> args(argv + 1, argv + argc);
  const auto* command = wingbeat::app::find_command(args[0]);
  if (command == nullptr || command->handler == nullptr)
    return wingbeat::app::usage_error("unknown command '" + args[0] + "'");
  return command->handler(args);
}
