// wingbeat: flapping-insect flow solver (Fourier pseudospectral, penalization, MPI).
#include <mpi.h>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "fft/runtime.hpp"
#include "io/ini_file.hpp"
#include "io/run_folder.hpp"
#include "io/schema.hpp"
#include "campaign_task.hpp"
#include "command_line.hpp"
#include "post.hpp"
#include "post_campaign.hpp"
#include "post_fields.hpp"
#include "post_run.hpp"
#include "post_turbulence.hpp"
#include "run.hpp"

namespace {

const char* kUsage =
    "usage: wingbeat run PARAMS.ini [--strict] [--restart FILE|auto] [--dry-run]\n"
    "       wingbeat check PARAMS.ini [--strict]     validate and print the effective parameters\n"
    "       wingbeat schema                          the parameter table (Markdown)\n"
    "       wingbeat post cycle-average FILE.t [--period T] [--t0 T] [--out OUT.t]\n"
    "                                                per-wing-beat means of forces.t, normalized\n"
    "       wingbeat campaign CAMPAIGN.ini [--dry-run]   ensembles: precursors, realizations, statistics\n"
    "       wingbeat post bee-units [--rho KG_M3]    the bee's mass, inertia, gravity as FLUSI keys\n"
    "       wingbeat post hit-plan | turbulence | upsample ...   the turbulence chain (docs/usage.md)\n"
    "       wingbeat post pressure PARAMS.ini UX.h5 | --checkpoint FILE   p with the run's right-hand side\n"
    "       wingbeat post to-body-frame PARAMS.ini FIELD.h5 [--checkpoint FILE]   a field in the body frame\n"
    "       wingbeat post campaign-stats DIR [--beats FIRST LAST]   ensemble statistics (docs/campaigns.md)\n"
    "       wingbeat post vorticity | vorabs | q-criterion | divergence | stats | difference | time-average |\n"
    "                     spectrum | keyvalues | compare-keys | compare-timeseries ...   fields (docs/usage.md)\n"
    "       wingbeat --help | --version\n"
    "Run with MPI as: mpirun -np N wingbeat run PARAMS.ini\n";

using wingbeat::app::root;

int usage_error(const std::string& why) {
  if (root()) std::fprintf(stderr, "wingbeat: %s\n%s", why.c_str(), kUsage);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  // Past a file-size limit (ulimit -f, a quota-like limit) a write then fails with EFBIG, which
  // the I/O code reports with the file's name, instead of SIGXFSZ killing the run without a word.
  std::signal(SIGXFSZ, SIG_IGN);
  // A campaign starts runs with mpirun; it must not be an MPI process itself (a singleton's
  // environment would leak into its children's mpirun).
  if (argc >= 2 && std::string(argv[1]) == "campaign") return wingbeat::app::campaign_command(argc, argv);
  wingbeat::fft::Runtime runtime(&argc, &argv);
  if (argc < 2) return usage_error("no command given");
  const std::string command = argv[1];
  if (command == "--help" || command == "-h") {
    if (root()) std::printf("%s", kUsage);
    return 0;
  }
  if (command == "--version") {
    if (root()) std::printf("wingbeat %s\n", WINGBEAT_VERSION);
    return 0;
  }
  if (command == "schema") {
    if (root()) std::printf("%s", wingbeat::io::schema_markdown().c_str());
    return 0;
  }
  if (command == "post") {
    const std::vector<std::string> post_args(argv + 2, argv + argc);
    if (wingbeat::app::is_turbulence_post(post_args)) return wingbeat::app::post_turbulence(post_args);
    if (wingbeat::app::is_field_post(post_args)) return wingbeat::app::post_fields(post_args);
    if (wingbeat::app::is_run_post(post_args)) return wingbeat::app::post_run(post_args);
    const bool campaign = !post_args.empty() && post_args[0] == "campaign-stats";
    int code = 0;
    if (root()) code = campaign ? wingbeat::app::post_campaign(post_args) : wingbeat::app::post(post_args);
    MPI_Bcast(&code, 1, MPI_INT, 0, MPI_COMM_WORLD);
    return code;
  }
  if (command != "run" && command != "check") return usage_error("unknown command '" + command + "'");

  wingbeat::app::RunOptions options;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--strict") options.strict = true;
    else if (a == "--dry-run" && command == "run") options.dry_run = true;
    else if (a == "--restart" && command == "run" && i + 1 < argc) options.restart = argv[++i];
    else if (!a.empty() && a[0] != '-' && options.params.empty()) options.params = a;
    else return usage_error("unexpected argument '" + a + "'");
  }
  if (options.params.empty()) return usage_error("no parameter file given");

  try {
    return command == "run" ? wingbeat::app::run(options) : wingbeat::app::check(options);
  } catch (const wingbeat::io::InputError& e) {
    if (root()) std::fprintf(stderr, "wingbeat: error in input:\n%s\n", e.what());
    return 2;
  } catch (const wingbeat::io::RunFolderError& e) {
    // Thrown on every rank alike: one message, no abort needed.
    if (root()) std::fprintf(stderr, "wingbeat: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wingbeat: %s\n", e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  return 1;
}
