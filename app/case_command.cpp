// `wingbeat case BASE.ini|NAME --resolution N [--out FILE]`: a case file at dx = R/N from a base case,
// by the project's rules (lib/campaign/case_resolution.hpp). It writes a file and runs nothing;
// it prints the new case's memory per rank and time step (as `wingbeat check` does).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "campaign/case_resolution.hpp"
#include "command_line.hpp"
#include "commands.hpp"
#include "io/ini_edit.hpp"
#include "io/ini_file.hpp"
#include "io/parameters.hpp"
#include "io/run_config.hpp"
#include "io/run_estimate.hpp"
#include "post_files.hpp"
#include "run.hpp"

namespace wingbeat::app {

namespace {

/// The files a case names (kinematics, inflow fields, initial fields), found beside the base as a
/// run finds them, rewritten relative to the new file's folder so that it runs where it is written.
std::vector<io::IniOverride> relocated_files(const io::Parameters& base, const std::string& out) {
  namespace fs = std::filesystem;
  const fs::path from = fs::absolute(base.file()).parent_path(), to = fs::absolute(out).parent_path();
  std::vector<std::pair<std::string, std::string>> keys = {
      {"TurbulentInlet", "file_ux"}, {"TurbulentInlet", "file_uy"}, {"TurbulentInlet", "file_uz"},
      {"InitialCondition", "file_ux"}, {"InitialCondition", "file_uy"}, {"InitialCondition", "file_uz"}};
  for (int k = 0; k < base.insect_sections(); ++k)
    for (const char* key : {"FlappingMotion_left", "FlappingMotion_right", "infile"})
      keys.emplace_back(io::Parameters::insect_section(k), key);
  std::vector<io::IniOverride> moved;
  for (const auto& [section, key] : keys) {
    if (!base.given(section, key)) continue;
    std::string value = base.text(section, key);
    const std::string prefix = value.rfind("from_file::", 0) == 0 ? "from_file::" : "";
    const fs::path file = value.substr(prefix.size());
    if (file.empty() || file.is_absolute() || fs::exists(file) || !fs::exists(from / file)) continue;
    moved.push_back({section, key, prefix + fs::relative(from / file, to).string()});
  }
  return moved;
}

/// The shipped bee cases a name stands for (app/cases/), each at its own grid; `case` moves it.
struct NamedCase {
  const char* name;
  const char* file;
  const char* what;
};
constexpr NamedCase kNamedCases[] = {
    {"bumblebee-tunnel", "bumblebee_tethered_demo.ini", "the tethered bee in the paper's 6R x 4R x 4R tunnel"},
    {"bumblebee-free", "bumblebee_free_demo.ini", "the same bee released in free flight (8 beats)"},
    {"bumblebee-four", "bumblebee_four_tethered_coarse.ini", "four tethered bees in a 6R x 8R x 8R tunnel"},
};

/// BASE.ini as given, or the file of a named case, with --free and --insects choosing among them.
std::string base_file(const Options& o) {
  const std::string& given = o.positional[0];
  const bool free = o.has("--free");
  const int insects = o.has("--insects") ? static_cast<int>(o.real("--insects")) : 1;
  if (given.ends_with(".ini")) {
    if (free || o.has("--insects"))
      throw std::invalid_argument("--free and --insects choose among the named cases; a BASE.ini is used as it is");
    return given;
  }
  if (insects != 1 && insects != 4) throw std::invalid_argument("--insects: allowed 1 or 4 (the shipped cases)");
  if (free && insects == 4) throw std::invalid_argument("--free --insects 4: no shipped case has four free bees");
  std::string name = given;
  if (name == "bumblebee-tunnel" && free) name = "bumblebee-free";
  if (name == "bumblebee-tunnel" && insects == 4) name = "bumblebee-four";
  std::vector<std::string> names;
  for (const NamedCase& c : kNamedCases) {
    if (name == c.name) return std::string(WINGBEAT_CASES_DIR) + "/" + c.file;
    names.emplace_back(c.name);
  }
  throw std::invalid_argument("'" + given + "' is neither a .ini file nor a named case" + did_you_mean(given, names) +
                              " (named: bumblebee-tunnel, bumblebee-free, bumblebee-four)");
}

/// --resolution N or --dx R/N, points per R.
int points_per_r(const Options& o) {
  std::string text;
  if (o.has("--dx")) {
    text = o.values.at("--dx").front();
    if (text.rfind("R/", 0) != 0) throw std::invalid_argument("--dx " + text + ": allowed R/N (N points per wing length)");
    text = text.substr(2);
  } else if (o.has("--resolution")) {
    text = o.values.at("--resolution").front();
  } else {
    throw std::invalid_argument("needs --resolution N or --dx R/N (points per R)");
  }
  const double n = number("--resolution", text);
  if (n != std::floor(n) || n < 1 || n > 4096) throw std::invalid_argument("--resolution takes a whole number of points per R, 1 .. 4096");
  return static_cast<int>(n);
}

/// --turbulent UX.h5: the inlet of the paper (0.25 R of columns at the tunnel's entry) fed by that
/// field and its uy, uz beside it; rescale 1, since the field's intensity is not known here.
std::vector<io::IniOverride> turbulent_inlet(const std::string& given, int n) {
  // By its absolute path where it exists: the case may be written to, and run in, another folder.
  const std::string ux = std::filesystem::exists(given) ? std::filesystem::absolute(given).string() : given;
  return {{"TurbulentInlet", "use_turbulent_inlet", "yes"}, {"TurbulentInlet", "file_ux", ux},
          {"TurbulentInlet", "file_uy", component_file(ux, 1)}, {"TurbulentInlet", "file_uz", component_file(ux, 2)},
          {"TurbulentInlet", "inlet_thickness", std::to_string(std::max(1, (n + 2) / 4))},
          {"TurbulentInlet", "rescale", "1.0"}};
}

}  // namespace

int case_command(const Args& args) {
  try {
    const Options o = parse(args, find_command("case")->options);
    if (o.positional.size() != 1) throw std::invalid_argument("needs one base case (a .ini file or a named case)");
    const std::string base_path = base_file(o);
    const int n = points_per_r(o);
    const io::Parameters base = io::Parameters::load(base_path);
    const campaign::CaseAtResolution c = campaign::case_at_resolution(base, n);
    std::ifstream in(base_path);
    std::stringstream text;
    text << in.rdbuf();
    const std::string stem = std::filesystem::path(base_path).stem().string();
    const std::string out = o.text("--out", stem + "_r" + std::to_string(n) + ".ini");
    if (std::filesystem::exists(out) && !o.has("--force"))
      throw io::InputError(out + ": exists (--force replaces it)");
    const std::string header = "; " + out + ": " + base_path + " at dx = R/" + std::to_string(n) +
                               ", written by wingbeat case (the rules: lib/campaign/case_resolution.hpp)\n";
    std::vector<io::IniOverride> overrides = c.overrides;
    if (o.has("--beats")) {
      const double beats = o.real("--beats");
      if (!(beats > 0) || beats > 1e4) throw std::invalid_argument("--beats: allowed a number of wing beats in (0, 1e4]");
      overrides.push_back({"Time", "Tmax", o.values.at("--beats").front()});
      std::printf("  Tmax = %s (--beats; T = 1)\n", o.values.at("--beats").front().c_str());
    }
    if (base_path != o.positional[0]) std::printf("  base: %s (%s)\n", base_path.c_str(), o.positional[0].c_str());
    if (o.has("--turbulent")) {
      if (base.boolean("TurbulentInlet", "use_turbulent_inlet"))
        throw std::invalid_argument("--turbulent: " + base_path + " has a turbulent inlet already");
      for (auto& t : turbulent_inlet(o.values.at("--turbulent").front(), n)) overrides.push_back(t);
      std::printf("  turbulent inlet: %s (uy, uz beside it), %d columns (0.25 R), rescale = 1: set [TurbulentInlet] rescale\n"
                  "  for the intensity you want (docs/guide/turbulent_bee.md); the field must have ny x nz of the new grid\n",
                  o.values.at("--turbulent").front().c_str(), std::max(1, (n + 2) / 4));
    }
    for (auto& moved : relocated_files(base, out)) {
      std::printf("  %s %s: %s (relative to %s's folder)\n", moved.section.c_str(), moved.key.c_str(), moved.value.c_str(),
                  out.c_str());
      overrides.push_back(moved);
    }
    const std::string written = header + io::ini_with_overrides(text.str(), overrides, base_path);
    // The new file must be a valid case (its relocated file names read from where it is written).
    const io::Parameters made = io::Parameters::from_ini(io::IniFile::parse(written, out));
    std::ofstream(out) << written;
    for (const auto& note : c.notes) std::printf("  %s\n", note.c_str());
    std::printf("wrote %s\n", out.c_str());
    const io::RunConfig run = io::RunConfig::from(made);
    const int ranks = o.has("--ranks") ? static_cast<int>(o.real("--ranks")) : 2;
    if (ranks < 1) throw std::invalid_argument("--ranks: allowed a whole number >= 1");
    std::printf("%s", estimate_text(run, {1, ranks}).c_str());
    for (const auto& w : io::resolution_warnings(run)) std::printf("warning: %s\n", w.c_str());
    std::printf("next: wingbeat check %s, then mpirun -np N wingbeat run %s\n", out.c_str(), out.c_str());
    return 0;
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "wingbeat case: error in input:\n%s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "wingbeat case: %s\n%s", e.what(), command_usage_hint("case").c_str());
    return 2;
  }
}

}  // namespace wingbeat::app
