// `wingbeat campaign CAMPAIGN.ini`: plans a campaign, shows its cost, runs what has not finished
// (the local launcher: a few processes) or submits it to Slurm, then writes its statistics.
// It holds no numerics: the runs are `wingbeat run`, the statistics `wingbeat post campaign-stats`.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "campaign/campaign_plan.hpp"
#include "campaign_process.hpp"
#include "campaign_task.hpp"
#include "commands.hpp"
#include "io/atomic_file.hpp"
#include "io/ini_file.hpp"

namespace wingbeat::app {

namespace fs = std::filesystem;
using campaign::CampaignConfig;
using campaign::CampaignPlan;
using campaign::Task;

namespace {

std::string kind_name(const Task& t) {
  switch (t.kind) {
    case campaign::TaskKind::precursor: return "HIT precursor";
    case campaign::TaskKind::realization: return "realization";
    case campaign::TaskKind::laminar: return "laminar reference";
  }
  return "?";
}

void print_plan(const CampaignConfig& c, const CampaignPlan& plan) {
  std::printf("campaign %s -> %s\n", c.file.c_str(), c.folder.c_str());
  std::printf("base %s (%s flight), grid %ld x %ld x %ld, %g beats, %d realization(s) per state, %d rank(s) per run, "
              "launcher %s\n", c.base.path.c_str(), c.flight.c_str(), c.base.n[0], c.base.n[1], c.base.n[2], c.beats,
              c.realizations, c.ranks_per_run, c.launcher.type.c_str());
  for (const auto& s : c.states)
    std::printf("state %-10s series %s  I = %-5g Lambda = %-5g R  %s\n", s.name.c_str(), s.series.c_str(), s.intensity,
                s.integral, s.fields.empty() ? "(its own precursor)" : ("fields of " + s.fields).c_str());
  for (const auto& n : plan.notes) std::printf("note: %s\n", n.c_str());
  std::printf("%-22s %-18s %5s %16s %10s %11s  %s\n", "task", "kind", "ranks", "grid", "steps~", "core-h~", "status");
  double left = 0.0, spent = 0.0;
  int finished = 0;
  for (const auto& t : plan.tasks) {
    const TaskStatus s = task_status(t);
    char grid[64];
    std::snprintf(grid, sizeof grid, "%ldx%ldx%ld", t.n[0], t.n[1], t.n[2]);
    std::string status = s.done ? "done (" + std::to_string(s.core_hours).substr(0, 8) + " core-h)"
                         : s.failed ? "failed: " + s.detail.substr(0, s.detail.find('\n'))
                         : s.checkpoint ? "interrupted: resumes from its checkpoint"
                                        : "to run";
    std::printf("%-22s %-18s %5d %16s %10.0f %11.4g  %s\n", t.id.c_str(), kind_name(t).c_str(), t.ranks, grid, t.steps,
                t.core_hours, status.c_str());
    if (s.done) ++finished, spent += s.core_hours;
    else left += t.core_hours;
  }
  std::printf("%zu task(s), %d finished (%.4g core-hours measured); estimated %.4g core-hours for the %zu left, "
              "%.4g for the whole campaign\n", plan.tasks.size(), finished, spent, left, plan.tasks.size() - finished,
              plan.core_hours);
  std::printf("(estimates: steps from the CFL rule with max|u| = %g R f + %g I u_inf (runs), %g u_rms (precursors); "
              "%.3g and %.3g core-s per point and step, measured: docs/results/campaigns.md)\n", c.cost.run_u_max,
              c.cost.inflow_factor, c.cost.precursor_u_max, c.cost.run, c.cost.precursor);
}

/// The local launcher: every task whose precursor has finished, `runs_at_once` at a time, each a
/// child `wingbeat campaign FILE --task ID`; a failed task stops only the tasks that wait for it.
int run_local(const CampaignConfig& c, const CampaignPlan& plan) {
  enum class State { waiting, running, done, failed, skipped };
  std::vector<State> state(plan.tasks.size(), State::waiting);
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < plan.tasks.size(); ++i) {
    index[plan.tasks[i].id] = i;
    if (task_status(plan.tasks[i]).done) state[i] = State::done;
  }
  std::map<pid_t, std::size_t> running;
  for (;;) {
    for (std::size_t i = 0; i < plan.tasks.size() && static_cast<int>(running.size()) < c.launcher.runs_at_once; ++i) {
      if (state[i] != State::waiting) continue;
      const Task& t = plan.tasks[i];
      if (!t.depends_on.empty()) {
        const State dep = state[index.at(t.depends_on)];
        if (dep == State::failed || dep == State::skipped) {
          state[i] = State::skipped;
          std::printf("task %s: not started: %s failed\n", t.id.c_str(), t.depends_on.c_str());
          continue;
        }
        if (dep != State::done) continue;
      }
      std::fflush(stdout);
      running[spawn({self_executable(), "campaign", c.file, "--task", t.id}, "", "")] = i;
      state[i] = State::running;
    }
    if (running.empty()) break;
    int code = 0;
    const pid_t pid = wait_child(-1, code);
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    state[it->second] = code == 0 ? State::done : State::failed;
    running.erase(it);
  }
  int failed = 0, skipped = 0;
  for (std::size_t i = 0; i < plan.tasks.size(); ++i) {
    if (state[i] == State::failed)
      ++failed, std::printf("failed: %s (log %s/run.log)\n", plan.tasks[i].id.c_str(), plan.tasks[i].folder.c_str());
    if (state[i] == State::skipped) ++skipped;
  }
  std::printf("campaign: %zu task(s), %d failed, %d not started for a failed precursor\n", plan.tasks.size(), failed, skipped);
  const int stats = execute_stats(c);
  return failed + skipped > 0 ? 1 : stats;
}

}  // namespace

int campaign_command(const std::vector<std::string>& args) {
  std::string file, task;
  bool dry_run = false, stats_only = false;
  try {
    const Options o = parse(args, find_command("campaign")->options);
    if (o.positional.size() > 1) throw std::invalid_argument("unexpected argument '" + o.positional[1] + "'");
    if (o.positional.empty()) throw std::invalid_argument("no campaign file given");
    file = o.positional[0];
    task = o.text("--task", "");
    dry_run = o.has("--dry-run");
    stats_only = o.has("--stats");
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "wingbeat campaign: %s\n%s", e.what(), command_usage_hint("campaign").c_str());
    return 2;
  }
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines in order with the children's
  (void)self_executable();                    // the program's path, before anything can replace it
  // Every mpirun a campaign starts loads hwloc, whose GL plugin opens the X displays :0 to :9 to
  // look for GPUs; an X server that exits during that probe (a desktop session ending) kills the
  // task with "X connection to :0 broken". Runs need no GPU, so the probe is off unless the user
  // set HWLOC_COMPONENTS.
  setenv("HWLOC_COMPONENTS", "-gl", 0);
  try {
    const CampaignConfig c = campaign::read_campaign(file);
    const CampaignPlan plan = campaign::plan_campaign(c);
    if (stats_only || task == "stats") return execute_stats(c);
    if (!task.empty()) {
      for (const auto& t : plan.tasks)
        if (t.id == task) return execute_task(c, plan, t);
      std::fprintf(stderr, "wingbeat campaign: %s has no task '%s'\n", file.c_str(), task.c_str());
      return 2;
    }
    print_plan(c, plan);
    if (!dry_run) {
      fs::create_directories(c.folder);
      io::write_file_atomically((fs::path(c.folder) / campaign::kStatisticsFile).string(), campaign::statistics_file_text(c));
    }
    if (c.launcher.type == "slurm") return submit_slurm(c, plan, dry_run);
    if (dry_run) return 0;
    return run_local(c, plan);
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "wingbeat campaign: error in input:\n%s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "wingbeat campaign: %s: %s\n", file.c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wingbeat campaign: %s\n", e.what());
    return 1;
  }
}

}  // namespace wingbeat::app
