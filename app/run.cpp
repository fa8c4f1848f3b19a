// The run loop: build the layers from the parameters, then step, write, checkpoint.
#include "run.hpp"

#include <mpi.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "fft/runtime.hpp"
#include "fft/transform.hpp"
#include "io/checkpoint.hpp"
#include "io/parameters.hpp"
#include "io/progress.hpp"
#include "io/run_config.hpp"
#include "io/run_estimate.hpp"
#include "io/run_control.hpp"
#include "io/run_folder.hpp"
#include "io/run_outputs.hpp"
#include "operators/dealias.hpp"
#include "operators/diagnostics.hpp"
#include "physics.hpp"
#include "solver/navier_stokes.hpp"

namespace wingbeat::app {

namespace {

bool root() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r == 0;
}

void say(const std::string& line) {
  if (root()) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  }
}

/// The start-up report: warnings, keys not supported yet, the grid, the active terms.
void report_setup(const io::Parameters& p, const grid::Grid& g, const solver::NavierStokes& ns) {
  for (const auto& w : p.warnings()) say("warning: " + w);
  if (!p.not_supported_yet().empty()) {
    say("FLUSI keys not supported yet (read, without effect):");
    for (const auto& k : p.not_supported_yet()) say("  " + k);
  }
  if (!p.ignored().empty()) {
    say("FLUSI keys ignored (they change nothing in Wingbeat; docs/flusi.md):");
    for (const auto& k : p.ignored()) say("  " + k);
  }
  for (const auto& n : p.not_read()) say(n);
  char b[256];
  std::snprintf(b, sizeof b, "grid %d x %d x %d, box %g x %g x %g, %d ranks x %d threads (threads from %s), nu = %g",
                g.n(grid::X), g.n(grid::Y), g.n(grid::Z), g.length(grid::X), g.length(grid::Y),
                g.length(grid::Z), g.ranks(), omp_get_max_threads(), fft::threads_reason().c_str(), ns.parameters().nu);
  say(b);
  say("right-hand side terms:");
  for (const auto& t : ns.term_names()) say("  " + t);
}

/// What the transforms cost to set up and what they prune.
void report_fft(const fft::Transform& fft) {
  char b[400];
  const fft::PrunedTransform* pruned = fft.pruned();
  if (pruned && pruned->prunes()) {
    const auto& box = pruned->box();
    std::snprintf(b, sizeof b, "FFT: pruned 2/3-rule transforms (kx < %d, |my| <= %d, |mz| <= %d), planned in %.2f s",
                  box.kx_count, box.my_max, box.mz_max, fft.planning_seconds());
  } else {
    std::snprintf(b, sizeof b, "FFT: %s transforms, planned in %.2f s", pruned ? "unpruned ([FFT] prune = 0)" : "full",
                  fft.planning_seconds());
  }
  say(b);
  if (!fft.wisdom_file().empty())
    say("FFT wisdom: " + fft.wisdom_file() + (fft.wisdom_read() ? " (read, rewritten)" : " (new)"));
  if (!fft.wisdom_problem().empty()) say("warning: " + fft.wisdom_problem() + " (the run goes on, planning again next time)");
}

/// A time is due when t has reached it (to a relative 1e-9 of the interval).
bool due(double t, double next, double interval) { return t >= next - 1e-9 * interval; }

}  // namespace

std::string estimate_text(const io::RunConfig& c, std::vector<int> ranks) {
  std::sort(ranks.begin(), ranks.end());
  ranks.erase(std::unique(ranks.begin(), ranks.end()), ranks.end());
  std::string text;
  char b[400];
  for (int r : ranks) {
    if (r < 1 || r > c.box.n[2]) continue;
    const io::RunEstimate e = io::estimate_run(c, r);
    std::snprintf(b, sizeof b, "; memory: %.1f MB per rank at %d rank(s) (the largest slab: %ld z planes, %.0f B per point, + %.0f MB)\n",
                  e.bytes_per_rank / 1e6, r, e.largest_slab_planes, io::bytes_per_slab_point(r), io::kBaseBytesPerRank / 1e6);
    text += b;
  }
  const io::RunEstimate e = io::estimate_run(c, 1);
  if (e.dt <= 0) return text + "; time step: not known before the run (no mean flow, no insect, no dt_fixed)\n";
  std::string bound = e.dt_bound;
  if (bound == "CFL") {
    std::snprintf(b, sizeof b, "CFL = %g at max|u| = %g (%s)", c.cfl, e.u_max,
                  c.physics.insects.empty() ? "the mean flow" : "a bee's, measured at R/32");
    bound = b;
  }
  std::snprintf(b, sizeof b, "; time step: dt = %.4g from %s: %.0f steps per unit time (a wing beat at f = 1)", e.dt,
                bound.c_str(), std::ceil(1.0 / e.dt));
  text += b;
  if (e.steps > 0) text += ", about " + std::to_string(static_cast<long>(e.steps)) + " in all";
  return text + "\n";
}

int check(const RunOptions& o) {
  const io::Parameters p = io::Parameters::load(o.params, o.strict);
  const io::RunConfig c = io::RunConfig::from(p);
  const grid::Grid g = io::make_grid(c, p, MPI_COMM_WORLD);
  io::check_initial_condition(c, p, g);
  for (const auto& w : io::resolution_warnings(c)) say("warning: " + w);
  for (const auto& w : p.warnings()) say("warning: " + w);
  for (const auto& k : p.not_supported_yet()) say("not supported yet (no effect): " + k);
  for (const auto& k : p.ignored()) say("ignored (changes nothing in Wingbeat): " + k);
  for (const auto& n : p.not_read()) say(n);
  say(p.effective_ini());
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  std::string estimate = estimate_text(c, {o.ranks > 0 ? o.ranks : size});
  if (!estimate.empty() && estimate.back() == '\n') estimate.pop_back();
  say(estimate);
  say(o.params + ": OK");
  return 0;
}

int run(const RunOptions& o) {
  // Everything that can fail on bad input happens before the first file is written.
  const io::Parameters p = io::Parameters::load(o.params, o.strict);
  const io::RunConfig c = io::RunConfig::from(p);
  const grid::Grid g = io::make_grid(c, p, MPI_COMM_WORLD);
  io::check_initial_condition(c, p, g);
  // Held to the end of the run: from here on this process owns the folder's files.
  const io::RunFolderClaim folder(MPI_COMM_WORLD);
  if (!folder.warning().empty()) say("warning: " + folder.warning());
  std::string restart = o.restart;
  if (!c.backup.empty()) {  // FLUSI's inicond=backup::FILE is --restart FILE
    if (!restart.empty() && restart != c.backup)
      throw io::InputError(p.where("InitialCondition", "inicond") + "names a backup, and --restart names " + restart +
                           ": give one of them");
    restart = c.backup;
  }
  if (restart.empty() && std::filesystem::exists(io::RunOutputs::parameters_used_name())) {
    if (!o.replace_outputs)
      throw io::InputError(std::string(io::RunOutputs::parameters_used_name()) +
                           ": this folder holds an earlier run's outputs, which a new run would replace; "
                           "--restart auto continues that run, --force replaces its outputs, or run in another folder");
    say("note: replacing the outputs of an earlier run in this folder (" +
        std::string(io::RunOutputs::parameters_used_name()) + " is there)");
  }
  if (restart == "auto") {
    std::vector<std::string> skipped;
    restart = io::newest_checkpoint(io::RunOutputs::checkpoint_names(), MPI_COMM_WORLD, &skipped);
    for (const auto& why : skipped) say("--restart auto: " + why);
    if (restart.empty()) throw io::InputError("--restart auto: no complete checkpoint (runtime_backup0.h5 or runtime_backup1.h5) here");
  }

  const fft::Transform fft(g, c.planner, c.wisdom_file, ops::dealias_box(g, c.fluid.dealias), c.prune);
  solver::NavierStokes ns(g, fft, c.fluid);
  const Physics physics = add_physics(c, g, fft, ns);
  io::CheckpointContent resumed;
  if (restart.empty()) {
    fft::VectorField& u = ns.initial_velocity_buffer();
    io::initial_velocity(c, g, fft, u);
    ns.set_velocity(std::move(u));
  } else {
    const double read_start = MPI_Wtime();
    resumed = io::read_checkpoint(restart, ns,
                                  physics.scalars ? physics.scalars->checkpoint_fields() : std::vector<io::CheckpointField>{});
    // Every term with state of its own (the penalization's backward differences, a free
    // body's STATE and history) continues from the checkpoint's layers.
    try {
      ns.restore_term_states(resumed.layers);
    } catch (const std::invalid_argument& e) {
      throw io::InputError(restart + ": " + e.what());
    }
    char read_time[64];
    std::snprintf(read_time, sizeof read_time, " (read in %.2f s)", MPI_Wtime() - read_start);
    say("restarting from " + restart + " at step " + std::to_string(ns.step_count()) + ", t = " +
        std::to_string(ns.time()) + read_time);
  }
  report_setup(p, g, ns);
  report_fft(fft);
  if (physics.mask) {
    double held[2] = {0.0, static_cast<double>(physics.mask->bytes())};
    for (const auto& r : physics.mask->regions()) held[0] += static_cast<double>(r.size());
    MPI_Allreduce(MPI_IN_PLACE, held, 2, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    char b[300];
    std::snprintf(b, sizeof b, "mask store: %zu region(s), %.0f points, %.2f MB (full chi + u_s arrays: %.2f MB)",
                  physics.mask->regions().size(), held[0], held[1] / 1e6, 4.0 * 8.0 * static_cast<double>(g.points()) / 1e6);
    say(b);
    // Regions that meet (an insect over the inlet layer, insects close together): FLUSI's max rule
    // decides at the points both fill (counted as drawn at start-up).
    for (penal::RegionOverlap o : physics.mask->overlaps()) {
      long n[2] = {o.shared, o.solid_in_both};
      MPI_Allreduce(MPI_IN_PLACE, n, 2, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
      std::snprintf(b, sizeof b, "mask regions '%s' and '%s' share %ld points, %ld with chi > 0 in both (the larger chi "
                    "takes them: FLUSI's max rule)", o.first.c_str(), o.second.c_str(), n[0], n[1]);
      say(b);
    }
  }

  io::RunOutputs out(c, p.effective_ini(), g, fft, !restart.empty(), ns.time(), physics.mask.get(),
                     physics.penalization);
  if (!restart.empty()) {
    out.schedule() = resumed.schedule;
    out.continue_after_checkpoint(restart);
  }
  out.set_insects({physics.insect_terms.begin(), physics.insect_terms.end()}, !restart.empty(), ns.time(), o.dry_run);
  if (!o.dry_run) out.set_scalars(physics.scalars, !restart.empty(), ns.time());  // FLUSI's dry run has no scalar
  if (o.dry_run) {
    // FLUSI's --dry-run: the solids at t = 0, tsave, 2 tsave, ... Tmax; no fluid.
    if (!physics.mask) throw io::InputError(o.params + ": --dry-run draws solids, and this case has none (iPenalization=0)");
    const long snapshots = static_cast<long>(std::floor(c.tmax / c.saving.tsave + 1e-9));
    for (long k = 0; k <= snapshots; ++k) {
      const double t = k * c.saving.tsave;
      for (auto* insect : physics.insect_terms) insect->before_rhs(t);
      out.write_solid_snapshot(t, c.saving.naming_by_time ? std::lround(1000.0 * t) : k);
      say("dry run: solids drawn at t = " + std::to_string(t));
    }
    out.flush();
    return 0;
  }
  io::set_checkpoint_kill_from_environment();
  io::RunControl control(MPI_COMM_WORLD, c.saving.wtimemax_hours);
  io::Timers timers;
  const auto rule = c.dt_rule();
  const double t0 = ns.time(), wall0 = MPI_Wtime();
  const long step0 = ns.step_count();
  double last_checkpoint_wall = wall0, last_step_seconds = 0.0;
  long last_checkpoint_step = -1;
  solver::StepInfo last;

  // The .t rows (every tintegral and every itdrag steps, as FLUSI) and the snapshots describe
  // the state at the current time: its right-hand side is prepared first (masks drawn, loads
  // integrated), and the next step uses it, so this costs no extra evaluation.
  double prepared_seconds = 0.0;  // spent preparing; counted in the next step's time
  // Per-term timers: each term's share of the right-hand sides, under the first word of its name.
  std::vector<std::string> term_labels;
  const auto names = ns.term_names();
  for (std::size_t k = 1; k < names.size(); ++k)  // names[0] is the nonlinear term, not an added one
    term_labels.push_back("step/terms/" + names[k].substr(0, names[k].find_first_of(" :")));
  std::vector<double> term_seconds_before;
  auto write_due_outputs = [&](bool at_start) {
    auto& s = out.schedule();
    // FLUSI's time_for_output: also at the final time Tmax, whether or not it is on the interval.
    const bool at_end = !at_start && ns.time() >= c.tmax - 1e-12 * std::max(1.0, c.tmax);
    const bool by_time = due(ns.time(), s.next_series, c.saving.tintegral) || at_end;
    const bool by_steps = !at_start && ns.step_count() % c.saving.itdrag == 0;
    const bool snapshot = ns.time() >= c.saving.tsave_first && (due(ns.time(), s.next_snapshot, c.saving.tsave) || at_end);
    // FLUSI's AB2_rigid_solid integrates the loads for the body every step and writes them
    // (forces*.t, rigidsolidsolver.t) every step; the other series keep their interval.
    const bool loads = by_time || by_steps || c.physics.free_flight();
    if (loads || snapshot) {
      const double tp = MPI_Wtime();
      ns.prepare_rhs();
      prepared_seconds = MPI_Wtime() - tp;
    }
    const double t1 = MPI_Wtime();
    if (!at_start) out.write_kinetic_energy(ns);  // every step, as FLUSI's ekin.t
    if (by_time || by_steps) out.write_series(ns, last, last_step_seconds);
    if (loads) out.write_loads(by_time || by_steps);  // nothing without solids
    while (due(ns.time(), s.next_series, c.saving.tintegral)) s.next_series += c.saving.tintegral;
    if (snapshot) {
      out.write_snapshot(ns);
      while (due(ns.time(), s.next_snapshot, c.saving.tsave)) s.next_snapshot += c.saving.tsave;
    }
    if (ns.step_count() % c.saving.it_flush == 0) out.flush();
    if (ns.step_count() > step0 + 2) timers.add("output", MPI_Wtime() - t1);
  };
  auto log_progress = [&] {
    const double e = ops::kinetic_energy(g, ns.velocity_hat()), div = out.max_divergence(ns);
    say(io::progress_line({ns.step_count(), ns.time(), last.dt, last.cfl, e, div, MPI_Wtime() - wall0}, t0,
                          c.tmax, step0, c.nt));
  };
  auto checkpoint = [&](const std::string& why) {
    if (!c.saving.backups) return;
    const double t1 = MPI_Wtime();
    const std::string file = out.write_checkpoint(ns);
    last_checkpoint_wall = MPI_Wtime();
    last_checkpoint_step = ns.step_count();
    timers.add("checkpoint", last_checkpoint_wall - t1);
    say("checkpoint " + file + " (" + why + ") at step " + std::to_string(ns.step_count()) + ", t = " +
        std::to_string(ns.time()));
  };

  if (restart.empty()) write_due_outputs(true);
  log_progress();
  int exit_code = 0;
  while (ns.time() < c.tmax - 1e-12 * std::max(1.0, c.tmax) && (c.nt == 0 || ns.step_count() < c.nt)) {
    const io::StopReason stop = control.poll();
    if (stop != io::StopReason::none) {
      checkpoint("stop requested: " + io::RunControl::describe(stop));
      if (stop == io::StopReason::control_file) control.acknowledge_control_file();
      say("stopped cleanly; continue with: wingbeat run " + o.params + " --restart auto");
      out.flush();
      return 0;
    }
    const double t1 = MPI_Wtime();
    out.before_step(ns.time());
    const solver::StepInfo info = ns.step(rule);
    out.after_step(ns.last_stage_time());
    last_step_seconds = MPI_Wtime() - t1 + prepared_seconds;
    prepared_seconds = 0.0;
    if (info.status != solver::StepStatus::ok) {
      char b[256];
      std::snprintf(b, sizeof b, "error: %s at step %ld, t = %.9g (dt = %.3e, max|u| = %.6g, CFL = %.3g)",
                    info.status == solver::StepStatus::cfl_exceeded ? "CFL number above 1" : "non-finite velocity",
                    ns.step_count() + 1, ns.time(), info.dt, info.umax, info.cfl);
      say(b);
      checkpoint("last good state before the failure");
      exit_code = 3;
      break;
    }
    last = info;
    if (ns.step_count() > step0 + 2) {  // warm-up excluded
      timers.add("step", last_step_seconds);
      timers.add("step/fft", info.timings.fft);
      timers.add("step/nonlinear", info.timings.nonlinear);
      timers.add("step/update", info.timings.update);
      timers.add("step/terms", info.timings.terms);
      const auto& spent = ns.term_seconds();
      for (std::size_t k = 0; k < spent.size() && k < term_labels.size(); ++k)
        timers.add(term_labels[k], spent[k] - (k < term_seconds_before.size() ? term_seconds_before[k] : 0.0));
    }
    term_seconds_before = ns.term_seconds();
    write_due_outputs(false);
    if (ns.step_count() % c.saving.it_log == 0) log_progress();
    const bool by_steps = c.saving.it_checkpoint > 0 && ns.step_count() % c.saving.it_checkpoint == 0;
    const bool by_wall = c.saving.truntime_hours > 0 && MPI_Wtime() - last_checkpoint_wall > 3600 * c.saving.truntime_hours;
    if (by_steps || by_wall) checkpoint(by_steps ? "every it_checkpoint steps" : "every truntime hours");
  }
  if (exit_code == 0) {
    if (ns.step_count() % c.saving.it_log != 0) log_progress();
    if (last_checkpoint_step != ns.step_count()) checkpoint("end of run");
  }
  out.flush();
  const double loop = MPI_Wtime() - wall0;
  const std::string table = timers.report(MPI_COMM_WORLD, static_cast<double>(g.points()),
                                          ns.step_count() - step0, loop, omp_get_max_threads());
  if (root()) std::printf("%s", table.c_str());
  say(io::peak_memory_line(MPI_COMM_WORLD, static_cast<double>(g.z_count()) * g.n(grid::Y) * g.n(grid::X)));
  say("done: " + std::to_string(ns.step_count() - step0) + " steps in " + io::hms(loop) +
      "; outputs in the current folder (*.t, *_NNNNNN.h5, fields.xmf, runtime_backup*.h5)");
  return exit_code;
}

}  // namespace wingbeat::app
