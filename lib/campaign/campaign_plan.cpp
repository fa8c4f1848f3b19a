#include "campaign/campaign_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "io/ini_file.hpp"
#include "turbulence/precursor_plan.hpp"

namespace wingbeat::campaign {

namespace fs = std::filesystem;

namespace {

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string number(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

/// The base's file references (kinematics, initial fields) as absolute paths: a campaign's
/// runs start in their own folders, where the base's relative names would not resolve.
std::vector<io::IniOverride> absolute_references(const io::IniFile& base, const fs::path& base_dir) {
  std::vector<io::IniOverride> out;
  for (const auto& e : base.entries())
    if (const std::string absolute = io::file_reference_beside(e.value, base_dir.string()); !absolute.empty())
      out.push_back({e.section, e.key, absolute});
  return out;
}

double run_steps(const CampaignConfig& c, double intensity) {
  const auto& b = c.base;
  if (b.dt_fixed > 0) return std::ceil(c.beats / b.dt_fixed);
  double dx = 1e300;
  for (int a = 0; a < 3; ++a) dx = std::min(dx, b.length[a] / static_cast<double>(b.n[a]));
  const double u = c.cost.run_u_max + c.cost.inflow_factor * intensity * b.u_inf;
  return std::ceil(c.beats * u / (b.cfl * dx));
}

double points(const std::array<long, 3>& n) { return static_cast<double>(n[0]) * n[1] * n[2]; }

}  // namespace

std::string state_file_text(const StateSpec& s) {
  return "; written by `wingbeat campaign` (docs/guide/campaigns.md)\n[State]\nseries=" + s.series + ";\nintensity=" +
         number(s.intensity) + ";\nintegral_scale=" + number(s.integral) + ";\n";
}

std::string statistics_file_text(const CampaignConfig& c) {
  return "; written by `wingbeat campaign " + c.file + "`: what `wingbeat post campaign-stats` uses by default\n"
         "[Statistics]\nbeats=" + std::to_string(c.stats_beats[0]) + " " + std::to_string(c.stats_beats[1]) +
         ";\nlast_cycles=" + std::to_string(c.last_cycles[0]) + " " + std::to_string(c.last_cycles[1]) + ";\n";
}

CampaignPlan plan_campaign(const CampaignConfig& c) {
  CampaignPlan plan;
  const fs::path root(c.folder);
  const std::string base_text = text_of(c.base.path);
  const io::IniFile base_ini = io::IniFile::parse(base_text, c.base.path);
  std::vector<io::IniOverride> common = absolute_references(base_ini, fs::path(c.base.path).parent_path());
  if (c.grid)
    for (int a = 0; a < 3; ++a) common.push_back({"Resolution", std::string("n") + "xyz"[a], std::to_string((*c.grid)[a])});
  common.insert(common.end(), c.resolution_overrides.begin(), c.resolution_overrides.end());
  common.push_back({"Time", "Tmax", number(c.beats)});
  if (c.checkpoint_every > 0) common.push_back({"Saving", "it_checkpoint", std::to_string(c.checkpoint_every)});

  auto run_task = [&](Task t, std::vector<io::IniOverride> overrides, double intensity) {
    t.ranks = c.ranks_per_run;
    t.n = c.base.n;
    t.steps = run_steps(c, intensity);
    t.core_hours = t.steps * points(t.n) * c.cost.run / 3600.0;
    t.parameter_file = "params.ini";
    overrides.insert(overrides.begin(), common.begin(), common.end());
    t.parameters = "; written by `wingbeat campaign " + c.file + "` from " + c.base.path + "\n" +
                   io::ini_with_overrides(base_text, overrides, c.base.path);
    return t;
  };

  if (c.laminar) {
    Task t;
    t.id = "laminar";
    t.kind = TaskKind::laminar;
    t.folder = (root / "laminar").string();
    plan.tasks.push_back(run_task(t, {{"TurbulentInlet", "use_turbulent_inlet", "no"}}, 0.0));
  }

  for (std::size_t k = 0; k < c.states.size(); ++k) {
    const StateSpec& s = c.states[k];
    turbulence::InflowTarget target;
    target.intensity = s.intensity;
    target.integral = s.integral;
    target.u_inf = c.base.u_inf;
    target.nu = c.base.nu;
    target.n = static_cast<int>(c.precursor_grid(s));
    target.box = c.base.length[1];
    const turbulence::PrecursorPlan p = turbulence::plan_precursor(target);
    if (p.integral_capped && s.fields.empty())
      plan.notes.push_back(s.name + ": Lambda = " + number(s.integral) + " R does not fit the " + number(target.box) +
                           " R box (kf >= 1): the precursor is planned for Lambda = " + number(p.insect.integral) + " R");
    if (p.precursor.kmax_eta < 1.0 && s.fields.empty())
      plan.notes.push_back(s.name + ": the precursor's kmax*eta = " + number(p.precursor.kmax_eta) + " at n = " +
                           std::to_string(target.n) + " (< 1: the dissipation range is under-resolved)");

    std::string field_folder = s.fields;
    if (s.fields.empty()) {
      Task pre;
      pre.id = s.name + "/precursor";
      pre.kind = TaskKind::precursor;
      pre.folder = (root / s.name / "precursor").string();
      pre.state = s.name;
      pre.ranks = c.precursor_ranks > 0 ? c.precursor_ranks : c.ranks_per_run;
      pre.n = {target.n, target.n, target.n};
      pre.parameter_file = "hit_precursor.ini";
      std::vector<io::IniOverride> o{{"InitialCondition", "seed", std::to_string(c.seed + static_cast<int>(k))}};
      if (c.checkpoint_every > 0) o.push_back({"Saving", "it_checkpoint", std::to_string(c.checkpoint_every)});
      const std::string planned = turbulence::precursor_parameter_file(target, p, c.realizations - 1, c.saves_apart);
      pre.parameters = io::ini_with_overrides(planned, o, pre.id);
      const io::IniFile written = io::IniFile::parse(pre.parameters, pre.id);
      const double tmax = std::stod(written.find("Time", "Tmax")->value);
      const double dx = 2.0 * std::numbers::pi / target.n;
      pre.steps = std::ceil(tmax * c.cost.precursor_u_max / (0.3 * dx));  // the planner's CFL is 0.3
      pre.core_hours = pre.steps * points(pre.n) * c.cost.precursor / 3600.0;
      field_folder = pre.folder;
      plan.tasks.push_back(pre);
    }
    const int thickness = c.inlet_thickness;  // read_campaign resolved the default (0.25 R)
    for (int r = 1; r <= c.realizations; ++r) {
      Task t;
      char id[16];
      std::snprintf(id, sizeof id, "r%02d", r);
      t.id = s.name + "/" + id;
      t.kind = TaskKind::realization;
      t.folder = (root / s.name / id).string();
      t.state = s.name;
      t.realization = r;
      t.depends_on = s.fields.empty() ? s.name + "/precursor" : "";
      t.field_folder = field_folder;
      t.field_index = r - 1;
      t.field_n = c.base.n[1];
      t.precursor_n = s.fields.empty() ? target.n : 0;  // given fields: their grid is read when they are resampled
      plan.tasks.push_back(run_task(t,
                                    {{"TurbulentInlet", "use_turbulent_inlet", "yes"},
                                     {"TurbulentInlet", "rescale", number(p.rescale)},
                                     {"TurbulentInlet", "inlet_thickness", std::to_string(thickness)},
                                     {"TurbulentInlet", "file_ux", kInflowFiles[0]},
                                     {"TurbulentInlet", "file_uy", kInflowFiles[1]},
                                     {"TurbulentInlet", "file_uz", kInflowFiles[2]}},
                                    s.intensity));
    }
  }
  // Precursors first: the runs wait for them, the laminar run does not.
  std::stable_partition(plan.tasks.begin(), plan.tasks.end(), [](const Task& t) { return t.kind == TaskKind::precursor; });
  for (const auto& t : plan.tasks) plan.core_hours += t.core_hours;
  return plan;
}

}  // namespace wingbeat::campaign
