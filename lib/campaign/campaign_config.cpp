#include "campaign/campaign_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "campaign/case_resolution.hpp"
#include "io/ini_file.hpp"
#include "io/parameters.hpp"
#include "io/run_config.hpp"

namespace wingbeat::campaign {

namespace fs = std::filesystem;

namespace {

/// Reads the entries of one section, collecting every error instead of stopping at the first.
class SectionReader {
 public:
  SectionReader(const io::IniFile& ini, std::string section, std::vector<std::string>& errors)
      : ini_(ini), section_(std::move(section)), errors_(errors) {}

  const io::IniEntry* entry(const std::string& key) {
    known_.insert(key);
    const io::IniEntry* e = ini_.find(section_, key);
    return e && !e->value.empty() ? e : nullptr;
  }
  void fail(const io::IniEntry& e, const std::string& allowed) {
    errors_.push_back(io::where(ini_.name(), e) + "allowed: " + allowed);
  }
  void missing(const std::string& key, const std::string& allowed) {
    errors_.push_back(ini_.name() + ": [" + section_ + "] " + key + " is missing (" + allowed + ")");
  }

  double real(const std::string& key, double fallback, double lo, double hi, bool required = false) {
    const std::string allowed = "a number in [" + num(lo) + ", " + num(hi) + "]";
    const io::IniEntry* e = entry(key);
    if (!e) {
      if (required) missing(key, allowed);
      return fallback;
    }
    try {
      std::size_t used = 0;
      const double v = std::stod(e->value, &used);
      if (used == e->value.size() && v >= lo && v <= hi) return v;
    } catch (const std::exception&) {
    }
    fail(*e, allowed);
    return fallback;
  }
  long integer(const std::string& key, long fallback, long lo, long hi, bool required = false) {
    const std::string allowed = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    const io::IniEntry* e = entry(key);
    if (!e) {
      if (required) missing(key, allowed);
      return fallback;
    }
    const auto v = parse_integers(e->value, 1);
    if (v && (*v)[0] >= lo && (*v)[0] <= hi) return (*v)[0];
    fail(*e, allowed);
    return fallback;
  }
  std::optional<std::vector<long>> integers(const std::string& key, std::size_t count, long lo, long hi) {
    const io::IniEntry* e = entry(key);
    if (!e) return std::nullopt;
    const auto v = parse_integers(e->value, count);
    if (v && std::all_of(v->begin(), v->end(), [&](long x) { return x >= lo && x <= hi; })) return v;
    fail(*e, std::to_string(count) + " integers in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return std::nullopt;
  }
  std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed) {
    const io::IniEntry* e = entry(key);
    if (!e) return fallback;
    if (std::find(allowed.begin(), allowed.end(), e->value) != allowed.end()) return e->value;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : " | ") + a;
    fail(*e, list);
    return fallback;
  }
  std::string text(const std::string& key, const std::string& fallback) {
    const io::IniEntry* e = entry(key);
    return e ? e->value : fallback;
  }
  /// Every entry of the section whose key was never asked for is an error listing the known keys.
  void refuse_unknown_keys() {
    std::string list;
    for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
    for (const auto& e : ini_.entries())
      if (e.section == section_ && !known_.count(e.key))
        errors_.push_back(io::where(ini_.name(), e) + "unknown key; [" + section_ + "] knows " + list);
  }

 private:
  static std::string num(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }
  static std::optional<std::vector<long>> parse_integers(const std::string& text, std::size_t count) {
    std::istringstream in(text);
    std::vector<long> v;
    std::string word;
    while (in >> word) {
      try {
        std::size_t used = 0;
        const long x = std::stol(word, &used);
        if (used != word.size()) return std::nullopt;
        v.push_back(x);
      } catch (const std::exception&) {
        return std::nullopt;
      }
    }
    if (v.size() != count) return std::nullopt;
    return v;
  }

  const io::IniFile& ini_;
  std::string section_;
  std::vector<std::string>& errors_;
  std::set<std::string> known_;
};

bool valid_name(const std::string& s) {
  return !s.empty() && s != "laminar" && s != "stats" && s != "slurm" &&
         std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; });
}

void read_base(CampaignConfig& c, const io::IniEntry& where, std::vector<std::string>& errors) {
  const std::string at = io::where(c.file, where);
  if (!fs::exists(c.base.path)) {
    errors.push_back(at + "the base parameter file " + c.base.path + " does not exist");
    return;
  }
  try {
    const io::Parameters p = io::Parameters::load(c.base.path);
    const io::RunConfig r = io::RunConfig::from(p);
    for (int a = 0; a < 3; ++a) c.base.n[a] = c.grid ? (*c.grid)[a] : r.box.n[a], c.base.length[a] = r.box.length[a];
    if (c.resolution > 0) {  // `wingbeat case`'s rules: the grid, C_eta, the sponge's and inlet's points
      const CaseAtResolution moved = case_at_resolution(p, c.resolution);
      c.resolution_overrides = moved.overrides;
      c.base.n = moved.n;
    }
    c.base.nu = r.fluid.nu;
    c.base.u_inf = r.mean_flow[0];
    c.base.cfl = r.cfl;
    c.base.dt_fixed = r.dt_fixed;
    c.base.free_flight = r.physics.free_flight();
    if (!r.physics.insect) errors.push_back(at + "the base run has no insect (iMask=Insect): a campaign runs insects");
  } catch (const io::InputError& e) {
    errors.push_back(at + "the base parameter file is not valid:\n" + e.what());
  }
}

/// What only the base run and the states together reveal.
void check_against_base(CampaignConfig& c, std::vector<std::string>& errors) {
  const auto& b = c.base;
  const std::string f = c.file + ": ";
  if ((c.flight == "free") != b.free_flight)
    errors.push_back(f + "[Campaign] flight = " + c.flight + " but the base run " + b.path + " is " +
                     (b.free_flight ? "free (BodyMotion=free_flight)" : "tethered"));
  if (!(b.u_inf > 0)) errors.push_back(f + "the base run needs a mean flow along x ([MeanFlow] ux > 0) for a turbulent inlet");
  const long lateral = std::min(b.n[1], b.n[2]);
  if (c.ranks_per_run > lateral)
    errors.push_back(f + "[Campaign] ranks_per_run = " + std::to_string(c.ranks_per_run) +
                     ": the launcher cannot split the grid " + std::to_string(b.n[0]) + " x " + std::to_string(b.n[1]) +
                     " x " + std::to_string(b.n[2]) + " (slabs need ny, nz >= ranks; allowed 1 .. " +
                     std::to_string(lateral) + ")");
  if (b.n[0] % 2 != 0) errors.push_back(f + "the grid's nx = " + std::to_string(b.n[0]) + " is odd (nx must be even)");
  if (c.states.empty()) return;
  if (b.n[1] != b.n[2] || std::abs(b.length[1] - b.length[2]) > 1e-12 * b.length[1])
    errors.push_back(f + "a turbulent inlet takes a cube of HIT: the tunnel needs ny = nz and yl = zl (has " +
                     std::to_string(b.n[1]) + ", " + std::to_string(b.n[2]) + ")");
  // A precursor finer than the tunnel (for k_max eta at a high intensity) has its fields
  // truncated spectrally to the tunnel's ny, a coarser one's are zero-padded.
  const int ranks = c.precursor_ranks > 0 ? c.precursor_ranks : c.ranks_per_run;
  for (const StateSpec& s : c.states) {
    const long n = c.precursor_grid(s);
    if (ranks > n)
      errors.push_back(f + "[Precursor] ranks = " + std::to_string(ranks) + ": the launcher cannot split state " + s.name +
                       "'s " + std::to_string(n) + "^3 precursor (allowed 1 .. " + std::to_string(n) + ")");
  }
  const double dx = b.length[1] / static_cast<double>(b.n[1]);
  if (c.inlet_thickness == 0) c.inlet_thickness = std::max(2, static_cast<int>(std::lround(0.25 / dx)));
  if (c.inlet_thickness >= b.n[0] / 2)
    errors.push_back(f + "[Campaign] inlet_thickness = " + std::to_string(c.inlet_thickness) + " columns is half the tunnel or more");
}

}  // namespace

std::vector<std::string> precursor_fields(const std::string& folder) {
  std::vector<std::string> files;
  if (!fs::is_directory(folder)) return files;
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string name = e.path().filename().string();
    if (name.size() == 12 && name.rfind("ux_", 0) == 0 && name.substr(9) == ".h5" && name != "ux_000000.h5" &&
        std::all_of(name.begin() + 3, name.begin() + 9, [](char ch) { return std::isdigit(static_cast<unsigned char>(ch)); }))
      files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());  // six digits: the order of the names is the order of the times
  return files;
}

CampaignConfig read_campaign(const std::string& path) {
  const io::IniFile ini = io::IniFile::read(path);
  CampaignConfig c;
  c.file = fs::absolute(path).lexically_normal().string();
  const fs::path dir = fs::path(c.file).parent_path();
  std::vector<std::string> errors;

  SectionReader camp(ini, "Campaign", errors);
  const io::IniEntry* base = camp.entry("base");
  if (!base) camp.missing("base", "the run's parameter file, relative to the campaign file");
  c.folder = (dir / camp.text("folder", fs::path(c.file).stem().string())).lexically_normal().string();
  c.flight = camp.choice("flight", "tethered", {"tethered", "free"});
  c.realizations = static_cast<int>(camp.integer("realizations", 3, 1, 99));
  c.beats = camp.real("beats", 6.0, 0.01, 1000.0);
  if (auto g = camp.integers("grid", 3, 4, 100000)) c.grid = std::array<long, 3>{(*g)[0], (*g)[1], (*g)[2]};
  c.resolution = static_cast<int>(camp.integer("resolution", 0, 1, 4096));
  if (c.grid && c.resolution > 0)
    errors.push_back(c.file + ": [Campaign] grid and resolution: give one (resolution = N moves the base to dx = R/N "
                              "by wingbeat case's rules; grid takes the base's C_eta and sponge as they are)");
  c.ranks_per_run = static_cast<int>(camp.integer("ranks_per_run", 1, 1, 100000));
  if (auto s = camp.integers("stats_beats", 2, 1, 1000)) c.stats_beats = {static_cast<int>((*s)[0]), static_cast<int>((*s)[1])};
  if (auto s = camp.integers("last_cycles", 2, 1, 1000)) c.last_cycles = {static_cast<int>((*s)[0]), static_cast<int>((*s)[1])};
  c.laminar = camp.choice("laminar", "yes", {"yes", "no"}) == "yes";
  c.inlet_thickness = static_cast<int>(camp.integer("inlet_thickness", 0, 1, 100000));
  c.checkpoint_every = camp.integer("checkpoint_every", 0, 1, 2000000000);
  camp.refuse_unknown_keys();
  if (c.stats_beats[0] > c.stats_beats[1] || c.stats_beats[1] > c.beats + 1e-9)
    errors.push_back(c.file + ": [Campaign] stats_beats = " + std::to_string(c.stats_beats[0]) + " " +
                     std::to_string(c.stats_beats[1]) + ": allowed FIRST <= LAST <= beats (" + std::to_string(c.beats) + ")");
  if (c.flight == "free" && (c.last_cycles[0] > c.last_cycles[1] || c.last_cycles[1] > c.beats + 1e-9))
    errors.push_back(c.file + ": [Campaign] last_cycles: allowed FIRST <= LAST <= beats");

  SectionReader pre(ini, "Precursor", errors);
  c.precursor_n = static_cast<int>(pre.integer("n", 0, 16, 100000));
  c.precursor_ranks = static_cast<int>(pre.integer("ranks", 0, 1, 100000));
  c.saves_apart = pre.real("saves_apart", 10.0, 10.0, 1000.0);
  c.seed = static_cast<int>(pre.integer("seed", 2019, 0, 2000000000));
  pre.refuse_unknown_keys();

  SectionReader launch(ini, "Launcher", errors);
  c.launcher.type = launch.choice("type", "local", {"local", "slurm"});
  c.launcher.runs_at_once = static_cast<int>(launch.integer("runs_at_once", 1, 1, 1000));
  c.launcher.mpirun = launch.text("mpirun", c.launcher.mpirun);
  c.launcher.partition = launch.text("partition", "");
  c.launcher.account = launch.text("account", "");
  c.launcher.time_limit = launch.text("time_limit", "");
  c.launcher.sbatch_options = launch.text("sbatch_options", "");
  launch.refuse_unknown_keys();
  if (c.launcher.mpirun.find("{ranks}") == std::string::npos)
    errors.push_back(c.file + ": [Launcher] mpirun = '" + c.launcher.mpirun + "': allowed a command with {ranks} in it");

  SectionReader cost(ini, "Cost", errors);
  c.cost.run = cost.real("core_seconds_per_point_step", c.cost.run, 1e-12, 1.0);
  c.cost.precursor = cost.real("precursor_core_seconds_per_point_step", c.cost.precursor, 1e-12, 1.0);
  c.cost.run_u_max = cost.real("u_max", c.cost.run_u_max, 1e-6, 1e6);
  cost.refuse_unknown_keys();

  std::set<std::string> names;
  for (const std::string& section : ini.sections()) {
    const bool state = section.rfind("State ", 0) == 0;
    if (!state) {
      if (section != "Campaign" && section != "Precursor" && section != "Launcher" && section != "Cost")
        errors.push_back(c.file + ": unknown section [" + section +
                         "] (allowed: [Campaign], [Precursor], [Launcher], [Cost], [State NAME])");
      continue;
    }
    StateSpec s;
    s.name = section.substr(6);
    if (!valid_name(s.name)) {
      errors.push_back(c.file + ": [" + section + "]: a state's name is its folder: letters, digits, _ and - (not laminar, stats, slurm)");
      continue;
    }
    if (!names.insert(s.name).second) continue;  // a repeated header continues the same state
    SectionReader st(ini, section, errors);
    s.series = st.choice("series", "-", {"A", "B", "-"});
    s.intensity = st.real("intensity", 0.0, 1e-6, 10.0, true);
    s.integral = st.real("integral_scale", 0.0, 1e-6, 1e3, true);
    s.fields = st.text("fields", "");
    s.precursor_n = static_cast<int>(st.integer("precursor_n", 0, 16, 100000));
    st.refuse_unknown_keys();
    if (!s.fields.empty()) {
      s.fields = (dir / s.fields).lexically_normal().string();
      s.field_files = precursor_fields(s.fields);
      std::string missing;
      for (const auto& ux : s.field_files)
        for (const char* comp : {"uy", "uz"}) {
          const std::string other = (fs::path(ux).parent_path() / (comp + fs::path(ux).filename().string().substr(2))).string();
          if (!fs::exists(other)) missing += " " + other;
        }
      if (static_cast<int>(s.field_files.size()) < c.realizations || !missing.empty())
        errors.push_back(c.file + ": [" + section + "] fields = " + s.fields + ": a missing HIT field: " +
                         std::to_string(c.realizations) + " realizations need as many ux_NNNNNN.h5 (t > 0) with uy_, uz_ beside; found " +
                         std::to_string(s.field_files.size()) + (missing.empty() ? "" : ", missing" + missing));
    }
    c.states.push_back(s);
  }

  if (base) {
    c.base.path = (dir / base->value).lexically_normal().string();
    const std::size_t before = errors.size();
    read_base(c, *base, errors);
    if (errors.size() == before) check_against_base(c, errors);  // what the base reveals, once it could be read
  }
  if (!errors.empty()) {
    std::string all;
    for (const auto& e : errors) all += (all.empty() ? "" : "\n") + e;
    throw io::InputError(all);
  }
  return c;
}

}  // namespace wingbeat::campaign
