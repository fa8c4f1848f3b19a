// The tasks of `wingbeat campaign`: folders, parameter files, inflow fields, the run, markers.
#include "campaign_task.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <thread>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "campaign_process.hpp"
#include "io/atomic_file.hpp"
#include "io/ini_edit.hpp"
#include "post/cycle_average.hpp"
#include "post/ensemble.hpp"

namespace wingbeat::app {

namespace fs = std::filesystem;
using campaign::Task;
using campaign::TaskKind;

namespace {

constexpr const char* kDone = "campaign_done.txt";
constexpr const char* kFailed = "campaign_failed.txt";
constexpr const char* kLog = "run.log";

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string now_text() {
  const std::time_t t = std::time(nullptr);
  char b[64];
  std::strftime(b, sizeof b, "%Y-%m-%d %H:%M:%S", std::localtime(&t));
  return b;
}

std::string last_lines(const fs::path& log, int count) {
  std::ifstream in(log);
  std::vector<std::string> lines;
  std::string l;
  while (std::getline(in, l)) lines.push_back(l);
  std::string out;
  for (std::size_t i = lines.size() > static_cast<std::size_t>(count) ? lines.size() - count : 0; i < lines.size(); ++i)
    out += "    " + lines[i] + "\n";
  return out;
}

std::vector<std::string> mpi_command(const campaign::CampaignConfig& c, int ranks) {
  std::string line = c.launcher.mpirun;
  const std::string key = "{ranks}";
  for (auto at = line.find(key); at != std::string::npos; at = line.find(key)) line.replace(at, key.size(), std::to_string(ranks));
  return split_words(line);
}

const Task* find_task(const campaign::CampaignPlan& plan, const std::string& id) {
  for (const auto& t : plan.tasks)
    if (t.id == id) return &t;
  return nullptr;
}

/// The ux field a realization takes (its uy, uz beside), or "" if its precursor saved too few.
std::string inflow_field(const Task& t) {
  const auto fields = campaign::precursor_fields(t.field_folder);
  return static_cast<int>(fields.size()) > t.field_index ? fields[static_cast<std::size_t>(t.field_index)] : "";
}

/// u_rms of a precursor field at its save time, from the precursor's own turbulence.t (linear
/// between its rows); 0 where that series is absent (fields given from elsewhere without it).
double field_u_rms(const fs::path& ux) {
  const fs::path series = ux.parent_path() / "turbulence.t";
  if (!fs::exists(series)) return 0.0;
  const double t = std::stod(ux.filename().string().substr(3, 6)) / 1000.0;  // ux_NNNNNN.h5: NNNNNN = 1000 t
  const post::TimeSeries s = post::read_time_series(series.string());
  if (s.rows.size() < 2) return 0.0;
  // The last save is the run's end, which can fall between two rows of the series (written
  // every tintegral): within one row interval the last row stands for it.
  const double last = s.rows.back()[0], spacing = last - s.rows[s.rows.size() - 2][0];
  const double at = t > last && t <= last + 1.01 * spacing ? last : t;
  for (std::size_t c = 0; c < s.columns.size(); ++c)
    if (s.columns[c] == "u_rms" && at >= s.rows.front()[0] && at <= last) return post::column_at(s, c, {at})[0];
  return 0.0;
}

/// A realization's inflow: its precursor's field, linked (same grid) or resampled (a coarser
/// precursor). Written under temporary names first, so a kill leaves no half field behind.
int prepare_inflow(const campaign::CampaignConfig& c, const Task& t, const fs::path& folder) {
  bool present = true;
  for (const char* f : campaign::kInflowFiles) present = present && fs::exists(folder / f);
  if (present) return 0;
  const fs::path ux = inflow_field(t);
  const std::string digits = ux.filename().string().substr(2);  // "_NNNNNN.h5"
  const fs::path staging = folder / "inflow.tmp";
  fs::remove_all(staging);
  fs::create_directories(staging);
  if (t.precursor_n == t.field_n) {
    for (int k = 0; k < 3; ++k) {
      const fs::path source = ux.parent_path() / (std::string("u") + "xyz"[k] + digits);
      std::error_code ec;
      fs::create_hard_link(source, staging / campaign::kInflowFiles[k], ec);  // no copy of a big field where a link does
      if (ec) fs::copy_file(source, staging / campaign::kInflowFiles[k]);
    }
  } else {
    std::vector<std::string> argv = mpi_command(c, t.ranks);
    const std::string n = std::to_string(t.field_n);
    for (const std::string& a : {self_executable(), std::string("post"), std::string("upsample"), ux.string(),
                                 (staging / campaign::kInflowFiles[0]).string(), std::string("--n"), n, n, n})
      argv.push_back(a);
    std::printf("task %s: upsampling %s to %s^3\n", t.id.c_str(), ux.c_str(), n.c_str());
    std::fflush(stdout);
    const int code = run_command(argv, folder.string(), (folder / kLog).string());
    if (code != 0) {
      std::printf("task %s: upsampling failed (exit %d); see %s\n", t.id.c_str(), code, (folder / kLog).c_str());
      return code;
    }
  }
  for (const char* f : campaign::kInflowFiles) fs::rename(staging / f, folder / f);
  fs::remove_all(staging);
  io::write_file_atomically(folder / "inflow_source.txt", "the inflow of this realization: " + ux.string() + " (uy, uz beside)\n");
  return 0;
}

/// Waits (up to `seconds`) until no process holds the run folder's lock (the one each run takes,
/// lib/io/run_folder): the ranks of a killed campaign's run can outlive it by a moment (Open
/// MPI gives them process groups of their own), and a run started meanwhile would be refused.
bool wait_for_folder(const fs::path& folder, double seconds) {
  const int fd = open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return true;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  bool said = false, free = false;
  while (!(free = flock(fd, LOCK_EX | LOCK_NB) == 0) && std::chrono::steady_clock::now() < until) {
    if (!said) std::printf("waiting for the previous run in %s to end (another process holds it)\n", folder.c_str());
    said = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  close(fd);  // frees our lock: the run takes it
  return free;
}

/// The part of a run's log that says why it failed: the lines of its last attempt that the
/// program wrote (MPI's banner lines left out), at most `count`.
std::string failure_lines(const fs::path& log, int count) {
  std::ifstream in(log);
  std::vector<std::string> lines;
  std::string l;
  while (std::getline(in, l)) {
    if (l.rfind("== ", 0) == 0) lines.clear();  // a new attempt
    if (l.rfind("wingbeat", 0) == 0 || l.find("error") != std::string::npos || l.find(": ") != std::string::npos)
      if (l.rfind("----", 0) != 0 && l.find("mpirun") == std::string::npos && l.find("mpiexec") == std::string::npos)
        lines.push_back(l);
  }
  std::string out;
  for (std::size_t i = lines.size() > static_cast<std::size_t>(count) ? lines.size() - count : 0; i < lines.size(); ++i)
    out += "    " + lines[i] + "\n";
  return out.empty() ? last_lines(log, count) : out;
}

}  // namespace

TaskStatus task_status(const Task& t) {
  TaskStatus s;
  const fs::path folder(t.folder);
  if (fs::exists(folder / kDone)) {
    s.done = true;
    s.detail = read_text(folder / kDone);
    std::istringstream in(s.detail);
    std::string word;
    while (in >> word)
      if (word.rfind("core_hours=", 0) == 0) s.core_hours = std::stod(word.substr(11));
    return s;
  }
  s.failed = fs::exists(folder / kFailed);
  if (s.failed) s.detail = read_text(folder / kFailed);
  s.checkpoint = fs::exists(folder / "runtime_backup0.h5") || fs::exists(folder / "runtime_backup1.h5");
  return s;
}

int execute_task(const campaign::CampaignConfig& c, const campaign::CampaignPlan& plan, const Task& t) {
  const fs::path folder(t.folder);
  if (task_status(t).done) {
    std::printf("task %s: finished before; not run again\n", t.id.c_str());
    return 0;
  }
  if (!t.depends_on.empty()) {
    const Task* dep = find_task(plan, t.depends_on);
    if (!dep || !task_status(*dep).done) {
      std::printf("task %s: waits for %s, which has not finished (see %s/%s)\n", t.id.c_str(), t.depends_on.c_str(),
                  dep ? dep->folder.c_str() : "?", kLog);
      return 1;
    }
  }
  fs::create_directories(folder);
  fs::remove(folder / kFailed);
  for (const auto& s : c.states)
    if (s.name == t.state) io::write_file_atomically(folder.parent_path() / "state.ini", campaign::state_file_text(s));
  std::string parameters = t.parameters;
  if (t.kind == TaskKind::realization) {
    // The field's own u_rms, measured by its precursor, sets the rescale, so that the inflow has
    // the state's I whatever energy the precursor settled at (the plan assumed u_rms = 1).
    const std::string ux = inflow_field(t);
    if (ux.empty()) {
      std::printf("task %s: the precursor folder %s holds too few fields after t = 0 for realization %d\n", t.id.c_str(),
                  t.field_folder.c_str(), t.realization);
      return 1;
    }
    const double u_rms = field_u_rms(ux);
    if (!(u_rms > 0))
      std::printf("task %s: no u_rms of %s in its precursor's turbulence.t: the planned rescale (u_rms = 1) stands\n",
                  t.id.c_str(), ux.c_str());
    for (const auto& s : c.states)
      if (s.name == t.state && u_rms > 0) {
        char b[64];
        std::snprintf(b, sizeof b, "%.10g", s.intensity * c.base.u_inf / u_rms);
        parameters = io::ini_with_overrides(parameters, {{"TurbulentInlet", "rescale", b}}, t.id);
        std::printf("task %s: inflow %s, u_rms = %.6g in its precursor: rescale = %s (I = %g)\n", t.id.c_str(), ux.c_str(),
                    u_rms, b, s.intensity);
      }
  }
  // The same text every time: a resumed run reads the parameters it started with.
  if (!fs::exists(folder / t.parameter_file) || read_text(folder / t.parameter_file) != parameters)
    io::write_file_atomically(folder / t.parameter_file, parameters);

  const auto started = std::chrono::steady_clock::now();
  int code = t.kind == TaskKind::realization ? prepare_inflow(c, t, folder) : 0;
  const bool resume = task_status(t).checkpoint;
  if (code == 0) {
    std::vector<std::string> argv = mpi_command(c, t.ranks);
    for (const std::string& a : {self_executable(), std::string("run"), t.parameter_file}) argv.push_back(a);
    // A task that starts again from nothing replaces what a failed attempt left in its folder.
    argv.insert(argv.end(), {resume ? "--restart" : "--force", resume ? "auto" : ""});
    if (argv.back().empty()) argv.pop_back();
    std::printf("task %s: %s on %d rank(s) in %s\n", t.id.c_str(), resume ? "resuming from its checkpoint" : "starting",
                t.ranks, t.folder.c_str());
    std::fflush(stdout);
    std::ofstream(folder / kLog, std::ios::app) << "== " << now_text() << ": wingbeat campaign starts:";
    {
      std::ofstream log(folder / kLog, std::ios::app);
      for (const auto& a : argv) log << ' ' << a;
      log << '\n';
    }
    wait_for_folder(folder, 120.0);
    code = run_command(argv, folder.string(), (folder / kLog).string());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  char line[512];
  if (code == 0) {
    std::snprintf(line, sizeof line, "finished=%s wall_s=%.1f ranks=%d core_hours=%.6g (this attempt%s)\n",
                  now_text().c_str(), seconds, t.ranks, seconds * t.ranks / 3600.0, resume ? ", resumed" : "");
    io::write_file_atomically((folder / kDone).string(), line);
    std::printf("task %s: done in %.1f s\n", t.id.c_str(), seconds);
    return 0;
  }
  std::snprintf(line, sizeof line, "failed=%s exit=%d wall_s=%.1f log=%s\n", now_text().c_str(), code, seconds,
                (folder / kLog).c_str());
  io::write_file_atomically((folder / kFailed).string(), line);
  std::printf("task %s: FAILED with exit %d after %.1f s; from %s:\n%s", t.id.c_str(), code, seconds,
              (folder / kLog).c_str(), failure_lines(folder / kLog, 8).c_str());
  return code;
}

int execute_stats(const campaign::CampaignConfig& c) {
  std::vector<std::string> argv{self_executable(), "post", "campaign-stats", c.folder, "--beats",
                                std::to_string(c.stats_beats[0]), std::to_string(c.stats_beats[1])};
  if (c.flight == "free")
    argv.insert(argv.end(), {"--last-cycles", std::to_string(c.last_cycles[0]), std::to_string(c.last_cycles[1])});
  std::fflush(stdout);
  const int code = run_command(argv, "", "");
  if (code != 0) {
    std::printf("campaign statistics: exit %d\n", code);
    return code;
  }
  const fs::path stats = fs::path(c.folder) / "stats";
  const fs::path script = fs::path(WINGBEAT_SCRIPTS_DIR) / "plot_campaign.py";
  const std::string python = "/usr/bin/python3";
  if (!fs::exists(python) || !fs::exists(script)) {
    std::printf("figures: %s %s %s (not run here: %s missing)\n", python.c_str(), script.c_str(), stats.c_str(),
                fs::exists(python) ? script.c_str() : python.c_str());
    return 0;
  }
  const int plotted = run_command({python, script.string(), stats.string()}, "", "");
  if (plotted != 0) std::printf("figures: %s %s failed (exit %d; its message is above): the tables stand\n", script.c_str(),
                                stats.c_str(), plotted);
  return 0;
}

}  // namespace wingbeat::app
