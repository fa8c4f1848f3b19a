// `wingbeat case BASE.ini --resolution N [--out FILE]`: a case file at dx = R/N from a base case,
// by the project's rules (lib/campaign/case_resolution.hpp). It writes a file and runs nothing;
// it prints the new case's memory per rank and time step (as `wingbeat check` does).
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

}  // namespace

int case_command(const Args& args) {
  try {
    const Options o = parse(args, find_command("case")->options);
    if (o.positional.size() != 1 || !o.has("--resolution"))
      throw std::invalid_argument("needs a base case file and --resolution N (points per R)");
    const std::string& base_path = o.positional[0];
    const double n = o.real("--resolution");
    if (n != std::floor(n)) throw std::invalid_argument("--resolution takes a whole number of points per R");
    const io::Parameters base = io::Parameters::load(base_path);
    const campaign::CaseAtResolution c = campaign::case_at_resolution(base, static_cast<int>(n));
    std::ifstream in(base_path);
    std::stringstream text;
    text << in.rdbuf();
    const std::string stem = std::filesystem::path(base_path).stem().string();
    const std::string out = o.text("--out", stem + "_r" + std::to_string(static_cast<int>(n)) + ".ini");
    if (std::filesystem::exists(out) && !o.has("--force"))
      throw io::InputError(out + ": exists (--force replaces it)");
    const std::string header = "; " + out + ": " + base_path + " at dx = R/" + std::to_string(static_cast<int>(n)) +
                               ", written by wingbeat case (the rules: lib/campaign/case_resolution.hpp)\n";
    std::vector<io::IniOverride> overrides = c.overrides;
    if (o.has("--beats")) {
      const double beats = o.real("--beats");
      if (!(beats > 0) || beats > 1e4) throw std::invalid_argument("--beats: allowed a number of wing beats in (0, 1e4]");
      overrides.push_back({"Time", "Tmax", o.values.at("--beats").front()});
      std::printf("  Tmax = %s (--beats; T = 1)\n", o.values.at("--beats").front().c_str());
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
