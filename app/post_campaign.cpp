// `wingbeat post campaign-stats DIR`: the ensemble statistics of a campaign folder (one folder
// per state of inflow turbulence, one run folder per realization, and the laminar reference),
// as tables in CSV and Markdown. Reads and writes files; the numbers come from lib/post.
#include "post_campaign.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <utility>

#include "campaign/campaign_plan.hpp"
#include "command_line.hpp"
#include "commands.hpp"
#include "io/ini_file.hpp"
#include "post/cycle_average.hpp"
#include "post/ensemble.hpp"
#include "post_campaign_free.hpp"

namespace wingbeat::app {

namespace fs = std::filesystem;

namespace {

struct State {
  std::string name, series;  ///< folder name; A (intensity series), B (integral-scale series) or -
  double intensity = 0, integral = 0;
  std::vector<std::string> runs;                  ///< realizations with the asked beats
  std::vector<std::array<double, 7>> beats;       ///< one row per (realization, beat)
  std::vector<std::pair<std::string, int>> which;  ///< (realization, beat) of each row
};

double state_number(const io::IniFile& ini, const std::string& key, const std::string& path) {
  const io::IniEntry* e = ini.find("State", key);
  if (!e || e->value.empty()) throw io::InputError(path + ": [State] " + key + " is missing (a number)");
  try {
    std::size_t used = 0;
    const double v = std::stod(e->value, &used);
    if (used == e->value.size() && v >= 0) return v;
  } catch (const std::exception&) {
  }
  throw io::InputError(io::where(path, *e) + "allowed: a number >= 0");
}

/// The beats FIRST..LAST of one run folder, or why they are not there (the run then counts as failed).
std::string read_beats(const fs::path& run, int first, int last, double period, State& s) {
  const fs::path forces = run / "forces.t";
  if (!fs::exists(forces)) return "no forces.t";
  post::TimeSeries series;
  std::vector<post::CycleMean> cycles;
  try {
    series = post::read_time_series(forces.string());
    cycles = post::cycle_means(series, period, 0.0);
  } catch (const std::exception& e) {
    return e.what();
  }
  std::vector<std::array<double, 7>> rows;
  for (int b = first; b <= last; ++b) {
    const auto it = std::find_if(cycles.begin(), cycles.end(), [&](const post::CycleMean& c) { return c.cycle == b; });
    if (it == cycles.end()) return "beat " + std::to_string(b) + " is not complete (" + std::to_string(cycles.size()) + " beats)";
    const auto q = post::normalized_loads(it->means, post::Bumblebee{});
    rows.push_back({q[0], q[1], q[2], q[3], q[4], q[5], q[6]});
  }
  for (int b = first; b <= last; ++b) s.which.emplace_back(run.filename().string(), b);
  s.beats.insert(s.beats.end(), rows.begin(), rows.end());
  s.runs.push_back(run.filename().string());
  return "";
}

void write_tables(const std::vector<State>& states, const fs::path& out, int first, int last) {
  fs::create_directories(out);
  std::ofstream beats(out / "beats.csv"), table(out / "states.csv"), md(out / "states.md");
  beats << "state,realization,beat";
  for (const auto& q : post::kBeatQuantities) beats << ',' << q;
  beats << '\n';
  table << "state,series,I,Lambda,quantity,N,mean,std,std_over_mean,median,q1,q3,whisker_low,whisker_high,outliers\n";
  md << "| state | series | I | Λ | N | quantity | median | IQR | mean ± σ | σ/mean | outliers |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n";
  char b[512];
  for (const State& s : states) {
    for (std::size_t r = 0; r < s.beats.size(); ++r) {
      beats << s.name << ',' << s.which[r].first << ',' << s.which[r].second;
      for (double v : s.beats[r]) std::snprintf(b, sizeof b, ",%.17g", v), beats << b;  // all digits: rerunnable
      beats << '\n';
    }
    if (s.beats.empty()) continue;
    for (std::size_t q = 0; q < post::kBeatQuantities.size(); ++q) {
      std::vector<double> samples;
      for (const auto& row : s.beats) samples.push_back(row[q]);
      const post::BoxStatistics x = post::box_statistics(samples);
      std::string outliers;
      for (double o : x.outliers) std::snprintf(b, sizeof b, "%s%.6g", outliers.empty() ? "" : ";", o), outliers += b;
      std::snprintf(b, sizeof b, "%s,%s,%.6g,%.6g,%s,%zu,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%s\n",
                    s.name.c_str(), s.series.c_str(), s.intensity, s.integral, post::kBeatQuantities[q].c_str(), x.n,
                    x.mean, x.std, x.cv, x.median, x.q1, x.q3, x.whisker_low, x.whisker_high, outliers.c_str());
      table << b;
      std::snprintf(b, sizeof b, "| %s | %s | %.3g | %.3g | %zu | %s | %.4g | %.4g | %.4g ± %.3g | %.3f | %zu |\n",
                    s.name.c_str(), s.series.c_str(), s.intensity, s.integral, x.n, post::kBeatQuantities[q].c_str(),
                    x.median, x.q3 - x.q1, x.mean, x.std, x.cv, x.outliers.size());
      md << b;
    }
  }
  md << "\nBeats " << first << "–" << last << " of every realization (N = realizations × beats); quartiles "
        "interpolated linearly between order statistics, whiskers at 1.5 IQR, σ the sample standard deviation.\n";
  if (!beats || !table || !md) throw std::runtime_error("cannot write the tables in " + out.string());
}

/// What the campaign folder says about its statistics (written by `wingbeat campaign`), else the
/// paper's beats 3-6 and last cycles 7-8.
struct CampaignDefaults {
  std::pair<int, int> beats{3, 6}, last_cycles{7, 8};
  std::string source;  ///< the file they came from, "" for the paper's defaults
};

CampaignDefaults campaign_defaults(const std::string& dir) {
  CampaignDefaults d;
  const fs::path path = fs::path(dir) / campaign::kStatisticsFile;
  if (!fs::exists(path)) return d;
  const io::IniFile ini = io::IniFile::read(path.string());
  const auto read_pair = [&](const char* key, std::pair<int, int>& into) {
    const io::IniEntry* e = ini.find("Statistics", key);
    if (!e) return;
    int a = 0, b = 0;
    char extra = 0;
    if (std::sscanf(e->value.c_str(), "%d %d %c", &a, &b, &extra) != 2 || a < 1 || b < a)
      throw io::InputError(io::where(path.string(), *e) + "allowed: two beats FIRST LAST, 1 <= FIRST <= LAST");
    into = {a, b};
  };
  read_pair("beats", d.beats);
  read_pair("last_cycles", d.last_cycles);
  d.source = path.string();
  return d;
}

/// The data rows of an earlier beats.csv (0 if there is none).
std::size_t rows_in(const fs::path& csv) {
  std::ifstream in(csv);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty();
  return n > 0 ? n - 1 : 0;
}

int campaign_stats(const std::vector<std::string>& args) {
  const Options o = parse(args, post_command_named("campaign-stats").options);
  if (o.positional.size() > 1) throw std::invalid_argument("unexpected argument '" + o.positional[1] + "'");
  const std::string dir = o.positional.empty() ? "" : o.positional[0];
  std::string out = o.text("--out", "");
  if (dir.empty()) throw std::invalid_argument("no campaign folder given");
  const CampaignDefaults defaults = campaign_defaults(dir);
  const auto pair = [&](const char* key, std::pair<int, int> fallback) {
    if (!o.has(key)) return fallback;
    const auto& v = o.values.at(key);
    return std::make_pair(static_cast<int>(number(key, v[0])), static_cast<int>(number(key, v[1])));
  };
  const auto [first, last] = pair("--beats", defaults.beats);
  const auto [last_first, last_last] = pair("--last-cycles", defaults.last_cycles);
  const double period = o.real("--period", 1.0);
  if (!defaults.source.empty() && (!o.has("--beats") || !o.has("--last-cycles")))
    std::printf("beats %d-%d, last cycles %d-%d (from %s unless given)\n", first, last, last_first, last_last,
                defaults.source.c_str());
  if (first < 1 || last < first) throw std::invalid_argument("--beats FIRST LAST: allowed 1 <= FIRST <= LAST");
  if (last_first < 1 || last_last < last_first)
    throw std::invalid_argument("--last-cycles FIRST LAST: allowed 1 <= FIRST <= LAST");
  if (!(period > 0)) throw std::invalid_argument("--period: allowed > 0");
  if (!fs::is_directory(dir)) throw io::InputError(dir + ": not a folder");
  if (out.empty()) out = (fs::path(dir) / "stats").string();

  std::vector<fs::path> folders;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory() && fs::exists(e.path() / "state.ini")) folders.push_back(e.path());
  std::sort(folders.begin(), folders.end());
  if (folders.empty()) throw io::InputError(dir + ": no state folder (a folder with a state.ini; docs/guide/campaigns.md)");
  std::vector<State> states;
  std::vector<CampaignGroup> groups{{"laminar", "-", 0.0, 0.0, {fs::path(dir) / "laminar"}}};
  int failed = 0;
  State laminar;
  laminar.name = "laminar", laminar.series = "-";
  const std::string why = read_beats(fs::path(dir) / "laminar", first, last, period, laminar);
  if (!why.empty()) std::printf("laminar reference %s: %s (left out)\n", (fs::path(dir) / "laminar").c_str(), why.c_str());
  else states.push_back(laminar);
  for (const fs::path& folder : folders) {
    const std::string ini_path = (folder / "state.ini").string();
    const io::IniFile ini = io::IniFile::read(ini_path);
    State s;
    s.name = folder.filename().string();
    const io::IniEntry* series = ini.find("State", "series");
    s.series = series && !series->value.empty() ? series->value : "-";
    if (s.series != "A" && s.series != "B" && s.series != "-")
      throw io::InputError(io::where(ini_path, *series) + "allowed: A (intensity series), B (integral-scale series), -");
    s.intensity = state_number(ini, "intensity", ini_path);
    s.integral = state_number(ini, "integral_scale", ini_path);
    std::vector<fs::path> runs;
    for (const auto& e : fs::directory_iterator(folder))
      if (e.is_directory() && e.path().filename() != "precursor") runs.push_back(e.path());  // the campaign's HIT run
    std::sort(runs.begin(), runs.end());
    groups.push_back({s.name, s.series, s.intensity, s.integral, runs});
    for (const fs::path& run : runs) {
      const std::string problem = read_beats(run, first, last, period, s);
      if (!problem.empty()) {
        ++failed;
        std::printf("%s: %s (left out; see its log)\n", run.c_str(), problem.c_str());
      }
    }
    std::printf("state %s (series %s, I = %g, Lambda = %g): %zu realization(s), %zu beats\n", s.name.c_str(),
                s.series.c_str(), s.intensity, s.integral, s.runs.size(), s.beats.size());
    states.push_back(std::move(s));
  }
  std::size_t rows = 0;
  for (const State& s : states) rows += s.beats.size();
  if (rows == 0)
    throw io::InputError(dir + ": no run has beats " + std::to_string(first) + "-" + std::to_string(last) +
                         " (see the lines above); nothing written");
  const std::size_t before = rows_in(fs::path(out) / "beats.csv");
  if (rows < before && !o.has("--force"))
    throw io::InputError(out + "/beats.csv holds " + std::to_string(before) + " beat rows, these statistics only " +
                         std::to_string(rows) + " (beats " + std::to_string(first) + "-" + std::to_string(last) +
                         "): not replaced; --force replaces them, --out writes elsewhere");
  write_tables(states, out, first, last);
  free_flight_tables(groups, last_first, last_last, period, out);
  std::printf("wrote %s/beats.csv, states.csv, states.md (beats %d-%d)%s\n", out.c_str(), first, last,
              failed ? (", " + std::to_string(failed) + " run(s) left out").c_str() : "");
  std::printf("plot: /usr/bin/python3 app/scripts/plot_campaign.py %s\n", out.c_str());
  return 0;
}

}  // namespace

int post_campaign(const std::vector<std::string>& args) {
  try {
    return campaign_stats(args);
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "wingbeat post campaign-stats: error in input:\n%s\n", e.what());
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "wingbeat post campaign-stats: %s\n%s", e.what(), post_usage_hint("campaign-stats").c_str());
  } catch (const std::exception& e) {  // a table that cannot be written
    std::fprintf(stderr, "wingbeat post campaign-stats: %s\n", e.what());
    return 1;
  }
  return 2;
}

}  // namespace wingbeat::app
