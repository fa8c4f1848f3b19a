#pragma once
/// \file campaign_plan.hpp
/// The tasks of a campaign: per state a HIT precursor (planned by turbulence::plan_precursor)
/// unless the state names finished fields, then one run per realization, each with its own
/// field of that precursor (the saves lie `saves_apart` >= 10 turnover times apart), and the
/// laminar reference. Every task has its folder, its parameter file's text, the task it waits
/// for, and an estimate of its cost (steps × points × the measured cost per point and step).

#include <array>
#include <string>
#include <vector>

#include "campaign/campaign_config.hpp"
#include "io/ini_edit.hpp"

namespace wingbeat::campaign {

enum class TaskKind { precursor, realization, laminar };

struct Task {
  std::string id;             ///< "STATE/precursor", "STATE/r01", "laminar": also the folder below the campaign's
  TaskKind kind = TaskKind::laminar;
  std::string folder;         ///< absolute
  std::string state;          ///< "" for the laminar reference
  int realization = 0;        ///< 1-based; 0 for the others
  std::string depends_on;     ///< the id of the precursor a realization waits for, or ""
  int ranks = 1;
  std::array<long, 3> n{};
  double steps = 0.0;         ///< estimated
  double core_hours = 0.0;    ///< estimated
  std::string parameter_file; ///< its name in the folder
  std::string parameters;     ///< its text
  /// A realization's inflow: field `field_index` (0-based, in time order) of the precursor
  /// folder `field_folder`, resampled to `field_n`³ unless the precursor's n is that (0: not
  /// known, the fields a state names are always resampled).
  std::string field_folder;
  int field_index = 0;
  long field_n = 0, precursor_n = 0;
};

struct CampaignPlan {
  std::vector<Task> tasks;  ///< precursors first, then the laminar run and the realizations
  double core_hours = 0.0;
  std::vector<std::string> notes;  ///< what the precursor planner warns about, per state
};

/// Throws std::invalid_argument where the precursor planner refuses a state.
CampaignPlan plan_campaign(const CampaignConfig& c);

/// The text of a state's state.ini (what `wingbeat post campaign-stats` reads).
std::string state_file_text(const StateSpec& s);

/// The campaign's statistics settings, kept in the campaign folder (kStatisticsFile) so that
/// `wingbeat post campaign-stats DIR` run by hand uses the campaign's beats, not its defaults.
inline constexpr const char* kStatisticsFile = "statistics.ini";
std::string statistics_file_text(const CampaignConfig& c);

/// The file names the inlet of a realization reads, in its folder.
inline constexpr std::array<const char*, 3> kInflowFiles{"ux_turb.h5", "uy_turb.h5", "uz_turb.h5"};

}  // namespace wingbeat::campaign
