// The Slurm launcher of `wingbeat campaign`: a job array per kind of task (precursors, then the
// runs, which wait for them) and a statistics job that waits for both. Each array task runs
// `wingbeat campaign FILE --task ID`, so Slurm schedules and the tasks themselves resume.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "campaign_process.hpp"
#include "campaign_task.hpp"

namespace wingbeat::app {

namespace fs = std::filesystem;
using campaign::Task;

namespace {

struct Array {
  std::string name;
  std::vector<const Task*> tasks;
  int ranks = 1;
};

std::string header(const campaign::CampaignConfig& c, const std::string& name, int ranks, const fs::path& logs) {
  std::string h = "#!/bin/bash\n# written by `wingbeat campaign " + c.file + "` (docs/guide/campaigns.md)\n#SBATCH --job-name=" +
                  name + "\n#SBATCH --ntasks=" + std::to_string(ranks) + "\n#SBATCH --output=" + (logs / "%x_%A_%a.out").string() + "\n";
  if (!c.launcher.partition.empty()) h += "#SBATCH --partition=" + c.launcher.partition + "\n";
  if (!c.launcher.account.empty()) h += "#SBATCH --account=" + c.launcher.account + "\n";
  if (!c.launcher.time_limit.empty()) h += "#SBATCH --time=" + c.launcher.time_limit + "\n";
  for (const auto& o : split_words(c.launcher.sbatch_options)) h += "#SBATCH " + o + "\n";
  return h;
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + p.string());
  fs::permissions(p, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
}

/// sbatch --parsable: the job's id, or "" (its message printed).
std::string submit(const std::vector<std::string>& argv) {
  int code = 0;
  std::string out = capture_command(argv, code);
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  if (code != 0 || out.empty()) {
    std::printf("sbatch failed (exit %d): %s\n", code, out.c_str());
    return "";
  }
  return out.substr(0, out.find(';'));  // "ID" or "ID;cluster"
}

}  // namespace

int submit_slurm(const campaign::CampaignConfig& c, const campaign::CampaignPlan& plan, bool dry_run) {
  const fs::path dir = fs::path(c.folder) / "slurm";
  const fs::path logs = dir / "logs";
  fs::create_directories(logs);
  Array pre{"precursors", {}, 1}, runs{"runs", {}, c.ranks_per_run};
  for (const auto& t : plan.tasks) {
    if (task_status(t).done) continue;
    Array& a = t.kind == campaign::TaskKind::precursor ? pre : runs;
    a.tasks.push_back(&t);
    a.ranks = t.ranks;
  }
  const std::string self = self_executable();
  const std::string base_name = "wb-" + fs::path(c.folder).filename().string();
  std::vector<std::string> scripts;
  for (const Array* a : {&pre, &runs}) {
    if (a->tasks.empty()) continue;
    std::string list;
    for (const Task* t : a->tasks) list += t->id + "\n";
    write_file(dir / (a->name + ".txt"), list);
    const std::string script = header(c, base_name + "-" + a->name, a->ranks, logs) + "#SBATCH --array=0-" +
                               std::to_string(a->tasks.size() - 1) + "\nid=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" " +
                               (dir / (a->name + ".txt")).string() + ")\nexec " + self + " campaign " + c.file +
                               " --task \"$id\"\n";
    write_file(dir / (a->name + ".sh"), script);
    scripts.push_back(a->name);
  }
  write_file(dir / "stats.sh", header(c, base_name + "-stats", 1, logs) + "exec " + self + " campaign " + c.file + " --stats\n");
  std::printf("slurm: %zu precursor task(s), %zu run task(s) to submit; scripts in %s\n", pre.tasks.size(),
              runs.tasks.size(), dir.c_str());
  if (dry_run) {
    for (const auto& s : scripts) std::printf("would submit: sbatch %s\n", (dir / (s + ".sh")).c_str());
    std::printf("would submit: sbatch --dependency=afterany:... %s\n", (dir / "stats.sh").c_str());
    return 0;
  }
  // afterany, not afterok: a run whose precursor failed starts, says so, and fails on its own;
  // the statistics count what finished.
  std::string pre_job, run_job, after;
  if (!pre.tasks.empty() && (pre_job = submit({"sbatch", "--parsable", (dir / "precursors.sh").string()})).empty()) return 1;
  if (!runs.tasks.empty()) {
    std::vector<std::string> argv{"sbatch", "--parsable"};
    if (!pre_job.empty()) argv.push_back("--dependency=afterany:" + pre_job);
    argv.push_back((dir / "runs.sh").string());
    if ((run_job = submit(argv)).empty()) return 1;
  }
  for (const auto& j : {pre_job, run_job})
    if (!j.empty()) after += (after.empty() ? "" : ":") + j;
  std::vector<std::string> argv{"sbatch", "--parsable"};
  if (!after.empty()) argv.push_back("--dependency=afterany:" + after);
  argv.push_back((dir / "stats.sh").string());
  const std::string stats_job = submit(argv);
  if (stats_job.empty()) return 1;
  std::ofstream(dir / "jobs.txt", std::ios::app) << "precursors=" << pre_job << " runs=" << run_job << " stats=" << stats_job << "\n";
  std::printf("slurm: submitted precursors %s, runs %s, statistics %s (job ids also in %s)\n",
              pre_job.empty() ? "-" : pre_job.c_str(), run_job.empty() ? "-" : run_job.c_str(), stats_job.c_str(),
              (dir / "jobs.txt").c_str());
  return 0;
}

}  // namespace wingbeat::app
